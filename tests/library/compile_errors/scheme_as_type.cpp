// SPDX-License-Identifier: MIT
// Must not compile: the 0.3 call shape, the scheme as a template argument. A scheme is a value
// passed first: submoments::moments<2>(submoments::four_point, points).
#include <submoments/submoments.hpp>

#include <array>
#include <vector>

int main() {
    const std::vector<std::array<double, 2>> points = {{0, 0}, {1, 0}, {0, 1}};
    return submoments::moments<submoments::four_point, 2>(points) ? 0 : 1;
}
