// SPDX-License-Identifier: MIT
// The double tables at every degree, against what defines the forms and not against the exact
// tables (which may stop at a lower degree: six_point's at 2): the unit-square calibration,
// invariance under one subdivision step, and the limit of the subdivided polygons.

#include <submoments/moments.hpp>
#include <submoments/subdivide.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "curves.hpp"

namespace sm = submoments;
namespace dt = submoments::detail;

namespace {

/// The unit square with each corner repeated m - 1 times, counter-clockwise: every window of
/// m points holds at most two corners, so the limit curve is the square's boundary.
std::vector<test::point> calibration_square(int m) {
    const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    std::vector<test::point> p;
    for (const auto& c : corner)
        for (int r = 0; r < m - 1; ++r) p.push_back({c[0], c[1]});
    return p;
}

double largest_coordinate(const std::vector<test::point>& p) {
    double r = 0;
    for (const auto& v : p) r = std::max({r, std::fabs(v[0]), std::fabs(v[1])});
    return r;
}

}  // namespace

TEST_CASE("double tables: the unit square gets M_pq = 1/((p+1)(q+1)) at every degree") {
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        constexpr int D = S::max_degree;
        const auto m = sm::moments<D>(S{}, calibration_square(S::support));
        REQUIRE(m);
        for (int d = 0; d <= D; ++d)
            for (int q = 0; q <= d; ++q) {
                CAPTURE(S::name, d - q, q);
                CHECK((*m)(d - q, q) == Approx(1.0 / ((d - q + 1) * (q + 1))).epsilon(1e-14));
            }
    });
}

TEST_CASE("double tables: one subdivision step keeps every moment, at every degree") {
    std::mt19937_64 rng(20261217);
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        constexpr int D = S::max_degree;
        for (std::size_t n : {3u, 9u, 25u}) {
            const auto p = test::translated(test::random_star(rng, n), 0.4, -0.3);
            const auto once = sm::subdivide(S{}, p);
            REQUIRE(once.size() == 2 * n);
            const auto a = sm::moments<D>(S{}, p);
            const auto b = sm::moments<D>(S{}, once);
            REQUIRE(a);
            REQUIRE(b);
            const double radius = largest_coordinate(p);
            for (int d = 0; d <= D; ++d)
                for (int q = 0; q <= d; ++q) {
                    CAPTURE(S::name, n, d - q, q, (*a)(d - q, q), (*b)(d - q, q));
                    const double scale = std::fabs((*a)(0, 0)) * std::pow(radius, d);
                    CHECK(std::fabs((*a)(d - q, q) - (*b)(d - q, q)) <= 1e-13 * scale);
                }
        }
    });
}

TEST_CASE("double tables: the polygons of repeated subdivision converge to the moments") {
    // The subdivided polygons converge to the limit curve, their moments (the linear scheme's,
    // i.e. the polygon formulas) to the scheme's at a rate of at least h^2 for these schemes:
    // each step must cut the difference by more than 3 once the polygon is fine.
    std::mt19937_64 rng(71217);
    const auto p = test::translated(test::random_star(rng, 9), 0.4, -0.3);
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        constexpr int D = S::max_degree;
        const auto limit = sm::moments<D>(S{}, p);
        REQUIRE(limit);
        const double radius = largest_coordinate(p);
        std::vector<test::point> polygon = p;
        double previous[dt::moment_count(D)] = {};
        for (int level = 1; level <= 8; ++level) {
            polygon = sm::subdivide(S{}, polygon);
            if (level < 6) continue;
            const auto m = sm::moments<D>(sm::linear, polygon);
            REQUIRE(m);
            for (int d = 0; d <= D; ++d)
                for (int q = 0; q <= d; ++q) {
                    const int mu = dt::moment_index(d - q, q);
                    const double difference = std::fabs((*m)(d - q, q) - (*limit)(d - q, q));
                    const double scale = std::fabs((*limit)(0, 0)) * std::pow(radius, d);
                    CAPTURE(S::name, level, d - q, q, difference / scale);
                    CHECK(difference <= 1e-4 * scale);
                    if (level > 6 && previous[mu] > 1e-12 * scale) CHECK(difference < previous[mu] / 3);
                    previous[mu] = difference;
                }
        }
    });
}
