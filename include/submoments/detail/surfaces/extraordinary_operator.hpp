// SPDX-License-Identifier: MIT
#pragma once
// The local subdivision operator around an extraordinary vertex (Catmull-Clark, Loop) or face
// (Doo-Sabin), read off a model neighbourhood (local_models.hpp) by subdividing it once:
//
// - the configuration: the control points that determine the irregular piece of surface
//   around the centre (the centre's region: its faces, or for Doo-Sabin the pieces of its
//   corners), in a canonical order (canonical_configuration);
// - rows: the next level's configuration, and the further points of the ring of regular
//   pieces between the two regions (the annulus), each as a combination of this level's
//   configuration;
// - nets: the annulus pieces' control nets, as indices into those rows.
//
// So the region of level k is the annulus of level k + 1 and the region of level k + 1, whose
// configuration is rows[0 .. K) times this one's: the irregular piece is the sum of the annuli
// of all levels (extraordinary_series.hpp).

#include <cstddef>
#include <vector>

#include "local_models.hpp"
#include "mesh_topology.hpp"
#include "scheme_rules.hpp"
#include "stencil_table.hpp"

namespace submoments::detail {

/// Vertices around a centre in an order that depends on the connectivity alone: ring 0 is the
/// centre vertex (or the centre face's corners from the start half-edge); each round takes the
/// vertices of the next ring in order and, counter-clockwise around each from the half-edge it
/// was found by, the corners of its faces, numbering the new ones. The signature records what
/// was seen (valences, face sizes, the number of every corner met), so that two neighbourhoods
/// with the same signature are the same up to the positions of their vertices.
struct configuration {
    std::vector<mesh_index> vertices;
    std::vector<mesh_index> signature;
    bool closed = true;  ///< false when a vertex to go around lies on a boundary
};

/// `slot` is scratch of the mesh's vertex count, all no_index, and left so.
inline configuration canonical_configuration(const mesh_topology& m, mesh_index start, bool center_is_face,
                                             int rounds, std::vector<mesh_index>& slot) {
    configuration c;
    std::vector<mesh_index> ref;  // per configuration vertex: the half-edge it was found by
    const auto number = [&](mesh_index h) {
        const mesh_index w = m.origin(h);
        if (slot[w] == no_index) {
            slot[w] = static_cast<mesh_index>(c.vertices.size());
            c.vertices.push_back(w);
            ref.push_back(h);
        }
        return slot[w];
    };
    if (center_is_face) {
        mesh_index h = start;
        do {
            number(h);
            h = m.next(h);
        } while (h != start);
    } else {
        number(start);
    }
    std::size_t ring_begin = 0;
    for (int round = 0; round < rounds && c.closed; ++round) {
        const std::size_t ring_end = c.vertices.size();
        for (std::size_t k = ring_begin; k < ring_end && c.closed; ++k) {
            const mesh_index v = c.vertices[k];
            if (!m.interior[v]) {
                c.closed = false;
                break;
            }
            c.signature.push_back(m.valence[v]);
            const mesh_index first = ref[k];
            mesh_index h = first;
            do {
                c.signature.push_back(m.face_size(m.face_of[h]));
                mesh_index g = h;
                do {
                    c.signature.push_back(number(g));
                    g = m.next(g);
                } while (g != h);
                h = m.rotate_ccw(h);
            } while (h != first);
        }
        ring_begin = ring_end;
    }
    for (mesh_index v : c.vertices) slot[v] = no_index;
    return c;
}

/// The pieces of the centre's region, in order: the faces around a vertex counter-clockwise
/// from `start`, or a face's corners from `start` (Doo-Sabin's pieces are vertices).
template <class Rules>
std::vector<mesh_index> region_elements(const mesh_topology& m, mesh_index start) {
    std::vector<mesh_index> r;
    mesh_index h = start;
    if constexpr (Rules::elements_are_faces) {
        do {
            r.push_back(m.face_of[h]);
            h = m.rotate_ccw(h);
        } while (h != start);
    } else {
        do {
            r.push_back(m.origin(h));
            h = m.next(h);
        } while (h != start);
    }
    return r;
}

template <class W>
struct extraordinary_operator {
    int valence = 0;               ///< the centre's valence, or face size
    std::size_t config_size = 0;   ///< K
    std::size_t row_count = 0;     ///< K + the annulus' further points
    std::vector<W> rows;           ///< row_count x K, row-major
    std::size_t annulus_count = 0;
    std::vector<mesh_index> nets;  ///< annulus_count x net_size, indices into the rows
    std::vector<mesh_index> signature;
    /// The configuration's symmetry: rotation[k] is the index of the vertex that takes the place
    /// of vertex k when the configuration starts one sector (or corner) further round; forms of
    /// the centre's region are invariant under it.
    std::vector<mesh_index> rotation;
    /// The configuration's first `closed_size` vertices (the centre's ring) are combinations of
    /// the same vertices only: rows[r][k] = 0 for r < closed_size <= k.
    std::size_t closed_size = 0;
    bool ok = false;
};

template <class Rules>
local_model model_of(int n) {
    if constexpr (Rules::shape == patch_shape::bicubic) return quad_fan_model(n, 5);
    else if constexpr (Rules::shape == patch_shape::loop_triangle) return triangle_fan_model(n, 5);
    else return polygon_fan_model(n, 5);
}

/// The start half-edge of a model's centre.
inline mesh_index model_start(const local_model& model, bool center_is_face) {
    return center_is_face ? model.mesh.face_start[model.center] : model.mesh.vertex_half_edge[model.center];
}

/// Reads the operator of valence (or face size) n off the model. Its weights are of type W
/// (which must represent the scheme's weights at n exactly when exact).
template <class Rules, class W>
extraordinary_operator<W> build_extraordinary_operator(int n) {
    extraordinary_operator<W> op;
    op.valence = n;
    constexpr bool face_center = !Rules::elements_are_faces;
    const local_model model = model_of<Rules>(n);
    const mesh_topology& coarse = model.mesh;
    std::vector<mesh_index> slot(coarse.vertex_count, no_index);
    const mesh_index start = model_start(model, face_center);
    const configuration c0 = canonical_configuration(coarse, start, face_center, Rules::config_rounds, slot);
    if (!c0.closed) return op;
    op.signature = c0.signature;
    op.config_size = c0.vertices.size();
    {
        const mesh_index turned = face_center ? coarse.next(start) : coarse.rotate_ccw(start);
        const configuration c = canonical_configuration(coarse, turned, face_center, Rules::config_rounds, slot);
        if (c.vertices.size() != op.config_size) return op;
        std::vector<mesh_index> where(coarse.vertex_count, no_index);
        for (std::size_t k = 0; k < c0.vertices.size(); ++k) where[c0.vertices[k]] = static_cast<mesh_index>(k);
        op.rotation.resize(op.config_size);
        for (std::size_t k = 0; k < op.config_size; ++k) op.rotation[k] = where[c.vertices[k]];
    }

    mesh_topology fine;
    stencil_table<W> s;
    Rules::template refine<W>(coarse, fine, s);
    const mesh_index fine_start = Rules::child_half_edge(coarse, start);
    std::vector<mesh_index> fine_slot(fine.vertex_count, no_index);
    const configuration c1 = canonical_configuration(fine, fine_start, face_center, Rules::config_rounds, fine_slot);
    if (!c1.closed || c1.signature != c0.signature) return op;

    // The annulus: the children of this level's region that are not the next level's region.
    const std::vector<mesh_index> region0 = region_elements<Rules>(coarse, start);
    const std::vector<mesh_index> region1 = region_elements<Rules>(fine, fine_start);
    std::vector<mesh_index> annulus;
    for (mesh_index e : region0)
        Rules::children(coarse, e, [&](mesh_index child) {
            bool inner = false;
            for (mesh_index r : region1) inner = inner || r == child;
            if (!inner) annulus.push_back(child);
        });
    // Rows: the next configuration first, then the nets' other points in order of appearance.
    std::vector<mesh_index> row_of(fine.vertex_count, no_index);
    std::vector<mesh_index> row_vertex = c1.vertices;
    for (std::size_t k = 0; k < row_vertex.size(); ++k) row_of[row_vertex[k]] = static_cast<mesh_index>(k);
    const std::vector<unsigned char> regular = Rules::regular_vertices(fine);
    for (mesh_index e : annulus) {
        if (!Rules::regular(fine, regular, e)) return op;
        mesh_index net[Rules::net_size];
        Rules::net(fine, e, net);
        for (mesh_index v : net) {
            if (row_of[v] == no_index) {
                row_of[v] = static_cast<mesh_index>(row_vertex.size());
                row_vertex.push_back(v);
            }
            op.nets.push_back(row_of[v]);
        }
    }
    op.annulus_count = annulus.size();
    op.row_count = row_vertex.size();
    // Each row's stencil must lie within this level's configuration: the model is large enough
    // and the configuration closed.
    std::vector<mesh_index> column(coarse.vertex_count, no_index);
    for (std::size_t k = 0; k < c0.vertices.size(); ++k) column[c0.vertices[k]] = static_cast<mesh_index>(k);
    op.rows.assign(op.row_count * op.config_size, W(0));
    for (std::size_t r = 0; r < op.row_count; ++r) {
        const mesh_index v = row_vertex[r];
        for (mesh_index e = s.start[v]; e < s.start[v + 1]; ++e) {
            const mesh_index k = column[s.source[e]];
            if (k == no_index) return op;
            op.rows[r * op.config_size + k] += s.weight[e];
        }
    }
    // The closed ring: the vertices found before the last round.
    op.closed_size = op.config_size;
    for (std::size_t size = 1; size < op.config_size; ++size) {
        bool closed = true;
        for (std::size_t r = 0; r < size && closed; ++r)
            for (std::size_t k = size; k < op.config_size && closed; ++k) closed = op.rows[r * op.config_size + k] == 0;
        if (closed) {
            op.closed_size = size;
            break;
        }
    }
    op.ok = true;
    return op;
}

}  // namespace submoments::detail
