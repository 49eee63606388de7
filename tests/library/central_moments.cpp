// SPDX-License-Identifier: MIT
#include <submoments/central_moments.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "allocations.hpp"
#include "curves.hpp"
#include "support/fp_traps.hpp"

#if SUBMOMENTS_TEST_RATIONAL
#include <submoments/rational.hpp>
#endif

namespace sm = submoments;

TEST_CASE("central_moments: status as for centroid") {
    const std::vector<test::point> one = {{2, 3}};
    const std::vector<test::point> line = {{0, 1}, {1, 1}, {3, 1}, {2, 1}};
    sm::for_each_scheme([&](auto tag) {
        CHECK(sm::central_moments<2>(tag, one).status() == sm::status::zero_area);
        CHECK(sm::central_moments<2>(tag, line).status() == sm::status::zero_area);
        CHECK(sm::central_moments<1>(tag, std::vector<test::point>{}).status() == sm::status::no_points);
    });
    const submoments_test::fp_traps_off traps_off;
    const std::vector<test::point> bad = {{0, 0}, {1, 0}, {0, NAN}};
    CHECK(sm::central_moments<2>(sm::chaikin, bad).status() == sm::status::non_finite_input);
}

TEST_CASE("central_moments: collinear points off the axes are zero_area, a thin sliver is not") {
    const auto thin = test::sliver(1e-7);
    sm::for_each_scheme([&](auto tag) {
        CHECK(sm::central_moments<2>(tag, test::slanted_collinear()).status() == sm::status::zero_area);
        CHECK(sm::central_moments<1>(tag, test::far_collinear()).status() == sm::status::zero_area);
        const auto c = sm::central_moments<2>(tag, thin);
        REQUIRE(c);
        CHECK(c->area > 0);
        CHECK(c->center[0] == Approx(1.0 / 3).margin(1e-6));
        CHECK((*c)(2, 0) > 0);
        CHECK((*c)(0, 2) > 0);
    });
}

TEST_CASE("central_moments: a rectangle far from the origin (double, float, interleaved)") {
    // w x h rectangle centred at (c, -c): mu20 = w^3 h / 12, mu02 = w h^3 / 12, odd ones vanish.
    const double c = 1e6;
    const std::vector<test::point> p = {{c - 2, -c - 1}, {c + 2, -c - 1}, {c + 2, -c + 1}, {c - 2, -c + 1}};
    const auto r = sm::central_moments<3>(sm::linear, p);
    REQUIRE(r);
    CHECK(r->area == 8);
    CHECK(r->center[0] == c);
    CHECK(r->center[1] == -c);
    CHECK((*r)(0, 0) == 8);
    CHECK((*r)(1, 0) == 0);
    CHECK((*r)(0, 1) == 0);
    CHECK((*r)(2, 0) == Approx(64.0 * 2 / 12).epsilon(1e-12));
    CHECK((*r)(0, 2) == Approx(4.0 * 8 / 12).epsilon(1e-12));
    CHECK((*r)(1, 1) == Approx(0).margin(1e-10));
    CHECK((*r)(3, 0) == Approx(0).margin(1e-9));
    CHECK((*r)(1, 2) == Approx(0).margin(1e-9));
    const std::vector<float> xy = {-2, -1, 2, -1, 2, 1, -2, 1};
    const auto f = sm::central_moments<2>(sm::linear, sm::interleaved(xy.data(), 4));
    REQUIRE(f);
    CHECK(f->area == 8.0f);
    CHECK((*f)(2, 0) == Approx(64.0 * 2 / 12).epsilon(1e-6));
    // Clockwise: area and moments negated, centroid the same.
    const auto back = sm::central_moments<2>(sm::linear, test::reversed(p));
    REQUIRE(back);
    CHECK(back->area == -8);
    CHECK(back->center[0] == c);
    CHECK((*back)(2, 0) == Approx(-64.0 * 2 / 12).epsilon(1e-12));
}

TEST_CASE("central_moments: no heap allocation for float and double") {
    double sink = 0;
    const std::size_t made = test::allocations_while([&](const auto& p, const auto& q) {
        sm::for_each_scheme([&](auto tag) {
            using scheme = decltype(tag);
            sink += (*sm::central_moments<scheme::max_degree>(tag, p))(2, 0);
            sink += static_cast<double>((*sm::central_moments<2>(tag, q))(0, 2));
        });
    });
    CHECK(made == 0);
    CHECK(sink != 0);
}

#if SUBMOMENTS_TEST_RATIONAL

namespace {

using test::qpoint;

mpq_class q(const char* text) {
    mpq_class v(text);
    v.canonicalize();
    return v;
}

const std::vector<qpoint> whale = {{0, 0}, {2, 0}, {2, 1}, {q("1/3"), q("1/4")}, {0, 1}};

template <class Set>
void check_central(const Set& r, const char* area, const char* cx, const char* cy, const char* mu20,
                   const char* mu11, const char* mu02) {
    CHECK(r.area == q(area));
    CHECK(r(0, 0) == q(area));
    CHECK(r.center[0] == q(cx));
    CHECK(r.center[1] == q(cy));
    CHECK(r(1, 0) == 0);
    CHECK(r(0, 1) == 0);
    CHECK(r(2, 0) == q(mu20));
    CHECK(r(1, 1) == q(mu11));
    CHECK(r(0, 2) == q(mu02));
}

// mu_{p,q} = sum C(p,i) C(q,j) (-cx)^(p-i) (-cy)^(q-j) M_{i,j}, written out here.
template <class Raw>
mpq_class binomial_central(const Raw& m, int p, int q_) {
    const auto choose = [](int n, int k) {
        long r = 1;
        for (int i = 0; i < k; ++i) r = r * (n - i) / (i + 1);
        return r;
    };
    const mpq_class cx = m(1, 0) / m(0, 0);
    const mpq_class cy = m(0, 1) / m(0, 0);
    mpq_class s = 0;
    for (int i = 0; i <= p; ++i) {
        for (int j = 0; j <= q_; ++j) {
            mpq_class w = choose(p, i) * choose(q_, j);
            for (int k = 0; k < p - i; ++k) w *= -cx;
            for (int k = 0; k < q_ - j; ++k) w *= -cy;
            s += w * m(i, j);
        }
    }
    return s;
}

}  // namespace

TEST_CASE("central_moments: the paper's central moments, exactly") {
    const auto linear = sm::central_moments<2>(sm::linear, whale);
    REQUIRE(linear);
    check_central(*linear, "5/4", "17/15", "7/20", "167/360", "11/240", "131/1920");

    const auto bspline = sm::central_moments<2>(sm::cubic_bspline, whale);
    REQUIRE(bspline);
    check_central(*bspline, "8/9", "125639/120960", "59257/161280", "3719211599/16460236800",
                  "2119004507/241416806400", "7388274661/321889075200");

    const std::vector<qpoint> example = {{0, -1}, {0, -1}, {1, 0}, {q("1/2"), q("1/2")},
                                         {0, 0},  {0, 0},  {q("-1/2"), q("1/2")}, {-1, 0}};
    const auto chaikin = sm::central_moments<2>(sm::chaikin, example);
    REQUIRE(chaikin);
    check_central(*chaikin, "11/8", "0", "-21/110", "118855/492800", "0", "63689/492800");

    // The interleaved form and a zero area.
    std::vector<mpq_class> xy;
    for (const auto& v : whale) xy.insert(xy.end(), {v[0], v[1]});
    const auto again = sm::central_moments<2>(sm::linear, sm::interleaved(xy.data(), whale.size()));
    REQUIRE(again);
    CHECK((*again)(2, 0) == q("167/360"));
    const std::vector<qpoint> line = {{0, 0}, {q("1/10"), q("3/10")}, {q("7/10"), q("21/10")}};
    sm::for_each_scheme([&](auto tag) {
        CHECK(sm::central_moments<2>(tag, line).status() == sm::status::zero_area);
    });
}

TEST_CASE("central_moments: the binomial formula on the raw moments, up to degree 3") {
    std::mt19937_64 rng(77);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        constexpr int D = scheme::exact_max_degree;  // rational points
        for (std::size_t n : {1u, 3u, 7u, 12u}) {
            auto p = test::random_rational_polygon(rng, n);
            if (n == 1) p.push_back({p[0][0] + 1, p[0][1]});  // something with area: n = 2
            const auto raw = sm::moments<D>(tag, p);
            REQUIRE(raw);
            const auto c = sm::central_moments<D>(tag, p);
            if ((*raw)(0, 0) == 0) {
                CHECK(c.status() == sm::status::zero_area);
                continue;
            }
            REQUIRE(c);
            for (int d = 0; d <= D; ++d) {
                for (int j = 0; j <= d; ++j) CHECK((*c)(d - j, j) == binomial_central(*raw, d - j, j));
            }
        }
    });
    // Degree 3 of a scheme with d = 3 tables, spelled out: the cubic B-spline whale.
    static_assert(sm::cubic_bspline_scheme::max_degree == 3, "cubic B-spline tables go to degree 3");
    const auto raw = sm::moments<3>(sm::cubic_bspline, whale);
    const auto c = sm::central_moments<3>(sm::cubic_bspline, whale);
    REQUIRE(raw);
    REQUIRE(c);
    CHECK((*c)(3, 0) == binomial_central(*raw, 3, 0));
    CHECK((*c)(2, 1) == binomial_central(*raw, 2, 1));
    CHECK((*c)(1, 2) == binomial_central(*raw, 1, 2));
    CHECK((*c)(0, 3) == binomial_central(*raw, 0, 3));
}

TEST_CASE("central_moments: double matches the exact central moments far from the origin") {
    std::mt19937_64 rng(78);
    const auto curve = test::translated(test::random_star(rng, 17), 3e7, -4e7);
    const auto exact = sm::central_moments<3>(sm::four_point, test::to_rational(curve));
    const auto r = sm::central_moments<3>(sm::four_point, curve);
    REQUIRE(exact);
    REQUIRE(r);
    const double scale = std::fabs((*exact)(2, 0).get_d()) + std::fabs((*exact)(0, 2).get_d());
    for (int d = 2; d <= 3; ++d) {
        for (int j = 0; j <= d; ++j) {
            const mpq_class err = mpq_class((*r)(d - j, j)) - (*exact)(d - j, j);
            CHECK(std::fabs(err.get_d()) <= 1e-12 * scale);
        }
    }
    CHECK(std::fabs(mpq_class(mpq_class(r->area) - exact->area).get_d()) <= 1e-13 * exact->area.get_d());
}

#endif
