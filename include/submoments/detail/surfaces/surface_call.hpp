// SPDX-License-Identifier: MIT
#pragma once
// What the surface calls (surface.hpp) share: which types are surface schemes, the limits each
// puts on a mesh, the compile-time checks, and the local moments of a mesh about a reference
// point in the thread's workspace.

#include <type_traits>
#include <utility>

#include "exact_weights.hpp"
#include "mesh_input.hpp"
#include "surface_evaluation.hpp"
#include "surface_workspace.hpp"

namespace submoments {
struct catmull_clark_scheme;
struct loop_scheme;
struct doo_sabin_scheme;
}  // namespace submoments

namespace submoments::detail {

template <class S>
inline constexpr bool is_surface_scheme = std::is_same_v<S, catmull_clark_scheme> ||
                                          std::is_same_v<S, loop_scheme> || std::is_same_v<S, doo_sabin_scheme>;

template <class Scheme>
mesh_limits limits_of() {
    mesh_limits l;
    l.scheme_name = Scheme::rules::name;
    l.triangles_only = std::is_same_v<Scheme, loop_scheme>;
    return l;
}

template <class Scheme, class Vertices, class Faces>
constexpr void check_surface_call() {
    static_assert(is_surface_scheme<Scheme>,
                  "submoments: the scheme is submoments::catmull_clark, submoments::loop or submoments::doo_sabin");
    check_vertex_range<Vertices>();
    check_face_range<Faces>();
    check_surface_coordinate<vertex_coordinate_t<Vertices>>();
}

template <class Scheme, int D, class Vertices, class Faces, class C>
surface_local_moments<C, D> surface_local_in(const Vertices& vertices, const Faces& faces, surface_workspace<C>& work) {
    using T = vertex_coordinate_t<Vertices>;
    prepared_mesh<C>& input = work.input;
    prepare_mesh(vertices, faces, limits_of<Scheme>(), input, work.scratch);
    surface_local_moments<C, D> r;
    if (!input.problem && surface_number<T>::exact) {
        if constexpr (std::is_same_v<Scheme, loop_scheme>) input.problem = loop_weights_rational(input.mesh.topology);
        if constexpr (std::is_same_v<Scheme, doo_sabin_scheme>)
            input.problem = doo_sabin_weights_rational(input.mesh.topology);
    }
    if (input.problem) {
        r.state = input.problem.state;
        r.message = std::move(input.problem.sentence);
        return r;
    }
    r = evaluate_surface<typename Scheme::rules, D, C>(input.mesh, input.scale);
    r.reference = input.reference;
    return r;
}

/// The moments about the reference point, or the problem.
template <class Scheme, int D, class Vertices, class Faces>
auto surface_local(const Vertices& vertices, const Faces& faces) {
    using T = vertex_coordinate_t<Vertices>;
    using C = surface_compute_t<T>;
    return with_workspace<C>([&](surface_workspace<C>& work) { return surface_local_in<Scheme, D>(vertices, faces, work); });
}

}  // namespace submoments::detail
