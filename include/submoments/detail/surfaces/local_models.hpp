// SPDX-License-Identifier: MIT
#pragma once
// Model neighbourhoods of an extraordinary vertex or face: open meshes, regular everywhere but
// at their centre, from which the local subdivision operators are read off
// (extraordinary_operator.hpp). A vertex of valence n gets n sectors of `rings` rings of faces;
// each vertex is labelled with its sector s and its coordinates (i, j) in the sector, whose
// axes are the sector's first edge (s, i, 0) and the next sector's (s + 1, j, 0) = (s, 0, j).

#include <cstddef>
#include <vector>

#include "mesh_topology.hpp"

namespace submoments::detail {

struct model_label {
    int sector, i, j;
};

struct local_model {
    mesh_topology mesh;
    std::vector<model_label> labels;  ///< per vertex
    mesh_index center = 0;            ///< the centre: a vertex (Catmull-Clark, Loop) or a face (Doo-Sabin)
};

namespace model_detail {

// Vertex ids of a fan of n sectors whose sector s owns the points (i, j), i = 1 .. rings,
// j = 0 .. width(i); the centre is vertex 0 and (0, j) is the next sector's (j, 0).
struct fan_numbering {
    int n, rings;
    bool triangles;
    std::vector<int> row_start;  // within a sector, the first id of row i (i = 1 .. rings)
    int per_sector = 0;

    fan_numbering(int n_, int rings_, bool triangles_) : n(n_), rings(rings_), triangles(triangles_) {
        row_start.assign(static_cast<std::size_t>(rings + 2), 0);
        for (int i = 1; i <= rings; ++i) {
            row_start[static_cast<std::size_t>(i)] = per_sector;
            per_sector += width(i) + 1;
        }
    }
    int width(int i) const { return triangles ? rings - i : rings; }
    mesh_index id(int s, int i, int j) const {
        if (i == 0 && j == 0) return 0;
        if (i == 0) return id((s + 1) % n, j, 0);
        return static_cast<mesh_index>(1 + s * per_sector + row_start[static_cast<std::size_t>(i)] + j);
    }
    int vertex_count() const { return 1 + n * per_sector; }
};

inline void add_face(mesh_topology& m, std::initializer_list<mesh_index> corners) {
    for (mesh_index v : corners) m.corner_vertex.push_back(v);
    m.face_start.push_back(static_cast<mesh_index>(m.corner_vertex.size()));
}

inline std::vector<model_label> fan_labels(const fan_numbering& at) {
    std::vector<model_label> labels(static_cast<std::size_t>(at.vertex_count()), model_label{0, 0, 0});
    for (int s = 0; s < at.n; ++s)
        for (int i = 1; i <= at.rings; ++i)
            for (int j = 0; j <= at.width(i); ++j) labels[at.id(s, i, j)] = model_label{s, i, j};
    return labels;
}

}  // namespace model_detail

/// A vertex of valence n in a quad mesh, with n * rings * rings quads around it.
inline local_model quad_fan_model(int n, int rings) {
    const model_detail::fan_numbering at(n, rings, false);
    local_model r;
    for (int s = 0; s < n; ++s)
        for (int i = 0; i < rings; ++i)
            for (int j = 0; j < rings; ++j)
                model_detail::add_face(r.mesh, {at.id(s, i, j), at.id(s, i + 1, j), at.id(s, i + 1, j + 1), at.id(s, i, j + 1)});
    connect_topology(r.mesh, static_cast<mesh_index>(at.vertex_count()));
    r.labels = model_detail::fan_labels(at);
    r.center = 0;
    return r;
}

/// A vertex of valence n in a triangle mesh, with the rings of triangles i + j <= rings around
/// it in each sector.
inline local_model triangle_fan_model(int n, int rings) {
    const model_detail::fan_numbering at(n, rings, true);
    local_model r;
    for (int s = 0; s < n; ++s)
        for (int i = 0; i < rings; ++i)
            for (int j = 0; i + j < rings; ++j) {
                model_detail::add_face(r.mesh, {at.id(s, i, j), at.id(s, i + 1, j), at.id(s, i, j + 1)});
                if (i + j + 2 <= rings)
                    model_detail::add_face(r.mesh, {at.id(s, i + 1, j), at.id(s, i + 1, j + 1), at.id(s, i, j + 1)});
            }
    connect_topology(r.mesh, static_cast<mesh_index>(at.vertex_count()));
    r.labels = model_detail::fan_labels(at);
    r.center = 0;
    return r;
}

/// A face of n sides in a mesh of quads whose vertices all have valence 4: the dual of
/// quad_fan_model(n, rings). Vertex v is the primal face v; its label is that face's corner
/// (s, i, j) nearest the centre. The centre is face 0, the dual of the primal centre.
inline local_model polygon_fan_model(int n, int rings) {
    const local_model primal = quad_fan_model(n, rings);
    const mesh_topology& p = primal.mesh;
    local_model r;
    // The dual faces of the primal's interior vertices, centre first.
    std::vector<mesh_index> order;
    order.push_back(0);
    for (mesh_index v = 1; v < p.vertex_count; ++v)
        if (p.interior[v]) order.push_back(v);
    for (mesh_index v : order) {
        const mesh_index first = p.vertex_half_edge[v];
        mesh_index h = first;
        do {
            r.mesh.corner_vertex.push_back(p.face_of[h]);
            h = p.rotate_ccw(h);
        } while (h != first);
        r.mesh.face_start.push_back(static_cast<mesh_index>(r.mesh.corner_vertex.size()));
    }
    connect_topology(r.mesh, static_cast<mesh_index>(p.face_count()));
    r.labels.resize(p.face_count());
    for (std::size_t f = 0; f < p.face_count(); ++f) r.labels[f] = primal.labels[p.corner_vertex[p.face_start[f]]];
    r.center = 0;
    return r;
}

}  // namespace submoments::detail
