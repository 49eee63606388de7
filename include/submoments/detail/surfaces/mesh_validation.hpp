// SPDX-License-Identifier: MIT
#pragma once
// The checks of mesh.hpp on the user's faces, in its order, with the sentence that names the
// first offending face, edge or vertex; on success, the mesh's connectivity.

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "../../mesh.hpp"
#include "../../status.hpp"
#include "face_access.hpp"
#include "mesh_topology.hpp"

namespace submoments::detail {

/// What the scheme allows beyond a closed manifold.
struct mesh_limits {
    bool triangles_only = false;
    const char* scheme_name = "";
    int max_face_size = max_surface_valence;
    int min_valence = 3;
    int max_valence = max_surface_valence;
};

/// A status and, when it is not ok, the sentence that says why.
struct mesh_problem {
    submoments::status state = status::ok;
    std::string sentence;
    explicit operator bool() const { return state != status::ok; }
};

inline mesh_problem problem(submoments::status s, std::string sentence) { return {s, std::move(sentence)}; }

/// The checks' own arrays, kept by the caller between calls so that their memory is reused.
struct validation_scratch {
    std::vector<mesh_index> last_face, ends, start, outgoing, bucket_end, fill;
};

inline std::string list_of_faces(const std::vector<mesh_index>& faces) {
    std::string s;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        if (i > 0) s += i + 1 == faces.size() ? " and " : ", ";
        s += std::to_string(faces[i]);
    }
    return s;
}

/// Reads the faces into `m` (face_start, corner_vertex) with the checks of step 2 of mesh.hpp,
/// and those of step 3 (the scheme's face limits).
template <class Faces>
mesh_problem read_faces(const Faces& faces, std::size_t vertex_count, const mesh_limits& limits, mesh_topology& m,
                        validation_scratch& scratch) {
    using access = face_access<Faces>;
    using index = typename access::index_type;
    const access a(faces);
    if (a.size() == 0) return problem(status::no_points, "the mesh has no faces");
    if (vertex_count >= no_index)
        return problem(status::unsupported_mesh, "the mesh has " + std::to_string(vertex_count) +
                                                     " vertices, more than 32-bit indices reach");
    if (a.size() >= no_index) return problem(status::unsupported_mesh, "the mesh has more faces than 32-bit indices reach");
    m.face_start.assign(1, 0);
    m.face_start.reserve(a.size() + 1);
    m.corner_vertex.clear();
    m.corner_vertex.reserve(4 * a.size());
    std::vector<mesh_index>& last_face = scratch.last_face;  // repeated indices in O(size)
    last_face.assign(vertex_count, no_index);
    mesh_problem found;
    a.for_each_face([&](std::size_t f, const index* corners, std::size_t count, bool negative) {
        const auto face = [f] { return "face " + std::to_string(f); };
        if (negative || count < 3) {
            found = problem(status::invalid_mesh,
                            face() + " has " + (negative ? std::string("a negative number of") : std::to_string(count)) +
                                (count == 1 ? " corner" : " corners") + "; a face needs at least 3");
            return false;
        }
        if (m.corner_vertex.size() + count >= no_index) {
            found = problem(status::unsupported_mesh, "the mesh has more corners than 32-bit indices reach");
            return false;
        }
        for (std::size_t j = 0; j < count; ++j) {
            const index i = corners[j];
            bool below = false;
            if constexpr (std::is_signed_v<index>) below = i < 0;
            if (below || static_cast<std::make_unsigned_t<index>>(i) >= vertex_count) {
                found = problem(status::invalid_mesh, face() + ", corner " + std::to_string(j) + ": index " +
                                                          std::to_string(i) + " is out of range: there " +
                                                          (vertex_count == 1 ? "is 1 vertex" : "are " + std::to_string(vertex_count) + " vertices"));
                return false;
            }
            const auto v = static_cast<mesh_index>(i);
            if (last_face[v] == f) {
                found = problem(status::invalid_mesh, face() + " repeats vertex " + std::to_string(v));
                return false;
            }
            last_face[v] = static_cast<mesh_index>(f);
            m.corner_vertex.push_back(v);
        }
        m.face_start.push_back(static_cast<mesh_index>(m.corner_vertex.size()));
        return true;
    });
    if (found) return found;
    for (std::size_t f = 0; f + 1 < m.face_start.size(); ++f) {
        const mesh_index size = m.face_size(f);
        if (limits.triangles_only && size != 3)
            return problem(status::unsupported_mesh, "face " + std::to_string(f) + " has " + std::to_string(size) +
                                                         " corners; " + limits.scheme_name + " takes triangles only");
        if (static_cast<int>(size) > limits.max_face_size)
            return problem(status::unsupported_mesh, "face " + std::to_string(f) + " has " + std::to_string(size) +
                                                         " corners; " + limits.scheme_name + " takes faces of up to " +
                                                         std::to_string(limits.max_face_size));
    }
    return {};
}

/// The sentence for the edge group {a -> b, b -> a} first met at half-edge h, which is not
/// one pair of opposite half-edges: found again from the buckets (only on failure).
inline mesh_problem edge_problem(const mesh_topology& m, const std::vector<mesh_index>& start,
                                 const std::vector<mesh_index>& outgoing, const std::vector<mesh_index>& ends,
                                 mesh_index h) {
    const mesh_index a = m.corner_vertex[h];
    const mesh_index b = ends[h];
    std::vector<mesh_index> along, against;
    for (mesh_index k = start[a]; k < start[a + 1]; ++k)
        if (ends[outgoing[k]] == b) along.push_back(outgoing[k]);
    for (mesh_index k = start[b]; k < start[b + 1]; ++k)
        if (ends[outgoing[k]] == a) against.push_back(outgoing[k]);
    const std::string edge = "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
    const std::size_t total = along.size() + against.size();
    if (total == 1)
        return problem(status::invalid_mesh, edge + " is on the boundary: it belongs to face " +
                                                 std::to_string(m.face_of[h]) + " only");
    if (total > 2) {
        std::vector<mesh_index> owners;
        std::size_t i = 0, j = 0;  // merged in half-edge order, which is face order
        while (i < along.size() || j < against.size()) {
            const bool take_along = j == against.size() || (i < along.size() && along[i] < against[j]);
            owners.push_back(m.face_of[take_along ? along[i++] : against[j++]]);
        }
        return problem(status::invalid_mesh, edge + " belongs to " + std::to_string(total) + " faces: " +
                                                 list_of_faces(owners) + "; an edge of a closed surface belongs to two");
    }
    return problem(status::invalid_mesh, "faces " + std::to_string(m.face_of[along[0]]) + " and " +
                                             std::to_string(m.face_of[along[1]]) + " both run along " + edge + " from " +
                                             std::to_string(a) + " to " + std::to_string(b) +
                                             ": their orientations disagree");
}

/// Steps 4 and 5 of mesh.hpp on faces read by read_faces: the edges, the fans and valences;
/// on success `m` is connected (twins, edges, valences; every used vertex interior).
inline mesh_problem connect_checked(mesh_topology& m, mesh_index vertex_count, const mesh_limits& limits,
                                    validation_scratch& scratch) {
    const std::size_t faces = m.face_count();
    const std::size_t H = m.half_edge_count();
    m.vertex_count = vertex_count;
    m.face_of.resize(H);
    std::vector<mesh_index>& ends = scratch.ends;  // the vertex each half-edge runs to
    ends.resize(H);
    for (std::size_t f = 0; f < faces; ++f) {
        const mesh_index first = m.face_start[f], last = m.face_start[f + 1] - 1;
        for (mesh_index h = first; h <= last; ++h) {
            m.face_of[h] = static_cast<mesh_index>(f);
            ends[h] = m.corner_vertex[h == last ? first : h + 1];
        }
    }
    std::vector<mesh_index>& start = scratch.start;
    start.assign(vertex_count + std::size_t{1}, 0);
    for (std::size_t h = 0; h < H; ++h) ++start[m.corner_vertex[h] + std::size_t{1}];
    for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
    std::vector<mesh_index>& outgoing = scratch.outgoing;  // per vertex: its half-edges
    std::vector<mesh_index>& bucket_end = scratch.bucket_end;  // and where they end
    outgoing.resize(H);
    bucket_end.resize(H);
    {
        std::vector<mesh_index>& fill = scratch.fill;
        fill.assign(start.begin(), start.end() - 1);
        for (std::size_t h = 0; h < H; ++h) {
            const mesh_index k = fill[m.corner_vertex[h]]++;
            outgoing[k] = static_cast<mesh_index>(h);
            bucket_end[k] = ends[h];
        }
    }
    // Edges: a half-edge a -> b whose twin is not yet known finds the one b -> a in b's bucket,
    // which must be alone and not yet taken (a second a -> b would find it taken). On the first
    // failure the edges are judged again in full, in the order of their first half-edge, so
    // that the sentence names the first offending edge.
    m.twin.assign(H, no_index);
    const auto first_edge_problem = [&] {
        for (std::size_t h = 0; h < H; ++h) {
            const mesh_index a = m.corner_vertex[h];
            const mesh_index b = ends[h];
            mesh_index along = 0, against = 0, first_along = no_index, first_against = no_index;
            for (mesh_index k = start[a]; k < start[a + 1]; ++k)
                if (bucket_end[k] == b) {
                    ++along;
                    if (first_along == no_index || outgoing[k] < first_along) first_along = outgoing[k];
                }
            for (mesh_index k = start[b]; k < start[b + 1]; ++k)
                if (bucket_end[k] == a) {
                    ++against;
                    if (first_against == no_index || outgoing[k] < first_against) first_against = outgoing[k];
                }
            if (first_along != h || (first_against != no_index && first_against < h)) continue;  // judged at its first
            if (along != 1 || against != 1) return edge_problem(m, start, outgoing, ends, static_cast<mesh_index>(h));
        }
        return problem(status::invalid_mesh, "the mesh's edges are inconsistent");  // not reached
    };
    for (std::size_t h = 0; h < H; ++h) {
        if (m.twin[h] != no_index) continue;
        const mesh_index a = m.corner_vertex[h];
        const mesh_index b = ends[h];
        mesh_index against = 0, opposite = no_index;
        for (mesh_index k = start[b]; k < start[b + 1]; ++k)
            if (bucket_end[k] == a) {
                ++against;
                opposite = outgoing[k];
            }
        if (against != 1 || m.twin[opposite] != no_index) return first_edge_problem();
        m.twin[h] = opposite;
        m.twin[opposite] = static_cast<mesh_index>(h);
    }
    number_edges(m);
    // Fans: every used vertex's outgoing half-edges must form one counter-clockwise cycle.
    m.vertex_half_edge.assign(vertex_count, no_index);
    m.valence.assign(vertex_count, 0);
    m.interior.assign(vertex_count, 0);
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const mesh_index out = start[v + 1] - start[v];
        if (out == 0) continue;
        const mesh_index first = outgoing[start[v]];
        mesh_index steps = 0;
        mesh_index h = first;
        do {
            h = m.rotate_ccw(h);
            ++steps;
        } while (h != first && steps <= out);
        if (steps != out) {
            std::vector<unsigned char> seen(out, 0);
            const auto slot = [&](mesh_index g) {
                mesh_index k = start[v];
                while (outgoing[k] != g) ++k;
                return k - start[v];
            };
            mesh_index fans = 0;
            for (mesh_index k = 0; k < out; ++k) {
                if (seen[k]) continue;
                ++fans;
                mesh_index g = outgoing[start[v] + k];
                do {
                    seen[slot(g)] = 1;
                    g = m.rotate_ccw(g);
                } while (g != outgoing[start[v] + k]);
            }
            return problem(status::invalid_mesh, "vertex " + std::to_string(v) + " is not manifold: its faces form " +
                                                     std::to_string(fans) + " separate fans");
        }
        m.vertex_half_edge[v] = first;
        m.valence[v] = out;
        m.interior[v] = 1;
    }
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const mesh_index n = m.valence[v];
        if (n == 0) continue;
        if (static_cast<int>(n) < limits.min_valence || static_cast<int>(n) > limits.max_valence)
            return problem(status::unsupported_mesh, "vertex " + std::to_string(v) + " has valence " + std::to_string(n) +
                                                         "; " + limits.scheme_name + " takes valences " +
                                                         std::to_string(limits.min_valence) + " to " +
                                                         std::to_string(limits.max_valence));
    }
    return {};
}

/// read_faces then connect_checked.
template <class Faces>
mesh_problem validate_mesh(const Faces& faces, std::size_t vertex_count, const mesh_limits& limits, mesh_topology& m,
                           validation_scratch& scratch) {
    mesh_problem p = read_faces(faces, vertex_count, limits, m, scratch);
    if (p) return p;
    return connect_checked(m, static_cast<mesh_index>(vertex_count), limits, scratch);
}

}  // namespace submoments::detail
