// SPDX-License-Identifier: MIT
// Compiled with SUBMOMENTS_COMPILED undefined: this unit instantiates the kernels itself.
#include <submoments/submoments.hpp>

#include "units.hpp"

bool header_only_unit_is_header_only() {
#if defined(SUBMOMENTS_COMPILED)
    return false;
#else
    return true;
#endif
}

std::array<double, 4> header_only_mass(int scheme, const points& p) {
    std::array<double, 4> out{};
    int i = 0;
    submoments::for_each_scheme([&](auto tag) {
        if (i++ != scheme) return;
        const auto m = submoments::mass_properties(decltype(tag){}, p);
        if (m) out = {m->mass, m->center[0], m->center[1], m->rotational_inertia};
    });
    return out;
}
