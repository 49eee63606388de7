// SPDX-License-Identifier: MIT
// Must not compile: shape descriptors need the moments of degree 3, and the six-point scheme's
// exact table (for mpq_class points) stops at degree 2.
#include <submoments/rational.hpp>

#include <array>
#include <vector>

int main() {
    const std::vector<std::array<mpq_class, 2>> points = {{0, 0}, {1, 0}, {0, 1}};
    return submoments::shape_moments(submoments::six_point, points) ? 0 : 1;
}
