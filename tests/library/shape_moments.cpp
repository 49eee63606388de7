// SPDX-License-Identifier: MIT
// shape_moments.hpp: OpenCV's moments and Hu's invariants, against the polygon formulas of
// OpenCV's contour moments (Green's theorem on each edge), Hu's formulas evaluated here, and
// the paper's whale.
#include <submoments/shape_moments.hpp>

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

namespace {

/// Hu's seven invariants written as in Hu (1962), from the normalised central moments.
template <class N>
std::array<N, 7> hu_formulas(const N& n20, const N& n11, const N& n02, const N& n30, const N& n21, const N& n12,
                             const N& n03) {
    const N a = n30 + n12;  // the sums and differences the formulas repeat
    const N b = n21 + n03;
    const N c = n30 - 3 * n12;
    const N d = 3 * n21 - n03;
    return {n20 + n02,
            (n20 - n02) * (n20 - n02) + 4 * n11 * n11,
            c * c + d * d,
            a * a + b * b,
            c * a * (a * a - 3 * b * b) + d * b * (3 * a * a - b * b),
            (n20 - n02) * (a * a - b * b) + 4 * n11 * a * b,
            d * a * (a * a - 3 * b * b) - c * b * (3 * a * a - b * b)};
}

/// The size of hu[k] for a curve whose hu[0] is `hu0`: hu[k] is a polynomial of degree
/// 1, 2, 3, 3, 6, 4, 6 in the nu of order 2 (those of order 3 count 3/2).
double hu_size(double hu0, std::size_t k) {
    const double degree[7] = {1, 2, 3, 3, 6, 4, 6};
    return std::pow(hu0, degree[k]);
}

template <class S>
std::array<double, 7> hu_of_fields(const S& s) {
    return hu_formulas<double>(s.nu20, s.nu11, s.nu02, s.nu30, s.nu21, s.nu12, s.nu03);
}

std::vector<test::point> rotated(const std::vector<test::point>& p, double angle, double scale, double dx, double dy) {
    const double c = std::cos(angle) * scale;
    const double s = std::sin(angle) * scale;
    std::vector<test::point> r;
    for (const auto& v : p) r.push_back({c * v[0] - s * v[1] + dx, s * v[0] + c * v[1] + dy});
    return r;
}

}  // namespace

TEST_CASE("shape_moments: Hu's invariants are Hu's formulas of the nu, every scheme of degree 3") {
    std::mt19937_64 rng(91);
    const auto p = test::translated(test::random_star(rng, 13), 2, -1);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if constexpr (scheme::max_degree >= 3) {
            INFO(scheme::name);
            const auto s = sm::shape_moments(tag, p);
            REQUIRE(s);
            const auto direct = hu_of_fields(*s);
            for (std::size_t k = 0; k < 7; ++k)
                CHECK(s->hu[k] == Approx(direct[k]).epsilon(0).margin(1e-14 * hu_size(s->hu[0], k)));
            // nu as OpenCV defines it, from the mu and m00 of the same set.
            CHECK(s->nu20 == Approx(s->mu20 / (s->m00 * s->m00)).epsilon(1e-14));
            CHECK(s->nu11 == Approx(s->mu11 / (s->m00 * s->m00)).epsilon(1e-14));
            CHECK(s->nu21 == Approx(s->mu21 / std::pow(s->m00, 2.5)).epsilon(1e-14));
            CHECK(s->nu03 == Approx(s->mu03 / std::pow(s->m00, 2.5)).epsilon(1e-14));
        }
    });
}

TEST_CASE("shape_moments: Hu's invariants do not change under rotation, translation and scaling") {
    std::mt19937_64 rng(92);
    const auto p = test::random_star(rng, 11);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if constexpr (scheme::max_degree >= 3) {
            INFO(scheme::name);
            const auto s = sm::shape_moments(tag, p);
            REQUIRE(s);
            for (const double angle : {0.4, 2.5, -1.3}) {
                const auto t = sm::shape_moments(tag, rotated(p, angle, 3.5, 1e3, -2e3));
                REQUIRE(t);
                CHECK(t->m00 == Approx(3.5 * 3.5 * s->m00).epsilon(1e-13));
                for (std::size_t k = 0; k < 7; ++k) {
                    INFO("hu[" << k << "], angle " << angle);
                    CHECK(t->hu[k] == Approx(s->hu[k]).epsilon(0).margin(1e-12 * hu_size(s->hu[0], k)));
                }
                // Not rotation invariant, but translation and scale invariant: nu20 + nu02.
                CHECK(t->nu20 + t->nu02 == Approx(s->nu20 + s->nu02).epsilon(1e-12));
            }
        }
    });
}

TEST_CASE("shape_moments: positive area for either orientation, the same values") {
    std::mt19937_64 rng(93);
    const auto p = test::translated(test::random_star(rng, 9), -3, 5);
    const auto a = sm::shape_moments(sm::cubic_bspline, p);
    const auto b = sm::shape_moments(sm::cubic_bspline, test::reversed(p));
    REQUIRE(a);
    REQUIRE(b);
    CHECK(a->m00 > 0);
    CHECK(b->m00 == Approx(a->m00).epsilon(1e-14));
    CHECK(b->m10 == Approx(a->m10).epsilon(1e-14));
    CHECK(b->m21 == Approx(a->m21).epsilon(1e-13));
    CHECK(b->mu20 == Approx(a->mu20).epsilon(1e-13));
    CHECK(b->mu30 == Approx(a->mu30).epsilon(0).margin(1e-12 * a->mu20));
    CHECK(b->nu12 == Approx(a->nu12).epsilon(0).margin(1e-12));
    for (std::size_t k = 0; k < 7; ++k)
        CHECK(b->hu[k] == Approx(a->hu[k]).epsilon(0).margin(1e-13 * hu_size(a->hu[0], k)));
    // The signed evaluators keep the sign.
    CHECK((*sm::moments<0>(sm::cubic_bspline, test::reversed(p)))(0, 0) == Approx(-a->m00).epsilon(1e-14));
}

TEST_CASE("shape_moments: status as for central_moments, float and interleaved points") {
    CHECK(sm::shape_moments(sm::chaikin, std::vector<test::point>{}).status() == sm::status::no_points);
    const std::vector<test::point> line = {{0, 1}, {1, 1}, {3, 1}, {2, 1}};
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if constexpr (scheme::max_degree >= 3) {
            CHECK(sm::shape_moments(tag, line).status() == sm::status::zero_area);
            CHECK(sm::shape_moments(tag, test::slanted_collinear()).status() == sm::status::zero_area);
        }
    });
    {
        const submoments_test::fp_traps_off traps_off;
        const std::vector<test::point> bad = {{0, 0}, {1, 0}, {0, NAN}};
        CHECK(sm::shape_moments(sm::four_point, bad).status() == sm::status::non_finite_input);
    }
    // A 4 x 2 rectangle centred at (1, -1): OpenCV's values in closed form.
    const std::vector<float> xy = {-1, -2, 3, -2, 3, 0, -1, 0};
    const auto f = sm::shape_moments(sm::linear, sm::interleaved(xy.data(), 4));
    REQUIRE(f);
    CHECK(f->m00 == 8.0f);
    CHECK(f->m10 == Approx(8.0).epsilon(1e-6));
    CHECK(f->m01 == Approx(-8.0).epsilon(1e-6));
    CHECK(f->mu20 == Approx(64.0 * 2 / 12).epsilon(1e-6));
    CHECK(f->mu02 == Approx(4.0 * 8 / 12).epsilon(1e-6));
    CHECK(f->mu11 == Approx(0).margin(1e-6));
    CHECK(f->nu20 == Approx((64.0 * 2 / 12) / 64).epsilon(1e-6));
    CHECK(f->hu[0] == Approx((64.0 * 2 / 12 + 4.0 * 8 / 12) / 64).epsilon(1e-6));
    CHECK(f->hu[2] == Approx(0).margin(1e-7));
    const std::vector<std::array<long double, 2>> l = {{-1, -2}, {3, -2}, {3, 0}, {-1, 0}};
    const auto ld = sm::shape_moments(sm::linear, l);
    REQUIRE(ld);
    CHECK(static_cast<double>(ld->nu02) == Approx((4.0 * 8 / 12) / 64).epsilon(1e-15));
}

TEST_CASE("shape_moments: no heap allocation for float and double") {
    double sink = 0;
    const std::size_t made = test::allocations_while([&](const auto& p, const auto& q) {
        sm::for_each_scheme([&](auto tag) {
            using scheme = decltype(tag);
            if constexpr (scheme::max_degree >= 3) {
                sink += sm::shape_moments(tag, p)->hu[0];
                sink += static_cast<double>(sm::shape_moments(tag, q)->nu30);
            }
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

/// OpenCV's contour moments of a polygon: Green's theorem edge by edge, each edge (xi, yi) to
/// (xj, yj) contributing its cross product a = xi yj - xj yi times a polynomial of the ends.
/// In the order m00, m10, m01, m20, m11, m02, m30, m21, m12, m03; signed.
std::array<mpq_class, 10> polygon_formulas(const std::vector<qpoint>& p) {
    std::array<mpq_class, 10> m;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const mpq_class& xi = p[k][0];
        const mpq_class& yi = p[k][1];
        const mpq_class& xj = p[(k + 1) % p.size()][0];
        const mpq_class& yj = p[(k + 1) % p.size()][1];
        const mpq_class a = xi * yj - xj * yi;
        m[0] += a;
        m[1] += a * (xi + xj);
        m[2] += a * (yi + yj);
        m[3] += a * (xi * xi + xi * xj + xj * xj);
        m[4] += a * (xi * (2 * yi + yj) + xj * (yi + 2 * yj));
        m[5] += a * (yi * yi + yi * yj + yj * yj);
        m[6] += a * (xi + xj) * (xi * xi + xj * xj);
        m[7] += a * (xi * xi * (3 * yi + yj) + 2 * xi * xj * (yi + yj) + xj * xj * (yi + 3 * yj));
        m[8] += a * (yi * yi * (3 * xi + xj) + 2 * yi * yj * (xi + xj) + yj * yj * (xi + 3 * xj));
        m[9] += a * (yi + yj) * (yi * yi + yj * yj);
    }
    const long divisor[10] = {2, 6, 6, 12, 24, 12, 20, 60, 60, 20};
    for (std::size_t i = 0; i < 10; ++i) m[i] /= divisor[i];
    return m;
}

/// The central moments from the spatial ones, OpenCV's closed forms (mu20, mu11, mu02, mu30,
/// mu21, mu12, mu03).
std::array<mpq_class, 7> central_formulas(const std::array<mpq_class, 10>& m) {
    const mpq_class cx = m[1] / m[0];
    const mpq_class cy = m[2] / m[0];
    return {m[3] - cx * m[1],
            m[4] - cx * m[2],
            m[5] - cy * m[2],
            m[6] - cx * (3 * m[3] - 2 * cx * m[1]),
            m[7] - cx * (2 * m[4] - 2 * cx * m[2]) - cy * m[3],
            m[8] - cy * (2 * m[4] - 2 * cy * m[1]) - cx * m[5],
            m[9] - cy * (3 * m[5] - 2 * cy * m[2])};
}

/// a + b sqrt(r): exact arithmetic with the one irrational number the nu of order 3 contain,
/// sqrt(m00), so that Hu's formulas can be evaluated on the true nu exactly.
struct surd {
    mpq_class a;
    mpq_class b;
    const mpq_class* r;
};
surd operator+(const surd& x, const surd& y) { return {x.a + y.a, x.b + y.b, x.r}; }
surd operator-(const surd& x, const surd& y) { return {x.a - y.a, x.b - y.b, x.r}; }
surd operator*(const surd& x, const surd& y) { return {x.a * y.a + x.b * y.b * *x.r, x.a * y.b + x.b * y.a, x.r}; }
surd operator*(int k, const surd& x) { return {k * x.a, k * x.b, x.r}; }

/// Hu's invariants of the exact nu: nu_pq = mu_pq / m00^2 for p + q = 2 and
/// mu_pq / m00^3 * sqrt(m00) for p + q = 3.
std::array<mpq_class, 7> exact_hu(const mpq_class& m00, const std::array<mpq_class, 7>& mu) {
    const mpq_class m2 = m00 * m00;
    const mpq_class m3 = m2 * m00;
    const auto second = [&](int i) { return surd{mu[static_cast<std::size_t>(i)] / m2, 0, &m00}; };
    const auto third = [&](int i) { return surd{0, mu[static_cast<std::size_t>(i)] / m3, &m00}; };
    const auto h = hu_formulas<surd>(second(0), second(1), second(2), third(3), third(4), third(5), third(6));
    std::array<mpq_class, 7> r;
    for (std::size_t k = 0; k < 7; ++k) {
        CHECK(h[k].b == 0);  // even in the nu of order 3: rational
        r[k] = h[k].a;
    }
    return r;
}

template <class S>
void check_against_formulas(const S& s, const std::vector<qpoint>& p) {
    std::array<mpq_class, 10> m = polygon_formulas(p);
    if (m[0] < 0)
        for (auto& v : m) v = -v;  // OpenCV: a clockwise contour reads as counter-clockwise
    const auto mu = central_formulas(m);
    const mpq_class spatial[] = {s.m00, s.m10, s.m01, s.m20, s.m11, s.m02, s.m30, s.m21, s.m12, s.m03};
    for (std::size_t i = 0; i < 10; ++i) CHECK(spatial[i] == m[i]);
    const mpq_class central[] = {s.mu20, s.mu11, s.mu02, s.mu30, s.mu21, s.mu12, s.mu03};
    for (std::size_t i = 0; i < 7; ++i) CHECK(central[i] == mu[i]);
    CHECK(s.nu20 == mu[0] / (m[0] * m[0]));
    CHECK(s.nu11 == mu[1] / (m[0] * m[0]));
    CHECK(s.nu02 == mu[2] / (m[0] * m[0]));
    const double root = std::pow(m[0].get_d(), 2.5);
    const mpq_class third[] = {s.nu30, s.nu21, s.nu12, s.nu03};
    for (std::size_t i = 0; i < 4; ++i) {
        const double expected = mu[3 + i].get_d() / root;
        CHECK(third[i].get_d() == Approx(expected).epsilon(1e-14).margin(1e-300));
    }
    const auto hu = exact_hu(m[0], mu);
    for (std::size_t k = 0; k < 7; ++k) CHECK(s.hu[k] == hu[k]);
}

std::vector<qpoint> transformed(const std::vector<qpoint>& p, const mpq_class& c, const mpq_class& s,
                                const mpq_class& dx, const mpq_class& dy) {
    std::vector<qpoint> r;
    for (const auto& v : p) r.push_back({c * v[0] - s * v[1] + dx, s * v[0] + c * v[1] + dy});
    return r;
}

const std::vector<qpoint> whale = {{0, 0}, {2, 0}, {2, 1}, {q("1/3"), q("1/4")}, {0, 1}};

}  // namespace

TEST_CASE("shape_moments: the linear scheme gives OpenCV's polygon moments exactly, either orientation") {
    std::mt19937_64 rng(94);
    int checked = 0;
    for (std::size_t n : {3u, 4u, 5u, 8u, 13u, 21u}) {
        for (int trial = 0; trial < 3; ++trial) {
            const auto p = test::random_rational_polygon(rng, n);
            for (const auto& curve : {p, test::reversed(p)}) {
                const auto s = sm::shape_moments(sm::linear, curve);
                if (polygon_formulas(curve)[0] == 0) {
                    CHECK(s.status() == sm::status::zero_area);
                    continue;
                }
                REQUIRE(s);
                INFO("n = " << n);
                CHECK(s->m00 > 0);
                check_against_formulas(*s, curve);
                ++checked;
            }
        }
    }
    CHECK(checked > 30);
}

TEST_CASE("shape_moments: the cubic B-spline whale, exactly, either orientation") {
    for (const auto& curve : {whale, test::reversed(whale)}) {
        const auto s = sm::shape_moments(sm::cubic_bspline, curve);
        REQUIRE(s);
        CHECK(s->m00 == q("8/9"));
        CHECK(s->m10 == q("125639/136080"));
        CHECK(s->m20 == q("725609/612360"));
        CHECK(s->m10 / s->m00 == q("125639/120960"));
        CHECK(s->m01 / s->m00 == q("59257/161280"));
        CHECK(s->mu20 == q("3719211599/16460236800"));
        CHECK(s->mu11 == q("2119004507/241416806400"));
        CHECK(s->mu02 == q("7388274661/321889075200"));
        CHECK(s->nu20 == s->mu20 / (s->m00 * s->m00));
        CHECK(s->nu02 == s->mu02 / (s->m00 * s->m00));
        // Third order against the library's own moments of degree 3 (signed, so flipped).
        const auto c = sm::central_moments<3>(sm::cubic_bspline, curve);
        REQUIRE(c);
        const mpq_class sign = c->area < 0 ? -1 : 1;
        CHECK(s->mu30 == sign * (*c)(3, 0));
        CHECK(s->mu21 == sign * (*c)(2, 1));
        CHECK(s->mu12 == sign * (*c)(1, 2));
        CHECK(s->mu03 == sign * (*c)(0, 3));
        const auto hu = exact_hu(s->m00, {s->mu20, s->mu11, s->mu02, s->mu30, s->mu21, s->mu12, s->mu03});
        for (std::size_t k = 0; k < 7; ++k) CHECK(s->hu[k] == hu[k]);
        CHECK(s->nu30.get_d() == Approx(s->mu30.get_d() / std::pow(8.0 / 9, 2.5)).epsilon(1e-15));
    }
}

TEST_CASE("shape_moments: exact Hu invariants under a rational rotation, translation and scaling") {
    std::mt19937_64 rng(95);
    const mpq_class three_fifths(3, 5);
    const mpq_class four_fifths(4, 5);
    for (std::size_t n : {4u, 7u}) {
        const auto p = test::random_rational_polygon(rng, n);
        const auto check = [&](auto tag) {
            using scheme = decltype(tag);
            INFO(scheme::name << ", n = " << n);
            const auto s = sm::shape_moments(tag, p);
            REQUIRE(s);
            // Rotation by (3/5, 4/5), then by it again scaled by 5/2 (a rotation and a scaling,
            // still rational), each translated.
            const auto r = sm::shape_moments(tag, transformed(p, three_fifths, four_fifths, q("7/3"), q("-5/2")));
            const auto t = sm::shape_moments(tag, transformed(p, mpq_class(3, 2), 2, -4, q("1/7")));
            REQUIRE(r);
            REQUIRE(t);
            for (std::size_t k = 0; k < 7; ++k) {
                CHECK(r->hu[k] == s->hu[k]);
                CHECK(t->hu[k] == s->hu[k]);
            }
            CHECK(r->m00 == s->m00);
            CHECK(t->m00 == s->m00 * mpq_class(25, 4));
            // Translation and scaling alone leave every nu as it is.
            const auto u = sm::shape_moments(tag, transformed(p, mpq_class(7, 3), 0, 11, -3));
            REQUIRE(u);
            CHECK(u->nu20 == s->nu20);
            CHECK(u->nu11 == s->nu11);
            CHECK(u->nu02 == s->nu02);
            CHECK(u->nu30.get_d() == Approx(s->nu30.get_d()).epsilon(1e-14));
            CHECK(u->nu12.get_d() == Approx(s->nu12.get_d()).epsilon(1e-14));
            // A mirror image reverses the curve and negates the skew invariant only.
            std::vector<qpoint> mirrored;
            for (const auto& v : p) mirrored.push_back({-v[0], v[1]});
            const auto m = sm::shape_moments(tag, mirrored);
            REQUIRE(m);
            CHECK(m->m00 == s->m00);
            for (std::size_t k = 0; k < 6; ++k) CHECK(m->hu[k] == s->hu[k]);
            CHECK(m->hu[6] == -s->hu[6]);
        };
        check(sm::linear);
        check(sm::chaikin);
        check(sm::cubic_bspline);
    }
}

TEST_CASE("shape_moments: nu of order 3 are exact when m00 is the square of a rational") {
    // A triangle of area 9/4: m00^(5/2) = 243/32.
    const std::vector<qpoint> t = {{0, 0}, {3, 0}, {0, q("3/2")}};
    const auto s = sm::shape_moments(sm::linear, t);
    REQUIRE(s);
    CHECK(s->m00 == q("9/4"));
    CHECK(s->mu30 != 0);
    CHECK(s->nu30 == s->mu30 * q("32/243"));
    CHECK(s->nu21 == s->mu21 * q("32/243"));
    CHECK(s->nu12 == s->mu12 * q("32/243"));
    CHECK(s->nu03 == s->mu03 * q("32/243"));
    CHECK(sm::shape_moments(sm::linear, std::vector<qpoint>{{0, 0}, {1, 1}, {2, 2}}).status() ==
          sm::status::zero_area);
}

TEST_CASE("shape_moments: double agrees with the exact values far from the origin") {
    std::mt19937_64 rng(96);
    const auto p = test::translated(test::random_star(rng, 17), 3e6, -4e6);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if constexpr (scheme::exact_max_degree >= 3) {  // rational points too
            INFO(scheme::name);
            const auto d = sm::shape_moments(tag, p);
            const auto e = sm::shape_moments(tag, test::to_rational(p));
            REQUIRE(d);
            REQUIRE(e);
            const double spread = e->mu20.get_d() + e->mu02.get_d();
            const double central[] = {d->mu20, d->mu11, d->mu02, d->mu30, d->mu21, d->mu12, d->mu03};
            const mpq_class exact_central[] = {e->mu20, e->mu11, e->mu02, e->mu30, e->mu21, e->mu12, e->mu03};
            for (std::size_t i = 0; i < 7; ++i) {
                const double scale = i < 3 ? spread : spread * std::sqrt(spread / e->m00.get_d());
                CHECK(std::fabs(mpq_class(mpq_class(central[i]) - exact_central[i]).get_d()) <= 1e-12 * scale);
            }
            const double nu[] = {d->nu20, d->nu11, d->nu02, d->nu30, d->nu21, d->nu12, d->nu03};
            const mpq_class exact_nu[] = {e->nu20, e->nu11, e->nu02, e->nu30, e->nu21, e->nu12, e->nu03};
            for (std::size_t i = 0; i < 7; ++i)
                CHECK(nu[i] == Approx(exact_nu[i].get_d()).epsilon(0).margin(1e-13 * e->hu[0].get_d()));
            for (std::size_t k = 0; k < 7; ++k)
                CHECK(d->hu[k] == Approx(e->hu[k].get_d()).epsilon(0).margin(1e-13 * hu_size(e->hu[0].get_d(), k)));
        }
    });
}

#endif
