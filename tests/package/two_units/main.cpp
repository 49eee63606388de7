#include "units.hpp"

#include <submoments/submoments.hpp>

#include <cstdio>

int main() {
    int failures = 0;
    for (int i = 0; i < 7; ++i) {
        const double a = area_in_first(i);
        const double b = area_in_second(i);
        if (!(a > 0) || a != b) {
            std::printf("FAILED: scheme %d: %.17g != %.17g\n", i, a, b);
            ++failures;
        }
    }
    if (failures == 0) std::printf("two_units: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
