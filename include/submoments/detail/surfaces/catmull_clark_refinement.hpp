// SPDX-License-Identifier: MIT
#pragma once
// One Catmull-Clark step (Catmull and Clark 1978), any polygons: the fine vertices are the
// coarse vertices' points [0, V), the edges' points [V, V + E) and the faces' points
// [V + E, V + E + F); coarse half-edge h (corner c of face f) becomes fine quad h,
// (vertex point of c, edge point of h, face point of f, edge point of the previous half-edge).
//
//   face point:   the mean of the face's corners
//   edge point:   (a + b + F0 + F1) / 4, F0 and F1 the face points on its sides
//   vertex point: (Q + 2 R + (n - 3) v) / n, Q the mean of the face points around v and R the
//                 mean of the midpoints of its edges, n its valence
//
// Vertices and edges on a boundary (the library's local meshes have one, far from anything
// evaluated) keep their position and take the midpoint.

#include "mesh_topology.hpp"
#include "stencil_table.hpp"

namespace submoments::detail {

struct catmull_clark_numbering {
    mesh_index vertices, edges;
    mesh_index vertex_point(mesh_index v) const { return v; }
    mesh_index edge_point(mesh_index e) const { return vertices + e; }
    mesh_index face_point(mesh_index f) const { return vertices + edges + f; }
};

template <class W>
void refine_catmull_clark(const mesh_topology& c, mesh_topology& fine, stencil_table<W>& s) {
    const catmull_clark_numbering at{c.vertex_count, c.edge_count};
    const std::size_t F = c.face_count();
    s = stencil_table<W>{};
    stencil_builder<W> b(s, c.vertex_count);
    const auto add_face_mean = [&](mesh_index f, const W& share) {
        const W w = share / W(static_cast<int>(c.face_size(f)));
        for (mesh_index h = c.face_start[f]; h < c.face_start[f + 1]; ++h) b.add(c.corner_vertex[h], w);
    };
    for (mesh_index v = 0; v < c.vertex_count; ++v) {
        const mesh_index first = c.vertex_half_edge[v];
        if (first == no_index || !c.interior[v]) {
            if (first != no_index) b.add(v, W(1));
            b.finish();
            continue;
        }
        const int n = static_cast<int>(c.valence[v]);
        const W nn = W(n) * W(n);
        b.add(v, W(n - 2) / W(n));  // (n - 3) / n from v itself, 1 / n from the midpoints' halves
        mesh_index h = first;
        do {
            b.add(c.target(h), W(1) / nn);
            add_face_mean(c.face_of[h], W(1) / nn);
            h = c.rotate_ccw(h);
        } while (h != first);
        b.finish();
    }
    {
        std::vector<mesh_index> first_half(c.edge_count, no_index);
        for (mesh_index h = 0; h < c.half_edge_count(); ++h)
            if (first_half[c.edge_of[h]] == no_index) first_half[c.edge_of[h]] = h;
        for (mesh_index e = 0; e < c.edge_count; ++e) {
            const mesh_index h = first_half[e];
            const mesh_index t = c.twin[h];
            if (t == no_index) {
                b.add(c.origin(h), W(1) / W(2));
                b.add(c.target(h), W(1) / W(2));
            } else {
                b.add(c.origin(h), W(1) / W(4));
                b.add(c.target(h), W(1) / W(4));
                add_face_mean(c.face_of[h], W(1) / W(4));
                add_face_mean(c.face_of[t], W(1) / W(4));
            }
            b.finish();
        }
    }
    for (mesh_index f = 0; f < F; ++f) {
        add_face_mean(f, W(1));
        b.finish();
    }
    fine = mesh_topology{};
    fine.face_start.resize(c.half_edge_count() + std::size_t{1});
    fine.corner_vertex.resize(4 * c.half_edge_count());
    for (mesh_index h = 0; h < c.half_edge_count(); ++h) {
        fine.face_start[h + std::size_t{1}] = 4 * (h + 1);
        mesh_index* q = &fine.corner_vertex[4 * std::size_t{h}];
        q[0] = at.vertex_point(c.origin(h));
        q[1] = at.edge_point(c.edge_of[h]);
        q[2] = at.face_point(c.face_of[h]);
        q[3] = at.edge_point(c.edge_of[c.prev(h)]);
    }
    connect_topology(fine, static_cast<mesh_index>(c.vertex_count + c.edge_count + F));
}

}  // namespace submoments::detail
