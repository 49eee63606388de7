// SPDX-License-Identifier: MIT
// polyhedron.hpp: the moments of a closed polyhedron, exact for boxes.
#include <submoments/polyhedron.hpp>
#include <submoments/rational.hpp>

#include <catch2/catch.hpp>

#include "meshes.hpp"

TEST_CASE("surface: polyhedron moments of a box are its integrals, exactly") {
    const mpq_class a(3, 2), b(5), c(2, 7);
    const auto m = surface_test::box<mpq_class>(a, b, c);
    const auto r = submoments::polyhedron_moments<2>(m.vertices, m.faces);
    REQUIRE(r);
    CHECK((*r)(0, 0, 0) == a * b * c);
    CHECK((*r)(1, 0, 0) == a * a * b * c / 2);
    CHECK((*r)(0, 1, 0) == a * b * b * c / 2);
    CHECK((*r)(0, 0, 1) == a * b * c * c / 2);
    CHECK((*r)(2, 0, 0) == a * a * a * b * c / 3);
    CHECK((*r)(1, 1, 0) == a * a * b * b * c / 4);
    CHECK((*r)(0, 1, 1) == a * b * b * c * c / 4);
    CHECK((*r)(0, 0, 2) == a * b * c * c * c / 3);
    const auto inward = surface_test::reversed(m);
    CHECK((*submoments::polyhedron_moments<1>(inward.vertices, inward.faces))(1, 0, 0) == -a * a * b * c / 2);
    const auto mass = submoments::polyhedron_mass_properties(inward.vertices, inward.faces, mpq_class(2));
    REQUIRE(mass);
    CHECK(mass->mass == 2 * a * b * c);  // positive: the inward orientation is taken round
    CHECK(mass->center == std::array<mpq_class, 3>{a / 2, b / 2, c / 2});
    CHECK(mass->inertia[0][0] == 2 * a * b * c * (b * b + c * c) / 12);
    CHECK(mass->inertia[0][1] == 0);
    CHECK(mass->principal_moments[0] == 2 * a * b * c * (a * a + b * b) / 12);  // the largest: about z
    CHECK(mass->principal_axes[2][0] == 1);
}

TEST_CASE("surface: polyhedron moments in double far from the origin") {
    const auto near = surface_test::box<double>(1, 2, 3);
    const auto far = surface_test::mapped(near, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {1e6, -2e6, 3e6});
    const auto n = submoments::polyhedron_mass_properties(near.vertices, near.faces);
    const auto f = submoments::polyhedron_mass_properties(far.vertices, far.faces);
    REQUIRE(n);
    REQUIRE(f);
    CHECK(f->mass == Approx(6).epsilon(1e-15));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(f->inertia[i][j] == Approx(n->inertia[i][j]).epsilon(1e-12).margin(1e-12));
    CHECK(f->center[0] == Approx(1e6 + 0.5).epsilon(1e-16));
}
