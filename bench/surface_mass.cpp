// SPDX-License-Identifier: MIT
// Contenders for the mass properties of a closed subdivision surface (surface.hpp):
//   surface_mass        surface_mass_properties of the control mesh, in double;
//   polyhedron_mass     the polyhedral mass properties of the control mesh itself (the floor:
//                       what one pass over the faces costs);
//   surface_subdivided  what a user would do without the library: subdivide k times and take
//                       the polyhedral mass properties of the result ("err": its relative error
//                       in the volume against surface_mass);
//   surface_exact       the exact (mpq_class) evaluation of a small regular torus.
// The main body: a cube of 6 x 41 x 41 quads (10 086) pushed onto the unit sphere, with the
// cube's 8 corners its extraordinary vertices (valence 3). n is the number of faces; the
// n:8 rows (a hexagonal prism, an octahedron) are the quick run of the CI.

#include <submoments/polyhedron.hpp>
#include <submoments/rational.hpp>
#include <submoments/surface.hpp>
#include <submoments/surface_subdivision.hpp>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "registry.hpp"

namespace submoments_bench {
namespace {

struct quad_body {
    std::vector<std::array<double, 3>> vertices;
    std::vector<std::vector<int>> faces;
};

// A cube of a x a quads per side, its vertices pushed onto the unit sphere.
quad_body cube_sphere(int a) {
    quad_body b;
    std::map<std::array<int, 3>, int> id;
    const auto vertex = [&](std::array<int, 3> p) {
        const auto found = id.find(p);
        if (found != id.end()) return found->second;
        const int k = static_cast<int>(b.vertices.size());
        id[p] = k;
        const double x = 2.0 * p[0] / a - 1, y = 2.0 * p[1] / a - 1, z = 2.0 * p[2] / a - 1;
        const double r = std::sqrt(x * x + y * y + z * z);
        b.vertices.push_back({x / r, y / r, z / r});
        return k;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
            for (int i = 0; i < a; ++i)
                for (int j = 0; j < a; ++j) {
                    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                    const auto at = [&](int ii, int jj) {
                        std::array<int, 3> p{};
                        p[static_cast<std::size_t>(axis)] = side ? a : 0;
                        p[static_cast<std::size_t>(u)] = ii;
                        p[static_cast<std::size_t>(v)] = jj;
                        return vertex(p);
                    };
                    std::vector<int> q = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
                    if (!side) q = {q[0], q[3], q[2], q[1]};
                    b.faces.push_back(q);
                }
    return b;
}

// A hexagonal prism: 8 faces, 12 vertices of valence 3.
quad_body hexagonal_prism() {
    quad_body b;
    std::vector<int> bottom, top;
    for (int k = 0; k < 6; ++k) {
        const double t = k * 3.14159265358979323846 / 3;
        b.vertices.push_back({std::cos(t), std::sin(t), 0});
        b.vertices.push_back({std::cos(t), std::sin(t), 1});
        bottom.insert(bottom.begin(), 2 * k);
        top.push_back(2 * k + 1);
        b.faces.push_back({2 * k, 2 * ((k + 1) % 6), 2 * ((k + 1) % 6) + 1, 2 * k + 1});
    }
    b.faces.push_back(bottom);
    b.faces.push_back(top);
    return b;
}

quad_body octahedron() {
    quad_body b;
    b.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    b.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return b;
}

// The body split into triangles (for Loop).
quad_body triangulated(quad_body b) {
    std::vector<std::vector<int>> t;
    for (const auto& f : b.faces)
        for (std::size_t k = 1; k + 1 < f.size(); ++k) t.push_back({f[0], f[k], f[k + 1]});
    b.faces = t;
    return b;
}

template <class Scheme>
void register_body(const char* scheme_name, Scheme scheme, const quad_body& body) {
    const std::size_t n = body.faces.size();
    add(bench_name("surface_mass", "scheme", scheme_name, "T", "double", "n", n), n, [scheme, body](benchmark::State& state) {
        for (auto _ : state) {
            auto r = submoments::surface_mass_properties(scheme, body.vertices, body.faces);
            benchmark::DoNotOptimize(r);
        }
        if (!submoments::surface_mass_properties(scheme, body.vertices, body.faces)) state.SkipWithError("failed");
    });
}

void register_subdivided(const quad_body& body, int steps) {
    const std::size_t n = body.faces.size();
    add(bench_name("surface_subdivided", "scheme", "catmull-clark", "k", steps, "T", "double", "n", n), n,
        [body, steps](benchmark::State& state) {
            for (auto _ : state) {
                const auto fine = submoments::subdivide_surface(submoments::catmull_clark, body.vertices, body.faces, steps);
                auto r = submoments::polyhedron_mass_properties(fine->vertices, fine->faces());
                benchmark::DoNotOptimize(r);
            }
            const auto fine = submoments::subdivide_surface(submoments::catmull_clark, body.vertices, body.faces, steps);
            const auto p = submoments::polyhedron_mass_properties(fine->vertices, fine->faces());
            const auto s = submoments::surface_mass_properties(submoments::catmull_clark, body.vertices, body.faces);
            state.counters["k"] = steps;
            state.counters["err"] = std::fabs(p->mass - s->mass) / s->mass;
        });
}

const registrar surface_benchmarks([] {
    const quad_body sphere = cube_sphere(41);
    register_body("catmull-clark", submoments::catmull_clark, sphere);
    register_body("doo-sabin", submoments::doo_sabin, sphere);
    register_body("loop", submoments::loop, triangulated(sphere));
    const std::size_t n = sphere.faces.size();
    add(bench_name("polyhedron_mass", "T", "double", "n", n), n, [sphere](benchmark::State& state) {
        for (auto _ : state) {
            auto r = submoments::polyhedron_mass_properties(sphere.vertices, sphere.faces);
            benchmark::DoNotOptimize(r);
        }
    });
    for (int k = 1; k <= 4; ++k) register_subdivided(sphere, k);
    const quad_body prism = hexagonal_prism();
    register_body("catmull-clark", submoments::catmull_clark, prism);
    register_body("doo-sabin", submoments::doo_sabin, prism);
    register_body("loop", submoments::loop, octahedron());
    register_subdivided(prism, 3);
    // exact: a torus of 6 x 4 quads, every vertex regular
    std::vector<std::array<mpq_class, 3>> torus;
    std::vector<std::vector<int>> faces;
    const int major[6][2] = {{4, 0}, {2, 3}, {-2, 3}, {-4, 0}, {-2, -3}, {2, -3}};
    const int section[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (const auto& c : major)
        for (const auto& s : section) {
            const mpq_class scale = 1 + mpq_class(s[0], 3);
            torus.push_back({c[0] * scale, c[1] * scale, mpq_class(s[1])});
        }
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 4; ++j) {
            const auto id = [](int a, int b) { return (a % 6) * 4 + b % 4; };
            faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    add(bench_name("surface_exact", "scheme", "catmull-clark", "T", "mpq", "n", faces.size()), faces.size(),
        [torus, faces](benchmark::State& state) {
            for (auto _ : state) {
                auto r = submoments::surface_mass_properties(submoments::catmull_clark, torus, faces);
                benchmark::DoNotOptimize(r);
            }
        });
});

}  // namespace
}  // namespace submoments_bench
