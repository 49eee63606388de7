// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Subdivision steps: the control polygon of the same limit curve, k times as fine per step.

#include "detail/schemes/scheme_moments.hpp"
#include "detail/subdivision/curve_subdivision.hpp"
#include "points.hpp"
#include "schemes.hpp"

namespace submoments {

/// `times` subdivision steps (default 1) of `scheme` on the closed control polygon `points` (as
/// for moments()): k^times n points (k the arity, 2 for every built-in scheme) whose limit curve
/// is that of `points`, so every moment is unchanged (exactly, for mpq_class). For a range of
/// curves, the steps of each: a std::vector of them. Returns a std::vector of std::array<T, 2>
/// (allocated); an empty input, times <= 0 (the points themselves) or a custom_scheme that holds
/// no scheme (empty) are not errors; non-finite coordinates propagate.
///
/// Convention, with the mask a_0 .. a_m, h = ceil(m / 2) and indices taken mod n:
///   Q[i] = sum over j = 0 .. m with h + i - j a multiple of k of a_j * P[(h + i - j) / k].
/// For the interpolatory schemes (linear, four_point, six_point) this keeps Q[2k] = P[k] and puts
/// the new point of edge (P[k], P[k+1]) at Q[2k+1]; for chaikin, dual_three_point and
/// dual_c2_four_point Q[2k] and Q[2k+1] are the two new points between P[k] and P[k+1] (nearer
/// to P[k] first); for the cubic B-spline Q[2k] is the new vertex point of P[k] and Q[2k+1] the
/// midpoint of edge (P[k], P[k+1]).
template <class Scheme, class Points>
auto subdivide(const Scheme& scheme, const Points& points, int times = 1) {
    detail::check_scheme_argument<Scheme>();
    using mask = detail::scheme_mask<Scheme>;
    auto finer = detail::copied_curves(points);
    if (mask::size(scheme) == 0) return decltype(finer){};  // a custom_scheme without a scheme
    for (int i = 0; i < times; ++i)
        finer = detail::subdivide_with(mask::numerators(scheme), mask::denominator(scheme), mask::size(scheme),
                                       mask::arity(scheme), finer);
    return finer;
}

}  // namespace submoments
