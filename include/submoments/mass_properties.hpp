#pragma once
/// @file
/// Mass properties of the region enclosed by a subdivision curve, in the conventions of
/// Box2D v3's b2MassData (mass, center, rotational inertia about the center of mass; note
/// that Box2D v2's b2MassData::I is about the body origin instead), plus the central second
/// moments and the principal axes.

#include <array>
#include <cstddef>

#include "detail/evaluation/local_centroid.hpp"
#include "detail/evaluation/orientation.hpp"
#include "moments.hpp"

namespace submoments {

/// What a rigid-body simulation needs, for a constant density.
template <class T>
struct mass_data {
    T mass{};                   ///< density * area
    std::array<T, 2> center{};  ///< the centroid
    /// Polar moment about the center of mass (not the origin): density * (mu20 + mu02), as
    /// b2MassData::rotationalInertia in Box2D v3. Add mass * |center - o|^2 for a point o.
    T rotational_inertia{};
    T mu20{};                   ///< ∫ (x - cx)^2 over the region (unit density)
    T mu11{};                   ///< ∫ (x - cx)(y - cy)
    T mu02{};                   ///< ∫ (y - cy)^2
    /// Eigenvalues of [[mu20, mu11], [mu11, mu02]], the larger first (unit density).
    std::array<T, 2> principal_moments{};
    /// Angle in radians, in (-pi/2, pi/2], from the x axis to the eigenvector of the larger
    /// principal moment (the direction in which the region is most spread out).
    T principal_angle{};
};

namespace detail {

template <class T, class C>
result<mass_data<T>> mass_data_from(const local_moments<C, 2>& local, const C& density) {
    using R = result<mass_data<T>>;
    if (local.state == status::ok && !evaluator<T>::finite(density)) return R(status::non_finite_input);
    const auto c = local_centroid<T>(local);
    if (c.state != status::ok) return R(c.state);
    const auto s = second_moments_about(local, c);  // clockwise: the positive mass of the region
    C larger;
    C smaller;
    C angle;
    evaluator<T>::principal_axes(s.mu20, s.mu11, s.mu02, larger, smaller, angle);
    const C values[] = {density * s.area, density * (s.mu20 + s.mu02), s.mu20, s.mu11, s.mu02, larger, smaller, angle};
    T out[8];
    for (int i = 0; i < 8; ++i) {
        if (!evaluator<T>::finite(values[i]) || !evaluator<T>::narrow(values[i], out[i])) {
            return R(status::non_finite_input);
        }
    }
    mass_data<T> m;
    m.mass = out[0];
    m.center = c.center;
    m.rotational_inertia = out[1];
    m.mu20 = out[2];
    m.mu11 = out[3];
    m.mu02 = out[4];
    m.principal_moments = {out[5], out[6]};
    m.principal_angle = out[7];
    return R(m);
}

}  // namespace detail

/// Mass, center, rotational inertia about the center, central second moments and principal
/// axes of the region enclosed by the limit curve of `Scheme` on `points` (as for moments()),
/// filled with the given density.
///
/// Orientation does not matter: a clockwise curve is treated as its counter-clockwise
/// reversal, so a simple curve always gives positive mass and inertia. A self-intersecting
/// curve gives the winding-number-weighted moments, with the sign flipped when the total
/// signed area is negative; for a figure eight that is the difference of the lobes, which
/// need not be a physical body (the inertia can even be negative).
///
/// Density: any finite value. mass and rotational_inertia are proportional to it; center,
/// mu20, mu11, mu02 and the principal axes are those of unit density and do not depend on it.
/// A negative density is not rejected: it gives negative mass and inertia (a hole to subtract
/// from a compound body); zero gives zero mass and inertia.
///
/// Status: no_points when empty; non_finite_input when a coordinate or the density is NaN or
/// infinite, or a result overflows T; zero_area when there is no area to divide by (see
/// status::zero_area). Floating point: central moments are formed about a reference point near
/// the curve, so far-translated curves keep their precision.
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto mass_properties(const Points& points, const detail::coordinate_t<Points>& density = 1) {
    const auto local = detail::evaluate_local<Scheme, 2>(points);
    using T = detail::coordinate_t<Points>;
    using C = typename detail::evaluator<T>::compute;
    return detail::mass_data_from<T>(local, C(density));
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ...
template <class Scheme, class T>
result<mass_data<T>> mass_properties(const T* xy, std::size_t n, const T& density = 1) {
    return mass_properties<Scheme>(detail::interleaved_points<T>(xy, n), density);
}

}  // namespace submoments
