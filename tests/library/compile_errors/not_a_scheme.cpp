// SPDX-License-Identifier: MIT
// Must not compile: the first argument is not a scheme.
#include <submoments/submoments.hpp>

#include <array>
#include <vector>

int main() {
    const std::vector<std::array<double, 2>> points = {{0, 0}, {1, 0}, {0, 1}};
    return submoments::area(2, points) ? 0 : 1;
}
