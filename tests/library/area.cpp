// SPDX-License-Identifier: MIT
#include <submoments/area.hpp>
#include <submoments/moments.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "curves.hpp"
#include "support/fp_traps.hpp"

namespace sm = submoments;

TEST_CASE("area: the unit square at the default tensions (the paper's formulas, docs/method.md)") {
    const std::vector<test::point> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const auto w3 = 1.0 / 32;
    CHECK(*sm::area(sm::dual_three_point, square) ==
          Approx((50 + 1003 * w3 + 8568 * w3 * w3 + 42048 * w3 * w3 * w3 + 96768 * w3 * w3 * w3 * w3) /
                 (60 + 90 * w3 + 2160 * w3 * w3))
              .epsilon(1e-15));
    const auto w4 = 1.0 / 16;
    CHECK(*sm::area(sm::four_point, square) ==
          Approx((3 + 7 * w4 + 11 * w4 * w4 + 16 * w4 * w4 * w4) /
                 (3 - 9 * w4 + 27 * w4 * w4 - 24 * w4 * w4 * w4 + 48 * w4 * w4 * w4 * w4))
              .epsilon(1e-15));
    CHECK(*sm::area(sm::dual_c2_four_point, square) == Approx(133808579579.0 / 102182653440.0).epsilon(1e-15));
    CHECK(*sm::area(sm::linear, square) == 1);
}

TEST_CASE("area: equals M_{0,0}, negated for the reversed curve, scaled by the square") {
    std::mt19937_64 rng(21);
    const auto p = test::random_star(rng, 17);
    sm::for_each_scheme([&](auto tag) {
        const auto a = sm::area(tag, p);
        REQUIRE(a);
        CHECK(*a == (*sm::moments<0>(tag, p))(0, 0));
        CHECK(*a > 0);
        CHECK(*sm::area(tag, test::reversed(p)) == Approx(-*a).epsilon(1e-14));
        auto doubled = p;
        for (auto& v : doubled) v = {2 * v[0], 2 * v[1]};
        CHECK(*sm::area(tag, doubled) == Approx(4 * *a).epsilon(1e-14));
    });
}

TEST_CASE("area: a figure eight gives the difference of its lobes") {
    // A counter-clockwise triangle of area 2 on the right, a clockwise one of area 3 on the left.
    const std::vector<test::point> eight = {{0, 0}, {2, -1}, {2, 1}, {0, 0}, {-3, -1}, {-3, 1}};
    CHECK(*sm::area(sm::linear, eight) == Approx(2.0 - 3.0).epsilon(1e-15));
}

TEST_CASE("area: status of empty and non-finite input and zero area as a value") {
    CHECK(sm::area(sm::chaikin, std::vector<test::point>{}).status() == sm::status::no_points);
    const std::vector<test::point> line = {{0, 1}, {1, 1}, {3, 1}};
    const auto a = sm::area(sm::cubic_bspline, line);
    CHECK(a);
    CHECK(*a == 0);
    const submoments_test::fp_traps_off traps_off;
    const double xy[] = {0, 0, 1, 0, std::nan(""), 1};
    CHECK(sm::area(sm::six_point, sm::interleaved(xy, 3)).status() == sm::status::non_finite_input);
}
