#pragma once
/// @file
/// Mass properties of a prism: the region enclosed by a subdivision curve in the xy plane,
/// extruded along z over [z0, z1], in the conventions of PhysX's PxMassProperties and Jolt's
/// MassProperties (mass, center of mass, inertia tensor about the center of mass).

#include <array>
#include <cassert>
#include <cstddef>
#include <utility>

#include "detail/evaluation/local_centroid.hpp"
#include "detail/evaluation/orientation.hpp"
#include "moments.hpp"

namespace submoments {

/// What a 3D rigid-body simulation needs for a prism of constant density.
template <class T>
struct extruded_mass_data {
    T mass{};                   ///< density * area * (z1 - z0)
    std::array<T, 3> center{};  ///< (cx, cy, (z0 + z1) / 2), (cx, cy) the centroid of the region
    /// The inertia tensor about the center of mass, as PxMassProperties::inertiaTensor and
    /// MassProperties::mInertia take it: on the diagonal the moments about the axes through the
    /// center, inertia[0][0] = ∫ρ ((y - cy)^2 + (z - cz)^2) and so on; off it the negated
    /// products, inertia[0][1] = -∫ρ (x - cx)(y - cy). Symmetric, and inertia[0][2] =
    /// inertia[1][2] = 0: a prism is symmetric about its middle plane z = cz.
    std::array<std::array<T, 3>, 3> inertia{};
    /// The eigenvalues of `inertia`, the largest first.
    std::array<T, 3> principal_moments{};
    /// A rotation (orthonormal, determinant +1) whose column k, principal_axes[i][k] for
    /// i = 0, 1, 2, is the axis of principal_moments[k]: inertia = R diag(principal_moments) R^T
    /// with R = principal_axes. One column is (0, 0, 1); the other two lie in the xy plane.
    std::array<std::array<T, 3>, 3> principal_axes{};

    /// The largest p + q and r that moment(p, q, r) holds.
    static constexpr int max_planar_degree = 2;
    static constexpr int max_z_degree = 2;

    /// M_{p,q,r} = ∫ x^p y^q z^r over the prism = M_{p,q} ∫_{z0}^{z1} z^r dz: the raw volume
    /// moment about the origin, for unit density (multiply by the density for mass moments).
    /// Requires p, q, r >= 0, p + q <= 2, r <= 2 (checked by assert; otherwise 0): all that the
    /// inertia about any point or axis needs, e.g. ∫ρ (y^2 + z^2) = density * (M_{0,2,0} + M_{0,0,2}).
    /// M_{p,q} is that of the region of positive area, as for `mass`.
    T moment(int p, int q, int r) const {
        assert(p >= 0 && q >= 0 && r >= 0 && p + q <= max_planar_degree && r <= max_z_degree);
        if (p < 0 || q < 0 || r < 0 || p + q > max_planar_degree || r > max_z_degree) return T(0);
        return raw_moments[static_cast<std::size_t>(detail::moment_index(p, q) * (max_z_degree + 1) + r)];
    }

    /// The M_{p,q,r} in the order of moment_index(p, q) (degree p + q, then q), then r.
    std::array<T, detail::moment_count(max_planar_degree) * (max_z_degree + 1)> raw_moments{};
};

namespace detail {

template <class T, class C>
result<extruded_mass_data<T>> extruded_from(const local_moments<C, 2>& local, const C& z0, const C& z1,
                                            const C& density) {
    using R = result<extruded_mass_data<T>>;
    if (local.state != status::ok) return R(local.state);
    using E = evaluator<T>;
    if (!E::finite(z0) || !E::finite(z1) || !E::finite(density)) return R(status::non_finite_input);
    if (!(z0 < z1)) return R(status::empty_extent);
    const auto c = local_centroid<T>(local);
    if (c.state != status::ok) return R(c.state);
    const auto s = second_moments_about(local, c);  // clockwise: the positive mass of the region

    const C h = z1 - z0;
    const C cz = z0 / 2 + z1 / 2;  // not (z0 + z1) / 2, which may overflow
    const C spread = h * h / 12;   // ∫ (z - cz)^2 dz / h
    const C slab = density * h;
    const C xx = slab * (s.mu02 + s.area * spread);
    const C yy = slab * (s.mu20 + s.area * spread);
    const C zz = slab * (s.mu20 + s.mu02);
    const C xy = -(slab * s.mu11);

    // The z axis decouples: the eigenproblem is that of the xy block, whose axes are
    // (cos, sin, 0) and (-sin, cos, 0); with (0, 0, 1) they form a right-handed frame.
    C larger;
    C smaller;
    C ux;  // (ux, uy): the axis of the larger one
    C uy;
    if (xy == 0) {  // diagonal already (a symmetric region, a box): exact, no rounding through an angle
        const bool x_first = !(yy > xx);
        larger = x_first ? xx : yy;
        smaller = x_first ? yy : xx;
        ux = x_first ? 1 : 0;
        uy = x_first ? 0 : 1;
    } else {
        C angle;
        E::principal_axes(xx, xy, yy, larger, smaller, angle);
        E::direction(angle, ux, uy);
    }
    const C eigenvalue[3] = {larger, smaller, zz};
    const C axis[3][3] = {{ux, uy, 0}, {-uy, ux, 0}, {0, 0, 1}};
    // Largest first, ties in the order above. {2, 0, 1} is a rotation of the frame; {0, 2, 1}
    // is a reflection, undone by negating the last axis.
    int order[3] = {0, 1, 2};
    if (zz > larger) {
        order[0] = 2;
        order[1] = 0;
        order[2] = 1;
    } else if (zz > smaller) {
        order[1] = 2;
        order[2] = 1;
    }
    const bool reflected = order[0] == 0 && order[1] == 2;

    C m[moment_count(2)];
    shift_moments<2>(local.m, local.ref_x, local.ref_y, m);
    negate_all_if(negative_area(local), m);
    const C z_moment[3] = {h, h * cz, h * (cz * cz + spread)};  // ∫ z^r dz, r = 0, 1, 2, without cancellation

    extruded_mass_data<T> r;
    bool fits = true;
    const auto put = [&](const C& v, T& out) { fits = fits && E::finite(v) && E::narrow(v, out); };
    put(slab * s.area, r.mass);
    r.center[0] = c.center[0];
    r.center[1] = c.center[1];
    put(cz, r.center[2]);
    const C tensor[3][3] = {{xx, xy, 0}, {xy, yy, 0}, {0, 0, zz}};
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) put(tensor[i][j], r.inertia[i][j]);
    for (std::size_t k = 0; k < 3; ++k) {
        const auto from = static_cast<std::size_t>(order[k]);
        put(eigenvalue[from], r.principal_moments[k]);
        for (std::size_t i = 0; i < 3; ++i)
            put(reflected && k == 2 ? C(-axis[from][i]) : axis[from][i], r.principal_axes[i][k]);
    }
    for (int pq = 0; pq < moment_count(2); ++pq)
        for (int z = 0; z < 3; ++z) put(C(m[pq] * z_moment[z]), r.raw_moments[static_cast<std::size_t>(pq * 3 + z)]);
    return fits ? R(std::move(r)) : R(status::non_finite_input);
}

}  // namespace detail

/// Mass, center of mass, inertia tensor about the center and principal axes of the prism
/// Ω × [z0, z1], Ω the region enclosed by the limit curve of `Scheme` on `points` (as for
/// moments()) in the xy plane, filled with the given density; the raw volume moments besides
/// (extruded_mass_data::moment).
///
/// Orientation as for mass_properties(): a simple curve gives positive mass and inertia either
/// way round; a self-intersecting one its winding-number-weighted region, flipped when the total
/// signed area is negative. The density may be any finite value, as for mass_properties().
///
/// Status: no_points when empty; non_finite_input when a coordinate, z0, z1 or the density is NaN
/// or infinite, or a result overflows T; empty_extent when z1 <= z0; zero_area when there is no
/// area to divide by (see status::zero_area).
///
/// Floating point: the central moments are formed in a frame near the curve (accurate far from
/// the origin); the raw moments are those about the origin and lose what raw moments lose.
/// mpq_class: exact, except the two principal moments of the xy block and the principal axes
/// when inertia[0][1] != 0: they need a square root and an angle, are computed in double (as
/// mass_data::principal_moments) and stored as rationals. The principal moment about the z
/// axis, inertia[2][2], is always exact, and so is everything when inertia[0][1] == 0.
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto extruded_mass_properties(const Points& points, const detail::coordinate_t<Points>& z0,
                              const detail::coordinate_t<Points>& z1, const detail::coordinate_t<Points>& density = 1) {
    const auto local = detail::evaluate_local<Scheme, 2>(points);
    using T = detail::coordinate_t<Points>;
    using C = typename detail::evaluator<T>::compute;
    return detail::extruded_from<T>(local, C(z0), C(z1), C(density));
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ...
template <class Scheme, class T>
result<extruded_mass_data<T>> extruded_mass_properties(const T* xy, std::size_t n, const T& z0, const T& z1,
                                                        const T& density = 1) {
    return extruded_mass_properties<Scheme>(detail::interleaved_points<T>(xy, n), z0, z1, density);
}

}  // namespace submoments
