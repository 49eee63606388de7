// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Subdividing a control mesh: `steps` steps of Catmull-Clark, Loop or Doo-Sabin (surface.hpp's
/// schemes) on the whole mesh, exact with mpq_class (where the weights are rational, as for
/// the moments), in double for float and double (rounded to T at the end). The polyhedron of
/// the result (polyhedron.hpp) tends to the limit surface's body as the steps grow.
///
/// Status: the mesh's (mesh.hpp); irrational_weights as surface.hpp says; unsupported_mesh when
/// the result would have more than 2^32 - 1 corners. Allocates the result.

#include <cstdint>
#include <utility>

#include "detail/surfaces/exact_weights.hpp"
#include "detail/surfaces/local_refinement.hpp"
#include "detail/surfaces/mesh_validation.hpp"
#include "mesh.hpp"
#include "status.hpp"
#include "surface.hpp"

namespace submoments {

/// The mesh after `steps` >= 0 subdivision steps of `scheme`.
template <class Scheme, class Vertices, class Faces>
auto subdivide_surface(const Scheme&, const Vertices& vertices, const Faces& faces, int steps = 1) {
    detail::check_surface_call<Scheme, Vertices, Faces>();
    using T = detail::vertex_coordinate_t<Vertices>;
    using number = detail::surface_number<T>;
    using C = typename number::compute;
    using R = result<polygon_mesh<T>>;
    auto input = detail::prepare_mesh(vertices, faces, detail::limits_of<Scheme>());
    if (!input.problem && number::exact) {
        if constexpr (std::is_same_v<Scheme, loop_scheme>) input.problem = detail::loop_weights_rational(input.mesh.topology);
        if constexpr (std::is_same_v<Scheme, doo_sabin_scheme>)
            input.problem = detail::doo_sabin_weights_rational(input.mesh.topology);
    }
    if (input.problem) return R(input.problem.state, input.problem.sentence);
    detail::positioned_mesh<C> mesh = std::move(input.mesh);
    for (int step = 0; step < steps; ++step) {
        const std::size_t growth = std::is_same_v<Scheme, doo_sabin_scheme> ? 4 : 4;
        if (mesh.topology.half_edge_count() * growth >= detail::no_index)
            return R(status::unsupported_mesh, "the subdivided mesh would have more corners than 32-bit indices reach");
        mesh = detail::refine_positioned<typename Scheme::rules>(mesh);
    }
    polygon_mesh<T> out;
    out.vertices.resize(mesh.points.size());
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
        for (std::size_t axis = 0; axis < 3; ++axis)
            if (!number::narrow(C(mesh.points[v][axis] + input.reference[axis]), out.vertices[v][axis]))
                return R(status::non_finite_input);
    out.indices.assign(mesh.topology.corner_vertex.begin(), mesh.topology.corner_vertex.end());
    out.sizes.resize(mesh.topology.face_count());
    for (std::size_t f = 0; f < out.sizes.size(); ++f) out.sizes[f] = mesh.topology.face_size(f);
    return R(std::move(out));
}

}  // namespace submoments
