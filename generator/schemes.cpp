// SPDX-License-Identifier: MIT
#include "schemes.hpp"

#include <submoments/masks.hpp>

#include <cstdlib>
#include <iostream>

namespace generator {

namespace {

struct entry {
    const char* stem;
    const char* name;
    const char* family;  // a family of masks.hpp at `weights` as its tension, or nullptr
    const char* weights; // the tension of the family, or the mask "a0,..,am"
    int max_degree;        // of the double table
    int exact_max_degree;  // of the exact table (mpq_class points) and the tests' tensors
    const char* description;
};

// The list. Degrees: the six-point scheme's degree 3 solves and verifies exactly (3575
// unknowns, about 3 minutes), but its exact table would be tens of megabytes (its numbers
// run to thousands of digits), so the exact table stops at degree 2 and degree 3 is in double.
constexpr entry builtin[] = {
    {"linear", "linear", nullptr, "1/2,1,1/2", 3, 3, "Linear B-spline: the control polygon itself"},
    {"chaikin", "chaikin", nullptr, "1/4,3/4,3/4,1/4", 3, 3, "Chaikin's scheme, the quadratic B-spline"},
    {"cubic_bspline", "cubic-bspline", nullptr, "1/8,1/2,3/4,1/2,1/8", 3, 3, "Cubic B-spline"},
    {"dual_three_point", "dual-three-point", "dual-three-point", "1/32", 3, 3,
     "Dual three-point scheme (Hormann/Sabin)"},
    {"four_point", "four-point", "four-point", "1/16", 3, 3, "Interpolatory C1 four-point scheme"},
    {"dual_c2_four_point", "dual-c2-four-point", "dual-c2-four-point", "1/128", 3, 3,
     "Dual C2 four-point scheme (Dyn/Floater/Hormann)"},
    {"six_point", "six-point", "six-point", "1/96", 3, 2, "Interpolatory C2 six-point scheme (Weissman)"},
};

[[noreturn]] void broken(const std::string& what) {
    std::cerr << "submoments-generate: the built-in list is broken: " << what << "\n";
    std::abort();
}

}  // namespace

std::vector<scheme_spec> builtin_schemes() {
    std::vector<scheme_spec> schemes;
    for (const entry& e : builtin) {
        scheme_spec s;
        s.stem = e.stem;
        s.name = e.name;
        s.space = "submoments";
        s.description = e.description;
        s.max_degree = e.max_degree;
        s.exact_max_degree = e.exact_max_degree;
        if (s.exact_max_degree > s.max_degree) broken(e.stem);
        if (e.family) {
            const auto omega = submoments::parse_rational(e.weights);
            if (!omega || !submoments::find_family(e.family)) broken(e.stem);
            s.tension = e.weights;
            s.mask = submoments::find_family(e.family)->mask(*omega);
        } else {
            const auto mask = submoments::parse_mask(e.weights);
            if (!mask) broken(e.stem);
            s.mask = *mask;
        }
        schemes.push_back(std::move(s));
    }
    return schemes;
}

}  // namespace generator
