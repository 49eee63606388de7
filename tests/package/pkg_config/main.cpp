// SPDX-License-Identifier: MIT
// A user of the pkg-config files: compiled with the flags of `pkg-config --cflags --libs`,
// nothing else. Prints the mode it was compiled in (the compiled kernels or the headers alone)
// and whether the exact path is there, for check.cmake to compare with the modules it asked for.
#include <submoments/submoments.hpp>
#if defined(SUBMOMENTS_PKG_CONFIG_RATIONAL)
#include <submoments/rational.hpp>
#endif

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

int main() {
    int failures = 0;
    // A 4 x 4 square: the linear scheme's area is the polygon's, 16; a B-spline's is less.
    const std::vector<std::array<double, 2>> square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    const auto polygon = submoments::area(submoments::linear, square);
    const auto smooth = submoments::area(submoments::cubic_bspline, square);
    if (!polygon || std::fabs(*polygon - 16) > 1e-12) ++failures;
    if (!smooth || !(*smooth > 0 && *smooth < 16)) ++failures;
#if defined(SUBMOMENTS_PKG_CONFIG_RATIONAL)
    const std::vector<std::array<mpq_class, 2>> whale = {
        {0, 0}, {2, 0}, {2, 1}, {mpq_class(1, 3), mpq_class(1, 4)}, {0, 1}};
    const auto exact = submoments::area(submoments::cubic_bspline, whale);
    if (!exact || *exact != mpq_class(8, 9)) ++failures;
    const char* exact_path = "exact";
#else
    const char* exact_path = "double";
#endif
#if defined(SUBMOMENTS_COMPILED)
    const char* mode = "compiled";
#else
    const char* mode = "headers";
#endif
    std::printf("%s %s %s\n", mode, exact_path, failures == 0 ? "ok" : "FAILED");
    return failures == 0 ? 0 : 1;
}
