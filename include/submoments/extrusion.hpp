// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The prism region x [z0, z1]: the body a 3D engine gets by extruding the region enclosed by a
/// subdivision curve along z. Its mass properties in the convention of PhysX
/// (PxMassProperties) and Jolt (MassProperties), and its moments ∫ x^p y^q z^r.

#include <cassert>

#include "detail/evaluation/mass_results.hpp"
#include "detail/numeric/extent_moments.hpp"
#include "detail/schemes/scheme_moments.hpp"
#include "moments.hpp"
#include "points.hpp"
#include "schemes.hpp"
#include "solid.hpp"
#include "status.hpp"

namespace submoments {

/// The moments M_{p,q,r} = ∫ x^p y^q z^r dV of a prism, p + q <= D and any r >= 0, read as
/// `m(p, q, r)`: the region's moment M_{p,q} times ∫ z^r dz over [z0, z1]. Signed like
/// moments(): a clockwise curve negates them.
template <class T, int D>
class prism_moment_set {
public:
    static constexpr int degree = D;

    prism_moment_set() = default;
    prism_moment_set(const moment_set<T, D>& region, const T& z0, const T& z1) : region_(region), z0_(z0), z1_(z1) {}

    /// M_{p,q,r}; requires p, q, r >= 0 and p + q <= D (checked by assert; otherwise 0).
    T operator()(int p, int q, int r) const {
        assert(r >= 0);
        if (r < 0) return T(0);
        return region_(p, q) * detail::extent_moment(z0_, z1_, r);
    }

private:
    moment_set<T, D> region_;
    T z0_{};
    T z1_{};
};

/// Mass, center of mass, the inertia tensor about it and its principal axes of the prism
/// (the region enclosed by the limit curve of `scheme` on `points`) x [z0, z1], filled with
/// `density`, for a 3D engine:
///
///     auto e = submoments::extruded_mass_properties(submoments::chaikin, outline, 0.0f, 0.5f, 7.8f);
///     if (e) use(e->mass, e->center, e->inertia);   // inertia[i][j]: PhysX / Jolt convention
///
/// The center is (cx, cy, (z0 + z1) / 2); the tensor is that of solid_mass_data, with I_zz =
/// density (z1 - z0)(mu20 + mu02) and I_xx = density ((z1 - z0) mu02 + area (z1 - z0)^3 / 12).
/// Orientation does not matter, as for mass_properties(). Status: no_points, non_finite_input
/// (a coordinate, density, z0 or z1 not finite, or a value that overflows T), empty_extent
/// (z1 <= z0), zero_area, no_table. mpq_class: exact but for principal_moments and
/// principal_axes of the xy block, computed in double (exact when inertia[0][1] is 0).
template <class Scheme, class Points>
auto extruded_mass_properties(const Scheme& scheme, const Points& points, const detail::coordinate_t<Points>& z0,
                              const detail::coordinate_t<Points>& z1, const detail::coordinate_t<Points>& density = 1) {
    using T = detail::coordinate_t<Points>;
    using C = typename detail::evaluator<T>::compute;
    return detail::prism_mass_result<solid_mass_data<T>, T>(detail::local_moments_of<2>(scheme, points), C(z0),
                                                             C(z1), C(density));
}

/// The moments of the prism region x [z0, z1] at unit density (the region's moments<D> times
/// ∫ z^r dz): `(*m)(p, q, r)` for p + q <= D. Status as for moments(), and non_finite_input for
/// z0 or z1 not finite, empty_extent for z1 <= z0.
template <int D, class Scheme, class Points>
auto extruded_moments(const Scheme& scheme, const Points& points, const detail::coordinate_t<Points>& z0,
                      const detail::coordinate_t<Points>& z1) {
    using T = detail::coordinate_t<Points>;
    using R = result<prism_moment_set<T, D>>;
    const status extent = detail::check_extent<T>(z0, z1, T(1));
    if (extent != status::ok) return R(extent);
    const auto m = moments<D>(scheme, points);
    if (!m) return R(m.status());
    return R(prism_moment_set<T, D>(*m, z0, z1));
}

}  // namespace submoments
