// SPDX-License-Identifier: MIT
#pragma once
// From the user's vertices and faces to a checked mesh with its points in the arithmetic of
// the evaluation: floating point relative to a reference point near the mesh (the mean of up
// to 64 corners at equal strides), so that a body far from the origin keeps its accuracy;
// exact types as they are.

#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "local_refinement.hpp"
#include "mesh_validation.hpp"
#include "surface_number.hpp"
#include "vertex_access.hpp"

namespace submoments::detail {

template <class C>
struct prepared_mesh {
    mesh_problem problem;
    positioned_mesh<C> mesh;
    std::array<C, 3> reference{};
    C scale = 0;  ///< the largest |coordinate - reference| (floating point; 0 when exact)
};

/// Checks the mesh into `r`, whose arrays (and the scratch's) are reused: a caller that keeps
/// them between calls allocates nothing once they have grown.
template <class Vertices, class Faces, class C>
void prepare_mesh(const Vertices& vertices, const Faces& faces, const mesh_limits& limits, prepared_mesh<C>& r,
                  validation_scratch& scratch) {
    using T = vertex_coordinate_t<Vertices>;
    using number = surface_number<T>;
    static_assert(std::is_same_v<C, typename number::compute>, "the arithmetic of the coordinates");
    r.problem = {};
    r.scale = 0;
    r.reference = {};
    const vertex_access<Vertices> points(vertices);
    r.problem = validate_mesh(faces, points.size(), limits, r.mesh.topology, scratch);
    if (r.problem) return;
    const mesh_topology& m = r.mesh.topology;
    for (mesh_index v = 0; v < m.vertex_count; ++v) {
        if (m.valence[v] == 0) continue;
        for (int axis = 0; axis < 3; ++axis)
            if (!number::finite(C(points.coordinate(v, axis)))) {
                r.problem = problem(status::non_finite_input,
                                    "vertex " + std::to_string(v) + " has a coordinate that is not finite");
                return;
            }
    }
    r.mesh.points.assign(m.vertex_count, std::array<C, 3>{});
    if constexpr (number::exact) {
        for (mesh_index v = 0; v < m.vertex_count; ++v)
            if (m.valence[v] != 0)
                for (int axis = 0; axis < 3; ++axis) r.mesh.points[v][static_cast<std::size_t>(axis)] = points.coordinate(v, axis);
    } else {
        const std::size_t corners = m.half_edge_count();
        const std::size_t samples = corners < 64 ? corners : 64;
        const mesh_index first = m.corner_vertex[0];
        for (int axis = 0; axis < 3; ++axis) {
            const C origin = points.coordinate(first, axis);
            C part[4] = {0, 0, 0, 0};  // a fixed order of additions
            for (std::size_t k = 0; k < samples; ++k) {
                const std::size_t h = corners < 64 ? k : (k * corners) >> 6;
                part[k % 4] += C(points.coordinate(m.corner_vertex[h], axis)) - origin;
            }
            const C mean = origin + ((part[0] + part[1]) + (part[2] + part[3])) / static_cast<C>(samples);
            r.reference[static_cast<std::size_t>(axis)] = math::isfinite(mean) ? mean : origin;
        }
        for (mesh_index v = 0; v < m.vertex_count; ++v) {
            if (m.valence[v] == 0) continue;
            for (std::size_t axis = 0; axis < 3; ++axis) {
                const C d = C(points.coordinate(v, static_cast<int>(axis))) - r.reference[axis];
                r.mesh.points[v][axis] = d;
                const C size = d < 0 ? -d : d;
                if (size > r.scale) r.scale = size;
            }
        }
        if (!math::isfinite(r.scale)) r.problem = problem(status::non_finite_input, "the mesh is too large for double");
    }
}

template <class Vertices, class Faces>
prepared_mesh<surface_compute_t<vertex_coordinate_t<Vertices>>> prepare_mesh(const Vertices& vertices,
                                                                               const Faces& faces,
                                                                               const mesh_limits& limits) {
    prepared_mesh<surface_compute_t<vertex_coordinate_t<Vertices>>> r;
    validation_scratch scratch;
    prepare_mesh(vertices, faces, limits, r, scratch);
    return r;
}

/// The arrays of the mesh being evaluated, one set per thread for floating point, kept between
/// calls so that a program that evaluates many meshes does not allocate (and fault in) them
/// every time.
template <class C>
struct surface_workspace {
    prepared_mesh<C> input;
    validation_scratch scratch;
};

}  // namespace submoments::detail
