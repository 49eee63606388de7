// SPDX-License-Identifier: MIT
// The surface tables. The regular Loop patch (the quartic box spline over a triangle of a
// valence-6 mesh) is derived from Loop's rules, not copied: a regular neighbourhood is
// subdivided twice exactly, the limit points of the 15 fine vertices on the triangle's order-4
// lattice (i/4, j/4) are formed with the regular limit mask (1/2 the vertex, 1/12 each
// neighbour), and the quartic through them is interpolated for each of the 12 control points;
// it must then match the limit points of a third step (45 lattice points), exactly.

#include "surfaces.hpp"
#include "surface_forms.hpp"

#include <submoments/detail/surfaces/local_models.hpp>
#include <submoments/detail/surfaces/loop_refinement.hpp>
#include <submoments/detail/surfaces/stencil_table.hpp>

#include <gmpxx.h>

#include <array>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace generator {

namespace {

using submoments::detail::mesh_index;
using submoments::detail::mesh_topology;
using submoments::detail::no_index;
using submoments::detail::stencil_table;

/// A fine vertex as a combination of the coarse vertices (dense, exact).
using combination = std::vector<mpq_class>;

/// The fine vertices of `s` as combinations of the vertices the coarse ones combine.
std::vector<combination> compose(const stencil_table<mpq_class>& s, const std::vector<combination>& coarse) {
    const std::size_t width = coarse.empty() ? 0 : coarse[0].size();
    std::vector<combination> fine(s.size(), combination(width));
    for (std::size_t i = 0; i < s.size(); ++i)
        for (mesh_index e = s.start[i]; e < s.start[i + 1]; ++e)
            for (std::size_t k = 0; k < width; ++k) fine[i][k] += s.weight[e] * coarse[s.source[e]][k];
    return fine;
}

void fail(const std::string& what) { throw std::runtime_error("surface tables: " + what); }

// Solves the square system a x = b exactly (Gauss-Jordan); fails when singular.
std::vector<mpq_class> solve(std::vector<std::vector<mpq_class>> a, std::vector<mpq_class> b) {
    const std::size_t n = b.size();
    for (std::size_t c = 0; c < n; ++c) {
        std::size_t r = c;
        while (r < n && a[r][c] == 0) ++r;
        if (r == n) fail("singular interpolation system");
        std::swap(a[r], a[c]);
        std::swap(b[r], b[c]);
        for (std::size_t k = 0; k < n; ++k) {
            if (k == c || a[k][c] == 0) continue;
            const mpq_class f = a[k][c] / a[c][c];
            for (std::size_t j = c; j < n; ++j) a[k][j] -= f * a[c][j];
            b[k] -= f * b[c];
        }
    }
    for (std::size_t c = 0; c < n; ++c) b[c] /= a[c][c];
    return b;
}

// The monomials u^a v^b, a + b <= 4, in the table's order: by degree, then by b.
std::vector<std::pair<int, int>> quartic_monomials() {
    std::vector<std::pair<int, int>> m;
    for (int d = 0; d <= 4; ++d)
        for (int b = 0; b <= d; ++b) m.emplace_back(d - b, b);
    return m;
}

mpq_class power(const mpq_class& x, int e) {
    mpq_class r = 1;
    for (int i = 0; i < e; ++i) r *= x;
    return r;
}

std::string loop_patch_basis() {
    // A valence-6 neighbourhood of 5 rings around the triangle's first corner.
    const submoments::detail::local_model model = submoments::detail::triangle_fan_model(6, 5);
    const std::size_t V = model.mesh.vertex_count;
    // Lattice coordinates: sector s spans the directions d_s and d_{s+1}, counter-clockwise.
    const int direction[6][2] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};
    std::vector<std::array<mpq_class, 2>> position(V);
    for (std::size_t v = 0; v < V; ++v) {
        const auto& l = model.labels[v];
        const int* a = direction[l.sector];
        const int* b = direction[(l.sector + 1) % 6];
        position[v] = {mpq_class(l.i * a[0] + l.j * b[0]), mpq_class(l.i * a[1] + l.j * b[1])};
    }
    // The 12 control points of the triangle (0,0), (1,0), (0,1), in the order of the table.
    const int net[12][2] = {{0, 0}, {1, 0}, {0, 1}, {1, -1}, {1, 1}, {-1, 1},
                            {-1, 0}, {0, -1}, {2, -1}, {2, 0}, {0, 2}, {-1, 2}};
    std::map<std::pair<mpq_class, mpq_class>, mesh_index> coarse_at;
    for (std::size_t v = 0; v < V; ++v) coarse_at[{position[v][0], position[v][1]}] = static_cast<mesh_index>(v);
    std::vector<std::size_t> net_vertex(12);
    for (int k = 0; k < 12; ++k) {
        const auto found = coarse_at.find({mpq_class(net[k][0]), mpq_class(net[k][1])});
        if (found == coarse_at.end()) fail("the model lacks a control point");
        net_vertex[static_cast<std::size_t>(k)] = found->second;
    }

    std::vector<combination> identity(V, combination(V));
    for (std::size_t v = 0; v < V; ++v) identity[v][v] = 1;
    mesh_topology mesh = model.mesh;
    std::vector<combination> in_coarse = identity;
    std::vector<std::array<mpq_class, 2>> at = position;
    // Limit combinations of the lattice points (i/2^k, j/2^k) on the triangle, level k.
    const auto limits = [&](int level) {
        std::map<std::pair<int, int>, combination> found;
        const int steps = 1 << level;
        for (std::size_t v = 0; v < mesh.vertex_count; ++v) {
            const mpq_class u = at[v][0] * steps;
            const mpq_class w = at[v][1] * steps;
            if (u.get_den() != 1 || w.get_den() != 1 || u < 0 || w < 0 || u + w > steps) continue;
            if (!mesh.interior[v] || mesh.valence[v] != 6) fail("a lattice point is not regular");
            combination c(V);
            for (std::size_t k = 0; k < V; ++k) c[k] = in_coarse[v][k] / 2;
            const mesh_index first = mesh.vertex_half_edge[v];
            mesh_index h = first;
            do {
                for (std::size_t k = 0; k < V; ++k) c[k] += in_coarse[mesh.target(h)][k] / 12;
                h = mesh.rotate_ccw(h);
            } while (h != first);
            found[{static_cast<int>(u.get_num().get_si()), static_cast<int>(w.get_num().get_si())}] = c;
        }
        return found;
    };
    const auto step = [&] {
        mesh_topology fine;
        stencil_table<mpq_class> s;
        submoments::detail::refine_loop(mesh, fine, s);
        in_coarse = compose(s, in_coarse);
        std::vector<std::array<mpq_class, 2>> moved;
        submoments::detail::apply_stencils(s, at, moved);
        at = std::move(moved);
        mesh = std::move(fine);
    };
    step();
    step();
    const auto level2 = limits(2);
    step();
    const auto level3 = limits(3);
    if (level2.size() != 15 || level3.size() != 45) fail("the lattice points are not all found");

    const auto monomials = quartic_monomials();
    std::vector<std::vector<mpq_class>> a;
    std::vector<std::pair<int, int>> nodes;
    for (const auto& entry : level2) {
        nodes.push_back(entry.first);
        std::vector<mpq_class> row;
        for (const auto& m : monomials)
            row.push_back(power(mpq_class(entry.first.first, 4), m.first) * power(mpq_class(entry.first.second, 4), m.second));
        a.push_back(row);
    }
    // coefficients[k][t]: control point k's basis function, monomial t
    std::vector<std::vector<mpq_class>> coefficients(12);
    for (std::size_t k = 0; k < 12; ++k) {
        std::vector<mpq_class> b;
        for (const auto& node : nodes) b.push_back(level2.at(node)[net_vertex[k]]);
        coefficients[k] = solve(a, b);
    }
    // Exact checks: the support is the 12 points, and the quartic holds at level 3.
    for (const auto* level : {&level2, &level3})
        for (const auto& entry : *level) {
            mpq_class net_sum = 0, all = 0;
            for (std::size_t k = 0; k < 12; ++k) net_sum += entry.second[net_vertex[k]];
            for (std::size_t v = 0; v < V; ++v) all += entry.second[v];
            if (net_sum != 1 || all != 1) fail("a limit point depends on more than the 12 control points");
        }
    for (const auto& entry : level3) {
        const mpq_class u(entry.first.first, 8), w(entry.first.second, 8);
        for (std::size_t k = 0; k < 12; ++k) {
            mpq_class value = 0;
            for (std::size_t t = 0; t < monomials.size(); ++t)
                value += coefficients[k][t] * power(u, monomials[t].first) * power(w, monomials[t].second);
            if (value != entry.second[net_vertex[k]]) fail("the quartic misses a limit point of the third step");
        }
    }
    mpz_class denominator = 1;
    for (const auto& c : coefficients)
        for (const auto& v : c) mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), v.get_den().get_mpz_t());

    std::ostringstream out;
    out << "// SPDX-License-Identifier: MIT\n"
           "// Generated by submoments-generate --surfaces (generator/surfaces.cpp). Do not edit.\n"
           "//\n"
           "// The regular Loop patch: over a triangle of a mesh whose vertices all have valence 6, the\n"
           "// limit surface is the quartic three-direction box spline\n"
           "//   S(u, v) = sum_k P_k B_k(u, v),  u, v >= 0, u + v <= 1,\n"
           "//   B_k(u, v) = sum_t numerator[k][t] / denominator * u^a(t) v^b(t),\n"
           "// with the monomials t = 0 .. 14 ordered by degree a + b, then by b (1, u, v, u^2, uv, v^2, ...).\n"
           "// The control points k, in lattice coordinates where the triangle's corners are (0, 0), (1, 0)\n"
           "// and (0, 1) (counter-clockwise), are\n"
           "//   (0,0) (1,0) (0,1) (1,-1) (1,1) (-1,1) (-1,0) (0,-1) (2,-1) (2,0) (0,2) (-1,2).\n"
           "// Derived from Loop's rules by the generator and checked exactly against a third step.\n"
           "\n"
           "#pragma once\n"
           "\n"
           "namespace submoments::tables::surfaces {\n"
           "\n"
           "struct loop_patch_basis {\n"
           "    static constexpr int points = 12;\n"
           "    static constexpr int monomials = 15;\n"
           "    static constexpr long long denominator = "
        << denominator.get_str() << ";\n"
        << "    static constexpr long long numerator[points][monomials] = {\n";
    for (std::size_t k = 0; k < 12; ++k) {
        out << "        {";
        for (std::size_t t = 0; t < monomials.size(); ++t) {
            const mpq_class scaled = coefficients[k][t] * denominator;
            out << (t ? ", " : "") << scaled.get_num().get_str();
        }
        out << "},  // (" << net[k][0] << ", " << net[k][1] << ")\n";
    }
    out << "    };\n};\n\n}  // namespace submoments::tables::surfaces\n";
    return out.str();
}

}  // namespace

std::vector<surface_table> surface_tables() {
    std::vector<surface_table> tables;
    tables.push_back({"loop_patch_basis.hpp", loop_patch_basis()});
    tables.push_back({"catmull_clark_volume_forms.hpp", volume_forms_header("catmull-clark", {3, 5, 6})});
    tables.push_back({"loop_volume_forms.hpp", volume_forms_header("loop", {3, 4})});
    tables.push_back({"doo_sabin_volume_forms.hpp", volume_forms_header("doo-sabin", {3, 6})});
    tables.push_back({"loop_moment_forms.hpp", moment_forms_header("loop", {3, 4})});
    tables.push_back({"doo_sabin_moment_forms.hpp", moment_forms_header("doo-sabin", {3})});
    return tables;
}

}  // namespace generator
