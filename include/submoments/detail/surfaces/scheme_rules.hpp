// SPDX-License-Identifier: MIT
#pragma once
// What the evaluation needs to know of each scheme, in one place: its elements (the pieces of
// the limit surface: faces for Catmull-Clark and Loop, vertices for Doo-Sabin), when an
// element is regular and its control net then, its children after one step, and the centres
// of the irregular pieces (an extraordinary vertex, or for Doo-Sabin a face that is not a
// quad), around which the surface is a union of rings of regular pieces.

#include <cstddef>
#include <vector>

#include "catmull_clark_refinement.hpp"
#include "doo_sabin_refinement.hpp"
#include "loop_refinement.hpp"
#include "mesh_topology.hpp"
#include "patch_kernels.hpp"
#include "stencil_table.hpp"

namespace submoments::detail {

/// The half-edge from a into the quad across h, and the two far corners of that quad:
/// for h = a -> b in one quad, the quad across it runs b -> a -> c -> d; far_first is c.
struct across_quad {
    mesh_index c, d;
};
inline across_quad far_corners(const mesh_topology& m, mesh_index h) {
    const mesh_index t = m.twin[h];
    return {m.target(m.next(t)), m.origin(m.prev(t))};
}

struct catmull_clark_rules {
    static constexpr patch_shape shape = patch_shape::bicubic;
    static constexpr int net_size = 16;
    static constexpr bool elements_are_faces = true;
    static constexpr mesh_index regular_valence = 4;
    static constexpr const char* name = "Catmull-Clark";
    /// Rounds of canonical_configuration that reach every control point of the centre's region.
    static constexpr int config_rounds = 2;

    static std::size_t element_count(const mesh_topology& m) { return m.face_count(); }

    /// Per vertex: valence 4, interior, all four faces quads.
    static std::vector<unsigned char> regular_vertices(const mesh_topology& m) {
        std::vector<unsigned char> r(m.vertex_count, 0);
        for (mesh_index v = 0; v < m.vertex_count; ++v) r[v] = m.interior[v] && m.valence[v] == 4;
        for (std::size_t f = 0; f < m.face_count(); ++f)
            if (m.face_size(f) != 4)
                for (mesh_index h = m.face_start[f]; h < m.face_start[f + 1]; ++h) r[m.corner_vertex[h]] = 0;
        return r;
    }
    static bool regular(const mesh_topology& m, const std::vector<unsigned char>& rv, mesh_index f) {
        if (m.face_size(f) != 4) return false;
        for (mesh_index h = m.face_start[f]; h < m.face_start[f + 1]; ++h)
            if (!rv[m.corner_vertex[h]]) return false;
        return true;
    }
    /// The 4 x 4 net of a regular quad, point (i, j) at i + 4 j: the face's corners are (1, 1),
    /// (2, 1), (2, 2), (1, 2) in its order, so u runs along its first edge.
    static void net(const mesh_topology& m, mesh_index f, mesh_index (&p)[16]) {
        const mesh_index h0 = m.face_start[f], h1 = h0 + 1, h2 = h0 + 2, h3 = h0 + 3;
        const auto at = [&p](int i, int j) -> mesh_index& { return p[i + 4 * j]; };
        at(1, 1) = m.origin(h0);
        at(2, 1) = m.origin(h1);
        at(2, 2) = m.origin(h2);
        at(1, 2) = m.origin(h3);
        const across_quad below = far_corners(m, h0), right = far_corners(m, h1), top = far_corners(m, h2),
                          left = far_corners(m, h3);
        at(1, 0) = below.c;
        at(2, 0) = below.d;
        at(3, 1) = right.c;
        at(3, 2) = right.d;
        at(2, 3) = top.c;
        at(1, 3) = top.d;
        at(0, 2) = left.c;
        at(0, 1) = left.d;
        const mesh_index t0 = m.twin[h0], t1 = m.twin[h1], t2 = m.twin[h2], t3 = m.twin[h3];
        at(0, 0) = far_corners(m, m.next(t0)).d;
        at(3, 0) = far_corners(m, m.prev(t0)).c;
        at(3, 3) = far_corners(m, m.prev(t1)).c;
        at(0, 3) = far_corners(m, m.prev(t2)).c;
        (void)t3;
    }
    template <class W>
    static void refine(const mesh_topology& c, mesh_topology& f, stencil_table<W>& s) {
        refine_catmull_clark(c, f, s);
    }
    /// f(child) for every child element of element e (a face: its quads, one per corner).
    template <class F>
    static void children(const mesh_topology& c, mesh_index e, F&& f) {
        for (mesh_index h = c.face_start[e]; h < c.face_start[e + 1]; ++h) f(h);
    }
    /// The fine half-edge that starts like coarse half-edge h (from h's vertex towards its edge).
    static mesh_index child_half_edge(const mesh_topology&, mesh_index h) { return 4 * h; }
    static mesh_index child_center(const mesh_topology&, mesh_index v) { return v; }
};

struct loop_rules {
    static constexpr patch_shape shape = patch_shape::loop_triangle;
    static constexpr int net_size = 12;
    static constexpr bool elements_are_faces = true;
    static constexpr mesh_index regular_valence = 6;
    static constexpr const char* name = "Loop";
    static constexpr int config_rounds = 2;

    static std::size_t element_count(const mesh_topology& m) { return m.face_count(); }
    static std::vector<unsigned char> regular_vertices(const mesh_topology& m) {
        std::vector<unsigned char> r(m.vertex_count, 0);
        for (mesh_index v = 0; v < m.vertex_count; ++v) r[v] = m.interior[v] && m.valence[v] == 6;
        return r;
    }
    static bool regular(const mesh_topology& m, const std::vector<unsigned char>& rv, mesh_index f) {
        for (mesh_index h = m.face_start[f]; h < m.face_start[f + 1]; ++h)
            if (!rv[m.corner_vertex[h]]) return false;
        return true;
    }
    /// The 12 points of the table's order (patch_basis.hpp): the corners A, B, C, the vertices
    /// across the edges AB, BC, CA, then two more around each of A, B and C.
    static void net(const mesh_topology& m, mesh_index f, mesh_index (&p)[12]) {
        const mesh_index h[3] = {m.face_start[f], m.face_start[f] + 1, m.face_start[f] + 2};
        for (int j = 0; j < 3; ++j) {
            p[j] = m.origin(h[j]);
            p[3 + j] = m.origin(m.prev(m.twin[h[j]]));
        }
        // Around corner j, counter-clockwise from the previous corner: across the edge, then two more.
        const int slot[3] = {6, 8, 10};
        for (int j = 0; j < 3; ++j) {
            const mesh_index back = m.twin[h[(j + 2) % 3]];  // from corner j to the previous corner
            const mesh_index second = m.rotate_ccw(m.rotate_ccw(back));
            p[slot[j]] = m.target(second);
            p[slot[j] + 1] = m.target(m.rotate_ccw(second));
        }
    }
    template <class W>
    static void refine(const mesh_topology& c, mesh_topology& f, stencil_table<W>& s) {
        refine_loop(c, f, s);
    }
    template <class F>
    static void children(const mesh_topology&, mesh_index e, F&& f) {
        for (mesh_index k = 0; k < 4; ++k) f(4 * e + k);
    }
    static mesh_index child_half_edge(const mesh_topology& c, mesh_index h) { return 3 * (h + c.face_of[h]); }
    static mesh_index child_center(const mesh_topology&, mesh_index v) { return v; }
};

struct doo_sabin_rules {
    static constexpr patch_shape shape = patch_shape::biquadratic;
    static constexpr int net_size = 9;
    static constexpr bool elements_are_faces = false;
    static constexpr const char* name = "Doo-Sabin";
    static constexpr int config_rounds = 1;

    static std::size_t element_count(const mesh_topology& m) { return m.vertex_count; }
    static std::vector<unsigned char> regular_vertices(const mesh_topology& m) {
        return catmull_clark_rules::regular_vertices(m);
    }
    static bool regular(const mesh_topology&, const std::vector<unsigned char>& rv, mesh_index v) { return rv[v] != 0; }
    /// The 3 x 3 net centred on vertex v, point (i, j) at i + 3 j: v at (1, 1), its first
    /// neighbour at (2, 1), the next counter-clockwise at (1, 2).
    static void net(const mesh_topology& m, mesh_index v, mesh_index (&p)[9]) {
        const mesh_index h0 = m.vertex_half_edge[v];
        const mesh_index h1 = m.rotate_ccw(h0), h2 = m.rotate_ccw(h1), h3 = m.rotate_ccw(h2);
        p[4] = v;
        p[5] = m.target(h0);
        p[7] = m.target(h1);
        p[3] = m.target(h2);
        p[1] = m.target(h3);
        p[8] = m.target(m.next(h0));
        p[6] = m.target(m.next(h1));
        p[0] = m.target(m.next(h2));
        p[2] = m.target(m.next(h3));
    }
    template <class W>
    static void refine(const mesh_topology& c, mesh_topology& f, stencil_table<W>& s) {
        refine_doo_sabin(c, f, s);
    }
    /// A vertex's children: the corners of its faces.
    template <class F>
    static void children(const mesh_topology& c, mesh_index v, F&& f) {
        const mesh_index first = c.vertex_half_edge[v];
        mesh_index h = first;
        do {
            f(h);
            h = c.rotate_ccw(h);
        } while (h != no_index && h != first);
    }
    static mesh_index child_half_edge(const mesh_topology&, mesh_index h) { return h; }
    static mesh_index child_center(const mesh_topology&, mesh_index f) { return f; }
};

}  // namespace submoments::detail
