#pragma once
/// @file
/// The centroid of the region enclosed by a subdivision curve.

#include <array>
#include <cstddef>

#include "moments.hpp"

namespace submoments {

namespace detail {

// (ref + M'_{1,0} / M'_{0,0}, ref + M'_{0,1} / M'_{0,0}) in the local frame of the evaluation.
template <class T, class C, int D>
result<std::array<T, 2>> centroid_from(const local_moments<C, D>& local) {
    using R = result<std::array<T, 2>>;
    if (local.state != status::ok) return R(local.state);
    const C& a = local(0, 0);
    if (local.degenerate()) return R(status::zero_area);
    const C cx = local.ref_x + local(1, 0) / a;
    const C cy = local.ref_y + local(0, 1) / a;
    std::array<T, 2> c{};
    if (!evaluator<T>::finite(cx) || !evaluator<T>::finite(cy) || !evaluator<T>::narrow(cx, c[0]) ||
        !evaluator<T>::narrow(cy, c[1])) {
        return R(status::zero_area);  // the area is so small that the center overflows
    }
    return R(c);
}

}  // namespace detail

/// The centroid (M_{1,0} / M_{0,0}, M_{0,1} / M_{0,0}) of the region enclosed by the limit curve
/// of `Scheme` on the closed control polygon `points` (points as for moments()).
/// The same for either orientation; for a self-intersecting curve, the centroid of the
/// winding-number-weighted region.
/// Status: no_points when empty; non_finite_input when a coordinate is NaN or infinite or a
/// moment overflows; zero_area when the signed area is zero, so that no division by zero (nor
/// by rounding noise) happens: exactly 0 for mpq_class; for float and double, |area| within
/// the rounding bound of its own computation (a small multiple of eps times the sum of the
/// magnitudes of the terms that make it up; collinear points, for instance), or so small that
/// the centroid overflows.
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto centroid(const Points& points) {
    const auto local = detail::evaluate_local<Scheme, 1>(points);
    using T = typename detail::point_access<Points>::value_type;
    return detail::centroid_from<T>(local);
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ...
template <class Scheme, class T>
result<std::array<T, 2>> centroid(const T* xy, std::size_t n) {
    return centroid<Scheme>(detail::interleaved_points<T>(xy, n));
}

}  // namespace submoments
