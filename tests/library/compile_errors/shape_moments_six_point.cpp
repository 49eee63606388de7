// Must not compile: shape descriptors need the moments of degree 3, and the six-point tables stop
// at degree 2.
#include <submoments/submoments.hpp>

#include <array>
#include <vector>

int main() {
    const std::vector<std::array<double, 2>> points = {{0, 0}, {1, 0}, {0, 1}};
    return submoments::shape_moments<submoments::six_point>(points) ? 0 : 1;
}
