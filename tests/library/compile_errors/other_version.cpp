// SPDX-License-Identifier: MIT
// Must not compile: a scheme header generated for another version of the library.
#include <submoments/submoments.hpp>

#include <array>
#include <vector>

struct stale_scheme : submoments::linear_scheme {
    static constexpr long generated_for_version = SUBMOMENTS_VERSION - 1;
};

int main() {
    const std::vector<std::array<double, 2>> points = {{0, 0}, {1, 0}, {0, 1}};
    return submoments::area(stale_scheme{}, points) ? 0 : 1;
}
