// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Mass properties of the region enclosed by a subdivision curve, in the conventions of
/// Box2D v3's b2MassData (mass, center, rotational inertia about the center of mass; Box2D v2's
/// b2MassData::I is about the body origin instead: add mass * |center|^2), plus the central
/// second moments; the principal axes on request (principal_axes(m): an engine does not need
/// them, and their square root and arc tangent would cost a third of a small body's time).

#include <array>

#include "detail/evaluation/mass_results.hpp"
#include "detail/schemes/scheme_moments.hpp"
#include "points.hpp"
#include "schemes.hpp"
#include "status.hpp"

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
};

/// The principal axes of a region: the eigenvalues of its central second-moment tensor
/// [[mu20, mu11], [mu11, mu02]] and the direction of the larger one.
template <class T>
struct planar_axes {
    /// The principal moments, the larger first (unit density).
    std::array<T, 2> moments{};
    /// Angle in radians, in (-pi/2, pi/2], from the x axis to the eigenvector of the larger
    /// principal moment (the direction in which the region is most spread out).
    T angle{};
};

/// Mass, center, rotational inertia about the center and central second moments of the region
/// enclosed by the limit curve of `scheme` on `points` (as for moments()), filled with
/// `density`:
///
///     auto m = submoments::mass_properties(submoments::cubic_bspline, outline, 2.0f);
///     if (m) body.set(m->mass, m->center, m->rotational_inertia);
///
/// Orientation does not matter: a clockwise curve is treated as its counter-clockwise
/// reversal, so a simple curve always gives positive mass and inertia. A self-intersecting
/// curve gives the winding-number-weighted moments, with the sign flipped when the total
/// signed area is negative; for a figure eight that is the difference of the lobes, which
/// need not be a physical body (the inertia can even be negative).
///
/// Density: any finite value. mass and rotational_inertia are proportional to it; center,
/// mu20, mu11 and mu02 are those of unit density and do not depend on it.
/// A negative density is not rejected: it gives negative mass and inertia (a hole to subtract
/// from a compound body); zero gives zero mass and inertia.
///
/// Status: no_points when empty; non_finite_input when a coordinate or the density is NaN or
/// infinite, or a result overflows T; zero_area when there is no area to divide by (see
/// status::zero_area); no_table for a custom_scheme without tables of degree 2. Floating point:
/// central moments are formed about a reference point near the curve, so far-translated curves
/// keep their precision. No heap allocation for floating-point T.
template <class Scheme, class Points>
auto mass_properties(const Scheme& scheme, const Points& points, const detail::coordinate_t<Points>& density = 1) {
    using T = detail::coordinate_t<Points>;
    using C = typename detail::evaluator<T>::compute;
    return detail::planar_mass_result<mass_data<T>, T>(detail::local_moments_of<2>(scheme, points), C(density));
}

/// The principal moments and axis of the region of `m` (mass_properties' result): computed on
/// request, from m's central second moments. For mpq_class the square root and the angle are
/// computed in double (scaled into its range) and stored as rationals: about 16 digits.
template <class T>
planar_axes<T> principal_axes(const mass_data<T>& m) {
    return detail::planar_axes_of<planar_axes<T>, T>(m.mu20, m.mu11, m.mu02);
}

}  // namespace submoments
