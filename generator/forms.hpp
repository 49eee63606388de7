#pragma once
// The multilinear forms of one scheme and degree: the per-facet tensor A^(d) of
// the paper (Corollary 1 plus calibration plus the gauge rule), its gauge
// direction X^(d), and the global form that the evaluators contract.

#include "schemes.hpp"

#include <gmpxx.h>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace generator {

/// A failed solve or a failed exact check; the message names scheme, degree and cause.
struct generation_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Numbers sharing one positive denominator.
struct integer_vector {
    std::vector<mpz_class> numerators;
    mpz_class denominator = 1;
};

/// The reduced unknowns: A_{i_1..i_{d+1}, j} with i_1 <= .. <= i_{d+1}, 0-based,
/// enumerated in lexicographic order of (i_1, .., i_{d+1}, j).
class reduced_index {
public:
    reduced_index(int support, int degree);
    int support() const { return m_; }
    int degree() const { return d_; }
    std::size_t size() const { return multisets_.size() * static_cast<std::size_t>(m_); }
    std::size_t multiset_count() const { return multisets_.size(); }
    const std::vector<int>& multiset(std::size_t k) const { return multisets_[k]; }
    /// Rank of the sorted version of `indices` (d+1 of them) among the multisets.
    std::size_t rank_of_unsorted(const int* indices) const;
    std::size_t id(std::size_t multiset_rank, int j) const { return multiset_rank * m_ + static_cast<std::size_t>(j); }
    /// The reversed index sigma(i) = m-1-i applied to every slot.
    std::size_t mirror(std::size_t id) const;

private:
    int m_, d_;
    std::vector<std::vector<int>> multisets_;
    std::vector<std::size_t> rank_by_key_;  // key: base-m digits of the sorted tuple
};

/// The global form of M_{p,q}: offsets (x offsets then y offsets) -> numerator.
using global_form = std::map<std::vector<std::uint8_t>, mpz_class>;

struct degree_forms {
    int degree = 0;
    integer_vector tensor;   // A^(d) on the reduced index
    integer_vector gauge;    // X^(d) on the reduced index, -1 at the gauge index
    std::vector<int> gauge_index;      // full index (i_1..i_{d+2}) 0-based where A vanishes
    std::vector<global_form> moments;  // p = 0 .. d (q = d - p), zero terms left out
    mpz_class moment_denominator = 1;  // shared by the moments of this degree
    std::size_t unknowns = 0;          // after the symmetry reductions
    double seconds = 0;
};

/// Solves, calibrates, fixes the gauge and verifies exactly; throws generation_error.
degree_forms solve_degree(const scheme_spec& scheme, int degree);

/// The refinement matrices S^1, S^2 (m x m) of a mask.
std::vector<std::vector<std::vector<mpq_class>>> refinement_matrices(const std::vector<mpq_class>& mask);

}  // namespace generator
