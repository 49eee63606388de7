// SPDX-License-Identifier: MIT
// extrusion.hpp: prisms against the formulas of a solid box, rotated boxes, and the
// parallel-axis theorem on the raw volume moments.
#include <submoments/extrusion.hpp>

#include <submoments/mass_properties.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

#include "allocations.hpp"
#include "curves.hpp"
#include "support/fp_traps.hpp"

#if SUBMOMENTS_TEST_RATIONAL
#include <submoments/rational.hpp>
#endif

namespace sm = submoments;

namespace {

using matrix = std::array<std::array<double, 3>, 3>;

double largest_entry(const matrix& a) {
    double m = 0;
    for (const auto& row : a)
        for (double v : row) m = std::max(m, std::fabs(v));
    return m;
}

/// The principal axes are a rotation and diagonalise the inertia tensor, largest moment first.
template <class E>
void check_principal_frame(const E& e) {
    const auto& r = e.principal_axes;
    for (std::size_t j = 0; j < 3; ++j) {
        for (std::size_t k = 0; k < 3; ++k) {
            double dot = 0;
            for (std::size_t i = 0; i < 3; ++i) dot += r[i][j] * r[i][k];
            CHECK(dot == Approx(j == k ? 1.0 : 0.0).epsilon(0).margin(1e-15));
        }
    }
    const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                       r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                       r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    CHECK(det == Approx(1).epsilon(1e-15));
    int z_columns = 0;  // the z axis itself, exactly, and two axes in the xy plane
    for (std::size_t k = 0; k < 3; ++k) {
        if (r[0][k] == 0 && r[1][k] == 0 && r[2][k] == 1) ++z_columns;
        else CHECK(r[2][k] == 0);
    }
    CHECK(z_columns == 1);
    CHECK(e.principal_moments[0] >= e.principal_moments[1]);
    CHECK(e.principal_moments[1] >= e.principal_moments[2]);
    const double size = largest_entry(e.inertia);
    for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
            double v = 0;  // (R diag(principal) R^T)_ij
            for (std::size_t k = 0; k < 3; ++k) v += r[i][k] * e.principal_moments[k] * r[j][k];
            CHECK(v == Approx(e.inertia[i][j]).epsilon(0).margin(1e-14 * size));
        }
    }
}

/// Inertia about the origin from the raw volume moments m (extruded_moments, signed with the
/// curve's orientation): density (tr(S) E - S), S the matrix of second moments ∫ x_i x_j of the
/// body (the moments negated for a clockwise curve).
template <class M, class T>
std::array<std::array<T, 3>, 3> inertia_about_origin(const M& m, const T& density) {
    const T sign = m(0, 0, 0) < 0 ? T(-1) : T(1);
    const T s[3][3] = {{sign * m(2, 0, 0), sign * m(1, 1, 0), sign * m(1, 0, 1)},
                       {sign * m(1, 1, 0), sign * m(0, 2, 0), sign * m(0, 1, 1)},
                       {sign * m(1, 0, 1), sign * m(0, 1, 1), sign * m(0, 0, 2)}};
    const T trace = s[0][0] + s[1][1] + s[2][2];
    std::array<std::array<T, 3>, 3> r;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) r[i][j] = density * ((i == j ? trace : T(0)) - s[i][j]);
    return r;
}

/// The parallel-axis theorem: the inertia about the center moved to the origin,
/// I + m (|c|^2 E - c c^T).
template <class E>
auto inertia_moved_to_origin(const E& e) {
    using T = std::decay_t<decltype(e.mass)>;
    auto r = e.inertia;
    const auto& c = e.center;
    const T c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) r[i][j] += e.mass * ((i == j ? c2 : T(0)) - c[i] * c[j]);
    return r;
}

}  // namespace

TEST_CASE("extrusion: a box, by the formulas of a solid cuboid") {
    // The a x b rectangle [0, a] x [0, b], extruded over [z0, z1]: the box a x b x c.
    const double a = 3;
    const double b = 1;
    const double z0 = -1;
    const double z1 = 2;
    const double c = z1 - z0;
    const double density = 0.5;
    const std::vector<test::point> p = {{0, 0}, {a, 0}, {a, b}, {0, b}};
    const auto e = sm::extruded_mass_properties(sm::linear, p, z0, z1, density);
    REQUIRE(e);
    const double m = density * a * b * c;
    CHECK(e->mass == Approx(m).epsilon(1e-14));
    CHECK(e->center[0] == Approx(a / 2).epsilon(1e-14));
    CHECK(e->center[1] == Approx(b / 2).epsilon(1e-14));
    CHECK(e->center[2] == 0.5);
    CHECK(e->inertia[0][0] == Approx(m / 12 * (b * b + c * c)).epsilon(1e-14));
    CHECK(e->inertia[1][1] == Approx(m / 12 * (a * a + c * c)).epsilon(1e-14));
    CHECK(e->inertia[2][2] == Approx(m / 12 * (a * a + b * b)).epsilon(1e-14));
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
            if (i != j) CHECK(e->inertia[i][j] == Approx(0).margin(1e-14));
    // 3 x 1 x 3: about the z axis 10 m / 12, about x 10 m / 12, about y 18 m / 12.
    CHECK(e->principal_moments[0] == Approx(18 * m / 12).epsilon(1e-14));
    CHECK(e->principal_moments[1] == Approx(10 * m / 12).epsilon(1e-14));
    CHECK(e->principal_moments[2] == Approx(10 * m / 12).epsilon(1e-14));
    check_principal_frame(*e);
    // Raw volume moments, unit density: M_pqr = (a^(p+1) / (p+1)) (b^(q+1) / (q+1)) (z1^(r+1) - z0^(r+1)) / (r+1).
    const auto box_moment = [&](int i, int j, int k) {
        return std::pow(a, i + 1) / (i + 1) * std::pow(b, j + 1) / (j + 1) *
               (std::pow(z1, k + 1) - std::pow(z0, k + 1)) / (k + 1);
    };
    const auto moments = sm::extruded_moments<2>(sm::linear, p, z0, z1);
    REQUIRE(moments);
    for (int d = 0; d <= 2; ++d)
        for (int j = 0; j <= d; ++j)
            for (int k = 0; k <= 2; ++k) {
                INFO("M_" << d - j << j << k);
                CHECK((*moments)(d - j, j, k) == Approx(box_moment(d - j, j, k)).epsilon(1e-14).margin(1e-13));
            }
}

TEST_CASE("extrusion: a rotated box has the box's principal moments and the rotated axes") {
    // 3 x 1 rectangles: extruded by 0.5 the z axis has the largest moment, by 2 the middle one,
    // by 4 the smallest, so every order of the three axes is reached.
    for (const double depth : {0.5, 2.0, 4.0}) {
        for (const double angle : {0.0, 0.3, 1.2, -0.7, 2.0}) {
            INFO("depth " << depth << ", angle " << angle);
            const auto e =
                sm::extruded_mass_properties(sm::linear, test::rectangle(3, 1, angle, 5, -2), 1.0, 1.0 + depth);
            REQUIRE(e);
            const double m = 3 * depth;
            // (moment, axis): about the long side, the short side, and z.
            std::array<std::pair<double, std::array<double, 3>>, 3> expected = {{
                {m / 12 * (1 + depth * depth), {std::cos(angle), std::sin(angle), 0}},
                {m / 12 * (9 + depth * depth), {-std::sin(angle), std::cos(angle), 0}},
                {m / 12 * 10, {0, 0, 1}},
            }};
            std::sort(expected.begin(), expected.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
            CHECK(e->center[2] == Approx(1 + depth / 2).epsilon(1e-15));
            for (std::size_t k = 0; k < 3; ++k) {
                CHECK(e->principal_moments[k] == Approx(expected[k].first).epsilon(1e-13));
                double dot = 0;
                for (std::size_t i = 0; i < 3; ++i) dot += e->principal_axes[i][k] * expected[k].second[i];
                CHECK(std::fabs(dot) == Approx(1).epsilon(1e-13));
            }
            check_principal_frame(*e);
            // The xy block of the tensor is the rotated diagonal one.
            const double cs = std::cos(angle);
            const double sn = std::sin(angle);
            const double along = m / 12 * (1 + depth * depth);
            const double across = m / 12 * (9 + depth * depth);
            CHECK(e->inertia[0][0] == Approx(cs * cs * along + sn * sn * across).epsilon(1e-13));
            CHECK(e->inertia[1][1] == Approx(sn * sn * along + cs * cs * across).epsilon(1e-13));
            CHECK(e->inertia[0][1] == Approx(cs * sn * (along - across)).epsilon(1e-13).margin(1e-13));
            CHECK(e->inertia[0][2] == 0);
            CHECK(e->inertia[1][2] == 0);
        }
    }
}

TEST_CASE("extrusion: the parallel-axis theorem on the raw volume moments, every scheme") {
    std::mt19937_64 rng(81);
    const auto p = test::translated(test::random_star(rng, 14), 2.5, -1.5);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        INFO(scheme::name);
        const auto e = sm::extruded_mass_properties(tag, p, -0.75, 3.0, 1.5);
        const auto m = sm::extruded_moments<2>(tag, p, -0.75, 3.0);
        REQUIRE(e);
        REQUIRE(m);
        const auto origin = inertia_about_origin(*m, 1.5);
        const auto moved = inertia_moved_to_origin(*e);
        const double size = largest_entry(origin);
        for (std::size_t i = 0; i < 3; ++i)
            for (std::size_t j = 0; j < 3; ++j)
                CHECK(moved[i][j] == Approx(origin[i][j]).epsilon(0).margin(1e-13 * size));
        CHECK(e->mass == Approx(1.5 * (*m)(0, 0, 0)).epsilon(1e-15));
        CHECK(e->center[0] == Approx((*m)(1, 0, 0) / (*m)(0, 0, 0)).epsilon(1e-14));
        CHECK(e->center[2] == Approx((*m)(0, 0, 1) / (*m)(0, 0, 0)).epsilon(1e-14));
        check_principal_frame(*e);
        // The planar part is mass_properties' with the area times the depth.
        const auto planar = sm::mass_properties(tag, p, 1.5);
        REQUIRE(planar);
        CHECK(e->mass == Approx(planar->mass * 3.75).epsilon(1e-15));
        CHECK(e->inertia[2][2] == Approx(planar->rotational_inertia * 3.75).epsilon(1e-14));
        CHECK(e->inertia[0][1] == Approx(-1.5 * 3.75 * planar->mu11).epsilon(1e-14));
    });
}

TEST_CASE("extrusion: either orientation gives the same body, with positive mass") {
    std::mt19937_64 rng(82);
    const auto p = test::translated(test::random_star(rng, 10), -4, 9);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        INFO(scheme::name);
        const auto a = sm::extruded_mass_properties(tag, p, 0.0, 2.0);
        const auto b = sm::extruded_mass_properties(tag, test::reversed(p), 0.0, 2.0);
        REQUIRE(a);
        REQUIRE(b);
        CHECK(a->mass > 0);
        CHECK(a->principal_moments[2] > 0);
        CHECK(b->mass == Approx(a->mass).epsilon(1e-14));
        for (std::size_t i = 0; i < 3; ++i) {
            CHECK(b->center[i] == Approx(a->center[i]).epsilon(1e-14));
            CHECK(b->principal_moments[i] == Approx(a->principal_moments[i]).epsilon(1e-13));
            for (std::size_t j = 0; j < 3; ++j)
                CHECK(b->inertia[i][j] == Approx(a->inertia[i][j]).epsilon(0).margin(1e-13 * a->inertia[2][2]));
        }
        // The moments stay signed with the orientation, as moments() are.
        const auto ma = sm::extruded_moments<2>(tag, p, 0.0, 2.0);
        const auto mb = sm::extruded_moments<2>(tag, test::reversed(p), 0.0, 2.0);
        REQUIRE(ma);
        REQUIRE(mb);
        CHECK(-(*mb)(1, 1, 2) == Approx((*ma)(1, 1, 2)).epsilon(1e-13));
    });
}

TEST_CASE("extrusion: empty and non-finite extents, densities and curves") {
    const std::vector<test::point> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    CHECK(sm::extruded_mass_properties(sm::chaikin, square, 1.0, 1.0).status() == sm::status::empty_extent);
    CHECK(sm::extruded_mass_properties(sm::chaikin, square, 2.0, 1.0).status() == sm::status::empty_extent);
    CHECK(sm::extruded_mass_properties(sm::chaikin, square, -0.0, 0.0).status() == sm::status::empty_extent);
    CHECK(sm::extruded_mass_properties(sm::chaikin, square, 0.0, 1e-300));
    CHECK(sm::extruded_mass_properties(sm::chaikin, std::vector<test::point>{}, 0.0, 1.0).status() ==
          sm::status::no_points);
    const std::vector<test::point> line = {{0, 1}, {1, 1}, {3, 1}};
    CHECK(sm::extruded_mass_properties(sm::chaikin, line, 0.0, 1.0).status() == sm::status::zero_area);
    // The extent is checked before the area: a wrong call is reported as such.
    CHECK(sm::extruded_mass_properties(sm::chaikin, line, 1.0, 0.0).status() == sm::status::empty_extent);
    const submoments_test::fp_traps_off traps_off;
    for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
        CHECK(sm::extruded_mass_properties(sm::chaikin, square, bad, 1.0).status() == sm::status::non_finite_input);
        CHECK(sm::extruded_mass_properties(sm::chaikin, square, 0.0, bad).status() == sm::status::non_finite_input);
        CHECK(sm::extruded_mass_properties(sm::chaikin, square, 0.0, 1.0, bad).status() ==
              sm::status::non_finite_input);
    }
    // A depth beyond the range of double: the extent is finite, the mass is not.
    CHECK(sm::extruded_mass_properties(sm::chaikin, square, -1.5e308, 1.5e308).status() ==
          sm::status::non_finite_input);
    const std::vector<test::point> bad_point = {{0, 0}, {1, 0}, {0, NAN}};
    CHECK(sm::extruded_mass_properties(sm::chaikin, bad_point, 0.0, 1.0).status() == sm::status::non_finite_input);
}

TEST_CASE("extrusion: float, long double and interleaved points, and density scales mass and inertia") {
    const auto p = test::rectangle(4, 2, 0.4, 1, -1);
    const auto d = sm::extruded_mass_properties(sm::cubic_bspline, p, 0.0, 3.0);
    REQUIRE(d);
    std::vector<float> xy;
    std::vector<std::array<long double, 2>> l;
    for (const auto& v : p) {
        xy.insert(xy.end(), {static_cast<float>(v[0]), static_cast<float>(v[1])});
        l.push_back({v[0], v[1]});
    }
    const auto f = sm::extruded_mass_properties(sm::cubic_bspline, sm::interleaved(xy.data(), p.size()), 0.0f, 3.0f);
    const auto ld = sm::extruded_mass_properties(sm::cubic_bspline, l, 0.0L, 3.0L);
    REQUIRE(f);
    REQUIRE(ld);
    CHECK(f->mass == Approx(d->mass).epsilon(1e-6));
    CHECK(static_cast<double>(ld->mass) == Approx(d->mass).epsilon(1e-15));
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(f->principal_moments[i] == Approx(d->principal_moments[i]).epsilon(1e-5));
        CHECK(static_cast<double>(ld->principal_moments[i]) == Approx(d->principal_moments[i]).epsilon(1e-13));
        for (std::size_t j = 0; j < 3; ++j)
            CHECK(f->principal_axes[i][j] == Approx(d->principal_axes[i][j]).epsilon(0).margin(1e-5));
    }
    const auto heavy = sm::extruded_mass_properties(sm::cubic_bspline, p, 0.0, 3.0, -2.0);
    REQUIRE(heavy);
    CHECK(heavy->mass == -2 * d->mass);
    CHECK(heavy->center == d->center);
    CHECK(heavy->inertia[1][1] == -2 * d->inertia[1][1]);
    CHECK(heavy->principal_moments[0] == Approx(-2 * d->principal_moments[2]).epsilon(1e-14));  // largest first
}

TEST_CASE("extrusion: no heap allocation for float and double") {
    double sink = 0;
    const std::size_t made = test::allocations_while([&](const auto& p, const auto& q) {
        sm::for_each_scheme([&](auto tag) {
            sink += sm::extruded_mass_properties(tag, p, -1.0, 1.0, 2.0)->principal_moments[0];
            sink += static_cast<double>(sm::extruded_mass_properties(tag, q, 0.0f, 1.0f)->inertia[0][1]);
        });
    });
    CHECK(made == 0);
    CHECK(sink != 0);
}

#if SUBMOMENTS_TEST_RATIONAL

namespace {

using test::qpoint;

mpq_class frac(long a, long b) {
    mpq_class v(a, b);
    v.canonicalize();
    return v;
}

}  // namespace

TEST_CASE("extrusion: a box and a rationally rotated box, exactly") {
    // The 3 x 1 x 5/2 box over [0, 3] x [0, 1] x [-1/2, 2], density 2/3.
    const std::vector<qpoint> box = {{0, 0}, {3, 0}, {3, 1}, {0, 1}};
    const mpq_class z0 = frac(-1, 2);
    const mpq_class z1 = 2;
    const mpq_class c = z1 - z0;
    const mpq_class density = frac(2, 3);
    const auto e = sm::extruded_mass_properties(sm::linear, box, z0, z1, density);
    REQUIRE(e);
    const mpq_class m = density * 3 * c;
    CHECK(e->mass == m);
    CHECK(e->center == std::array<mpq_class, 3>{frac(3, 2), frac(1, 2), frac(3, 4)});
    CHECK(e->inertia[0][0] == m / 12 * (1 + c * c));
    CHECK(e->inertia[1][1] == m / 12 * (9 + c * c));
    CHECK(e->inertia[2][2] == m / 12 * 10);
    CHECK(e->inertia[0][1] == 0);
    CHECK(e->inertia[0][2] == 0);
    CHECK(e->inertia[1][2] == 0);
    const auto moments = sm::extruded_moments<2>(sm::linear, box, z0, z1);
    REQUIRE(moments);
    CHECK((*moments)(0, 0, 0) == 3 * c);
    CHECK((*moments)(2, 0, 2) == 9 * (z1 * z1 * z1 - z0 * z0 * z0) / 3);
    CHECK((*moments)(1, 1, 1) == frac(9, 2) * frac(1, 2) * (z1 * z1 - z0 * z0) / 2);
    CHECK((*moments)(0, 2, 0) == 3 * frac(1, 3) * c);
    CHECK((*moments)(0, 0, 3) == 3 * (z1 * z1 * z1 * z1 - z0 * z0 * z0 * z0) / 4);  // any power of z
    // A diagonal tensor: the principal moments and axes are exact too. About y, z, x, in this order.
    CHECK(e->principal_moments == std::array<mpq_class, 3>{m / 12 * (9 + c * c), m / 12 * 10, m / 12 * (1 + c * c)});
    using column = std::array<mpq_class, 3>;
    const auto axis = [&](std::size_t k) {
        return column{e->principal_axes[0][k], e->principal_axes[1][k], e->principal_axes[2][k]};
    };
    CHECK(axis(0) == column{0, 1, 0});
    CHECK(axis(1) == column{0, 0, 1});
    CHECK(axis(2) == column{1, 0, 0});

    // Rotated by (3/5, 4/5): the xy block is R diag(along, across) R^T, exactly.
    std::vector<qpoint> turned;
    for (const auto& v : box)
        turned.push_back({frac(3, 5) * v[0] - frac(4, 5) * v[1] + 7, frac(4, 5) * v[0] + frac(3, 5) * v[1]});
    const auto r = sm::extruded_mass_properties(sm::linear, turned, z0, z1, density);
    REQUIRE(r);
    const mpq_class along = m / 12 * (1 + c * c);
    const mpq_class across = m / 12 * (9 + c * c);
    const mpq_class cs = frac(3, 5);
    const mpq_class sn = frac(4, 5);
    CHECK(r->mass == m);
    CHECK(r->inertia[0][0] == cs * cs * along + sn * sn * across);
    CHECK(r->inertia[1][1] == sn * sn * along + cs * cs * across);
    CHECK(r->inertia[0][1] == cs * sn * (along - across));
    CHECK(r->inertia[1][0] == r->inertia[0][1]);
    CHECK(r->inertia[2][2] == e->inertia[2][2]);
    // Not diagonal: principal moments and axes through double. The axis of the largest moment,
    // across the long side: (-4/5, 3/5, 0) up to sign.
    CHECK(std::fabs(r->principal_axes[0][0].get_d()) == Approx(0.8).epsilon(1e-15));
    CHECK(std::fabs(r->principal_axes[1][0].get_d()) == Approx(0.6).epsilon(1e-15));
    CHECK(r->principal_axes[2][0] == 0);
    CHECK(r->principal_moments[0].get_d() == Approx(across.get_d()).epsilon(1e-15));
    CHECK(r->principal_moments[1] == e->inertia[2][2]);
    CHECK(r->principal_moments[2].get_d() == Approx(along.get_d()).epsilon(1e-15));
}

TEST_CASE("extrusion: the parallel-axis theorem holds exactly for mpq_class, either orientation") {
    std::mt19937_64 rng(83);
    const auto p = test::random_rational_polygon(rng, 6);
    for (const auto& curve : {p, test::reversed(p)}) {
        const auto e = sm::extruded_mass_properties(sm::cubic_bspline, curve, frac(-1, 3), frac(5, 2), frac(7, 4));
        const auto m = sm::extruded_moments<2>(sm::cubic_bspline, curve, frac(-1, 3), frac(5, 2));
        REQUIRE(e);
        REQUIRE(m);
        CHECK(e->mass > 0);
        CHECK(inertia_moved_to_origin(*e) == inertia_about_origin(*m, frac(7, 4)));
    }
    CHECK(sm::extruded_mass_properties(sm::cubic_bspline, p, frac(1, 3), frac(1, 3)).status() ==
          sm::status::empty_extent);
}

#endif
