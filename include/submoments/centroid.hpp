#pragma once
/// @file
/// The centroid of the region enclosed by a subdivision curve.

#include <array>
#include <cstddef>

#include "detail/evaluation/local_centroid.hpp"
#include "moments.hpp"

namespace submoments {

namespace detail {

template <class T, class C, int D>
result<std::array<T, 2>> centroid_from(const local_moments<C, D>& local) {
    const auto c = local_centroid<T>(local);
    return c.state == status::ok ? result<std::array<T, 2>>(c.center) : result<std::array<T, 2>>(c.state);
}

}  // namespace detail

/// The centroid (M_{1,0} / M_{0,0}, M_{0,1} / M_{0,0}) of the region enclosed by the limit curve
/// of `Scheme` on the closed control polygon `points` (points as for moments()).
/// The same for either orientation; for a self-intersecting curve, the centroid of the
/// winding-number-weighted region.
/// Status: no_points when empty; non_finite_input when a coordinate is NaN or infinite or a
/// moment overflows; zero_area when there is no area to divide by (see status::zero_area).
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto centroid(const Points& points) {
    using T = detail::coordinate_t<Points>;
    return detail::centroid_from<T>(detail::evaluate_local<Scheme, 1>(points));
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ...
template <class Scheme, class T>
result<std::array<T, 2>> centroid(const T* xy, std::size_t n) {
    return centroid<Scheme>(detail::interleaved_points<T>(xy, n));
}

}  // namespace submoments
