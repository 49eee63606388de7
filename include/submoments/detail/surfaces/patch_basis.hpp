// SPDX-License-Identifier: MIT
#pragma once
// The regular patches of the three schemes as polynomials of their control points:
//   Catmull-Clark: the bicubic B-spline of a 4 x 4 net over [0, 1]^2,
//   Doo-Sabin:     the biquadratic B-spline of a 3 x 3 net over [0, 1]^2,
//   Loop:          the quartic box spline of a 12-point net over the triangle u, v >= 0, u + v <= 1.
// A tensor net stores point (i, j) (i along u) at i + order * j. The bases are in the power basis
// with rational coefficients (numerator / denominator), for the quadrature nodes of
// patch_rules.hpp and for exact integration (exact_patch.hpp).

#include "../../tables/surfaces/loop_patch_basis.hpp"

namespace submoments::detail {

/// The uniform B-spline pieces of order 3 (quadratic) and 4 (cubic) on [0, 1]: basis function i
/// is sum_e coefficient[i][e] / denominator * t^e, for the piece whose control points are
/// i = 0 .. order - 1.
template <int order>
struct bspline_piece;

template <>
struct bspline_piece<4> {
    static constexpr int denominator = 6;
    static constexpr int coefficient[4][4] = {{1, -3, 3, -1}, {4, 0, -6, 3}, {1, 3, 3, -3}, {0, 0, 0, 1}};
};

template <>
struct bspline_piece<3> {
    static constexpr int denominator = 2;
    static constexpr int coefficient[3][3] = {{1, -2, 1}, {1, 2, -2}, {0, 0, 1}};
};

/// The Loop patch's basis (generated, tables/surfaces/loop_patch_basis.hpp): control point k,
/// monomial t = 0 .. 14 of u^a v^b ordered by degree, then by b.
using loop_basis = tables::surfaces::loop_patch_basis;

/// The exponents (a, b) of the Loop table's monomial t.
constexpr int loop_monomial_u(int t) {
    int d = 0;
    while ((d + 1) * (d + 2) / 2 <= t) ++d;
    return d - (t - d * (d + 1) / 2);
}
constexpr int loop_monomial_v(int t) {
    int d = 0;
    while ((d + 1) * (d + 2) / 2 <= t) ++d;
    return t - d * (d + 1) / 2;
}

}  // namespace submoments::detail
