// SPDX-License-Identifier: MIT
#pragma once
// The moments of the body enclosed by a subdivision surface, about a reference point:
//
// 1. every regular piece of the mesh is a polynomial patch, integrated directly
//    (patch_accumulator.hpp);
// 2. the irregular ones are refined locally (local_refinement.hpp), and their regular children
//    integrated, until every irregular piece left lies around one centre (an extraordinary
//    vertex, or a Doo-Sabin face that is not a quad) whose neighbourhood is the model's
//    (extraordinary_operator.hpp): at most three steps from any valid mesh;
// 3. the piece around each centre is the sum of its rings of regular patches, level after
//    level (extraordinary_series.hpp in double; exact forms for exact arithmetic).
//
// The same field F = ((x - r)^{p+1} ... / (p + 1), 0, 0) is integrated over every piece, so the
// pieces add up to the closed surface's flux whatever their sizes.

#include <array>
#include <cstddef>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "../../mesh.hpp"
#include "../../status.hpp"
#include "extraordinary_operator.hpp"
#include "extraordinary_series.hpp"
#include "local_refinement.hpp"
#include "mesh_topology.hpp"
#include "patch_accumulator.hpp"
#include "scheme_rules.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

/// Raw moments about a reference point, in the arithmetic C.
template <class C, int D>
struct surface_local_moments {
    submoments::status state = status::ok;
    std::string message;
    std::array<C, 3> reference{};
    C m[solid_moment_count(D)] = {};
    /// The sum of the magnitudes of the volume's quadrature terms (double; 0 when exact): the
    /// scale of the volume's rounding error.
    C magnitude = 0;
};

/// The most local refinement steps before every irregular piece lies around an isolated centre.
inline constexpr int max_isolation_steps = 3;

/// The operators in double of every valence up to max_surface_valence, each built once for the
/// program when first needed (thread-safe), since building one costs as much as integrating
/// some hundred patches.
template <class Rules>
const extraordinary_operator<double>& shared_operator(int n) {
    static std::once_flag once[max_surface_valence + 1];
    static extraordinary_operator<double> built[max_surface_valence + 1];
    const auto k = static_cast<std::size_t>(n);
    std::call_once(once[k], [k] { built[k] = build_extraordinary_operator<Rules, double>(static_cast<int>(k)); });
    return built[k];
}

/// The operators of the valences met so far: the shared ones in double, built per call for
/// exact types.
template <class Rules, class C>
class operator_cache {
public:
    const extraordinary_operator<C>& get(int n) {
        if constexpr (std::is_same_v<C, double>) {
            if (n <= max_surface_valence) return shared_operator<Rules>(n);
        }
        if (static_cast<std::size_t>(n) >= built_.size()) built_.resize(static_cast<std::size_t>(n) + 1);
        auto& slot = built_[static_cast<std::size_t>(n)];
        if (slot.valence == 0) slot = build_extraordinary_operator<Rules, C>(n);
        return slot;
    }

private:
    std::vector<extraordinary_operator<C>> built_;
};

/// The centres of the irregular pieces, as start half-edges of canonical_configuration, when
/// every piece lies around exactly one centre whose neighbourhood matches its operator; empty
/// otherwise (another refinement step is needed).
template <class Rules, class C>
bool find_centers(const mesh_topology& m, const std::vector<unsigned char>& regular,
                  const std::vector<mesh_index>& irregular, operator_cache<Rules, C>& operators,
                  std::vector<mesh_index>& centers) {
    centers.clear();
    constexpr bool face_center = !Rules::elements_are_faces;
    std::vector<mesh_index> slot(m.vertex_count, no_index);
    std::vector<unsigned char> seen(face_center ? m.face_count() : m.vertex_count, 0);
    std::size_t covered = 0;
    for (mesh_index e : irregular) {
        mesh_index center = no_index;
        if constexpr (Rules::elements_are_faces) {
            if (Rules::shape == patch_shape::bicubic && m.face_size(e) != 4) return false;
            for (mesh_index h = m.face_start[e]; h < m.face_start[e + 1]; ++h) {
                const mesh_index v = m.corner_vertex[h];
                if (regular[v]) continue;
                if (center != no_index || !m.interior[v]) return false;  // two irregular corners
                center = v;
            }
            if (center == no_index) return false;
        } else {
            if (!m.interior[e] || m.valence[e] != 4) return false;
            const mesh_index first = m.vertex_half_edge[e];
            mesh_index h = first;
            do {
                if (m.face_size(m.face_of[h]) != 4) {
                    if (center != no_index) return false;  // two faces that are not quads
                    center = m.face_of[h];
                }
                h = m.rotate_ccw(h);
            } while (h != first);
            if (center == no_index) return false;
        }
        if (seen[center]) continue;
        seen[center] = 1;
        const mesh_index start = face_center ? m.face_start[center] : m.vertex_half_edge[center];
        const int n = static_cast<int>(face_center ? m.face_size(center) : m.valence[center]);
        const extraordinary_operator<C>& op = operators.get(n);
        if (!op.ok) return false;
        const configuration c = canonical_configuration(m, start, face_center, Rules::config_rounds, slot);
        if (!c.closed || c.signature != op.signature) return false;
        centers.push_back(start);
        covered += static_cast<std::size_t>(n);
    }
    return covered == irregular.size();
}

/// The moments of the regular pieces among `targets`, the irregular ones into `irregular`.
template <class Rules, class Accumulator, class C>
void add_regular_pieces(const positioned_mesh<C>& mesh, const std::vector<mesh_index>& targets,
                        const std::vector<unsigned char>& regular, Accumulator& sum, std::vector<mesh_index>& irregular) {
    irregular.clear();
    mesh_index net[Rules::net_size];
    for (mesh_index e : targets) {
        if (!Rules::regular(mesh.topology, regular, e)) {
            irregular.push_back(e);
            continue;
        }
        Rules::net(mesh.topology, e, net);
        sum.add([&](int k) -> const std::array<C, 3>& { return mesh.points[net[k]]; });
    }
}

/// Moments of degree <= D of the body of `mesh` (connectivity validated, points relative to the
/// reference point; `scale` bounds their size, for the series' end in double).
template <class Rules, int D, class C>
surface_local_moments<C, D> evaluate_surface(const positioned_mesh<C>& top, const C& scale) {
    surface_local_moments<C, D> result;
    patch_accumulator<Rules::shape, D, C> sum;
    operator_cache<Rules, C> operators;
    const positioned_mesh<C>* current = &top;  // the mesh, then the refined pieces
    positioned_mesh<C> refined;
    std::vector<mesh_index> targets(Rules::element_count(top.topology));
    for (std::size_t e = 0; e < targets.size(); ++e) targets[e] = static_cast<mesh_index>(e);
    std::vector<mesh_index> irregular, centers, mapped;
    for (int step = 0;; ++step) {
        const positioned_mesh<C>& mesh = *current;
        const std::vector<unsigned char> regular = Rules::regular_vertices(mesh.topology);
        add_regular_pieces<Rules>(mesh, targets, regular, sum, irregular);
        if (irregular.empty()) break;
        if (find_centers<Rules>(mesh.topology, regular, irregular, operators, centers)) {
            if (!add_extraordinary_pieces<Rules, D>(mesh, centers, operators, scale, sum, result.message)) {
                result.state = status::unsupported_mesh;
                return result;
            }
            break;
        }
        if (step == max_isolation_steps) {  // not reached from a valid mesh; a status, not a loop
            result.state = status::unsupported_mesh;
            result.message = "the irregular parts of the mesh could not be isolated";
            return result;
        }
        const positioned_mesh<C> piece = extract_piece(mesh, irregular, Rules::elements_are_faces, local_rings, mapped);
        refined = refine_positioned<Rules>(piece);
        current = &refined;
        targets.clear();
        for (mesh_index e : mapped) Rules::children(piece.topology, e, [&](mesh_index child) { targets.push_back(child); });
    }
    sum.result(result.m, result.magnitude);
    return result;
}

}  // namespace submoments::detail
