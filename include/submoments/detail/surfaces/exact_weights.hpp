// SPDX-License-Identifier: MIT
#pragma once
// Exact arithmetic needs rational weights: Loop's beta(n) and Doo-Sabin's alpha_k are rational
// only for n, k in {3, 4, 6} (cos(2 pi / n) is rational only there). The first vertex or face
// that has none, with its sentence.

#include <string>

#include "mesh_topology.hpp"
#include "mesh_validation.hpp"

namespace submoments::detail {

inline bool rational_cosine(mesh_index n) { return n == 3 || n == 4 || n == 6; }

/// Loop: every valence in {3, 4, 6}.
inline mesh_problem loop_weights_rational(const mesh_topology& m) {
    for (mesh_index v = 0; v < m.vertex_count; ++v)
        if (m.valence[v] != 0 && !rational_cosine(m.valence[v]))
            return problem(status::irrational_weights,
                           "vertex " + std::to_string(v) + " has valence " + std::to_string(m.valence[v]) +
                               ": Loop's weight beta(" + std::to_string(m.valence[v]) + ") involves cos(2 pi / " +
                               std::to_string(m.valence[v]) +
                               "), which is irrational, so there is no exact rational answer (use double)");
    return {};
}

/// Doo-Sabin: every face size and every valence (the size of the face a vertex becomes) in
/// {3, 4, 6}.
inline mesh_problem doo_sabin_weights_rational(const mesh_topology& m) {
    for (std::size_t f = 0; f < m.face_count(); ++f)
        if (!rational_cosine(m.face_size(f)))
            return problem(status::irrational_weights,
                           "face " + std::to_string(f) + " has " + std::to_string(m.face_size(f)) +
                               " corners: Doo-Sabin's weights for it involve cos(2 pi / " + std::to_string(m.face_size(f)) +
                               "), which is irrational, so there is no exact rational answer (use double)");
    for (mesh_index v = 0; v < m.vertex_count; ++v)
        if (m.valence[v] != 0 && !rational_cosine(m.valence[v]))
            return problem(status::irrational_weights,
                           "vertex " + std::to_string(v) + " has valence " + std::to_string(m.valence[v]) +
                               ": after one Doo-Sabin step it is a face of " + std::to_string(m.valence[v]) +
                               " corners, whose weights involve cos(2 pi / " + std::to_string(m.valence[v]) +
                               "), which is irrational, so there is no exact rational answer (use double)");
    return {};
}

}  // namespace submoments::detail
