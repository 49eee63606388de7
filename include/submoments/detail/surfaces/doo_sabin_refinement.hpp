// SPDX-License-Identifier: MIT
#pragma once
// One Doo-Sabin step (Doo and Sabin 1978), any polygons: fine vertex h for every coarse
// half-edge h, the corner origin(h) of face f moved into f,
//
//   sum over the corners i of f of alpha_k((i - j) mod k) p_i,  j the corner of h, k = |f|,
//   alpha_k(0) = 1/4 + 5 / (4k),  alpha_k(i) = (3 + 2 cos(2 pi i / k)) / (4k),
//
// Doo and Sabin's own weights (for k = 4 those of the biquadratic B-spline, 9/16, 3/16, 1/16,
// 3/16). The fine faces: one per coarse face [0, F) (its corners' points), one quad per edge
// [F, F + E), one per vertex [F + E, ...) (the points of its corners, counter-clockwise).
// alpha_k is rational for k = 3, 4, 6 only; an exact W needs those.

#include <vector>

#include "mesh_topology.hpp"
#include "stencil_table.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

/// alpha_k(0 .. k-1) in W; false when one is irrational and W exact.
template <class W>
bool doo_sabin_alpha(int k, std::vector<W>& alpha) {
    alpha.assign(static_cast<std::size_t>(k), W(0));
    for (int i = 0; i < k; ++i) {
        W c;
        if (!surface_number<W>::cosine_of_turn(i, k, c)) return false;
        alpha[static_cast<std::size_t>(i)] =
            i == 0 ? W(W(1) / W(4) + W(5) / W(4 * k)) : W((W(3) + W(2) * c) / W(4 * k));
    }
    return true;
}

/// Where the fine faces of refine_doo_sabin start: the faces', the edges' and the vertices'.
struct doo_sabin_numbering {
    mesh_index edge_faces, vertex_faces;
};

template <class W>
doo_sabin_numbering refine_doo_sabin(const mesh_topology& c, mesh_topology& fine, stencil_table<W>& s) {
    s = stencil_table<W>{};
    stencil_builder<W> b(s, c.vertex_count);
    std::vector<W> alpha;
    int alpha_size = 0;
    for (std::size_t f = 0; f < c.face_count(); ++f) {
        const int k = static_cast<int>(c.face_size(f));
        if (k != alpha_size) {
            doo_sabin_alpha(k, alpha);  // representable: the callers check exact meshes beforehand
            alpha_size = k;
        }
        for (int j = 0; j < k; ++j) {
            for (int i = 0; i < k; ++i)
                b.add(c.corner_vertex[c.face_start[f] + static_cast<mesh_index>(i)],
                      alpha[static_cast<std::size_t>((i - j + k) % k)]);
            b.finish();
        }
    }
    fine = mesh_topology{};
    fine.corner_vertex.reserve(4 * c.half_edge_count());
    fine.face_start.assign(1, 0);
    const auto close_face = [&] { fine.face_start.push_back(static_cast<mesh_index>(fine.corner_vertex.size())); };
    for (std::size_t f = 0; f < c.face_count(); ++f) {
        for (mesh_index h = c.face_start[f]; h < c.face_start[f + 1]; ++h) fine.corner_vertex.push_back(h);
        close_face();
    }
    doo_sabin_numbering at;
    at.edge_faces = static_cast<mesh_index>(fine.face_count());
    for (mesh_index h = 0; h < c.half_edge_count(); ++h) {
        const mesh_index t = c.twin[h];
        if (t == no_index || t < h) continue;
        fine.corner_vertex.insert(fine.corner_vertex.end(), {c.next(t), t, c.next(h), h});
        close_face();
    }
    at.vertex_faces = static_cast<mesh_index>(fine.face_count());
    for (mesh_index v = 0; v < c.vertex_count; ++v) {
        const mesh_index first = c.vertex_half_edge[v];
        if (first == no_index || !c.interior[v]) continue;
        mesh_index h = first;
        do {
            fine.corner_vertex.push_back(h);
            h = c.rotate_ccw(h);
        } while (h != first);
        close_face();
    }
    connect_topology(fine, static_cast<mesh_index>(c.half_edge_count()));
    return at;
}

}  // namespace submoments::detail
