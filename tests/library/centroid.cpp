// SPDX-License-Identifier: MIT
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

TEST_CASE("centroid: the linear scheme gives the polygon's centroid") {
    std::mt19937_64 rng(31);
    const auto p = test::random_star(rng, 13);
    const auto m = test::polygon_moments(p);
    const auto c = sm::centroid(sm::linear, p);
    REQUIRE(c);
    CHECK((*c)[0] == Approx(m[1] / m[0]).margin(1e-14));
    CHECK((*c)[1] == Approx(m[2] / m[0]).margin(1e-14));
}

TEST_CASE("centroid: symmetric control polygons have their center of symmetry as centroid") {
    // Point symmetric about (5, -7): every scheme's curve is, too.
    std::vector<test::point> p = {{1, 0}, {0.8, 0.9}, {-0.2, 1.1}, {-0.9, 0.3}};
    const std::size_t half = p.size();
    for (std::size_t i = 0; i < half; ++i) p.push_back({-p[i][0], -p[i][1]});
    p = test::translated(p, 5, -7);
    sm::for_each_scheme([&](auto tag) {
        const auto c = sm::centroid(tag, p);
        REQUIRE(c);
        CHECK((*c)[0] == Approx(5).epsilon(1e-14));
        CHECK((*c)[1] == Approx(-7).epsilon(1e-14));
        const auto r = sm::centroid(tag, test::reversed(p));  // orientation does not matter
        REQUIRE(r);
        CHECK((*r)[0] == Approx(5).epsilon(1e-14));
    });
}

TEST_CASE("centroid: zero area is reported, not divided by") {
    const std::vector<test::point> one = {{2, 3}};
    const std::vector<test::point> line = {{0, 1}, {1, 1}, {3, 1}, {2, 1}};
    sm::for_each_scheme([&](auto tag) {
        CHECK(sm::centroid(tag, one).status() == sm::status::zero_area);
        CHECK(sm::centroid(tag, line).status() == sm::status::zero_area);
        CHECK(sm::centroid(tag, std::vector<test::point>{}).status() == sm::status::no_points);
    });
    const submoments_test::fp_traps_off traps_off;
    const std::vector<test::point> bad = {{0, 0}, {1, 0}, {0, HUGE_VAL}};
    CHECK(sm::centroid(sm::chaikin, bad).status() == sm::status::non_finite_input);
}

TEST_CASE("centroid: collinear points off the axes are zero_area, a thin sliver is not") {
    std::mt19937_64 rng(33);
    std::uniform_int_distribution<int> tenths(-30, 30);
    std::vector<test::point> many;  // 60 decimal points on y = 3x in random order
    for (int i = 0; i < 60; ++i) {
        const double t = tenths(rng) / 10.0;
        many.push_back({t, 3 * t});
    }
    const auto thin = test::sliver(1e-7);
    const auto thick_enough_for_float = test::sliver(1e-3);
    sm::for_each_scheme([&](auto tag) {
        CHECK(sm::centroid(tag, test::slanted_collinear()).status() == sm::status::zero_area);
        CHECK(sm::centroid(tag, test::far_collinear()).status() == sm::status::zero_area);
        CHECK(sm::centroid(tag, many).status() == sm::status::zero_area);
        std::vector<std::array<float, 2>> f;
        for (const auto& v : test::slanted_collinear()) f.push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
        CHECK(sm::centroid(tag, f).status() == sm::status::zero_area);

        const auto c = sm::centroid(tag, thin);
        REQUIRE(c);
        CHECK((*c)[0] == Approx(1.0 / 3).margin(1e-6));
        CHECK((*c)[1] == Approx((3.0 + 1e-7) / 3).margin(1e-6));
        std::vector<std::array<float, 2>> g;
        for (const auto& v : thick_enough_for_float) g.push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
        const auto cf = sm::centroid(tag, g);
        REQUIRE(cf);
        CHECK((*cf)[0] == Approx(1.0 / 3).margin(1e-4));
        CHECK((*cf)[1] == Approx((3.0 + 1e-3) / 3).margin(1e-4));
    });
}

TEST_CASE("centroid: follows a translation of the control points") {
    std::mt19937_64 rng(32);
    const auto p = test::random_star(rng, 21);
    sm::for_each_scheme([&](auto tag) {
        const auto c = sm::centroid(tag, p);
        const auto far = sm::centroid(tag, test::translated(p, 1e6, -3e6));
        REQUIRE(c);
        REQUIRE(far);
        CHECK((*far)[0] - 1e6 == Approx((*c)[0]).margin(1e-9));
        CHECK((*far)[1] + 3e6 == Approx((*c)[1]).margin(1e-9));
    });
}

TEST_CASE("centroid: no heap allocation for float and double") {
    double sink = 0;
    const std::size_t made = test::allocations_while([&](const auto& p, const auto& q) {
        sm::for_each_scheme([&](auto tag) {
            sink += (*sm::centroid(tag, p))[0];
            sink += static_cast<double>((*sm::centroid(tag, q))[1]);
        });
    });
    CHECK(made == 0);
    CHECK(sink != 0);
}
