// SPDX-License-Identifier: MIT
// Must not compile: the six-point scheme's exact table stops at degree six_point::exact_max_degree,
// below its double table's.
#include <submoments/rational.hpp>

#include <array>
#include <vector>

static_assert(submoments::six_point_scheme::exact_max_degree < submoments::six_point_scheme::max_degree);

int main() {
    const std::vector<std::array<mpq_class, 2>> points = {{0, 0}, {1, 0}, {0, 1}};
    return submoments::moments<submoments::six_point_scheme::exact_max_degree + 1>(submoments::six_point, points) ? 0 : 1;
}
