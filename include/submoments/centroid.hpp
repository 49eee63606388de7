// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The centroid of the region enclosed by a subdivision curve.

#include "detail/evaluation/moment_results.hpp"
#include "detail/schemes/scheme_moments.hpp"
#include "points.hpp"
#include "schemes.hpp"
#include "status.hpp"

namespace submoments {

/// The centroid (M_{1,0} / M_{0,0}, M_{0,1} / M_{0,0}) of the region enclosed by the limit curve
/// of `scheme` on the closed control polygon `points` (as for moments()), a std::array<T, 2>.
/// The same for either orientation; for a self-intersecting curve, the centroid of the
/// winding-number-weighted region. Status: no_points when empty; non_finite_input when a
/// coordinate is NaN or infinite or a moment overflows; zero_area when there is no area to
/// divide by (see status::zero_area); no_table for a custom_scheme without tables.
template <class Scheme, class Points>
auto centroid(const Scheme& scheme, const Points& points) {
    using T = detail::coordinate_t<Points>;
    return detail::centroid_result<T>(detail::local_moments_of<1>(scheme, points));
}

}  // namespace submoments
