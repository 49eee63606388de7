// SPDX-License-Identifier: MIT
// The 1.0 API in one place: every function takes the scheme first, built-in or solved at run
// time alike. The expected values are what version 0.3 printed (as hex floats) for its calls
// on the same points, moments<four_point, 2>(pts), area<cubic_bspline>(pts), ...: the new shape
// must compute the same numbers. 1.0 evaluates curves of up to 64 points by other paths (closed
// forms, sums in registers), so they agree to a few units in the last place, not bit for bit;
// preserve_moments iterates to its tolerance, 2e-13.
#include <submoments/custom.hpp>
#include <submoments/submoments.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int failures = 0;

// Within `ulps` units in the last place of the larger.
bool close(double a, double b, double ulps = 16) {
    return std::fabs(a - b) <= ulps * 2.220446049250313e-16 * std::fmax(std::fabs(a), std::fabs(b));
}

void check(bool passed, const char* what) {
    if (!passed) {
        std::printf("FAILED: %s\n", what);
        ++failures;
    }
}

int main() {
    // The paper's whale, 1/3 rounded to double.
    std::vector<std::array<double, 2>> pts = {{0, 0}, {2, 0}, {2, 1}, {1.0 / 3, 0.25}, {0, 1}};
    const double* xy = &pts[0][0];
    const std::size_t n = pts.size();
    auto edited = pts;
    edited[3] = {0.6, 0.5};
    submoments::preserve_options o;
    o.pinned = {3};

    auto m  = submoments::moments<2>(submoments::four_point, pts);      // result<moment_set<T, 2>>
    auto a  = submoments::area(submoments::cubic_bspline, pts);
    auto mp = submoments::mass_properties(submoments::cubic_bspline, pts, 2.0);
    auto c  = submoments::central_moments<2>(submoments::six_point, pts);  // (*c)(2, 0)
    auto e  = submoments::extruded_mass_properties(submoments::chaikin, pts, 0.0, 1.0);
    auto g  = submoments::moment_gradient<2>(submoments::four_point, pts);
    auto q  = submoments::preserve_moments(submoments::four_point, pts, edited, submoments::keep::area, o);
    auto s  = submoments::solve_scheme(submoments::family_mask("four-point", mpq_class(1, 10)), 2);
    if (!s) std::puts(std::string(s.message()).c_str());
    auto m2 = submoments::moments<2>(*s, pts);                            // the same call
    auto a2 = submoments::area(submoments::four_point, submoments::interleaved(xy, n));

    check(m && a && mp && c && e && g && q && s && m2 && a2, "every call is ok");
    check(close((*m)(2, 0), 0x1.9129224d8e99ep+1), "moments<2>(four_point): M20");
    check(close(*a, 0x1.c71c71c71c71ep-1), "area(cubic_bspline)");
    check(close(mp->mass, 0x1.c71c71c71c71ep+0), "mass_properties: mass");
    check(close(mp->rotational_inertia, 0x1.fdc17445f077p-2), "mass_properties: rotational inertia");
    check(close((*c)(2, 0), 0x1.c4e82c89c21a4p-1), "central_moments<2>(six_point): mu20");
    check(close(e->inertia[0][0], 0x1.025e60d0f7fa6p-3), "extruded_mass_properties: I_xx");
    check(close((*g)[1].x(1, 1), 0x1.f2f70b09a6c1p-2), "moment_gradient<2>: dM11/dx_1");
    check(close((*q)[0][0], 0x1.45c9f71dd0a13p-5, 2e-13 / 2.220446049250313e-16), "preserve_moments: the first point");
    check(close((*m2)(1, 1), 0x1.cbf035785bde1p-1), "a scheme solved at run time: M11");
    check(close(*a2, 0x1.ad6d38c4085fcp+0), "area of interleaved points");
    if (failures == 0) std::printf("snippet: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
