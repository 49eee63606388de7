// SPDX-License-Identifier: MIT
#pragma once
// The moments through degree 3 of a small polygon (the linear scheme, n <= small_curve_max),
// in closed form edge by edge, as a physics engine's polygon mass computes them: one scalar
// pass over the points where they are, no frame, no chunk kernel. At n = 8 the chunk kernels'
// copy, calls and lane sums cost more than the edges' arithmetic itself.
//
// Green's theorem over the edge from (x0, y0) to (x1, y1), with c = x0 y1 - x1 y0, adds
//   M00: c / 2                 M10: c (x0 + x1) / 6             M01: c (y0 + y1) / 6
//   M20: c (x0^2 + x0 x1 + x1^2) / 12                           M02: the same in y
//   M11: c (2 x0 y0 + x0 y1 + x1 y0 + 2 x1 y1) / 24
//   M30: c (x0 + x1) (x0^2 + x1^2) / 20                         M03: the same in y
//   M21: c (x0^2 (3 y0 + y1) + 2 x0 x1 (y0 + y1) + x1^2 (y0 + 3 y1)) / 60, M12 the same in y,
// exactly the linear scheme's moments (the table's global form sums the same polynomials).

#include <cstddef>

#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"

namespace submoments::detail {

/// Adds M_{p,q}, p + q <= D (1 <= D <= 3), of the closed polygon of the n >= 1 points local(i)
/// (relative to a point near the curve) to `out`, and to `area_magnitude` the sum of the
/// magnitudes of M_{0,0}'s products as the linear table has them, |x_k y_{k+1}| / 2 +
/// |x_{k+1} y_k| / 2. M_{0,0} is summed alike for every D, so that moments<linear, 1> and
/// moments<linear, 3> have the same area. A NaN or infinite coordinate makes M_{0,0} and the
/// magnitude NaN or infinite.
template <int D, class Local>
void small_polygon_moments(const Local& local, std::size_t n, double (&out)[moment_count(D)],
                           double& area_magnitude) {
    static_assert(D >= 1 && D <= 3, "the closed form is written out through degree 3");
    const auto last = local(n - 1);
    double x0 = last[0];
    double y0 = last[1];
    double m[moment_count(D)] = {};
    double magnitude = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const auto p = local(k);
        const double x1 = p[0];
        const double y1 = p[1];
        const double a = x0 * y1;
        const double b = x1 * y0;
        const double c = a - b;
        m[moment_index(0, 0)] += c;
        magnitude += math::fabs(a) + math::fabs(b);  // fabs, not a branch on the sign
        const double sx = x0 + x1;
        const double sy = y0 + y1;
        m[moment_index(1, 0)] += c * sx;
        m[moment_index(0, 1)] += c * sy;
        if constexpr (D >= 2) {
            m[moment_index(2, 0)] += c * (x0 * sx + x1 * x1);
            m[moment_index(0, 2)] += c * (y0 * sy + y1 * y1);
            m[moment_index(1, 1)] += c * (x0 * (y0 + sy) + x1 * (sy + y1));
        }
        if constexpr (D >= 3) {
            m[moment_index(3, 0)] += c * (sx * (x0 * x0 + x1 * x1));
            m[moment_index(0, 3)] += c * (sy * (y0 * y0 + y1 * y1));
            m[moment_index(2, 1)] += c * (x0 * x0 * (y0 + y0 + sy) + 2 * x0 * x1 * sy + x1 * x1 * (sy + y1 + y1));
            m[moment_index(1, 2)] += c * (y0 * y0 * (x0 + x0 + sx) + 2 * y0 * y1 * sx + y1 * y1 * (sx + x1 + x1));
        }
        x0 = x1;
        y0 = y1;
    }
    constexpr double divisor[] = {2, 6, 6, 12, 24, 12, 20, 60, 60, 20};  // in the order of moment_index
    for (int mu = 0; mu < moment_count(D); ++mu) out[mu] += m[mu] / divisor[mu];
    area_magnitude += magnitude / 2;
}

}  // namespace submoments::detail
