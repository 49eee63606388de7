// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The signed area enclosed by a subdivision curve.

#include "detail/evaluation/moment_results.hpp"
#include "detail/schemes/scheme_moments.hpp"
#include "points.hpp"
#include "schemes.hpp"
#include "status.hpp"

namespace submoments {

/// The signed area M_{0,0} enclosed by the limit curve of `scheme` on the closed control
/// polygon `points` (as for moments()): positive when counter-clockwise, weighted by the winding
/// number. Status: no_points when empty, non_finite_input when a coordinate is NaN or infinite
/// or the area overflows T, no_table for a custom_scheme without tables. A zero area is a valid
/// result here.
template <class Scheme, class Points>
auto area(const Scheme& scheme, const Points& points) {
    using T = detail::coordinate_t<Points>;
    return detail::area_result<T>(detail::local_moments_of<0>(scheme, points));
}

}  // namespace submoments
