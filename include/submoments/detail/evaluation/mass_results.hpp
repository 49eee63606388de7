// SPDX-License-Identifier: MIT
#pragma once
// From local moments to mass properties: the planar body of mass_properties() (Box2D's
// b2MassData quantities, the central second moments; its principal axes on request) and the prism of
// extruded_mass_properties() (PhysX's and Jolt's mass, center and inertia tensor). The result
// types come in as template arguments, as in moment_results.hpp.

#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "../../status.hpp"
#include "evaluate.hpp"
#include "local_centroid.hpp"
#include "orientation.hpp"

namespace submoments::detail {

/// mass_data<T> of `local` with `density`. `Mass` is mass_data<T>.
template <class Mass, class T, class C>
result<Mass> planar_mass_result(const local_moments<C, 2>& local, const C& density) {
    using R = result<Mass>;
    if (local.state == status::ok && !evaluator<T>::finite(density)) return R(status::non_finite_input);
    const auto c = local_centroid<T>(local);
    if (c.state != status::ok) return R(c.state);
    const auto s = second_moments_about(local, c);  // clockwise: the positive mass of the region
    const C values[] = {density * s.area, density * (s.mu20 + s.mu02), s.mu20, s.mu11, s.mu02};
    T out[5];
    for (int i = 0; i < 5; ++i) {
        if (!evaluator<T>::finite(values[i]) || !evaluator<T>::narrow(values[i], out[i])) {
            return R(status::non_finite_input);
        }
    }
    Mass m;
    m.mass = out[0];
    m.center = c.center;
    m.rotational_inertia = out[1];
    m.mu20 = out[2];
    m.mu11 = out[3];
    m.mu02 = out[4];
    return R(std::move(m));
}

/// The principal moments (larger first) and the angle of the larger one's axis of the central
/// second moments (mu20, mu11, mu02) of type T, computed in T's compute type. `Axes` is
/// planar_axes<T>.
template <class Axes, class T>
Axes planar_axes_of(const T& mu20, const T& mu11, const T& mu02) {
    using C = typename evaluator<T>::compute;
    C larger;
    C smaller;
    C angle;
    evaluator<T>::principal_axes(C(mu20), C(mu11), C(mu02), larger, smaller, angle);
    // Rounded to T; for float, a principal moment beyond its range (the trace of two moments
    // near the largest float) reads as infinity rather than as an out-of-range conversion.
    const auto rounded = [](const C& v) {
        T out{};
        if (!evaluator<T>::narrow(v, out)) {
            if constexpr (std::is_floating_point_v<T>) out = v < 0 ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
        }
        return out;
    };
    Axes a;
    a.moments = {rounded(larger), rounded(smaller)};
    a.angle = rounded(angle);
    return a;
}

/// Checks the extent [z0, z1]: non_finite_input for a non-finite bound (or density), empty_extent
/// when z1 <= z0, else ok.
template <class T, class C>
status check_extent(const C& z0, const C& z1, const C& density) {
    using E = evaluator<T>;
    if (!E::finite(z0) || !E::finite(z1) || !E::finite(density)) return status::non_finite_input;
    if (!(z0 < z1)) return status::empty_extent;
    return status::ok;
}

/// solid_mass_data<T> of the prism region x [z0, z1] with `density`. `Solid` is
/// solid_mass_data<T>.
template <class Solid, class T, class C>
result<Solid> prism_mass_result(const local_moments<C, 2>& local, const C& z0, const C& z1, const C& density) {
    using R = result<Solid>;
    if (local.state != status::ok) return R(local.state);
    using E = evaluator<T>;
    const status extent = check_extent<T>(z0, z1, density);
    if (extent != status::ok) return R(extent);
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

    Solid r;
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
    return fits ? R(std::move(r)) : R(status::non_finite_input);
}

}  // namespace submoments::detail
