// SPDX-License-Identifier: MIT
// surface.hpp's surface_mass_properties: conventions, symmetry, orientation, degenerate bodies.
#include <submoments/rational.hpp>
#include <submoments/surface.hpp>

#include <catch2/catch.hpp>

#include "meshes.hpp"

#include <submoments/surface_subdivision.hpp>

#include <cmath>

using submoments::status;
using surface_test::test_mesh;

namespace {

double as_double(double v) { return v; }
double as_double(const mpq_class& v) { return v.get_d(); }

template <class T>
void inertia_is_rotated_diagonal(const submoments::solid_mass_data<T>& m, double tolerance) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double s = 0;  // (R diag(p) R^T)_ij
            for (int k = 0; k < 3; ++k)
                s += as_double(m.principal_axes[i][k]) * as_double(m.principal_moments[k]) * as_double(m.principal_axes[j][k]);
            CHECK(s == Approx(as_double(m.inertia[i][j])).margin(tolerance));
        }
    const auto& r = m.principal_axes;
    const double det = as_double(T(r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                                   r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                                   r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])));
    CHECK(det == Approx(1).epsilon(1e-12));
    CHECK(m.principal_moments[0] >= m.principal_moments[1]);
    CHECK(m.principal_moments[1] >= m.principal_moments[2]);
}

}  // namespace

TEST_CASE("surface: symmetric bodies have their centre at the symmetry centre") {
    // exactly: the torus is symmetric under x -> -x, y -> -y and z -> -z
    const auto torus = surface_test::quad_torus<mpq_class>(8, 4);
    for (int scheme = 0; scheme < 2; ++scheme) {
        const auto m = scheme == 0 ? submoments::surface_mass_properties(submoments::catmull_clark, torus.vertices, torus.faces)
                                   : submoments::surface_mass_properties(submoments::doo_sabin, torus.vertices, torus.faces);
        REQUIRE(m);
        CHECK(m->center == std::array<mpq_class, 3>{0, 0, 0});
        CHECK(m->inertia[0][1] == 0);
        CHECK(m->inertia[0][2] == 0);
        CHECK(m->inertia[1][2] == 0);
        CHECK(m->principal_moments[0] == m->inertia[2][2]);  // diagonal: exact eigenvalues, about z the largest
        CHECK(m->principal_axes[2][0] == 1);
    }
    // in double around extraordinary vertices: a cube centred at the origin
    const auto cube = surface_test::mapped(surface_test::box<double>(2, 2, 2), {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {-1, -1, -1});
    const auto check = [](const auto& m) {
        REQUIRE(m);
        for (int i = 0; i < 3; ++i) CHECK(std::fabs(m->center[i]) < 1e-15);
        CHECK(m->inertia[0][0] == Approx(m->inertia[1][1]).epsilon(1e-14));
        CHECK(std::fabs(m->inertia[0][1]) < 1e-15 * m->inertia[0][0]);
    };
    check(submoments::surface_mass_properties(submoments::catmull_clark, cube.vertices, cube.faces));
    check(submoments::surface_mass_properties(submoments::doo_sabin, cube.vertices, cube.faces));
    const auto octa = surface_test::octahedron<double>();
    check(submoments::surface_mass_properties(submoments::loop, octa.vertices, octa.faces));
}

TEST_CASE("surface: the inertia tensor is PhysX's and Jolt's, with its principal frame") {
    const auto torus = surface_test::mapped(surface_test::quad_torus<mpq_class>(6, 5),
                                            {{{mpq_class(3, 5), mpq_class(-4, 5), 0}, {mpq_class(4, 5), mpq_class(3, 5), 0}, {0, 0, 1}}},
                                            {mpq_class(1, 2), 3, mpq_class(-1, 7)});
    const auto moments = submoments::surface_moments<2>(submoments::catmull_clark, torus.vertices, torus.faces);
    const auto mass = submoments::surface_mass_properties(submoments::catmull_clark, torus.vertices, torus.faces, mpq_class(5, 2));
    REQUIRE(moments);
    REQUIRE(mass);
    const auto& m = *moments;
    const mpq_class V = m(0, 0, 0), rho(5, 2);
    const mpq_class c[3] = {m(1, 0, 0) / V, m(0, 1, 0) / V, m(0, 0, 1) / V};
    CHECK(mass->mass == rho * V);
    CHECK(mass->center == std::array<mpq_class, 3>{c[0], c[1], c[2]});
    CHECK(mass->inertia[0][0] == rho * (m(0, 2, 0) - V * c[1] * c[1] + m(0, 0, 2) - V * c[2] * c[2]));
    CHECK(mass->inertia[0][1] == -rho * (m(1, 1, 0) - V * c[0] * c[1]));
    CHECK(mass->inertia[1][0] == mass->inertia[0][1]);
    CHECK(mass->inertia[1][2] == -rho * (m(0, 1, 1) - V * c[1] * c[2]));
    inertia_is_rotated_diagonal(*mass, 1e-12 * mass->inertia[2][2].get_d());
    const auto in_double = surface_test::converted<double>(torus);
    const auto d = submoments::surface_mass_properties(submoments::catmull_clark, in_double.vertices, in_double.faces, 2.5);
    REQUIRE(d);
    inertia_is_rotated_diagonal(*d, 1e-13 * d->inertia[2][2]);
    const auto cube = surface_test::box<double>(1, 1.5, 0.75);
    const auto e = submoments::surface_mass_properties(submoments::loop, surface_test::triangulated_cube<double>().vertices,
                                                       surface_test::triangulated_cube<double>().faces);
    REQUIRE(e);
    inertia_is_rotated_diagonal(*e, 1e-14);
    (void)cube;
}

TEST_CASE("surface: orientation, density and bodies without volume") {
    const auto cube = surface_test::box<mpq_class>(1, 2, 3);
    const auto inward = surface_test::reversed(cube);
    const auto torus = surface_test::quad_torus<mpq_class>(6, 4);
    const auto out = submoments::surface_mass_properties(submoments::catmull_clark, torus.vertices, torus.faces);
    const auto in = submoments::surface_mass_properties(submoments::catmull_clark, surface_test::reversed(torus).vertices,
                                                        surface_test::reversed(torus).faces);
    REQUIRE(out);
    REQUIRE(in);
    CHECK(in->mass == out->mass);
    CHECK(in->inertia == out->inertia);
    const auto negative = submoments::surface_mass_properties(submoments::catmull_clark, torus.vertices, torus.faces, mpq_class(-2));
    REQUIRE(negative);
    CHECK(negative->mass == -2 * out->mass);
    CHECK(submoments::surface_moments<0>(submoments::catmull_clark, surface_test::reversed(torus).vertices,
                                         surface_test::reversed(torus).faces)
              ->operator()(0, 0, 0) < 0);
    // a flat box: the limit surface is flat, the volume zero
    const auto flat = surface_test::box<double>(1, 1, 0);
    const auto f = submoments::surface_mass_properties(submoments::catmull_clark, flat.vertices, flat.faces);
    CHECK(f.status() == status::zero_area);
    const auto flat_exact = surface_test::quad_torus<mpq_class>(6, 4);
    auto squashed = flat_exact;
    for (auto& v : squashed.vertices) v[2] = 0;
    const auto z = submoments::surface_mass_properties(submoments::catmull_clark, squashed.vertices, squashed.faces);
    CHECK(z.status() == status::zero_area);
    (void)inward;
}
