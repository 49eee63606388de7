// SPDX-License-Identifier: MIT
// Must not compile: a vector of doubles is not a range of points.
#include <submoments/submoments.hpp>

#include <vector>

int main() {
    const std::vector<double> xy = {0, 0, 1, 0, 0, 1};
    return submoments::area(submoments::chaikin, xy) ? 0 : 1;
}
