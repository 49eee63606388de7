// SPDX-License-Identifier: MIT
// Tags generated at build time by submoments_add_scheme (see CMakeLists.txt) against the
// library's own answers: the run-time solver for the same mask and the built-in Chaikin tag.
#include <submoments/custom.hpp>

#include <four_point_tenth.hpp>
#include <four_point_tenth_exact.hpp>
#include <my_chaikin.hpp>
#include <my_chaikin_exact.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

int failures = 0;

void check(bool ok, const char* what) {
    if (!ok) {
        std::printf("FAILED: %s\n", what);
        ++failures;
    }
}

template <class A, class B>
bool equal_exactly(const A& a, const B& b) {
    if (!a || !b) return false;
    for (int d = 0; d <= 2; ++d)
        for (int q = 0; q <= d; ++q)
            if ((*a)(d - q, q) != (*b)(d - q, q)) return false;
    return true;
}

template <class A, class B>
bool close(const A& approximate, const B& exact, int degree = 2) {
    if (!approximate || !exact) return false;
    for (int d = 0; d <= degree; ++d)
        for (int q = 0; q <= d; ++q) {
            const double want = (*exact)(d - q, q).get_d();
            if (!(std::fabs((*approximate)(d - q, q) - want) <= 1e-14 * std::fabs(want))) return false;
        }
    return true;
}

}  // namespace

int main() {
    // A curve away from the axes, so that every moment through degree 2 is far from zero; the
    // coordinates are exact in double.
    const std::vector<std::array<double, 2>> curve = {
        {1, 1}, {3, 0.5}, {4, 2}, {3.5, 3}, {2, 3.25}, {1.25, 2.5}, {0.75, 1.75}};
    std::vector<std::array<mpq_class, 2>> exact_curve;
    for (const auto& p : curve) exact_curve.push_back({mpq_class(p[0]), mpq_class(p[1])});

    using tenth = my::schemes::four_point_tenth_scheme;
    check(tenth::name == "four-point-tenth", "four_point_tenth::name");
    check(tenth::tension == "1/10", "four_point_tenth::tension");
    check(tenth::support == 6, "four_point_tenth::support");
    check(tenth::max_degree == 2, "four_point_tenth::max_degree");

    const auto solved = submoments::solve_scheme(submoments::family_mask("four-point", mpq_class(1, 10)), 2);
    check(static_cast<bool>(solved), "the run-time solver solves four-point at 1/10");
    const auto exact_tenth = submoments::moments<2>(tenth{}, exact_curve);
    check(equal_exactly(exact_tenth, submoments::moments<2>(*solved, exact_curve)),
          "four_point_tenth: exact moments equal the run-time solver's");
    check(close(submoments::moments<2>(tenth{}, curve), exact_tenth),
          "four_point_tenth: double moments within 1e-14 of the exact ones");

    using chaikin = submoments_schemes::my_chaikin_scheme;
    check(chaikin::name == "my_chaikin", "my_chaikin::name");
    check(chaikin::tension.empty(), "my_chaikin::tension");
    check(chaikin::support == 3, "my_chaikin::support");
    check(chaikin::max_degree == 3, "my_chaikin::max_degree");
    check(chaikin::exact_max_degree == 2, "my_chaikin::exact_max_degree (EXACT_DEGREE 2)");

    const auto exact_chaikin = submoments::moments<2>(chaikin{}, exact_curve);
    check(equal_exactly(exact_chaikin, submoments::moments<2>(submoments::chaikin, exact_curve)),
          "my_chaikin: exact moments equal submoments::chaikin's");
    check(close(submoments::moments<2>(chaikin{}, curve), exact_chaikin),
          "my_chaikin: double moments within 1e-14 of the exact ones");
    check(close(submoments::moments<3>(chaikin{}, curve), submoments::moments<3>(submoments::chaikin, exact_curve), 3),
          "my_chaikin: double moments of degree 3 (beyond its exact table) within 1e-14 of the exact ones");
    const auto mass = submoments::mass_properties(submoments_schemes::my_chaikin, curve);
    check(mass && mass->mass > 0, "my_chaikin: mass_properties");

    if (failures == 0) std::printf("schemes: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
