// SPDX-License-Identifier: MIT
// surface_subdivision.hpp and the detail it stands on: the schemes' steps, exact and in double,
// and the local operators around extraordinary vertices and faces.
#include <submoments/rational.hpp>
#include <submoments/surface.hpp>
#include <submoments/surface_subdivision.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "meshes.hpp"

using submoments::status;

TEST_CASE("surface: one step of each scheme has the expected counts") {
    const auto cube = surface_test::box<double>();
    const auto cc = submoments::subdivide_surface(submoments::catmull_clark, cube.vertices, cube.faces);
    REQUIRE(cc);
    CHECK(cc->vertices.size() == 8 + 12 + 6);
    CHECK(cc->sizes.size() == 24);
    const auto ds = submoments::subdivide_surface(submoments::doo_sabin, cube.vertices, cube.faces);
    REQUIRE(ds);
    CHECK(ds->vertices.size() == 24);
    CHECK(ds->sizes.size() == 6 + 12 + 8);
    const auto octa = surface_test::octahedron<double>();
    const auto loop = submoments::subdivide_surface(submoments::loop, octa.vertices, octa.faces, 2);
    REQUIRE(loop);
    CHECK(loop->vertices.size() == 66);  // V - E + F = 2 with F = 128, E = 192
    CHECK(loop->sizes.size() == 128);
    // the result is a valid mesh again, and stepping twice is stepping once twice
    const auto exact_cube = surface_test::box<mpq_class>();
    const auto once = submoments::subdivide_surface(submoments::catmull_clark, exact_cube.vertices, exact_cube.faces);
    const auto twice = submoments::subdivide_surface(submoments::catmull_clark, once->vertices, once->faces());
    const auto direct = submoments::subdivide_surface(submoments::catmull_clark, exact_cube.vertices, exact_cube.faces, 2);
    REQUIRE(twice);
    REQUIRE(direct);
    CHECK(twice->vertices == direct->vertices);
    CHECK(twice->indices == direct->indices);
}

TEST_CASE("surface: the schemes' rules, checked at known points") {
    // Catmull-Clark on the unit cube: the vertex point of a corner of valence 3 is
    // (Q + 2R + 0 v) / 3 = 5/9 v + ... ; by symmetry it lies on the diagonal at 5/18 from the corner... checked exactly.
    const auto cube = surface_test::box<mpq_class>();
    const auto cc = submoments::subdivide_surface(submoments::catmull_clark, cube.vertices, cube.faces);
    REQUIRE(cc);
    // corner 0 at the origin: Q = mean of (1/2,1/2,0), (1/2,0,1/2), (0,1/2,1/2) = (1/3,1/3,1/3);
    // R = mean of (1/2,0,0), (0,1/2,0), (0,0,1/2) = (1/6,1/6,1/6); (Q + 2R) / 3 = (2/9, 2/9, 2/9)
    CHECK(cc->vertices[0] == std::array<mpq_class, 3>{mpq_class(2, 9), mpq_class(2, 9), mpq_class(2, 9)});
    // an edge point: edge (0, 3) of face 0: (0 + (0,1,0) + (1/2,1/2,0) + (0,1/2,1/2)) / 4
    CHECK(cc->vertices[8] == std::array<mpq_class, 3>{mpq_class(1, 8), mpq_class(1, 2), mpq_class(1, 8)});
    // Doo-Sabin: corner 0 of face 0 moves to 9/16 p0 + 3/16 (p3 + p1) + 1/16 p2
    const auto ds = submoments::subdivide_surface(submoments::doo_sabin, cube.vertices, cube.faces);
    REQUIRE(ds);
    CHECK(ds->vertices[0] == std::array<mpq_class, 3>{mpq_class(1, 4), mpq_class(1, 4), mpq_class(0)});
    // Loop on the octahedron: a vertex of valence 4, beta(4) = 31/256: (1 - 124/256) e_x + 31/256 (sum of 4 neighbours)
    const auto octa = surface_test::octahedron<mpq_class>();
    const auto loop = submoments::subdivide_surface(submoments::loop, octa.vertices, octa.faces);
    REQUIRE(loop);
    CHECK(loop->vertices[0] == std::array<mpq_class, 3>{mpq_class(33, 64), mpq_class(0), mpq_class(0)});
    // an edge point: 3/8 (e_x + e_y) + 1/8 (e_z - e_z)
    CHECK(loop->vertices[6] == std::array<mpq_class, 3>{mpq_class(3, 8), mpq_class(3, 8), mpq_class(0)});
}

TEST_CASE("surface: subdividing in double agrees with exact arithmetic") {
    const auto torus = surface_test::quad_torus<mpq_class>(8, 5);
    const auto exact = submoments::subdivide_surface(submoments::catmull_clark, torus.vertices, torus.faces, 2);
    const auto approx = submoments::subdivide_surface(submoments::catmull_clark,
                                                      surface_test::converted<double>(torus).vertices, torus.faces, 2);
    REQUIRE(exact);
    REQUIRE(approx);
    REQUIRE(exact->vertices.size() == approx->vertices.size());
    for (std::size_t v = 0; v < exact->vertices.size(); ++v)
        for (std::size_t a = 0; a < 3; ++a) CHECK(approx->vertices[v][a] == Approx(exact->vertices[v][a].get_d()).margin(1e-14));
}

TEST_CASE("surface: the local operators close on their configurations, valences 3 to 32") {
    using namespace submoments::detail;
    const auto check = [](auto rules, int regular, int K, int rows, int per_sector) {
        using R = decltype(rules);
        for (int n = 3; n <= 32; ++n) {
            const auto op = build_extraordinary_operator<R, double>(n);
            INFO(R::name << " at " << n);
            REQUIRE(op.ok);
            CHECK(static_cast<int>(op.config_size) == K * n + (regular ? 1 : 0));
            CHECK(static_cast<int>(op.row_count) == rows * n + (regular ? 1 : 0));
            CHECK(static_cast<int>(op.annulus_count) == per_sector * n);
            for (std::size_t r = 0; r < op.row_count; ++r) {  // affine: each row sums to 1
                double sum = 0;
                for (std::size_t k = 0; k < op.config_size; ++k) sum += op.rows[r * op.config_size + k];
                CHECK(sum == Approx(1).epsilon(1e-14));
            }
        }
    };
    check(catmull_clark_rules{}, 1, 6, 12, 3);
    check(loop_rules{}, 1, 3, 6, 3);
    check(doo_sabin_rules{}, 0, 4, 9, 3);
    // exact operators where the weights are rational
    for (int n : {3, 4, 5, 7, 12}) CHECK(build_extraordinary_operator<catmull_clark_rules, mpq_class>(n).ok);
    for (int n : {3, 4, 6}) {
        CHECK(build_extraordinary_operator<loop_rules, mpq_class>(n).ok);
        CHECK(build_extraordinary_operator<doo_sabin_rules, mpq_class>(n).ok);
    }
}
