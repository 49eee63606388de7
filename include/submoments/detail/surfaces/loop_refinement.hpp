// SPDX-License-Identifier: MIT
#pragma once
// One Loop step (Loop 1987), triangles: the fine vertices are the coarse vertices' points
// [0, V) and the edges' points [V, V + E); coarse triangle f becomes fine triangles 4f + j
// (the corner j's, starting at its vertex point) and 4f + 3 (the middle one).
//
//   edge point:   3/8 (a + b) + 1/8 (c + d), c and d the opposite corners of its two triangles
//   vertex point: (1 - n beta) v + beta * (sum of its n neighbours), with Loop's weight
//                 beta(n) = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n
//
// beta is rational for n = 3, 4, 6 only (cos(2 pi / n) = -1/2, 0, 1/2); an exact W needs those.

#include "mesh_topology.hpp"
#include "stencil_table.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

/// Loop's beta(n) in W; false when it is irrational and W exact.
template <class W>
bool loop_beta(int n, W& beta) {
    W c;
    if (!surface_number<W>::cosine_of_turn(1, n, c)) return false;
    const W t = W(3) / W(8) + c / W(4);
    beta = (W(5) / W(8) - t * t) / W(n);
    return true;
}

template <class W>
void refine_loop(const mesh_topology& c, mesh_topology& fine, stencil_table<W>& s) {
    s = stencil_table<W>{};
    stencil_builder<W> b(s, c.vertex_count);
    for (mesh_index v = 0; v < c.vertex_count; ++v) {
        const mesh_index first = c.vertex_half_edge[v];
        if (first == no_index || !c.interior[v]) {
            if (first != no_index) b.add(v, W(1));
            b.finish();
            continue;
        }
        const int n = static_cast<int>(c.valence[v]);
        W beta;
        loop_beta(n, beta);  // representable: the callers check exact meshes beforehand
        b.add(v, W(1) - W(n) * beta);
        mesh_index h = first;
        do {
            b.add(c.target(h), beta);
            h = c.rotate_ccw(h);
        } while (h != first);
        b.finish();
    }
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
            b.add(c.origin(h), W(3) / W(8));
            b.add(c.target(h), W(3) / W(8));
            b.add(c.origin(c.prev(h)), W(1) / W(8));
            b.add(c.origin(c.prev(t)), W(1) / W(8));
        }
        b.finish();
    }
    const mesh_index V = c.vertex_count;
    const std::size_t F = c.face_count();
    fine = mesh_topology{};
    fine.face_start.resize(4 * F + 1);
    for (std::size_t i = 0; i <= 4 * F; ++i) fine.face_start[i] = static_cast<mesh_index>(3 * i);
    fine.corner_vertex.resize(12 * F);
    for (std::size_t f = 0; f < F; ++f) {
        const mesh_index h0 = c.face_start[f];
        mesh_index* q = &fine.corner_vertex[12 * f];
        for (mesh_index j = 0; j < 3; ++j) {
            const mesh_index h = h0 + j;
            q[3 * j] = c.origin(h);
            q[3 * j + 1] = V + c.edge_of[h];
            q[3 * j + 2] = V + c.edge_of[c.prev(h)];
        }
        q[9] = V + c.edge_of[h0];
        q[10] = V + c.edge_of[h0 + 1];
        q[11] = V + c.edge_of[h0 + 2];
    }
    connect_topology(fine, V + c.edge_count);
}

}  // namespace submoments::detail
