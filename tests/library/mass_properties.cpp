// SPDX-License-Identifier: MIT
#include <submoments/mass_properties.hpp>

#include <submoments/central_moments.hpp>
#include <submoments/centroid.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "allocations.hpp"
#include "curves.hpp"
#include "support/fp_traps.hpp"

namespace sm = submoments;

using test::rectangle;

TEST_CASE("mass_properties: a rectangle, in b2MassData conventions") {
    const double w = 4;
    const double h = 2;
    const double density = 0.75;
    const auto m = sm::mass_properties(sm::linear, rectangle(w, h, 0, 10, -20), density);
    REQUIRE(m);
    CHECK(m->mass == Approx(density * w * h));
    CHECK(m->center[0] == Approx(10));
    CHECK(m->center[1] == Approx(-20));
    CHECK(m->mu20 == Approx(w * w * w * h / 12));
    CHECK(m->mu02 == Approx(w * h * h * h / 12));
    CHECK(m->mu11 == Approx(0).margin(1e-13));
    CHECK(m->rotational_inertia == Approx(density * w * h * (w * w + h * h) / 12));
    CHECK(sm::principal_axes(*m).moments[0] == Approx(w * w * w * h / 12));
    CHECK(sm::principal_axes(*m).moments[1] == Approx(w * h * h * h / 12));
    CHECK(sm::principal_axes(*m).angle == Approx(0).margin(1e-12));
}

TEST_CASE("mass_properties: principal axes of a rotated rectangle") {
    for (double angle : {0.3, 1.2, -0.7, 1.5}) {
        const auto m = sm::mass_properties(sm::linear, rectangle(3, 1, angle, 1, 2));
        REQUIRE(m);
        CHECK(sm::principal_axes(*m).moments[0] == Approx(27.0 / 12));
        CHECK(sm::principal_axes(*m).moments[1] == Approx(3.0 / 12));
        CHECK(sm::principal_axes(*m).angle == Approx(angle).epsilon(1e-12));
        // Invariants of the tensor.
        CHECK(m->mu20 + m->mu02 == Approx(sm::principal_axes(*m).moments[0] + sm::principal_axes(*m).moments[1]));
    }
    // A tall rectangle: the major axis is vertical, angle pi/2.
    const auto tall = sm::mass_properties(sm::linear, rectangle(1, 3, 0, 0, 0));
    REQUIRE(tall);
    CHECK(sm::principal_axes(*tall).angle == Approx(std::acos(0.0)));
}

TEST_CASE("mass_properties: the same for either orientation, positive for simple curves") {
    std::mt19937_64 rng(41);
    const auto p = test::translated(test::random_star(rng, 15), -4, 9);
    sm::for_each_scheme([&](auto tag) {
        const auto a = sm::mass_properties(tag, p, 2.0);
        const auto b = sm::mass_properties(tag, test::reversed(p), 2.0);
        REQUIRE(a);
        REQUIRE(b);
        CHECK(a->mass > 0);
        CHECK(a->rotational_inertia > 0);
        CHECK(sm::principal_axes(*a).moments[1] > 0);
        CHECK(b->mass == Approx(a->mass).epsilon(1e-14));
        CHECK(b->center[0] == Approx(a->center[0]).epsilon(1e-14));
        CHECK(b->mu20 == Approx(a->mu20).epsilon(1e-13));
        CHECK(b->mu11 == Approx(a->mu11).margin(1e-13 * a->mu20));
        CHECK(b->rotational_inertia == Approx(a->rotational_inertia).epsilon(1e-13));
        CHECK(a->rotational_inertia == Approx(2.0 * (a->mu20 + a->mu02)).epsilon(1e-15));
    });
}

TEST_CASE("mass_properties: agrees with the polygon formulas for the linear scheme") {
    std::mt19937_64 rng(42);
    const auto p = test::translated(test::random_star(rng, 30), 0.5, 0.25);
    const auto pm = test::polygon_moments(p);
    const double cx = pm[1] / pm[0];
    const double cy = pm[2] / pm[0];
    const auto m = sm::mass_properties(sm::linear, p);
    REQUIRE(m);
    CHECK(m->mass == Approx(pm[0]));
    CHECK(m->mu20 == Approx(pm[3] - cx * pm[1]).epsilon(1e-12));
    CHECK(m->mu11 == Approx(pm[4] - cx * pm[2]).margin(1e-12));
    CHECK(m->mu02 == Approx(pm[5] - cy * pm[2]).epsilon(1e-12));
}

TEST_CASE("mass_properties: a figure eight uses the difference of its lobes") {
    // Counter-clockwise lobe of area 2, clockwise lobe of area 3: mass 1, flipped positive.
    const std::vector<test::point> eight = {{0, 0}, {2, -1}, {2, 1}, {0, 0}, {-3, -1}, {-3, 1}};
    const auto m = sm::mass_properties(sm::linear, eight);
    REQUIRE(m);
    CHECK(m->mass == Approx(1));
}

TEST_CASE("mass_properties: status of empty, non-finite and zero-area input") {
    CHECK(sm::mass_properties(sm::chaikin, std::vector<test::point>{}).status() == sm::status::no_points);
    const std::vector<test::point> line = {{0, 1}, {1, 1}, {3, 1}};
    sm::for_each_scheme([&](auto tag) {
        CHECK(sm::mass_properties(tag, line).status() == sm::status::zero_area);
    });
    const submoments_test::fp_traps_off traps_off;
    const float xy[] = {0, 0, 1, 0, 1, HUGE_VALF};
    CHECK(sm::mass_properties(sm::four_point, sm::interleaved(xy, 3)).status() == sm::status::non_finite_input);
}

TEST_CASE("mass_properties: a center beyond the range of T is zero_area, as for centroid") {
    // A float figure eight whose lobes nearly cancel: the centroid, about -4 s / (3e-5), lies
    // beyond the range of float, and so does the mass, the net area 1e-5 s^2. The center is
    // checked first, in all three functions.
    const float s = 1e34f;
    const float t = s * (1 + 1e-5f);
    const std::vector<std::array<float, 2>> eight = {{0, 0}, {s, -s}, {s, s}, {0, 0}, {-t, -s}, {-t, s}};
    CHECK(sm::centroid(sm::linear, eight).status() == sm::status::zero_area);
    CHECK(sm::central_moments<2>(sm::linear, eight).status() == sm::status::zero_area);
    CHECK(sm::mass_properties(sm::linear, eight).status() == sm::status::zero_area);
}

TEST_CASE("mass_properties: collinear points off the axes are zero_area, a thin sliver is not") {
    const auto thin = test::sliver(1e-7);
    sm::for_each_scheme([&](auto tag) {
        CHECK(sm::mass_properties(tag, test::slanted_collinear()).status() == sm::status::zero_area);
        CHECK(sm::mass_properties(tag, test::far_collinear()).status() == sm::status::zero_area);
        CHECK(sm::mass_properties(tag, test::reversed(test::slanted_collinear())).status() == sm::status::zero_area);
        const auto m = sm::mass_properties(tag, thin);
        REQUIRE(m);
        CHECK(m->mass > 0);
        CHECK(m->rotational_inertia > 0);
        CHECK(m->center[0] == Approx(1.0 / 3).margin(1e-6));  // the mean of the vertices
        CHECK(m->center[1] == Approx((3.0 + 1e-7) / 3).margin(1e-6));
        // Along the line y = 3x: the angle of the major axis is atan(3).
        CHECK(sm::principal_axes(*m).angle == Approx(std::atan(3.0)).epsilon(1e-6));
    });
}

TEST_CASE("mass_properties: density: NaN and infinity are rejected, negative scales mass and inertia") {
    const auto p = rectangle(4, 2, 0.3, 1, 1);
    const auto unit = sm::mass_properties(sm::cubic_bspline, p);
    REQUIRE(unit);
    {
        const submoments_test::fp_traps_off traps_off;
        for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
            CHECK(sm::mass_properties(sm::cubic_bspline, p, bad).status() == sm::status::non_finite_input);
        }
        CHECK(sm::mass_properties(sm::cubic_bspline, std::vector<std::array<float, 2>>{{0, 0}, {1, 0}, {0, 1}},
                                                     std::nanf(""))
                  .status() == sm::status::non_finite_input);
    }
    const auto negative = sm::mass_properties(sm::cubic_bspline, p, -2.0);
    REQUIRE(negative);
    CHECK(negative->mass == -2 * unit->mass);
    CHECK(negative->rotational_inertia == -2 * unit->rotational_inertia);
    CHECK(negative->center == unit->center);
    CHECK(negative->mu20 == unit->mu20);
    CHECK(sm::principal_axes(*negative).moments == sm::principal_axes(*unit).moments);
    const auto zero = sm::mass_properties(sm::cubic_bspline, p, 0.0);
    REQUIRE(zero);
    CHECK(zero->mass == 0);
    CHECK(zero->center == unit->center);
}

TEST_CASE("mass_properties: no heap allocation for float and double") {
    double sink = 0;
    const std::size_t made = test::allocations_while([&](const auto& p, const auto& q) {
        sm::for_each_scheme([&](auto tag) {
            sink += sm::mass_properties(tag, p, 2.0)->rotational_inertia;
            sink += static_cast<double>(sm::principal_axes(*sm::mass_properties(tag, q, 2.0f)).angle);
        });
    });
    CHECK(made == 0);
    CHECK(sink != 0);
}
