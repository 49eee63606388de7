// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Moments and mass properties of a closed polyhedron: the body enclosed by the mesh's faces
/// themselves (each face a fan of triangles from its first corner, so a face that is not planar
/// is that fan). What a tessellation gives; the surface functions' independent reference.
/// The mesh as in mesh.hpp (any valence, any face size); exact with mpq_class.

#include "detail/numeric/moment_values.hpp"
#include "detail/surfaces/mesh_input.hpp"
#include "detail/surfaces/surface_workspace.hpp"
#include "detail/surfaces/polyhedron_moments.hpp"
#include "detail/surfaces/solid_mass.hpp"
#include "detail/surfaces/solid_moment_shift.hpp"
#include "mesh.hpp"
#include "solid.hpp"

namespace submoments {

/// The raw moments M_{p,q,r}, p + q + r <= D <= 2, of the polyhedron about the origin, signed
/// as surface_moments. Status: the mesh's (mesh.hpp), non_finite_input when a moment overflows.
template <int D, class Vertices, class Faces>
auto polyhedron_moments(const Vertices& vertices, const Faces& faces) {
    static_assert(D >= 0 && D <= 2, "submoments: polyhedron_moments has the moments of degree 0 to 2");
    detail::check_polyhedron_call<Vertices, Faces>();
    using T = detail::vertex_coordinate_t<Vertices>;
    using C = detail::surface_compute_t<T>;
    using R = result<solid_moment_set<T, D>>;
    C raw[detail::solid_moment_count(D)];
    const auto problem = detail::with_workspace<C>([&](detail::surface_workspace<C>& work) {
        auto& input = work.input;
        detail::prepare_mesh(vertices, faces, detail::polyhedron_limits(), input, work.scratch);
        if (!input.problem) {
            C local[detail::solid_moment_count(D)], magnitude;
            detail::polyhedron_local_moments<D>(input.mesh.topology, input.mesh.points, local, magnitude);
            detail::shift_solid_moments<D>(local, input.reference, raw);
        }
        return input.problem;
    });
    if (problem) return R(problem.state, problem.sentence);
    solid_moment_set<T, D> set;
    auto& values = detail::moment_values::of(set);
    for (int mu = 0; mu < detail::solid_moment_count(D); ++mu)
        if (!detail::surface_number<T>::narrow(raw[mu], values[mu])) return R(status::non_finite_input);
    return R(std::move(set));
}

/// Mass properties of the polyhedron filled with `density`, as surface_mass_properties.
template <class Vertices, class Faces>
auto polyhedron_mass_properties(const Vertices& vertices, const Faces& faces,
                                const detail::vertex_coordinate_t<Vertices>& density = 1) {
    detail::check_polyhedron_call<Vertices, Faces>();
    using T = detail::vertex_coordinate_t<Vertices>;
    using C = detail::surface_compute_t<T>;
    using R = result<solid_mass_data<T>>;
    return detail::with_workspace<C>([&](detail::surface_workspace<C>& work) {
        auto& input = work.input;
        detail::prepare_mesh(vertices, faces, detail::polyhedron_limits(), input, work.scratch);
        if (input.problem) return R(input.problem.state, input.problem.sentence);
        C local[detail::solid_moment_count(2)], magnitude;
        detail::polyhedron_local_moments<2>(input.mesh.topology, input.mesh.points, local, magnitude);
        return detail::solid_mass_from<T>(local, input.reference, detail::volume_tolerance(magnitude, 8), C(density));
    });
}

}  // namespace submoments
