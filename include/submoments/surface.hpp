// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Moments and mass properties of the body enclosed by a subdivision surface, from its control
/// mesh: Catmull-Clark, Loop or Doo-Sabin. The schemes are values passed first:
///
///     auto m = submoments::surface_mass_properties(submoments::catmull_clark, vertices, faces, 7.8);
///     if (m) body.set(m->mass, m->center, m->inertia);   // PhysX / Jolt conventions (solid.hpp)
///     else   log(m.message());                          // "edge (3, 7) is on the boundary: ..."
///
/// The mesh (vertices, faces, what is valid and how a bad one is reported) is described in
/// mesh.hpp. The limit surface's regular pieces are polynomial patches (bicubic, biquadratic,
/// quartic box spline), integrated by the divergence theorem; near an extraordinary vertex
/// (or a Doo-Sabin face that is not a quad) the surface is the union of infinitely many rings
/// of such patches, which are summed (docs/surfaces.md derives it all).
///
/// **Precision.** float is computed in double and rounded once; double to about 1e-14 of the
/// body's moments, about a reference point near the mesh, so far from the origin too.
/// mpq_class (with <submoments/rational.hpp>) is exact, no rounding anywhere:
/// - every moment when every piece of the surface is regular (every vertex of valence 4 among
///   quads for Catmull-Clark and Doo-Sabin, of valence 6 for Loop);
/// - around extraordinary vertices (Doo-Sabin: faces that are not quads) the volume,
///   surface_moments<0>, from generated forms (tables/surfaces/*_volume_forms.hpp) for
///   Catmull-Clark valences 3, 5 and 6 (4 is regular), Loop valences 3 and 4, Doo-Sabin faces of
///   3 and 6 corners (all of Loop's and Doo-Sabin's rational ones); and the first moments,
///   surface_moments<1> (hence the centroid), for Loop valences 3 and 4 and Doo-Sabin faces of 3
///   corners (tables/surfaces/*_moment_forms.hpp);
/// - otherwise (a valence beyond those tables, or the second moments around an extraordinary
///   piece, so surface_mass_properties there) status::unsupported_mesh, with a sentence that
///   names the valence.
/// Loop's and Doo-Sabin's weights are rational only for valences and face sizes 3, 4 and 6:
/// elsewhere an exact call returns status::irrational_weights, naming the vertex or face.
///
/// **Allocation.** The calls allocate (the mesh's connectivity, the local refinement near
/// extraordinary vertices); nothing throws but std::bad_alloc.

#include <string_view>
#include <type_traits>

#include "detail/numeric/moment_values.hpp"
#include "detail/surfaces/solid_mass.hpp"
#include "detail/surfaces/solid_moment_shift.hpp"
#include "detail/surfaces/surface_call.hpp"
#include "mesh.hpp"
#include "solid.hpp"
#include "status.hpp"

namespace submoments {

/// Catmull-Clark subdivision (1978): any polygons; the limit surface is C2 but at
/// extraordinary vertices (valence other than 4, and the points of faces other than quads).
struct catmull_clark_scheme {
    static constexpr std::string_view name = "catmull-clark";
    using rules = detail::catmull_clark_rules;
};
/// Loop subdivision (1987): triangles only; C2 but at vertices of valence other than 6. Loop's
/// weight beta(n) = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n.
struct loop_scheme {
    static constexpr std::string_view name = "loop";
    using rules = detail::loop_rules;
};
/// Doo-Sabin subdivision (1978) with Doo and Sabin's weights alpha_k(0) = 1/4 + 5 / (4k),
/// alpha_k(i) = (3 + 2 cos(2 pi i / k)) / (4k): any polygons; C1, the biquadratic B-spline
/// where every vertex has valence 4 among quads.
struct doo_sabin_scheme {
    static constexpr std::string_view name = "doo-sabin";
    using rules = detail::doo_sabin_rules;
};

inline constexpr catmull_clark_scheme catmull_clark{};
inline constexpr loop_scheme loop{};
inline constexpr doo_sabin_scheme doo_sabin{};


/// The raw moments M_{p,q,r} = ∫ x^p y^q z^r dV, p + q + r <= D <= 2, of the body enclosed by
/// the limit surface of `scheme` on the mesh (vertices, faces), about the origin, read as
/// (*m)(p, q, r). Signed: faces counter-clockwise seen from outside give a positive volume, the
/// other orientation negates every moment.
///
/// Status: the mesh's (mesh.hpp: no_points, invalid_mesh, unsupported_mesh, non_finite_input,
/// each with message()); irrational_weights and unsupported_mesh for exact arithmetic as the
/// file comment says; non_finite_input when a moment overflows T.
template <int D, class Scheme, class Vertices, class Faces>
auto surface_moments(const Scheme&, const Vertices& vertices, const Faces& faces) {
    static_assert(D >= 0 && D <= 2, "submoments: surface_moments has the moments of degree 0 to 2");
    detail::check_surface_call<Scheme, Vertices, Faces>();
    using T = detail::vertex_coordinate_t<Vertices>;
    using C = detail::surface_compute_t<T>;
    using R = result<solid_moment_set<T, D>>;
    const auto local = detail::surface_local<Scheme, D>(vertices, faces);
    if (local.state != status::ok) {
        if (local.message.empty()) return R(local.state);
        return R(local.state, local.message);
    }
    C raw[detail::solid_moment_count(D)];
    detail::shift_solid_moments<D>(local.m, local.reference, raw);
    solid_moment_set<T, D> set;
    auto& values = detail::moment_values::of(set);
    for (int mu = 0; mu < detail::solid_moment_count(D); ++mu)
        if (!detail::surface_number<T>::narrow(raw[mu], values[mu])) return R(status::non_finite_input);
    return R(std::move(set));
}

/// Mass, centre of mass, inertia tensor about it (PhysX's and Jolt's convention: I_xx =
/// ∫ρ((y-cy)² + (z-cz)²), products negated), principal moments (largest first) and axes (a
/// rotation) of the body enclosed by the limit surface, filled with `density` (finite, any
/// sign). A body whose faces all run inwards is taken with its moments negated, so the mass has
/// the sign of the density either way.
///
/// Status: as surface_moments, and zero_area when the volume is zero (within its rounding in
/// double). mpq_class: exact but for the principal moments and axes of a tensor that is not
/// diagonal (a square root and an eigenvector), computed in double from the exact tensor.
template <class Scheme, class Vertices, class Faces>
auto surface_mass_properties(const Scheme&, const Vertices& vertices, const Faces& faces,
                             const detail::vertex_coordinate_t<Vertices>& density = 1) {
    detail::check_surface_call<Scheme, Vertices, Faces>();
    using T = detail::vertex_coordinate_t<Vertices>;
    using C = detail::surface_compute_t<T>;
    using R = result<solid_mass_data<T>>;
    const auto local = detail::surface_local<Scheme, 2>(vertices, faces);
    if (local.state != status::ok) {
        if (local.message.empty()) return R(local.state);
        return R(local.state, local.message);
    }
    return detail::solid_mass_from<T>(local.m, local.reference, detail::volume_tolerance(local.magnitude), C(density));
}

}  // namespace submoments
