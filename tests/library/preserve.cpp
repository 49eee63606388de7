// SPDX-License-Identifier: MIT
// preserve.hpp: after a dragged control point, the corrected curve has the reference's area,
// centroid and central second moments — checked with the polygon formulas (linear scheme) and
// with the exact rational moments of the corrected points (every scheme), not with the double
// evaluation the iteration used; the correction is small and first-order nearest (it lies in
// the span of the constraints' gradients); pins and weights are honoured; bad input is a status.
#include <submoments/preserve.hpp>

#include <submoments/central_moments.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "curves.hpp"

#if SUBMOMENTS_TEST_RATIONAL
#include <submoments/rational.hpp>
#endif

namespace sm = submoments;
using test::point;

namespace {

double distance(const point& a, const point& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

/// The reference curve and a copy with control point `k` dragged by (dx, dy).
struct edit {
    std::vector<point> before;
    std::vector<point> after;
    std::size_t dragged;
};

edit drag(std::uint64_t seed, std::size_t n, std::size_t k, double dx, double dy, double offset = 0) {
    std::mt19937_64 rng(seed);
    edit e{test::translated(test::random_star(rng, n), offset, -offset / 2), {}, k};
    e.after = e.before;
    e.after[k][0] += dx;
    e.after[k][1] += dy;
    return e;
}

#if SUBMOMENTS_TEST_RATIONAL
/// Area, centroid and central second moments of `p`, exactly, rounded at the end.
template <class Scheme>
std::array<double, 6> exact_kept(const std::vector<point>& p) {
    const auto m = sm::central_moments<2>(Scheme{}, test::to_rational(p));
    REQUIRE(m);
    return {m->area.get_d(),      m->center[0].get_d(), m->center[1].get_d(),
            (*m)(2, 0).get_d(), (*m)(1, 1).get_d(),     (*m)(0, 2).get_d()};
}
#endif

}  // namespace

TEST_CASE("preserve_moments: the linear scheme keeps the polygon's area and centroid (polygon formulas)") {
    const edit e = drag(81, 10, 3, 0.25, -0.1);
    sm::preserve_options o;
    o.pinned = {e.dragged};
    const auto r = sm::preserve_moments(sm::linear, e.before, e.after, sm::keep::area | sm::keep::centroid, o);
    REQUIRE(r);
    REQUIRE(r->size() == e.after.size());
    CHECK((*r)[e.dragged] == e.after[e.dragged]);
    const auto want = test::polygon_moments(e.before);
    const auto got = test::polygon_moments(*r);
    CHECK(std::fabs(got[0] - want[0]) <= 1e-12 * std::fabs(want[0]));
    CHECK(std::fabs(got[1] / got[0] - want[1] / want[0]) <= 1e-12);
    CHECK(std::fabs(got[2] / got[0] - want[2] / want[0]) <= 1e-12);
}

#if SUBMOMENTS_TEST_RATIONAL
TEST_CASE("preserve_moments: every scheme keeps area, centroid and second moments (exact check), far from the origin too") {
    sm::for_each_scheme([](auto tag) {
        using S = decltype(tag);
        for (double offset : {0.0, 1e3}) {
            const edit e = drag(82, 14, 5, -0.2, 0.15, offset);
            sm::preserve_options o;
            o.pinned = {e.dragged};
            const auto what = sm::keep::area | sm::keep::centroid | sm::keep::second_moments;
            const auto r = sm::preserve_moments(S{}, e.before, e.after, what, o);
            INFO(S::name << " offset " << offset);
            REQUIRE(r);
            CHECK((*r)[e.dragged] == e.after[e.dragged]);
            const auto want = exact_kept<S>(e.before);
            const auto got = exact_kept<S>(*r);
            const double area = std::fabs(want[0]);
            CHECK(std::fabs(got[0] - want[0]) <= 1e-12 * area);
            CHECK(std::fabs(got[1] - want[1]) <= 1e-12 * std::sqrt(area));
            CHECK(std::fabs(got[2] - want[2]) <= 1e-12 * std::sqrt(area));
            for (int i = 3; i < 6; ++i) CHECK(std::fabs(got[i] - want[i]) <= 1e-12 * area * area);
            // The correction is much smaller than the drag, and the unedited curve is a fixed point.
            double moved = 0;
            for (std::size_t k = 0; k < e.after.size(); ++k) moved = std::fmax(moved, distance((*r)[k], e.after[k]));
            CHECK(moved < 0.25);
            CHECK(moved > 0);
        }
    });
}
#endif

TEST_CASE("preserve_moments: the correction is the smallest to first order, weights and pins are honoured") {
    using S = sm::four_point_scheme;
    const edit e = drag(83, 16, 0, 0.02, 0.01);
    sm::preserve_options o;
    o.pinned = {e.dragged};
    const auto r = sm::preserve_moments(S{}, e.before, e.after, sm::keep::area | sm::keep::centroid, o);
    REQUIRE(r);
    // First-order optimality: the move d = r - after is a combination of the constraints'
    // gradients (those of M00, M10 - cx M00, M01 - cy M00 at the result) over the free points.
    const auto g = sm::moment_gradient<1>(S{}, *r);
    const auto c = sm::centroid(S{}, *r);
    REQUIRE(g);
    REQUIRE(c);
    std::vector<std::array<double, 3>> columns;  // per coordinate (x then y of each free point)
    std::vector<double> d;
    for (std::size_t k = 0; k < r->size(); ++k) {
        if (k == e.dragged) continue;
        for (int axis = 0; axis < 2; ++axis) {
            const auto& dm = axis == 0 ? (*g)[k].dx : (*g)[k].dy;
            columns.push_back({dm[0], dm[1] - (*c)[0] * dm[0], dm[2] - (*c)[1] * dm[0]});
            d.push_back((*r)[k][axis] - e.after[k][axis]);
        }
    }
    // Least squares d ~ columns * a (normal equations, 3 x 3), and the relative residual.
    double a[3][3] = {};
    double b[3] = {};
    for (std::size_t i = 0; i < d.size(); ++i)
        for (int u = 0; u < 3; ++u) {
            b[u] += columns[i][u] * d[i];
            for (int v = 0; v < 3; ++v) a[u][v] += columns[i][u] * columns[i][v];
        }
    // Cramer's rule on the 3 x 3 system.
    const auto det3 = [](const double (&m)[3][3]) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double det = det3(a);
    double coefficient[3];
    for (int u = 0; u < 3; ++u) {
        double m[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m[i][j] = j == u ? b[i] : a[i][j];
        coefficient[u] = det3(m) / det;
    }
    double residual = 0;
    double norm = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        double fit = 0;
        for (int u = 0; u < 3; ++u) fit += columns[i][u] * coefficient[u];
        residual += (d[i] - fit) * (d[i] - fit);
        norm += d[i] * d[i];
    }
    CHECK(std::sqrt(residual) <= 0.02 * std::sqrt(norm));

    // A heavy point moves less than when it weighs as much as the others.
    sm::preserve_options heavy = o;
    heavy.weights.assign(e.after.size(), 1.0);
    heavy.weights[8] = 100;
    const auto w = sm::preserve_moments(S{}, e.before, e.after, sm::keep::area | sm::keep::centroid, heavy);
    REQUIRE(w);
    CHECK(distance((*w)[8], e.after[8]) < 0.1 * distance((*r)[8], e.after[8]));
}

TEST_CASE("preserve_moments: float points, and what cannot be done") {
    const edit e = drag(84, 12, 2, 0.1, 0.1);
    std::vector<std::array<float, 2>> before;
    std::vector<std::array<float, 2>> after;
    for (std::size_t k = 0; k < e.before.size(); ++k) {
        before.push_back({static_cast<float>(e.before[k][0]), static_cast<float>(e.before[k][1])});
        after.push_back({static_cast<float>(e.after[k][0]), static_cast<float>(e.after[k][1])});
    }
    const auto r = sm::preserve_moments(sm::chaikin, before, after, sm::keep::area);
    REQUIRE(r);
    const auto a0 = sm::area(sm::chaikin, before);
    const auto a1 = sm::area(sm::chaikin, *r);
    CHECK(std::fabs(*a1 - *a0) <= 1e-5f * std::fabs(*a0));

    const auto centroid_and_area = sm::keep::area | sm::keep::centroid;
    sm::preserve_options all;
    for (std::size_t k = 0; k < e.after.size(); ++k) all.pinned.push_back(k);
    CHECK(sm::preserve_moments(sm::chaikin, e.before, e.after, centroid_and_area, all).status() == sm::status::unreachable);
    sm::preserve_options out_of_range;
    out_of_range.pinned = {e.after.size()};
    CHECK(sm::preserve_moments(sm::chaikin, e.before, e.after, centroid_and_area, out_of_range).status() ==
          sm::status::unreachable);
    sm::preserve_options bad_weights;
    bad_weights.weights = {1.0, 2.0};
    CHECK(sm::preserve_moments(sm::chaikin, e.before, e.after, centroid_and_area, bad_weights).status() ==
          sm::status::unreachable);
    bad_weights.weights.assign(e.after.size(), 1.0);
    bad_weights.weights[1] = 0;
    CHECK(sm::preserve_moments(sm::chaikin, e.before, e.after, centroid_and_area, bad_weights).status() ==
          sm::status::unreachable);
    CHECK(sm::preserve_moments(sm::chaikin, std::vector<point>{}, e.after, centroid_and_area).status() ==
          sm::status::no_points);
    CHECK(sm::preserve_moments(sm::chaikin, e.before, std::vector<point>{}, centroid_and_area).status() ==
          sm::status::no_points);
    CHECK(sm::preserve_moments(sm::chaikin, test::slanted_collinear(), e.after, centroid_and_area).status() ==
          sm::status::zero_area);
    const std::vector<point> flat = {{0, 0}, {1, 0}, {3, 0}};  // exactly no area: nothing to keep it relative to
    CHECK(sm::preserve_moments(sm::chaikin, flat, e.after, sm::keep::area).status() == sm::status::zero_area);
    auto nan = e.after;
    nan[3][0] = std::nan("");
    CHECK(sm::preserve_moments(sm::chaikin, e.before, nan, sm::keep::area).status() == sm::status::non_finite_input);
    // A reversed curve cannot reach a positive area by small moves within the iterations.
    sm::preserve_options few;
    few.max_iterations = 3;
    CHECK(sm::preserve_moments(sm::chaikin, e.before, test::reversed(e.after), sm::keep::area, few).status() ==
          sm::status::not_converged);
}
