// SPDX-License-Identifier: MIT
#pragma once
// The connectivity of a polygon mesh as a corner table: the corners of face f are the
// half-edges face_start[f] .. face_start[f + 1] - 1, half-edge h runs from corner_vertex[h] to
// the next corner's vertex, and twin[h] is the half-edge of the neighbouring face that runs the
// other way (no_index on a boundary, which only the library's own local meshes have: the
// meshes it is given are checked to be closed, mesh_validation.hpp).
//
// Faces are counter-clockwise seen from outside, so around a vertex v the outgoing half-edges
// follow each other counter-clockwise as h -> twin[prev(h)].

#include <cstddef>
#include <cstdint>
#include <vector>

namespace submoments::detail {

using mesh_index = std::uint32_t;
inline constexpr mesh_index no_index = ~mesh_index{0};

struct mesh_topology {
    std::vector<mesh_index> face_start{0};  ///< face_count() + 1 offsets into the half-edges
    std::vector<mesh_index> corner_vertex;  ///< per half-edge: the vertex it starts at
    std::vector<mesh_index> face_of;        ///< per half-edge: its face
    std::vector<mesh_index> twin;           ///< per half-edge: the opposite one, or no_index
    std::vector<mesh_index> edge_of;        ///< per half-edge: its undirected edge, shared by twins
    /// Per vertex: an outgoing half-edge (for a vertex on a boundary, the one that starts its
    /// fan counter-clockwise), or no_index for a vertex of no face.
    std::vector<mesh_index> vertex_half_edge;
    std::vector<mesh_index> valence;       ///< per vertex: the number of edges at it
    std::vector<unsigned char> interior;   ///< per vertex: 1 when its faces close around it
    mesh_index edge_count = 0;
    mesh_index vertex_count = 0;

    std::size_t face_count() const { return face_start.size() - 1; }
    std::size_t half_edge_count() const { return corner_vertex.size(); }
    mesh_index face_size(std::size_t f) const { return face_start[f + 1] - face_start[f]; }

    mesh_index next(mesh_index h) const {
        const mesh_index f = face_of[h];
        return h + 1 == face_start[f + 1] ? face_start[f] : h + 1;
    }
    mesh_index prev(mesh_index h) const {
        const mesh_index f = face_of[h];
        return h == face_start[f] ? face_start[f + 1] - 1 : h - 1;
    }
    mesh_index origin(mesh_index h) const { return corner_vertex[h]; }
    mesh_index target(mesh_index h) const { return corner_vertex[next(h)]; }
    /// The next outgoing half-edge counter-clockwise around origin(h); no_index at a boundary.
    mesh_index rotate_ccw(mesh_index h) const { return twin[prev(h)]; }
    /// The next one clockwise; no_index at a boundary.
    mesh_index rotate_cw(mesh_index h) const {
        const mesh_index t = twin[h];
        return t == no_index ? no_index : next(t);
    }
};

/// Numbers the undirected edges (edge_of, edge_count) in the order of their first half-edge.
inline void number_edges(mesh_topology& m) {
    const std::size_t H = m.half_edge_count();
    m.edge_of.assign(H, no_index);
    m.edge_count = 0;
    for (std::size_t h = 0; h < H; ++h) {
        const mesh_index t = m.twin[h];
        m.edge_of[h] = t != no_index && t < h ? m.edge_of[t] : m.edge_count++;
    }
}

/// Twins, edges, valences and fans of a mesh whose face_start and corner_vertex are set, with
/// `vertex_count` vertices: for the library's own meshes (local pieces, refined meshes), which
/// may have a boundary but are otherwise manifold and consistently oriented by construction.
/// The user's meshes go through validate_mesh (mesh_validation.hpp), which checks all that.
inline void connect_topology(mesh_topology& m, mesh_index vertex_count) {
    const std::size_t faces = m.face_count();
    const std::size_t H = m.half_edge_count();
    m.vertex_count = vertex_count;
    m.face_of.resize(H);
    for (std::size_t f = 0; f < faces; ++f)
        for (mesh_index h = m.face_start[f]; h < m.face_start[f + 1]; ++h) m.face_of[h] = static_cast<mesh_index>(f);
    // Outgoing half-edges bucketed by their vertex (counting sort).
    std::vector<mesh_index> start(vertex_count + std::size_t{1}, 0);
    for (std::size_t h = 0; h < H; ++h) ++start[m.corner_vertex[h] + std::size_t{1}];
    for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
    std::vector<mesh_index> outgoing(H);
    {
        std::vector<mesh_index> fill(start.begin(), start.end() - 1);
        for (std::size_t h = 0; h < H; ++h) outgoing[fill[m.corner_vertex[h]]++] = static_cast<mesh_index>(h);
    }
    m.twin.assign(H, no_index);
    for (std::size_t h = 0; h < H; ++h) {
        const mesh_index a = m.corner_vertex[h];
        const mesh_index b = m.target(static_cast<mesh_index>(h));
        for (mesh_index k = start[b]; k < start[b + 1]; ++k)
            if (m.target(outgoing[k]) == a) {
                m.twin[h] = outgoing[k];
                break;
            }
    }
    number_edges(m);
    m.vertex_half_edge.assign(vertex_count, no_index);
    m.valence.assign(vertex_count, 0);
    m.interior.assign(vertex_count, 0);
    for (std::size_t v = 0; v < vertex_count; ++v) {
        if (start[v] == start[v + 1]) continue;
        mesh_index h = outgoing[start[v]];
        // Back clockwise to the fan's first half-edge (where a boundary stops it), or round.
        mesh_index first = h;
        bool closed = false;
        for (mesh_index steps = 0; steps <= start[v + 1] - start[v]; ++steps) {
            const mesh_index back = m.rotate_cw(first);
            if (back == no_index) break;
            first = back;
            if (first == h) {
                closed = true;
                break;
            }
        }
        m.vertex_half_edge[v] = first;
        m.interior[v] = closed ? 1 : 0;
        const mesh_index out = start[v + 1] - start[v];
        m.valence[v] = closed ? out : out + 1;
    }
}

}  // namespace submoments::detail
