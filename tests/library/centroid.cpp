#include <submoments/centroid.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "curves.hpp"
#include "support/fp_traps.hpp"

namespace sm = submoments;

TEST_CASE("centroid: the linear scheme gives the polygon's centroid") {
    std::mt19937_64 rng(31);
    const auto p = test::random_star(rng, 13);
    const auto m = test::polygon_moments(p);
    const auto c = sm::centroid<sm::linear>(p);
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
        using scheme = decltype(tag);
        const auto c = sm::centroid<scheme>(p);
        REQUIRE(c);
        CHECK((*c)[0] == Approx(5).epsilon(1e-14));
        CHECK((*c)[1] == Approx(-7).epsilon(1e-14));
        const auto r = sm::centroid<scheme>(test::reversed(p));  // orientation does not matter
        REQUIRE(r);
        CHECK((*r)[0] == Approx(5).epsilon(1e-14));
    });
}

TEST_CASE("centroid: zero area is reported, not divided by") {
    const std::vector<test::point> one = {{2, 3}};
    const std::vector<test::point> line = {{0, 1}, {1, 1}, {3, 1}, {2, 1}};
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        CHECK(sm::centroid<scheme>(one).status() == sm::status::zero_area);
        CHECK(sm::centroid<scheme>(line).status() == sm::status::zero_area);
        CHECK(sm::centroid<scheme>(std::vector<test::point>{}).status() == sm::status::no_points);
    });
    const submoments_test::fp_traps_off traps_off;
    const std::vector<test::point> bad = {{0, 0}, {1, 0}, {0, HUGE_VAL}};
    CHECK(sm::centroid<sm::chaikin>(bad).status() == sm::status::non_finite_input);
}

TEST_CASE("centroid: follows a translation of the control points") {
    std::mt19937_64 rng(32);
    const auto p = test::random_star(rng, 21);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        const auto c = sm::centroid<scheme>(p);
        const auto far = sm::centroid<scheme>(test::translated(p, 1e6, -3e6));
        REQUIRE(c);
        REQUIRE(far);
        CHECK((*far)[0] - 1e6 == Approx((*c)[0]).margin(1e-9));
        CHECK((*far)[1] + 3e6 == Approx((*c)[1]).margin(1e-9));
    });
}
