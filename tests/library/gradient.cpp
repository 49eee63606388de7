// SPDX-License-Identifier: MIT
// gradient.hpp: the derivatives of the moments in the control points, against exact identities
// of the moments (homogeneity in x and in y, translation), against exact directional
// derivatives of the moments along a line (a polynomial in t, differentiated by a stencil that
// is exact for its degree), and in double against the exact gradients far from the origin.
#include <submoments/gradient.hpp>

#include <submoments/moments.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "curves.hpp"
#include "support/fp_traps.hpp"

#if SUBMOMENTS_TEST_RATIONAL
#include <submoments/custom.hpp>
#include <submoments/rational.hpp>
#endif

namespace sm = submoments;

#if SUBMOMENTS_TEST_RATIONAL
namespace {

using test::qpoint;

/// The exact identities every gradient of a (p+1, q+1)-homogeneous, translation-covariant form
/// satisfies: sum_k x_k dM/dx_k = (p+1) M, sum_k y_k dM/dy_k = (q+1) M (Euler), and
/// sum_k dM_{p,q}/dx_k = p M_{p-1,q}, sum_k dM_{p,q}/dy_k = q M_{p,q-1} (moving the curve by
/// (a, b) moves M_{p,q} by the binomial formula).
template <int D, class G, class M>
void check_identities(const std::vector<qpoint>& p, const G& g, const M& m) {
    REQUIRE(g->size() == p.size());
    for (int d = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q) {
            const int pp = d - q;
            mpq_class euler_x = 0, euler_y = 0, shift_x = 0, shift_y = 0;
            for (std::size_t k = 0; k < p.size(); ++k) {
                euler_x += p[k][0] * (*g)[k].x(pp, q);
                euler_y += p[k][1] * (*g)[k].y(pp, q);
                shift_x += (*g)[k].x(pp, q);
                shift_y += (*g)[k].y(pp, q);
            }
            CHECK(euler_x == (pp + 1) * (*m)(pp, q));
            CHECK(euler_y == (q + 1) * (*m)(pp, q));
            CHECK(shift_x == (pp > 0 ? pp * (*m)(pp - 1, q) : mpq_class(0)));
            CHECK(shift_y == (q > 0 ? q * (*m)(pp, q - 1) : mpq_class(0)));
        }
    }
}

/// d/dt M(p + t v) at t = 0 from M at t = -2 .. 2: the five-point stencil is exact for the
/// polynomials of degree <= 4 that the moments of degree <= 2 are along a line.
template <class Scheme, int D>
std::array<mpq_class, sm::detail::moment_count(D)> directional_derivative(const std::vector<qpoint>& p,
                                                                          const std::vector<qpoint>& v) {
    static_assert(D <= 2, "the stencil is exact up to degree 4 in t");
    std::array<mpq_class, sm::detail::moment_count(D)> out{};
    const int weights[5] = {1, -8, 0, 8, -1};
    for (int s = -2; s <= 2; ++s) {
        std::vector<qpoint> moved = p;
        for (std::size_t k = 0; k < p.size(); ++k)
            for (int c = 0; c < 2; ++c) moved[k][c] += s * v[k][c];
        const auto m = sm::moments<D>(Scheme{}, moved);
        REQUIRE(m);
        for (int d = 0; d <= D; ++d)
            for (int q = 0; q <= d; ++q) out[sm::detail::moment_index(d - q, q)] += weights[s + 2] * (*m)(d - q, q);
    }
    for (auto& value : out) value /= 12;
    return out;
}

}  // namespace

TEST_CASE("moment_gradient: exact gradients satisfy Euler's and the translation identities, every scheme") {
    std::mt19937_64 rng(71);
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        constexpr int D = S::exact_max_degree < 3 ? S::exact_max_degree : 3;  // rational points
        for (std::size_t n : {1u, 3u, 8u, 13u}) {
            const auto p = test::random_rational_polygon(rng, n);
            const auto g = sm::moment_gradient<D>(S{}, p);
            REQUIRE(g);
            check_identities<D>(p, g, sm::moments<D>(S{}, p));
        }
    });
}

TEST_CASE("moment_gradient: exact gradients are the directional derivatives of the moments") {
    std::mt19937_64 rng(72);
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        const auto p = test::random_rational_polygon(rng, 9);
        const auto v = test::random_rational_polygon(rng, 9);
        const auto g = sm::moment_gradient<2>(S{}, p);
        REQUIRE(g);
        const auto derivative = directional_derivative<S, 2>(p, v);
        for (int d = 0; d <= 2; ++d) {
            for (int q = 0; q <= d; ++q) {
                mpq_class along = 0;
                for (std::size_t k = 0; k < p.size(); ++k) along += (*g)[k].x(d - q, q) * v[k][0] + (*g)[k].y(d - q, q) * v[k][1];
                CHECK(along == derivative[sm::detail::moment_index(d - q, q)]);
            }
        }
    });
}

TEST_CASE("moment_gradient: double far from the origin is within 1e-12 of the exact gradient") {
    std::mt19937_64 rng(73);
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        for (double offset : {0.0, 1e6}) {
            const auto p = test::translated(test::random_star(rng, 40), offset, -offset / 3);
            std::vector<qpoint> exact_points;
            for (const auto& v : p) exact_points.push_back({mpq_class(v[0]), mpq_class(v[1])});
            const auto g = sm::moment_gradient<2>(S{}, p);
            const auto exact = sm::moment_gradient<2>(S{}, exact_points);
            REQUIRE(g);
            REQUIRE(exact);
            // The scale of a derivative of M_{p,q}: that of the moment over a length, here
            // (|offset| + 1.4)^(p+q) times the curve's size.
            const double radius = std::fabs(offset) + 1.4;
            double worst = 0;
            for (std::size_t k = 0; k < p.size(); ++k) {
                for (int d = 0; d <= 2; ++d) {
                    for (int q = 0; q <= d; ++q) {
                        const double scale = std::pow(radius, d);
                        worst = std::max(worst, std::fabs((*g)[k].x(d - q, q) - (*exact)[k].x(d - q, q).get_d()) / scale);
                        worst = std::max(worst, std::fabs((*g)[k].y(d - q, q) - (*exact)[k].y(d - q, q).get_d()) / scale);
                    }
                }
            }
            INFO(S::name << " offset " << offset);
            CHECK(worst < 1e-12);
        }
    });
}

TEST_CASE("moment_gradient: a scheme solved at run time has the gradients of the built-in tag") {
    std::mt19937_64 rng(74);
    const auto solved = sm::solve_scheme(sm::family_mask("four-point", mpq_class(1, 16)), 2);
    REQUIRE(solved);
    const sm::custom_scheme& s = *solved;
    const auto p = test::random_rational_polygon(rng, 8);
    const auto g = sm::moment_gradient<2>(s, p);
    const auto expected = sm::moment_gradient<2>(sm::four_point, p);
    REQUIRE(g);
    for (std::size_t k = 0; k < p.size(); ++k)
        for (int mu = 0; mu < sm::detail::moment_count(2); ++mu) {
            CHECK((*g)[k].dx[mu] == (*expected)[k].dx[mu]);
            CHECK((*g)[k].dy[mu] == (*expected)[k].dy[mu]);
        }
    std::vector<std::array<double, 2>> q;
    for (const auto& v : p) q.push_back({v[0].get_d(), v[1].get_d()});
    const auto gd = sm::moment_gradient<2>(s, q);
    const auto ed = sm::moment_gradient<2>(sm::four_point, q);
    REQUIRE(gd);
    for (std::size_t k = 0; k < q.size(); ++k) CHECK((*gd)[k].x(1, 1) == Approx((*ed)[k].x(1, 1)).epsilon(1e-13).margin(1e-13));
    CHECK(sm::moment_gradient<3>(s, q).status() == sm::status::no_table);
    CHECK(sm::moment_gradient<1>(sm::custom_scheme{}, q).status() == sm::status::no_table);
}
#endif

TEST_CASE("moment_gradient: float, the caller's buffer, curve ranges, bad input") {
    std::mt19937_64 rng(75);
    const auto p = test::translated(test::random_star(rng, 30), 100, 50);
    const auto g = sm::moment_gradient<2>(sm::dual_three_point, p);
    REQUIRE(g);
    REQUIRE(g->size() == p.size());

    // float: computed in double, rounded once (compared with the same float points in double).
    std::vector<std::array<float, 2>> f;
    std::vector<std::array<double, 2>> f_in_double;
    for (const auto& v : p) {
        f.push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
        f_in_double.push_back({f.back()[0], f.back()[1]});
    }
    const auto gf = sm::moment_gradient<2>(sm::dual_three_point, f);
    const auto gfd = sm::moment_gradient<2>(sm::dual_three_point, f_in_double);
    REQUIRE(gf);
    for (std::size_t k = 0; k < p.size(); ++k) CHECK((*gf)[k].x(0, 0) == Approx((*gfd)[k].x(0, 0)).epsilon(1e-7));

    // The buffer overload: the same values, and no allocation once the scratch has grown.
    std::vector<sm::point_gradient<double, 2>> buffer(p.size());
    std::vector<double> scratch;
    const auto written = sm::moment_gradient<2>(sm::dual_three_point, p, buffer.data(), scratch);
    REQUIRE(written);
    CHECK(*written == p.size());
    for (std::size_t k = 0; k < p.size(); ++k) CHECK(buffer[k].y(1, 1) == (*g)[k].y(1, 1));

    // A range of curves: the points numbered over all curves, each curve's as alone.
    const auto hole = test::reversed(test::random_star(rng, 12, 0.3));
    const std::vector<std::vector<std::array<double, 2>>> region = {p, {}, hole};
    const auto gr = sm::moment_gradient<2>(sm::dual_three_point, region);
    const auto gh = sm::moment_gradient<2>(sm::dual_three_point, hole);
    REQUIRE(gr);
    REQUIRE(gr->size() == p.size() + hole.size());
    CHECK((*gr)[3].x(2, 0) == (*g)[3].x(2, 0));
    CHECK((*gr)[p.size() + 5].y(0, 2) == (*gh)[5].y(0, 2));

    CHECK(sm::moment_gradient<1>(sm::chaikin, std::vector<std::array<double, 2>>{}).status() == sm::status::no_points);
    auto bad = p;
    bad[4][1] = std::nan("");
    CHECK(sm::moment_gradient<1>(sm::chaikin, bad).status() == sm::status::non_finite_input);
    CHECK(sm::moment_gradient<1>(sm::chaikin, std::vector<std::vector<std::array<double, 2>>>{{}, {}}).status() ==
          sm::status::no_points);
}
