// SPDX-License-Identifier: MIT
// The compiled mode gives the same mass properties as the headers alone, for every built-in
// scheme, and the linear scheme's are the polygon's (shoelace formula).
#include <submoments/submoments.hpp>

#include <cmath>
#include <cstdio>

#include "units.hpp"

#if !defined(SUBMOMENTS_COMPILED)
#error "linking submoments::compiled defines SUBMOMENTS_COMPILED"
#endif

namespace {

int failures = 0;

void check(bool ok, const char* what, const char* scheme = "") {
    if (!ok) {
        std::printf("FAILED: %s %s\n", what, scheme);
        ++failures;
    }
}

bool close(double a, double b) { return std::fabs(a - b) <= 1e-13 * (std::fabs(a) + std::fabs(b)) + 1e-300; }

}  // namespace

int main() {
    check(header_only_unit_is_header_only(), "headers.cpp is compiled without SUBMOMENTS_COMPILED");
    // A star-shaped 300-gon (several chunks of the kernels' frame), away from the origin.
    points p;
    for (int k = 0; k < 300; ++k) {
        const double t = 6.283185307179586 * k / 300;
        const double r = 2 + std::sin(5 * t);
        p.push_back({1000 + r * std::cos(t), -500 + r * std::sin(t)});
    }
    int i = 0;
    submoments::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        const auto m = submoments::mass_properties(tag, p);
        const auto h = header_only_mass(i++, p);
        const char* name = scheme::name.data();
        check(static_cast<bool>(m), "compiled mass_properties ok", name);
        if (!m) return;
        check(close(m->mass, h[0]) && close(m->center[0], h[1]) && close(m->center[1], h[2]) &&
                  close(m->rotational_inertia, h[3]),
              "compiled = headers only", name);
    });

    double twice_area = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const auto& a = p[k];
        const auto& b = p[(k + 1) % p.size()];
        twice_area += (a[0] - 1000) * (b[1] + 500) - (b[0] - 1000) * (a[1] + 500);
    }
    const auto polygon = submoments::area(submoments::linear, p);
    check(polygon && close(*polygon, twice_area / 2), "linear area = shoelace");

    if (failures == 0) std::printf("compiled mode: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
