// SPDX-License-Identifier: MIT
// Must not compile: the six-point tables stop at degree six_point::max_degree.
#include <submoments/submoments.hpp>

#include <array>
#include <vector>

int main() {
    const std::vector<std::array<double, 2>> points = {{0, 0}, {1, 0}, {0, 1}};
    return submoments::moments<submoments::six_point_scheme::max_degree + 1>(submoments::six_point, points) ? 0 : 1;
}
