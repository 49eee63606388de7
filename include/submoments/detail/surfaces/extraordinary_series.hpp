// SPDX-License-Identifier: MIT
#pragma once
// The irregular piece around a centre as the sum of its rings of regular patches: the
// configuration P of level k gives, through the operator's rows, the annulus of level k + 1
// and the configuration of level k + 1. The annulus of level k spans about lambda^k of the
// first, lambda the subdominant eigenvalue of the local subdivision matrix (at most about
// 0.66 for Catmull-Clark, 0.5 for Doo-Sabin, 0.6 for Loop at the valences taken), so its
// flux, whose integrand is bounded by the size of the body about the reference point, falls
// like lambda^(2k); the sum stops when the configuration is 2^-28 of the body's size, where
// what is left is below 2^-56 of the body's moments (the last bits of double are 2^-53).

#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "../numeric/math.hpp"
#include "exact_volume_forms.hpp"
#include "extraordinary_operator.hpp"
#include "local_refinement.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

/// The relative size of a configuration at which the series stops.
inline constexpr double series_end = 0x1p-28;
/// A bound on the levels, whatever the input (a degenerate one that does not shrink).
inline constexpr int max_series_levels = 400;

template <class Rules, class C>
class operator_cache;
template <class Rules>
const extraordinary_operator<double>& shared_operator(int n);

/// Adds the pieces around every centre (start half-edges of their configurations) to `sum`.
/// Double: the series. Exact: false with a message (the exact pieces are in exact_forms.hpp).
template <class Rules, int D, class C, class Accumulator>
bool add_extraordinary_pieces(const positioned_mesh<C>& mesh, const std::vector<mesh_index>& centers,
                              operator_cache<Rules, C>& operators, const C& scale, Accumulator& sum,
                              std::string& message) {
    constexpr bool face_center = !Rules::elements_are_faces;
    const mesh_topology& m = mesh.topology;
    if constexpr (surface_number<C>::exact) {
        // The volume from the generated forms; the first and second moments have none.
        (void)operators;
        (void)scale;
        const char* what = face_center ? "face" : "vertex";
        const char* of = face_center ? " with " : " of valence ";
        std::vector<mesh_index> slot(m.vertex_count, no_index);
        std::vector<std::array<C, 3>> p;
        for (mesh_index start : centers) {
            const int n = static_cast<int>(face_center ? m.face_size(m.face_of[start]) : m.valence[m.origin(start)]);
            const std::string where = std::string(what) + of + std::to_string(n) + (face_center ? " corners" : "");
            if (D > 1) {
                message = "exact second moments around an extraordinary " + where +
                          " are not available (the volume is, and the first moments for Loop's valences 3 and 4 and "
                          "Doo-Sabin's triangles); use double";
                return false;
            }
            if (D == 1 && !has_moment_form<Rules>(n)) {
                message = "exact first moments around an extraordinary " + where + " are not in the tables (" +
                          (std::string(Rules::name) == "Catmull-Clark" ? std::string("Catmull-Clark has none")
                                                                        : std::string("Loop: valences 3 and 4, Doo-Sabin: faces of 3")) +
                          "; the volume is); use double";
                return false;
            }
            if (!has_volume_form<Rules>(n)) {
                message = std::string("the exact volume around an extraordinary ") + where + " is not in the tables (" +
                          Rules::name + ": " + volume_form_valences<Rules>() + "); use double";
                return false;
            }
            const auto terms = volume_form_terms<Rules, C>(n, shared_operator<Rules>(n).rotation);
            const configuration c = canonical_configuration(m, start, face_center, Rules::config_rounds, slot);
            p.resize(c.vertices.size());
            for (std::size_t k = 0; k < p.size(); ++k) p[k] = mesh.points[c.vertices[k]];
            sum.add_volume(form_volume(terms, p));
            if constexpr (D == 1) sum.add_first_moments(form_first_moments(moment_form_terms<Rules, C>(n), p));
        }
        return true;
    } else {
        std::vector<mesh_index> slot(m.vertex_count, no_index);
        std::vector<std::array<double, 3>> p, q;
        for (mesh_index start : centers) {
            const int n = static_cast<int>(face_center ? m.face_size(m.face_of[start]) : m.valence[m.origin(start)]);
            const extraordinary_operator<double>& op = operators.get(n);
            const configuration c = canonical_configuration(m, start, face_center, Rules::config_rounds, slot);
            const std::size_t K = op.config_size;
            p.resize(K);
            for (std::size_t k = 0; k < K; ++k) p[k] = mesh.points[c.vertices[k]];
            q.resize(op.row_count);
            const double end = series_end * scale;
            for (int level = 0; level < max_series_levels; ++level) {
                for (std::size_t r = 0; r < op.row_count; ++r) {
                    const double* w = &op.rows[r * K];
                    double x = 0, y = 0, z = 0;
                    for (std::size_t k = 0; k < K; ++k) {
                        x += w[k] * p[k][0];
                        y += w[k] * p[k][1];
                        z += w[k] * p[k][2];
                    }
                    q[r] = {x, y, z};
                }
                for (std::size_t a = 0; a < op.annulus_count; ++a) {
                    const mesh_index* net = &op.nets[a * Rules::net_size];
                    sum.add([&](int k) -> const std::array<double, 3>& { return q[net[k]]; });
                }
                double spread = 0;
                for (std::size_t k = 0; k < K; ++k) {
                    p[k] = q[k];
                    for (int axis = 0; axis < 3; ++axis) {
                        const double d = math::fabs(p[k][axis] - p[0][axis]);
                        spread = d > spread ? d : spread;
                    }
                }
                if (!(spread > end)) break;
            }
        }
        return true;
    }
}

}  // namespace submoments::detail
