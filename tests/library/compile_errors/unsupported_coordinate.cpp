// SPDX-License-Identifier: MIT
// Must not compile: integer coordinates (convert them to double or mpq_class first).
#include <submoments/submoments.hpp>

#include <array>
#include <vector>

int main() {
    const std::vector<std::array<int, 2>> points = {{0, 0}, {1, 0}, {0, 1}};
    return submoments::area(submoments::chaikin, points) ? 0 : 1;
}
