// SPDX-License-Identifier: MIT
#pragma once
// Subdividing where it is needed only: the faces within a few rings of the irregular pieces are
// copied into a small mesh of their own (with a boundary), which is refined. Points near that
// boundary come out wrong, but nothing evaluated reaches them: the children's nets and the
// centres' configurations use the fine points of the coarse elements that touch an irregular
// piece's corners, and one ring of faces around the pieces holds all of those (the results are
// the same to the last bit with one ring and with three); two are taken, for a margin.

#include <array>
#include <cstddef>
#include <vector>

#include "mesh_topology.hpp"
#include "stencil_table.hpp"

namespace submoments::detail {

/// Rings of faces taken around the irregular pieces.
inline constexpr int local_rings = 2;

/// A mesh with its points (of type C, each a std::array<C, 3>).
template <class C>
struct positioned_mesh {
    mesh_topology topology;
    std::vector<std::array<C, 3>> points;
};

/// The faces within `rings` rings of the seed faces (those of the seed elements: faces, or for
/// elements that are vertices, the faces around them), as a mesh of their own. `element_map`
/// gets, for each seed, its index in the piece.
template <class C>
positioned_mesh<C> extract_piece(const positioned_mesh<C>& from, const std::vector<mesh_index>& seeds,
                                 bool seeds_are_faces, int rings, std::vector<mesh_index>& element_map) {
    const mesh_topology& m = from.topology;
    std::vector<mesh_index> face_slot(m.face_count(), no_index);
    std::vector<unsigned char> vertex_done(m.vertex_count, 0);
    std::vector<mesh_index> faces;
    const auto take = [&](mesh_index f) {
        if (face_slot[f] == no_index) {
            face_slot[f] = static_cast<mesh_index>(faces.size());
            faces.push_back(f);
        }
    };
    const auto around = [&](mesh_index v) {  // every face at v
        if (vertex_done[v]) return;
        vertex_done[v] = 1;
        const mesh_index first = m.vertex_half_edge[v];
        if (first == no_index) return;
        mesh_index h = first;
        do {
            take(m.face_of[h]);
            h = m.rotate_ccw(h);
        } while (h != no_index && h != first);
    };
    for (mesh_index s : seeds) {
        if (seeds_are_faces) take(s);
        else around(s);
    }
    std::size_t ring_begin = 0;
    for (int ring = 0; ring < rings; ++ring) {
        const std::size_t ring_end = faces.size();
        for (std::size_t k = ring_begin; k < ring_end; ++k)
            for (mesh_index h = m.face_start[faces[k]]; h < m.face_start[faces[k] + 1]; ++h) around(m.corner_vertex[h]);
        ring_begin = ring_end;
    }
    positioned_mesh<C> piece;
    std::vector<mesh_index> vertex_slot(m.vertex_count, no_index);
    for (mesh_index f : faces) {
        for (mesh_index h = m.face_start[f]; h < m.face_start[f + 1]; ++h) {
            const mesh_index v = m.corner_vertex[h];
            if (vertex_slot[v] == no_index) {
                vertex_slot[v] = static_cast<mesh_index>(piece.points.size());
                piece.points.push_back(from.points[v]);
            }
            piece.topology.corner_vertex.push_back(vertex_slot[v]);
        }
        piece.topology.face_start.push_back(static_cast<mesh_index>(piece.topology.corner_vertex.size()));
    }
    connect_topology(piece.topology, static_cast<mesh_index>(piece.points.size()));
    element_map.clear();
    for (mesh_index s : seeds) element_map.push_back(seeds_are_faces ? face_slot[s] : vertex_slot[s]);
    return piece;
}

/// One step of the scheme on a mesh with its points.
template <class Rules, class C>
positioned_mesh<C> refine_positioned(const positioned_mesh<C>& coarse) {
    positioned_mesh<C> fine;
    stencil_table<C> s;
    Rules::template refine<C>(coarse.topology, fine.topology, s);
    apply_stencils(s, coarse.points, fine.points);
    return fine;
}

}  // namespace submoments::detail
