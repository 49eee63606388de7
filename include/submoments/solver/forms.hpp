// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The exact solver: the multilinear forms of one binary scheme and one degree d, by the
/// method of the paper (Hakenberg, Reif, Schaefer, Warren): the per-facet tensor A^(d) in the
/// nullspace of E - I (Corollary 1), calibrated on the unit square, in a fixed gauge, its gauge
/// direction X^(d), and the global form that the evaluators contract. Every result is verified
/// exactly by routes other than the one that produced it. Needs GMP; used by the table generator
/// and by custom.hpp. Nothing here throws except std::bad_alloc: a failure is a sentence.

#include <gmpxx.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "dixon.hpp"
#include "../masks.hpp"
#include "modular.hpp"

namespace submoments::solver {

/// Numbers sharing one positive denominator.
struct integer_vector {
    std::vector<mpz_class> numerators;
    mpz_class denominator = 1;
};

/// The reduced unknowns: A_{i_1..i_{d+1}, j} with i_1 <= .. <= i_{d+1}, 0-based,
/// enumerated in lexicographic order of (i_1, .., i_{d+1}, j).
class reduced_index {
public:
    inline reduced_index(int support, int degree);
    int support() const { return m_; }
    int degree() const { return d_; }
    std::size_t size() const { return multisets_.size() * static_cast<std::size_t>(m_); }
    std::size_t multiset_count() const { return multisets_.size(); }
    const std::vector<int>& multiset(std::size_t k) const { return multisets_[k]; }
    /// Rank of the sorted version of `indices` (d+1 of them) among the multisets.
    inline std::size_t rank_of_unsorted(const int* indices) const;
    std::size_t id(std::size_t multiset_rank, int j) const { return multiset_rank * m_ + static_cast<std::size_t>(j); }
    /// The reversed index sigma(i) = m-1-i applied to every slot.
    inline std::size_t mirror(std::size_t id) const;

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

/// The refinement matrices S^1 .. S^k (M x M, M the facet support) of a k-ary mask a_0 .. a_m.
/// A facet depends on the control points P_{-M+1} .. P_0 (local index u = j + M - 1); its sub-facet
/// h (0-based) on the refined points Q_{h-M+1} .. Q_h, with Q_i = sum_j a_{i - k j} P_j, so
/// S^h[r][u] = a((k - 1)(M - 1) + h + r - k u). For k = 2 that is the paper's
/// S1[r][i] = a(m + r - 2i), S2[r][i] = a(m + r + 1 - 2i) (1-based r, i).
inline std::vector<std::vector<std::vector<mpq_class>>> refinement_matrices(const std::vector<mpq_class>& mask) {
    const int m = static_cast<int>(mask.size()) - 1;
    const int k = mask_arity(mask);
    const int support = facet_support(mask);
    auto a = [&](int j) { return j < 0 || j > m ? mpq_class(0) : mask[static_cast<std::size_t>(j)]; };
    const auto size = static_cast<std::size_t>(support);
    std::vector<std::vector<std::vector<mpq_class>>> s(
        static_cast<std::size_t>(k), std::vector<std::vector<mpq_class>>(size, std::vector<mpq_class>(size)));
    for (int h = 0; h < k; ++h)
        for (int r = 0; r < support; ++r)
            for (int u = 0; u < support; ++u)
                s[static_cast<std::size_t>(h)][static_cast<std::size_t>(r)][static_cast<std::size_t>(u)] =
                    a((k - 1) * (support - 1) + h + r - k * u);
    return s;
}

namespace detail {

// Two primes below 2^31; the second is used when the first divides something it must not.
constexpr std::uint64_t first_prime = 2147483647;   // 2^31 - 1
constexpr std::uint64_t second_prime = 2147483629;  // 2^31 - 19

inline std::size_t power(std::size_t base, int exponent) {
    std::size_t r = 1;
    for (int i = 0; i < exponent; ++i) r *= base;
    return r;
}


using integer_matrix = std::vector<std::vector<std::int64_t>>;  // m x m

/// S^h, h < k, scaled by the mask's common denominator, so that their entries are integers.
struct scaled_refinement {
    std::int64_t scale = 1;
    std::vector<integer_matrix> s;
};

/// False (and `error` says why) when the mask's denominators are too large for 64-bit integers.
inline bool scale_refinement(const std::vector<mpq_class>& mask, scaled_refinement& r, std::string& error) {
    const auto matrices = refinement_matrices(mask);
    mpz_class scale = 1;
    for (const auto& a : mask) mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), a.get_den().get_mpz_t());
    if (!scale.fits_slong_p() || scale > 1 << 20) {
        error = "the mask's common denominator " + scale.get_str() + " is too large (at most 2^20)";
        return false;
    }
    r.scale = scale.get_si();
    const std::size_t m = matrices[0].size();
    r.s.resize(matrices.size());
    for (std::size_t h = 0; h < matrices.size(); ++h) {
        r.s[h].assign(m, std::vector<std::int64_t>(m));
        for (std::size_t i = 0; i < m; ++i)
            for (std::size_t j = 0; j < m; ++j) {
                mpq_class v = matrices[h][i][j] * scale;
                r.s[h][i][j] = mpz_class(v.get_num()).get_si();
            }
    }
    return true;
}

/// Calls f(tuple) for every ordered tuple in [0, m)^length.
template <class F>
void for_each_tuple(int m, int length, F&& f) {
    std::vector<int> t(static_cast<std::size_t>(length), 0);
    while (true) {
        f(t);
        int l = length - 1;
        while (l >= 0 && t[static_cast<std::size_t>(l)] == m - 1) t[static_cast<std::size_t>(l--)] = 0;
        if (l < 0) return;
        ++t[static_cast<std::size_t>(l)];
    }
}

/// Rows of s^(d+2) E on the reduced index: A_u = sum_v E[u][v] A_v (Corollary 1).
inline std::vector<std::vector<std::pair<std::size_t, std::int64_t>>> invariance_rows(const reduced_index& index,
                                                                              const scaled_refinement& r) {
    const int m = index.support(), d = index.degree();
    std::vector<std::vector<std::pair<std::size_t, std::int64_t>>> rows(index.size());
    std::vector<std::int64_t> by_multiset(index.multiset_count());
    std::vector<std::int64_t> row(index.size());
    std::vector<std::size_t> touched;
    for (std::size_t target = 0; target < index.multiset_count(); ++target) {
        const std::vector<int>& in = index.multiset(target);
        // For each h: c(alpha) = sum over orderings a of alpha of prod_l S^h[a_l][in_l].
        std::vector<std::vector<std::int64_t>> c(r.s.size());
        for (std::size_t h = 0; h < r.s.size(); ++h) {
            std::fill(by_multiset.begin(), by_multiset.end(), 0);
            for_each_tuple(m, d + 1, [&](const std::vector<int>& a) {
                std::int64_t product = 1;
                for (int l = 0; l <= d && product != 0; ++l) product *= r.s[h][a[l]][in[l]];
                if (product != 0) by_multiset[index.rank_of_unsorted(a.data())] += product;
            });
            c[h] = by_multiset;
        }
        for (int j = 0; j < m; ++j) {
            for (std::size_t h = 0; h < r.s.size(); ++h)
                for (std::size_t alpha = 0; alpha < index.multiset_count(); ++alpha) {
                    if (c[h][alpha] == 0) continue;
                    for (int b = 0; b < m; ++b) {
                        const std::int64_t v = c[h][alpha] * r.s[h][b][j];
                        if (v == 0) continue;
                        const std::size_t column = index.id(alpha, b);
                        if (row[column] == 0) touched.push_back(column);
                        row[column] += v;
                    }
                }
            auto& out = rows[index.id(target, j)];
            std::sort(touched.begin(), touched.end());
            for (std::size_t column : touched)
                if (row[column] != 0) out.emplace_back(column, row[column]);
            for (std::size_t column : touched) row[column] = 0;
            touched.clear();
        }
    }
    return rows;
}

/// The reduced unknowns restricted to tensors with A_u = sign * A_mirror(u).
struct mirrored_space {
    std::vector<std::size_t> representative;  // reduced id of each unknown
    std::vector<std::ptrdiff_t> unknown_of;   // reduced id -> unknown, or -1 when forced to zero
    std::vector<int> sign_of;                 // reduced id -> +1 / -1 relative to its unknown
};

inline mirrored_space mirror_space(const reduced_index& index, int sign) {
    mirrored_space space;
    space.unknown_of.assign(index.size(), -1);
    space.sign_of.assign(index.size(), 0);
    for (std::size_t u = 0; u < index.size(); ++u) {
        const std::size_t partner = index.mirror(u);
        if (u > partner) continue;
        if (u == partner && sign < 0) continue;  // antisymmetric: a fixed entry is zero
        const auto k = static_cast<std::ptrdiff_t>(space.representative.size());
        space.representative.push_back(u);
        space.unknown_of[u] = k;
        space.sign_of[u] = 1;
        space.unknown_of[partner] = k;
        space.sign_of[partner] = u == partner ? 1 : sign;
    }
    return space;
}

/// (s^(d+2) E - s^(d+2) I) restricted to a mirrored space, one row per unknown.
inline sparse_integer_matrix restricted_system(const std::vector<std::vector<std::pair<std::size_t, std::int64_t>>>& rows,
                                        const mirrored_space& space, std::int64_t diagonal) {
    sparse_integer_matrix b;
    const std::size_t n = space.representative.size();
    b.columns = n;
    b.rows.resize(n);
    std::vector<std::int64_t> dense(n);
    for (std::size_t k = 0; k < n; ++k) {
        std::fill(dense.begin(), dense.end(), 0);
        for (const auto& [column, value] : rows[space.representative[k]]) {
            const std::ptrdiff_t unknown = space.unknown_of[column];
            if (unknown >= 0) dense[static_cast<std::size_t>(unknown)] += space.sign_of[column] * value;
        }
        dense[k] -= diagonal;
        for (std::size_t c = 0; c < n; ++c)
            if (dense[c] != 0) b.rows[k].push_back({c, dense[c]});
    }
    return b;
}

template <std::uint64_t P>
residue_matrix to_residues(const sparse_integer_matrix& b) {
    residue_matrix m;
    m.size = b.rows.size();
    m.entries.assign(m.size * m.size, 0);
    for (std::size_t r = 0; r < m.size; ++r)
        for (const auto& e : b.rows[r]) m.row(r)[e.column] = static_cast<std::uint32_t>(modular<P>::from_signed(e.value));
    return m;
}

template <std::uint64_t P>
std::optional<std::vector<std::vector<mpq_class>>> nullspace_with(const sparse_integer_matrix& b,
                                                                   std::size_t expected_dimension,
                                                                   std::size_t& dimension_found) {
    const echelon_shape shape = row_echelon<P>(to_residues<P>(b));
    dimension_found = shape.free_columns.size();
    if (dimension_found != expected_dimension) return std::nullopt;
    // Square, nonsingular subsystem on the pivot rows and columns; free columns move right.
    std::vector<std::ptrdiff_t> position(b.columns, -1);
    for (std::size_t k = 0; k < shape.pivot_columns.size(); ++k)
        position[shape.pivot_columns[k]] = static_cast<std::ptrdiff_t>(k);
    sparse_integer_matrix sub;
    sub.columns = shape.pivot_columns.size();
    std::vector<std::vector<std::int64_t>> rhs(shape.free_columns.size(),
                                               std::vector<std::int64_t>(shape.pivot_rows.size(), 0));
    for (std::size_t r = 0; r < shape.pivot_rows.size(); ++r) {
        std::vector<sparse_integer_matrix::entry> row;
        for (const auto& e : b.rows[shape.pivot_rows[r]]) {
            if (position[e.column] >= 0) {
                row.push_back({static_cast<std::size_t>(position[e.column]), e.value});
                continue;
            }
            for (std::size_t f = 0; f < shape.free_columns.size(); ++f)
                if (shape.free_columns[f] == e.column) rhs[f][r] = -e.value;
        }
        sub.rows.push_back(std::move(row));
    }
    auto solved = dixon_solve<P>(sub, rhs);
    if (!solved) return std::nullopt;
    std::vector<std::vector<mpq_class>> basis;
    for (std::size_t f = 0; f < shape.free_columns.size(); ++f) {
        std::vector<mpq_class> v(b.columns, 0);
        for (std::size_t k = 0; k < shape.pivot_columns.size(); ++k) v[shape.pivot_columns[k]] = (*solved)[f][k];
        v[shape.free_columns[f]] = 1;
        basis.push_back(std::move(v));
    }
    return basis;
}

template <std::uint64_t P>
std::size_t nullity(const sparse_integer_matrix& b) {
    return row_echelon<P>(to_residues<P>(b)).free_columns.size();
}

/// Rational vector -> common denominator and integer numerators, in lowest terms.
inline integer_vector to_integers(const std::vector<mpq_class>& v) {
    integer_vector r;
    for (const auto& x : v) mpz_lcm(r.denominator.get_mpz_t(), r.denominator.get_mpz_t(), x.get_den().get_mpz_t());
    r.numerators.reserve(v.size());
    for (const auto& x : v) r.numerators.push_back(x.get_num() * (r.denominator / x.get_den()));
    return r;
}

/// Which corner of the calibration polygon P_c (each corner m-1 times) point k is.
struct calibration_polygon {
    int m;
    std::size_t size() const { return 4 * static_cast<std::size_t>(m - 1); }
    int corner(std::size_t k) const { return static_cast<int>((k % size()) / static_cast<std::size_t>(m - 1)); }
    int x(std::size_t k) const { const int c = corner(k); return c == 1 || c == 2; }
    int y(std::size_t k) const { const int c = corner(k); return c == 2 || c == 3; }
};

/// count_p[u]: how often the monomial of reduced entry u is 1 on P_c, over facets and orderings;
/// M_{p,q}(P_c) = sum_u A_u count_p[u] / (p+1).
inline std::vector<std::vector<long>> calibration_counts(const reduced_index& index) {
    const int m = index.support(), d = index.degree();
    const calibration_polygon square{m};
    std::vector<std::vector<long>> counts(static_cast<std::size_t>(d + 1), std::vector<long>(index.size(), 0));
    for (std::size_t k = 0; k < square.size(); ++k)
        for_each_tuple(m, d + 1, [&](const std::vector<int>& a) {
            const std::size_t rank = index.rank_of_unsorted(a.data());
            for (int p = 0; p <= d; ++p) {
                bool one = true;
                for (int l = 0; l <= d && one; ++l) one = l <= p ? square.x(k + a[l]) : square.y(k + a[l]);
                if (!one) continue;
                for (int j = 0; j < m; ++j)
                    if (square.y(k + static_cast<std::size_t>(j))) ++counts[p][index.id(rank, j)];
            }
        });
    return counts;
}

/// The full tensor (all m^(d+2) entries, i_1 most significant) of a reduced one.
inline std::vector<mpz_class> full_tensor(const reduced_index& index, const std::vector<mpz_class>& reduced) {
    const int m = index.support(), d = index.degree();
    std::vector<mpz_class> full;
    full.reserve(power(static_cast<std::size_t>(m), d + 2));
    for_each_tuple(m, d + 2, [&](const std::vector<int>& i) {
        full.push_back(reduced[index.id(index.rank_of_unsorted(i.data()), i[static_cast<std::size_t>(d + 1)])]);
    });
    return full;
}

/// Whether sum_h (S^h)^T x .. x (S^h)^T T = T, checked on the full tensor by mode products.
inline bool invariant(const reduced_index& index, const scaled_refinement& r, const std::vector<mpz_class>& reduced) {
    const int m = index.support(), d = index.degree();
    const std::vector<mpz_class> tensor = full_tensor(index, reduced);
    std::vector<mpz_class> total(tensor.size(), 0);
    for (std::size_t h = 0; h < r.s.size(); ++h) {
        std::vector<mpz_class> t = tensor, next(tensor.size());
        for (int axis = 0; axis < d + 2; ++axis) {
            const std::size_t stride = power(static_cast<std::size_t>(m), d + 1 - axis);
            for (std::size_t flat = 0; flat < t.size(); ++flat) {
                const std::size_t i = (flat / stride) % static_cast<std::size_t>(m);
                const std::size_t base = flat - i * stride;
                mpz_class& out = next[flat];
                out = 0;
                for (int a = 0; a < m; ++a) {
                    const std::int64_t s = r.s[h][static_cast<std::size_t>(a)][i];
                    const mpz_class& v = t[base + static_cast<std::size_t>(a) * stride];
                    if (s > 0) mpz_addmul_ui(out.get_mpz_t(), v.get_mpz_t(), static_cast<unsigned long>(s));
                    if (s < 0) mpz_submul_ui(out.get_mpz_t(), v.get_mpz_t(), static_cast<unsigned long>(-s));
                }
            }
            std::swap(t, next);
        }
        for (std::size_t k = 0; k < t.size(); ++k) total[k] += t[k];
    }
    mpz_class scale;
    mpz_ui_pow_ui(scale.get_mpz_t(), static_cast<unsigned long>(r.scale), static_cast<unsigned long>(d + 2));
    for (std::size_t k = 0; k < tensor.size(); ++k)
        if (total[k] != scale * tensor[k]) return false;
    return true;
}

/// Global forms of M_{p,q}, p = 0..d, of a reduced tensor: every ordered entry's monomial,
/// shifted so that its smallest offset is 0. Numerators over denominator * lcm(1..d+1).
inline std::vector<global_form> global_forms(const reduced_index& index, const std::vector<mpz_class>& reduced,
                                      long& denominator_factor) {
    const int m = index.support(), d = index.degree();
    long l = 1;
    for (long k = 1; k <= d + 1; ++k) l = std::lcm(l, k);
    denominator_factor = l;
    std::vector<global_form> forms(static_cast<std::size_t>(d + 1));
    std::vector<std::uint8_t> offsets(static_cast<std::size_t>(d + 2));
    for_each_tuple(m, d + 2, [&](const std::vector<int>& i) {
        const mpz_class& a = reduced[index.id(index.rank_of_unsorted(i.data()), i[static_cast<std::size_t>(d + 1)])];
        if (a == 0) return;
        const int low = *std::min_element(i.begin(), i.end());
        for (int p = 0; p <= d; ++p) {
            for (int k = 0; k < d + 2; ++k) offsets[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(i[static_cast<std::size_t>(k)] - low);
            std::sort(offsets.begin(), offsets.begin() + p + 1);
            std::sort(offsets.begin() + p + 1, offsets.end());
            forms[static_cast<std::size_t>(p)][offsets] += a * (l / (p + 1));
        }
    });
    for (auto& form : forms)
        for (auto it = form.begin(); it != form.end();) it = it->second == 0 ? form.erase(it) : std::next(it);
    return forms;
}

/// M_{p,q} of the calibration polygon from a global form (numerators over `denominator`).
inline mpq_class evaluate_on_square(const global_form& form, int m, int p, const mpz_class& denominator) {
    const calibration_polygon square{m};
    mpz_class sum = 0;
    for (std::size_t k = 0; k < square.size(); ++k)
        for (const auto& [offsets, numerator] : form) {
            bool one = true;
            for (std::size_t s = 0; s < offsets.size() && one; ++s)
                one = static_cast<int>(s) <= p ? square.x(k + offsets[s]) : square.y(k + offsets[s]);
            if (one) sum += numerator;
        }
    mpq_class r(sum, denominator);
    r.canonicalize();
    return r;
}

}  // namespace detail

reduced_index::reduced_index(int support, int degree) : m_(support), d_(degree) {
    rank_by_key_.assign(detail::power(static_cast<std::size_t>(m_), d_ + 1), std::numeric_limits<std::size_t>::max());
    std::vector<int> t(static_cast<std::size_t>(d_ + 1), 0);
    while (true) {
        std::size_t key = 0;
        for (int v : t) key = key * static_cast<std::size_t>(m_) + static_cast<std::size_t>(v);
        rank_by_key_[key] = multisets_.size();
        multisets_.push_back(t);
        int l = d_;
        while (l >= 0 && t[static_cast<std::size_t>(l)] == m_ - 1) --l;
        if (l < 0) break;
        const int v = t[static_cast<std::size_t>(l)] + 1;
        for (int k = l; k <= d_; ++k) t[static_cast<std::size_t>(k)] = v;
    }
}

std::size_t reduced_index::rank_of_unsorted(const int* indices) const {
    int sorted[16];
    std::copy(indices, indices + d_ + 1, sorted);
    std::sort(sorted, sorted + d_ + 1);
    std::size_t key = 0;
    for (int l = 0; l <= d_; ++l) key = key * static_cast<std::size_t>(m_) + static_cast<std::size_t>(sorted[l]);
    return rank_by_key_[key];
}

std::size_t reduced_index::mirror(std::size_t id) const {
    const std::vector<int>& in = multisets_[id / static_cast<std::size_t>(m_)];
    int mirrored[16];
    for (int l = 0; l <= d_; ++l) mirrored[l] = m_ - 1 - in[static_cast<std::size_t>(l)];
    const int j = static_cast<int>(id % static_cast<std::size_t>(m_));
    return this->id(rank_of_unsorted(mirrored), m_ - 1 - j);
}


namespace detail {

/// The invariance system on the antisymmetric and the symmetric reduced unknowns.
struct invariance_system {
    reduced_index index;
    scaled_refinement refinement;
    mirrored_space odd, even;
    sparse_integer_matrix odd_system, even_system;
};

/// Step 1: the checks on the input, and the system (E - I) x = 0 of Corollary 1, scaled to
/// integers. The system is built and lifted in 64-bit integers: every entry of s^(d+2) E,
/// summed over the (d+1)! orderings and the k sub-facets, times the number of unknowns, must stay
/// below 2^62.
inline std::optional<invariance_system> build_system(const std::vector<mpq_class>& mask, int degree,
                                                     std::string& error) {
    error = submoments::detail::mask_problem(mask);
    if (!error.empty()) return std::nullopt;
    if (mask != trimmed_mask(mask)) {
        error = "the mask has zero weights at its ends; trim them first (trimmed_mask)";
        return std::nullopt;
    }
    if (degree < 0 || degree > 4) {
        error = "degrees 0 to 4 are supported";
        return std::nullopt;
    }
    invariance_system sys{reduced_index(facet_support(mask), degree), {}, {}, {}, {}, {}};
    if (!scale_refinement(mask, sys.refinement, error)) return std::nullopt;
    const scaled_refinement& r = sys.refinement;
    std::int64_t largest = 0;
    for (const auto& s : r.s)
        for (const auto& row : s)
            for (std::int64_t v : row) largest = std::max(largest, v < 0 ? -v : v);
    mpz_class bound = r.s.size() * sys.index.size();
    for (int k = 1; k <= degree + 1; ++k) bound *= k;
    for (int k = 0; k < degree + 2; ++k) bound *= std::max<std::int64_t>(largest, r.scale);
    if (bound >= mpz_class(1) << 62) {
        error = "the mask's weights, scaled to integers by their common denominator " + std::to_string(r.scale) +
                ", are too large for the solver's 64-bit integer arithmetic";
        return std::nullopt;
    }
    const auto rows = invariance_rows(sys.index, r);
    mpz_class diagonal;
    mpz_ui_pow_ui(diagonal.get_mpz_t(), static_cast<unsigned long>(r.scale), static_cast<unsigned long>(degree + 2));
    // The integral solution is antisymmetric under the mirror i -> m-1-i (the mask is
    // symmetric), and so is the gauge; solve there, and show the symmetric part is trivial.
    sys.odd = mirror_space(sys.index, -1);
    sys.even = mirror_space(sys.index, +1);
    sys.odd_system = restricted_system(rows, sys.odd, diagonal.get_si());
    sys.even_system = restricted_system(rows, sys.even, diagonal.get_si());
    return sys;
}

/// Step 2: a basis of the nullspace (dimension 2: the moment and the gauge), on the reduced index.
inline std::optional<std::vector<std::vector<mpq_class>>> nullspace_basis(const invariance_system& sys,
                                                                         std::string& error) {
    std::size_t odd_nullity = 0;
    auto basis = nullspace_with<first_prime>(sys.odd_system, 2, odd_nullity);
    if (!basis) basis = nullspace_with<second_prime>(sys.odd_system, 2, odd_nullity);
    if (!basis) {
        error = "the nullspace of E - I (antisymmetric part) has dimension " + std::to_string(odd_nullity) +
                ", expected 2 (the moment and the gauge)";
        return std::nullopt;
    }
    std::size_t even_nullity = nullity<first_prime>(sys.even_system);
    if (even_nullity != 0) even_nullity = nullity<second_prime>(sys.even_system);
    if (even_nullity != 0) {
        error = "the nullspace of E - I has a symmetric part of dimension " + std::to_string(even_nullity) +
                ", expected 0";
        return std::nullopt;
    }
    std::vector<std::vector<mpq_class>> vectors;
    for (const auto& v : *basis) {
        std::vector<mpq_class> full(sys.index.size(), 0);
        for (std::size_t u = 0; u < sys.index.size(); ++u)
            if (sys.odd.unknown_of[u] >= 0)
                full[u] = sys.odd.sign_of[u] * v[static_cast<std::size_t>(sys.odd.unknown_of[u])];
        vectors.push_back(std::move(full));
    }
    return vectors;
}

/// The moment and the gauge direction, as combinations of the basis.
struct calibrated {
    std::vector<mpq_class> moment;
    std::vector<mpq_class> gauge;
};

/// Step 3: the calibration on the unit square, for every p + q = d at once: the combination
/// whose M_{p,q} of the calibration polygon is 1/((p+1)(q+1)), and the one that gives 0.
inline std::optional<calibrated> calibrate(const reduced_index& index, const std::vector<std::vector<mpq_class>>& basis,
                                          std::string& error) {
    const int degree = index.degree();
    const auto counts = calibration_counts(index);
    auto on_square = [&](const std::vector<mpq_class>& v, int p) {
        mpq_class sum = 0;
        for (std::size_t u = 0; u < v.size(); ++u)
            if (counts[static_cast<std::size_t>(p)][u] != 0 && v[u] != 0) sum += v[u] * counts[static_cast<std::size_t>(p)][u];
        return mpq_class(sum / (p + 1));
    };
    std::vector<mpq_class> c0, c1, target;
    for (int p = 0; p <= degree; ++p) {
        c0.push_back(on_square(basis[0], p));
        c1.push_back(on_square(basis[1], p));
        target.push_back(mpq_class(1, (p + 1) * (degree - p + 1)));
    }
    int pick = 0;
    while (pick <= degree && c0[static_cast<std::size_t>(pick)] == 0 && c1[static_cast<std::size_t>(pick)] == 0) ++pick;
    if (pick > degree) {
        error = "the nullspace gives zero on the unit square";
        return std::nullopt;
    }
    const auto at = static_cast<std::size_t>(pick);
    auto combine = [&](const mpq_class& a, const mpq_class& b) {
        std::vector<mpq_class> v(index.size());
        for (std::size_t u = 0; u < v.size(); ++u) v[u] = a * basis[0][u] + b * basis[1][u];
        return v;
    };
    calibrated c;
    c.gauge = combine(c1[at], -c0[at]);
    c.moment = c0[at] != 0 ? combine(target[at] / c0[at], 0) : combine(0, target[at] / c1[at]);
    for (int p = 0; p <= degree; ++p) {
        if (on_square(c.gauge, p) != 0 || on_square(c.moment, p) != target[static_cast<std::size_t>(p)]) {
            error = "calibration for p = " + std::to_string(p) + " is inconsistent with p = " + std::to_string(pick);
            return std::nullopt;
        }
    }
    return c;
}

/// Step 4: the gauge rule. A vanishes at the lexicographically first full index where X does
/// not; X is scaled to -1 there.
inline bool fix_gauge(const reduced_index& index, calibrated& c, degree_forms& out, std::string& error) {
    const int degree = index.degree();
    for_each_tuple(index.support(), degree + 2, [&](const std::vector<int>& i) {
        if (!out.gauge_index.empty()) return;
        if (c.gauge[index.id(index.rank_of_unsorted(i.data()), i[static_cast<std::size_t>(degree + 1)])] != 0)
            out.gauge_index = i;
    });
    if (out.gauge_index.empty()) {
        error = "the gauge direction is zero";
        return false;
    }
    const std::size_t g = index.id(index.rank_of_unsorted(out.gauge_index.data()), out.gauge_index.back());
    const mpq_class gauge_scale = -1 / c.gauge[g];
    for (auto& v : c.gauge) v *= gauge_scale;
    const mpq_class shift = c.moment[g];
    for (std::size_t u = 0; u < c.moment.size(); ++u) c.moment[u] += shift * c.gauge[u];
    out.tensor = to_integers(c.moment);
    out.gauge = to_integers(c.gauge);
    return true;
}

/// Step 5: the exact checks, each by a route other than the one that produced the numbers:
/// A and X invariant under subdivision (mode products on the full tensors), the global form
/// right on the unit square, the gauge's global form zero. Then the global form in lowest terms.
inline bool verify_and_reduce(const invariance_system& sys, degree_forms& out, std::string& error) {
    const reduced_index& index = sys.index;
    const int m = index.support(), degree = index.degree();
    if (!invariant(index, sys.refinement, out.tensor.numerators)) {
        error = "the tensor A is not invariant under subdivision";
        return false;
    }
    if (!invariant(index, sys.refinement, out.gauge.numerators)) {
        error = "the gauge direction X is not invariant under subdivision";
        return false;
    }
    long factor = 1;
    out.moments = global_forms(index, out.tensor.numerators, factor);
    out.moment_denominator = out.tensor.denominator * factor;
    for (int p = 0; p <= degree; ++p) {
        if (evaluate_on_square(out.moments[static_cast<std::size_t>(p)], m, p, out.moment_denominator) !=
            mpq_class(1, (p + 1) * (degree - p + 1))) {
            error = "the global form misses the unit square's M_{" + std::to_string(p) + "," +
                    std::to_string(degree - p) + "}";
            return false;
        }
    }
    long unused = 1;
    for (const auto& form : global_forms(index, out.gauge.numerators, unused)) {
        if (!form.empty()) {
            error = "the gauge direction has a nonzero global form";
            return false;
        }
    }
    mpz_class common = out.moment_denominator;
    for (const auto& form : out.moments)
        for (const auto& term : form) mpz_gcd(common.get_mpz_t(), common.get_mpz_t(), term.second.get_mpz_t());
    out.moment_denominator /= common;
    for (auto& form : out.moments)
        for (auto& term : form) term.second /= common;
    return true;
}

}  // namespace detail

/// Solves, calibrates, fixes the gauge and verifies the forms of degree `degree` (0 .. 4) of
/// the scheme with the (trimmed) mask `mask`. Nothing, and `error` names the cause in one
/// sentence ("the nullspace of E - I ... has dimension 3, expected 2"), when the mask is not a
/// binary scheme the solver handles or a check fails.
inline std::optional<degree_forms> solve_degree(const std::vector<mpq_class>& mask, int degree, std::string& error) {
    const auto start = std::chrono::steady_clock::now();
    error.clear();
    const auto sys = detail::build_system(mask, degree, error);
    if (!sys) return std::nullopt;
    const auto basis = detail::nullspace_basis(*sys, error);
    if (!basis) return std::nullopt;
    auto forms = detail::calibrate(sys->index, *basis, error);
    if (!forms) return std::nullopt;
    degree_forms out;
    out.degree = degree;
    out.unknowns = sys->odd.representative.size();
    if (!detail::fix_gauge(sys->index, *forms, out, error)) return std::nullopt;
    if (!detail::verify_and_reduce(*sys, out, error)) return std::nullopt;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace submoments::solver
