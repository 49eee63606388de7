#include "units.hpp"

#include <submoments/submoments.hpp>

#include <array>
#include <vector>

double area_in_first(int scheme_index) {
    const std::vector<std::array<double, 2>> whale = {{0, 0}, {2, 0}, {2, 1}, {1.0 / 3, 0.25}, {0, 1}};
    double result = 0;
    int index = 0;
    submoments::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if (index++ == scheme_index) {
            const auto m = submoments::mass_properties<scheme>(whale);
            result = m ? m->mass : -1;
        }
    });
    return result;
}
