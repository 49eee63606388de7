// SPDX-License-Identifier: MIT
// Several curves at once: an outer curve and its holes, summed with their winding, checked
// against the sum of the curves evaluated one by one and against exact polygon areas.
#include <submoments/submoments.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "curves.hpp"

#if SUBMOMENTS_TEST_RATIONAL
#include <submoments/custom.hpp>
#include <submoments/rational.hpp>
#endif

namespace sm = submoments;
using test::point;

namespace {

struct vec2 {
    float x, y;
};

std::vector<point> square(double x0, double y0, double side, bool clockwise) {
    std::vector<point> p = {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
    if (clockwise) std::swap(p[1], p[3]);
    return p;
}

}  // namespace

TEST_CASE("holes: a square with a square hole under the linear scheme") {
    const std::vector<std::vector<point>> region = {square(0, 0, 4, false), square(1, 1, 2, true)};
    const auto a = sm::area(sm::linear, region);
    REQUIRE(a);
    CHECK(*a == 12);
    const auto c = sm::centroid(sm::linear, region);
    REQUIRE(c);
    CHECK((*c)[0] == Approx(2).epsilon(1e-15));
    CHECK((*c)[1] == Approx(2).epsilon(1e-15));
    const auto m = sm::mass_properties(sm::linear, region, 2.0);
    REQUIRE(m);
    CHECK(m->mass == Approx(24).epsilon(1e-15));
    // Polar inertia of a square of side s about its center: s^4 / 6 per unit density.
    CHECK(m->rotational_inertia == Approx(2 * (256.0 / 6 - 16.0 / 6)).epsilon(1e-14));
}

TEST_CASE("holes: the sum of the curves, far from the origin, for every scheme") {
    std::mt19937_64 rng(5);
    const auto outer = test::translated(test::random_star(rng, 40, 3.0), 1e6, -2e6);
    auto hole = test::translated(test::random_star(rng, 17, 0.5), 1e6 + 0.3, -2e6 - 0.2);
    std::reverse(hole.begin(), hole.end());
    const std::vector<std::vector<point>> region = {outer, {}, hole};
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        INFO(S::name);
        const auto both = sm::central_moments<2>(S{}, region);
        const auto m_outer = sm::moments<2>(S{}, outer);
        const auto m_hole = sm::moments<2>(S{}, hole);
        REQUIRE(both);
        REQUIRE(m_outer);
        REQUIRE(m_hole);
        const double area = (*m_outer)(0, 0) + (*m_hole)(0, 0);
        CHECK(both->area == Approx(area).epsilon(1e-13));
        CHECK(both->area < (*m_outer)(0, 0));
        const double cx = ((*m_outer)(1, 0) + (*m_hole)(1, 0)) / area;
        CHECK(both->center[0] == Approx(cx).epsilon(1e-15));
        // Subdivision of each curve keeps the moments of the region, up to the rounding of the
        // new points: about 1e6 eps = 2e-10 in each coordinate, so 1e-9 of the area here.
        const auto finer = sm::subdivide(S{}, region);
        REQUIRE(finer.size() == 3);
        CHECK(finer[1].empty());
        const auto again = sm::area(S{}, finer);
        REQUIRE(again);
        CHECK(*again == Approx(both->area).epsilon(1e-9));
    });
}

TEST_CASE("holes: statuses of curve ranges") {
    const std::vector<std::vector<point>> none;
    CHECK(sm::area(sm::chaikin, none).status() == sm::status::no_points);
    const std::vector<std::vector<point>> empty_curves(3);
    CHECK(sm::area(sm::chaikin, empty_curves).status() == sm::status::no_points);
    const std::vector<std::vector<point>> bad = {square(0, 0, 1, false), {{0, 0}, {NAN, 1}, {1, 1}}};
    CHECK(sm::mass_properties(sm::chaikin, bad).status() == sm::status::non_finite_input);
    // A hole that cancels the outer curve exactly: no area.
    const std::vector<std::vector<point>> cancel = {square(0, 0, 1, false), square(0, 0, 1, true)};
    CHECK(sm::centroid(sm::four_point, cancel).status() == sm::status::zero_area);
    // Points of any accepted type, float here.
    const std::vector<std::vector<vec2>> floats = {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{0.5f, 0.5f}, {0.5f, 1}, {1, 1}, {1, 0.5f}}};
    const auto a = sm::area(sm::linear, floats);
    REQUIRE(a);
    CHECK(*a == Approx(3.75f));
}

#if SUBMOMENTS_TEST_RATIONAL
TEST_CASE("holes: exact with mpq_class, and with a run-time scheme") {
    std::mt19937_64 rng(9);
    const auto a = test::random_rational_polygon(rng, 6);
    const auto b = test::random_rational_polygon(rng, 4);
    const std::vector<std::vector<test::qpoint>> both = {a, b};
    const auto s_solved = sm::solve_scheme(sm::family_mask("dual-three-point", mpq_class(1, 32)), 2);
    REQUIRE(s_solved);
    const sm::custom_scheme& s = *s_solved;
    const auto m = sm::moments<2>(sm::dual_three_point, both);
    const auto ma = sm::moments<2>(sm::dual_three_point, a);
    const auto mb = sm::moments<2>(sm::dual_three_point, b);
    const auto mc = sm::moments<2>(s, both);
    REQUIRE(m);
    REQUIRE(mc);
    for (int d = 0; d <= 2; ++d)
        for (int q = 0; q <= d; ++q) {
            CHECK((*m)(d - q, q) == (*ma)(d - q, q) + (*mb)(d - q, q));
            CHECK((*mc)(d - q, q) == (*m)(d - q, q));
        }
}
#endif
