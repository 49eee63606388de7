// SPDX-License-Identifier: MIT
// Exact moments through submoments::rational, Eigen matrices through submoments::eigen.
#include <submoments/eigen.hpp>
#include <submoments/rational.hpp>

#include <cstdio>
#include <vector>

int main() {
    int failures = 0;
    // The paper's whale under the cubic B-spline scheme has area 8/9.
    const std::vector<std::array<mpq_class, 2>> whale = {
        {0, 0}, {2, 0}, {2, 1}, {mpq_class(1, 3), mpq_class(1, 4)}, {0, 1}};
    const auto a = submoments::area(submoments::cubic_bspline, whale);
    if (!a || *a != mpq_class(8, 9)) {
        std::printf("FAILED: exact area\n");
        ++failures;
    }
    Eigen::Matrix2Xd square(2, 4);
    square << 0, 1, 1, 0,
              0, 0, 1, 1;
    const auto s = submoments::area(submoments::linear, square);
    if (!s || *s != 1.0) {
        std::printf("FAILED: Eigen area\n");
        ++failures;
    }
    if (failures == 0) std::printf("components: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
