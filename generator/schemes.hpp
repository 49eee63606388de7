#pragma once
// The subdivision schemes the generator knows, by their exact masks, and the
// checks that a mask is a binary scheme the solver can handle.

#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

namespace generator {

struct scheme_spec {
    std::string stem;                // file and namespace name, e.g. "dual_three_point"
    std::string tension;             // "1/32", or "" for a scheme without tension
    std::vector<mpq_class> mask;     // a_0 .. a_m
    int max_degree = 0;              // tables are written for d = 0 .. max_degree

    int support() const { return static_cast<int>(mask.size()) - 1; }  // m
};

/// The seven schemes of the library, each at its default tension.
std::vector<scheme_spec> builtin_schemes();

/// Parses "1/4,3/4,3/4,1/4" into a mask; nothing on malformed text.
std::optional<std::vector<mpq_class>> parse_mask(const std::string& text);

/// Why a mask cannot be handled, or "" when it can. The solver relies on the
/// mask being symmetric (a_j = a_{m-j}) and on m >= 2; a binary scheme's even and
/// odd weights each sum to 1 (so all of them sum to 2).
std::string mask_problem(const std::vector<mpq_class>& mask);

}  // namespace generator
