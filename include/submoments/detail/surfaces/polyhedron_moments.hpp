// SPDX-License-Identifier: MIT
#pragma once
// The moments of a closed polyhedron (polyhedron.hpp), by the divergence theorem over its
// faces: each face is a fan of triangles from its first corner, and each triangle (a, b, c)
// with the reference point o spans a tetrahedron of signed volume det(a, b, c) / 6 (a, b, c
// relative to o), first moments V (a + b + c) / 4 and second moments
//   ∫ x_i x_j = V / 20 (sum over a, b, c of v_i v_j + S_i S_j),  S = a + b + c.

#include <array>
#include <cstddef>
#include <vector>

#include "../numeric/moment_index.hpp"
#include "mesh_input.hpp"
#include "mesh_topology.hpp"
#include "patch_accumulator.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

template <int D, class C>
void polyhedron_local_moments(const mesh_topology& m, const std::vector<std::array<C, 3>>& p,
                              C (&out)[solid_moment_count(D)], C& magnitude) {
    constexpr bool exact = surface_number<C>::exact;
    std::array<C, solid_moment_count(2)> exact_sum{};
    std::array<surface_compensated_sum, solid_moment_count(2)> sum{};
    surface_compensated_sum size;
    C t[solid_moment_count(2)];
    C face[solid_moment_count(2)] = {};
    C face_size = 0;
    for (std::size_t f = 0; f < m.face_count(); ++f) {
        const std::array<C, 3>& a = p[m.corner_vertex[m.face_start[f]]];
        for (mesh_index h = m.face_start[f] + 1; h + 1 < m.face_start[f + 1]; ++h) {
            const std::array<C, 3>& b = p[m.corner_vertex[h]];
            const std::array<C, 3>& c = p[m.corner_vertex[h + 1]];
            const C det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                          a[2] * (b[0] * c[1] - b[1] * c[0]);
            const C v = det / C(6);
            t[0] = v;
            if constexpr (D >= 1) {
                const C s[3] = {a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
                for (int i = 0; i < 3; ++i) {
                    int e[3] = {0, 0, 0};
                    ++e[i];
                    t[solid_moment_index(e[0], e[1], e[2])] = v * s[i] / C(4);
                }
                if constexpr (D >= 2) {
                    for (int i = 0; i < 3; ++i)
                        for (int j = i; j < 3; ++j) {
                            int e[3] = {0, 0, 0};
                            ++e[i];
                            ++e[j];
                            const C sq = a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + s[i] * s[j];
                            t[solid_moment_index(e[0], e[1], e[2])] = v * sq / C(20);
                        }
                }
            }
            for (int mu = 0; mu < solid_moment_count(D); ++mu) {
                if constexpr (exact) exact_sum[static_cast<std::size_t>(mu)] += t[mu];
                else face[mu] += t[mu];
            }
            if constexpr (!exact) face_size += math::fabs(v);
        }
        if constexpr (!exact) {  // the faces' sums with compensation
            for (int mu = 0; mu < solid_moment_count(D); ++mu) {
                sum[static_cast<std::size_t>(mu)].add(face[mu]);
                face[mu] = 0;
            }
            size.add(face_size);
            face_size = 0;
        }
    }
    for (int mu = 0; mu < solid_moment_count(D); ++mu) {
        if constexpr (exact) out[mu] = exact_sum[static_cast<std::size_t>(mu)];
        else out[mu] = sum[static_cast<std::size_t>(mu)].value();
    }
    if constexpr (exact) magnitude = 0;
    else magnitude = size.value();
}

inline mesh_limits polyhedron_limits() {
    mesh_limits l;
    l.scheme_name = "a polyhedron";
    l.max_face_size = 1 << 30;
    l.min_valence = 0;
    l.max_valence = 1 << 30;
    return l;
}

template <class Vertices, class Faces>
constexpr void check_polyhedron_call() {
    check_vertex_range<Vertices>();
    check_face_range<Faces>();
    check_surface_coordinate<vertex_coordinate_t<Vertices>>();
}

}  // namespace submoments::detail
