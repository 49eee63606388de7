#pragma once
/// @file
/// The signed area enclosed by a subdivision curve.

#include <cstddef>

#include "moments.hpp"

namespace submoments {

/// The signed area M_{0,0} enclosed by the limit curve of `Scheme` on the closed control
/// polygon `points` (positive when counter-clockwise; weighted by the winding number).
/// Points as for moments(). Status: no_points when empty, non_finite_input when a coordinate
/// is NaN or infinite or the area overflows T. A zero area is a valid result here.
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto area(const Points& points) {
    const auto m = moments<Scheme, 0>(points);
    using T = detail::coordinate_t<Points>;
    return m ? result<T>((*m)(0, 0)) : result<T>(m.status());
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ...
template <class Scheme, class T>
result<T> area(const T* xy, std::size_t n) {
    return area<Scheme>(detail::interleaved_points<T>(xy, n));
}

}  // namespace submoments
