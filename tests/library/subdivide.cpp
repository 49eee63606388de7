// SPDX-License-Identifier: MIT
#include <submoments/subdivide.hpp>

#include <submoments/moments.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "curves.hpp"

namespace sm = submoments;

namespace {

using point = test::point;

point combine(std::initializer_list<std::pair<double, point>> terms) {
    point r{0, 0};
    for (const auto& [w, p] : terms) {
        r[0] += w * p[0];
        r[1] += w * p[1];
    }
    return r;
}

template <class Rule>
void check_rule(const std::vector<point>& q, const std::vector<point>& p, Rule rule) {
    const std::size_t n = p.size();
    const auto at = [&](long i) { return p[static_cast<std::size_t>((i % static_cast<long>(n) + static_cast<long>(n)) % static_cast<long>(n))]; };
    REQUIRE(q.size() == 2 * n);
    for (std::size_t k = 0; k < n; ++k) {
        const auto [even, odd] = rule(at, static_cast<long>(k));
        CHECK(q[2 * k][0] == Approx(even[0]).margin(1e-14));
        CHECK(q[2 * k][1] == Approx(even[1]).margin(1e-14));
        CHECK(q[2 * k + 1][0] == Approx(odd[0]).margin(1e-14));
        CHECK(q[2 * k + 1][1] == Approx(odd[1]).margin(1e-14));
    }
}

}  // namespace

TEST_CASE("subdivide: Chaikin on the whale gives the paper's S(P)") {
    const std::vector<point> whale = {{0, 0}, {2, 0}, {2, 1}, {1.0 / 3, 0.25}, {0, 1}};
    const std::vector<point> expected = {{0.5, 0},     {1.5, 0},         {2, 0.25},        {2, 0.75},
                                         {19.0 / 12, 13.0 / 16}, {0.75, 7.0 / 16}, {0.25, 7.0 / 16},
                                         {1.0 / 12, 13.0 / 16},  {0, 0.75},        {0, 0.25}};
    const auto q = sm::subdivide(sm::chaikin, whale);
    REQUIRE(q.size() == expected.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
        CHECK(q[i][0] == Approx(expected[i][0]).margin(1e-15));
        CHECK(q[i][1] == Approx(expected[i][1]).margin(1e-15));
    }
}

TEST_CASE("subdivide: the point rules of every scheme (the paper's masks, docs/method.md)") {
    std::mt19937_64 rng(51);
    const auto p = test::random_star(rng, 11);
    check_rule(sm::subdivide(sm::linear, p), p, [](auto at, long k) {
        return std::pair{at(k), combine({{0.5, at(k)}, {0.5, at(k + 1)}})};
    });
    check_rule(sm::subdivide(sm::chaikin, p), p, [](auto at, long k) {
        return std::pair{combine({{0.75, at(k)}, {0.25, at(k + 1)}}), combine({{0.25, at(k)}, {0.75, at(k + 1)}})};
    });
    check_rule(sm::subdivide(sm::cubic_bspline, p), p, [](auto at, long k) {
        return std::pair{combine({{0.125, at(k - 1)}, {0.75, at(k)}, {0.125, at(k + 1)}}),
                         combine({{0.5, at(k)}, {0.5, at(k + 1)}})};
    });
    const double w3 = 1.0 / 32;
    check_rule(sm::subdivide(sm::dual_three_point, p), p, [&](auto at, long k) {
        return std::pair{combine({{-3 * w3, at(k - 1)}, {0.75 + 6 * w3, at(k)}, {0.25 - 3 * w3, at(k + 1)}}),
                         combine({{0.25 - 3 * w3, at(k)}, {0.75 + 6 * w3, at(k + 1)}, {-3 * w3, at(k + 2)}})};
    });
    const double w4 = 1.0 / 16;
    check_rule(sm::subdivide(sm::four_point, p), p, [&](auto at, long k) {
        return std::pair{at(k), combine({{-w4, at(k - 1)}, {0.5 + w4, at(k)}, {0.5 + w4, at(k + 1)}, {-w4, at(k + 2)}})};
    });
    const double w7 = 1.0 / 128;
    check_rule(sm::subdivide(sm::dual_c2_four_point, p), p, [&](auto at, long k) {
        return std::pair{
            combine({{-7 * w7, at(k - 1)}, {0.75 + 9 * w7, at(k)}, {0.25 + 3 * w7, at(k + 1)}, {-5 * w7, at(k + 2)}}),
            combine({{-5 * w7, at(k - 1)}, {0.25 + 3 * w7, at(k)}, {0.75 + 9 * w7, at(k + 1)}, {-7 * w7, at(k + 2)}})};
    });
    const double w6 = 1.0 / 96;
    check_rule(sm::subdivide(sm::six_point, p), p, [&](auto at, long k) {
        return std::pair{at(k), combine({{w6, at(k - 2)},
                                         {-1.0 / 16 - 3 * w6, at(k - 1)},
                                         {9.0 / 16 + 2 * w6, at(k)},
                                         {9.0 / 16 + 2 * w6, at(k + 1)},
                                         {-1.0 / 16 - 3 * w6, at(k + 2)},
                                         {w6, at(k + 3)}})};
    });
}

TEST_CASE("subdivide: interpolatory schemes keep the old points exactly, sizes double") {
    std::mt19937_64 rng(52);
    const auto p = test::random_star(rng, 7);
    const auto check = [&](const std::vector<point>& q) {
        REQUIRE(q.size() == 14);
        for (std::size_t k = 0; k < 7; ++k) CHECK(q[2 * k] == p[k]);
    };
    check(sm::subdivide(sm::linear, p));
    check(sm::subdivide(sm::four_point, p));
    check(sm::subdivide(sm::six_point, p));
    CHECK(sm::subdivide(sm::chaikin, std::vector<point>{}).empty());
    const auto single = sm::subdivide(sm::six_point, std::vector<point>{{1, 2}});
    REQUIRE(single.size() == 2);
    CHECK(single[1][0] == Approx(1).epsilon(1e-15));  // the weights sum to 1
    CHECK(single[1][1] == Approx(2).epsilon(1e-15));
    const double xy[] = {0, 0, 1, 0, 0, 1};
    CHECK(sm::subdivide(sm::chaikin, sm::interleaved(xy, 3)).size() == 6);
}

TEST_CASE("subdivide: keeps the moments (double)") {
    std::mt19937_64 rng(53);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        for (std::size_t n : {2u, 3u, 9u}) {
            const auto p = test::translated(test::random_star(rng, n), 0.3, -0.2);
            const auto a = sm::moments<2>(tag, p);
            const auto b = sm::moments<2>(tag, sm::subdivide(scheme{}, p));
            REQUIRE(a);
            REQUIRE(b);
            for (int d = 0; d <= 2; ++d)
                for (int q = 0; q <= d; ++q) CHECK((*b)(d - q, q) == Approx((*a)(d - q, q)).margin(1e-13));
        }
    });
}

TEST_CASE("subdivide: polygons of repeated subdivision converge to the moments at rate 1/4") {
    std::mt19937_64 rng(54);
    const auto start = test::translated(test::random_star(rng, 8), 0.2, 0.1);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if constexpr (scheme::support > 2) {
            const auto limit = sm::moments<2>(tag, start);
            REQUIRE(limit);
            auto p = start;
            double previous[2] = {0, 0};
            for (int k = 1; k <= 8; ++k) {
                p = sm::subdivide(tag, p);
                const auto polygon = test::polygon_moments(p);
                const double error[2] = {std::fabs(polygon[0] - (*limit)(0, 0)) / (*limit)(0, 0),
                                         std::fabs(polygon[3] - (*limit)(2, 0)) / (*limit)(2, 0)};
                if (k >= 6) {
                    INFO(scheme::name << " step " << k << ": errors " << error[0] << ", " << error[1]);
                    CHECK(error[0] / previous[0] == Approx(0.25).margin(0.03));
                    CHECK(error[1] / previous[1] == Approx(0.25).margin(0.03));
                }
                previous[0] = error[0];
                previous[1] = error[1];
            }
            CHECK(previous[0] < 1e-3);
        } else {  // linear: the polygon is the curve at every step
            const auto q = sm::subdivide(tag, sm::subdivide(scheme{}, start));
            CHECK(test::polygon_moments(q)[0] == Approx(test::polygon_moments(start)[0]).epsilon(1e-14));
        }
    });
}
