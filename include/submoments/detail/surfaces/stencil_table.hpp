// SPDX-License-Identifier: MIT
#pragma once
// One subdivision step as numbers: each fine vertex a weighted sum of coarse vertices (its
// stencil). The weights are of type W: double, or an exact rational type.

#include <cstddef>
#include <vector>

#include "mesh_topology.hpp"

namespace submoments::detail {

template <class W>
struct stencil_table {
    std::vector<mesh_index> start{0};  ///< fine vertex i's entries are start[i] .. start[i + 1] - 1
    std::vector<mesh_index> source;    ///< the coarse vertex of an entry
    std::vector<W> weight;             ///< its weight

    std::size_t size() const { return start.size() - 1; }
};

/// Builds one stencil at a time, merging the weights of a coarse vertex that comes up more than
/// once (a vertex point's neighbours are corners of two of its faces). Entries keep the order
/// of first appearance, so the tables are the same on every platform.
template <class W>
class stencil_builder {
public:
    stencil_builder(stencil_table<W>& table, std::size_t coarse_vertices)
        : table_(table), slot_(coarse_vertices, no_index) {}

    void add(mesh_index v, const W& w) {
        if (slot_[v] == no_index) {
            slot_[v] = static_cast<mesh_index>(table_.source.size());
            table_.source.push_back(v);
            table_.weight.push_back(w);
        } else {
            table_.weight[slot_[v]] += w;
        }
    }
    /// Ends the current fine vertex's stencil.
    void finish() {
        for (std::size_t e = table_.start.back(); e < table_.source.size(); ++e) slot_[table_.source[e]] = no_index;
        table_.start.push_back(static_cast<mesh_index>(table_.source.size()));
    }

private:
    stencil_table<W>& table_;
    std::vector<mesh_index> slot_;
};

/// fine[i][axis] = sum of the stencil's weight * coarse[source][axis], for points of any type
/// with operator[] (std::array<C, 3>).
template <class W, class Point>
void apply_stencils(const stencil_table<W>& s, const std::vector<Point>& coarse, std::vector<Point>& fine) {
    fine.assign(s.size(), Point{});
    for (std::size_t i = 0; i < s.size(); ++i) {
        Point& p = fine[i];
        for (mesh_index e = s.start[i]; e < s.start[i + 1]; ++e) {
            const Point& q = coarse[s.source[e]];
            for (std::size_t axis = 0; axis < p.size(); ++axis) p[axis] += s.weight[e] * q[axis];
        }
    }
}

}  // namespace submoments::detail
