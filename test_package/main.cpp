// SPDX-License-Identifier: MIT
// The packaged headers at work: the area of a closed cubic B-spline curve, in double and,
// with GMP, exactly.
#include <submoments/submoments.hpp>
#include <submoments/version.hpp>
#if defined(SUBMOMENTS_TEST_PACKAGE_RATIONAL)
#include <submoments/rational.hpp>
#endif

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

int main() {
    // The control points of the whale (the rational.hpp example): area 8/9.
    const std::vector<std::array<double, 2>> whale = {{0, 0}, {2, 0}, {2, 1}, {1.0 / 3, 0.25}, {0, 1}};
    const auto area = submoments::area(submoments::cubic_bspline, whale);
    if (!area || std::fabs(*area - 8.0 / 9) > 1e-14) {
        std::printf("submoments %d.%d.%d: wrong area\n", SUBMOMENTS_VERSION_MAJOR, SUBMOMENTS_VERSION_MINOR,
                    SUBMOMENTS_VERSION_PATCH);
        return 1;
    }
#if defined(SUBMOMENTS_TEST_PACKAGE_RATIONAL)
    const std::vector<std::array<mpq_class, 2>> exact_whale = {
        {0, 0}, {2, 0}, {2, 1}, {mpq_class(1, 3), mpq_class(1, 4)}, {0, 1}};
    const auto exact = submoments::area(submoments::cubic_bspline, exact_whale);
    if (!exact || *exact != mpq_class(8, 9)) {
        std::printf("submoments: wrong exact area\n");
        return 1;
    }
    std::printf("submoments %d.%d.%d: area 8/9, exactly and in double\n", SUBMOMENTS_VERSION_MAJOR,
                SUBMOMENTS_VERSION_MINOR, SUBMOMENTS_VERSION_PATCH);
#else
    std::printf("submoments %d.%d.%d: area 8/9 in double\n", SUBMOMENTS_VERSION_MAJOR, SUBMOMENTS_VERSION_MINOR,
                SUBMOMENTS_VERSION_PATCH);
#endif
    return 0;
}
