// SPDX-License-Identifier: MIT
#include <submoments/rational.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "curves.hpp"

namespace sm = submoments;
using test::qpoint;

namespace {

// Fractions canonicalised: mpq_class(a, b) alone keeps common factors and then compares wrongly.
mpq_class frac(long a, long b) {
    mpq_class v(a, b);
    v.canonicalize();
    return v;
}

mpq_class q(const char* text) {
    mpq_class v(text);
    v.canonicalize();
    return v;
}

const std::vector<qpoint> whale = {{0, 0}, {2, 0}, {2, 1}, {frac(1, 3), frac(1, 4)}, {0, 1}};
const std::vector<qpoint> unit_square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

template <class Scheme>
std::array<mpq_class, 2> exact_centroid(const std::vector<qpoint>& p) {
    const auto c = sm::centroid(Scheme{}, p);
    REQUIRE(c);
    return *c;
}

// Binomial translation, written out independently of the library.
template <class Moments>
mpq_class translated_moment(const Moments& m, int p, int q_, const mpq_class& tx, const mpq_class& ty) {
    const auto choose = [](int n, int k) {
        long r = 1;
        for (int i = 0; i < k; ++i) r = r * (n - i) / (i + 1);
        return r;
    };
    mpq_class s = 0;
    for (int i = 0; i <= p; ++i) {
        for (int j = 0; j <= q_; ++j) {
            mpq_class w = choose(p, i) * choose(q_, j);
            for (int k = 0; k < p - i; ++k) w *= tx;
            for (int k = 0; k < q_ - j; ++k) w *= ty;
            s += w * m(i, j);
        }
    }
    return s;
}

}  // namespace

TEST_CASE("rational: the paper's values for the whale and the unit square, every scheme") {
    // Linear
    CHECK(*sm::area(sm::linear, whale) == frac(5, 4));
    CHECK(exact_centroid<sm::linear_scheme>(whale) == std::array<mpq_class, 2>{frac(17, 15), frac(7, 20)});
    const auto lm = sm::mass_properties(sm::linear, whale);
    REQUIRE(lm);
    CHECK(lm->mu20 == frac(167, 360));
    CHECK(lm->mu11 == frac(11, 240));
    CHECK(lm->mu02 == frac(131, 1920));

    // Chaikin
    CHECK(*sm::area(sm::chaikin, whale) == frac(17, 16));

    // Cubic B-spline
    CHECK(*sm::area(sm::cubic_bspline, whale) == frac(8, 9));
    CHECK(exact_centroid<sm::cubic_bspline_scheme>(whale) ==
          std::array<mpq_class, 2>{frac(125639, 120960), frac(59257, 161280)});
    const auto cm = sm::mass_properties(sm::cubic_bspline, whale);
    REQUIRE(cm);
    CHECK(cm->mu20 == q("3719211599/16460236800"));
    CHECK(cm->mu11 == q("2119004507/241416806400"));
    CHECK(cm->mu02 == q("7388274661/321889075200"));

    // Dual three-point, tension 1/32
    CHECK(*sm::area(sm::dual_three_point, whale) == q("1456445/850944"));
    CHECK(exact_centroid<sm::dual_three_point_scheme>(whale) ==
          std::array<mpq_class, 2>{q("44666484485295089/36926311571244900"), q("33257983105353359/98470164189986400")});
    const auto dm = sm::mass_properties(sm::dual_three_point, whale);
    REQUIRE(dm);
    CHECK(dm->mu20 == q("32137042929772663012437962049279564628673087849333915076973555465457/"
                        "38943309347110449308760420808529781447226085360717752602094141440000"));
    CHECK(dm->mu11 == q("2689489081140368354080449370909309347338305597043084628297632283557/"
                        "25962206231406966205840280539019854298150723573811835068062760960000"));
    const mpq_class w3 = frac(1, 32);
    CHECK(*sm::area(sm::dual_three_point, unit_square) ==
          (50 + 1003 * w3 + 8568 * w3 * w3 + 42048 * w3 * w3 * w3 + 96768 * w3 * w3 * w3 * w3) /
              (60 + 90 * w3 + 2160 * w3 * w3));

    // Four-point, tension 1/16
    CHECK(*sm::area(sm::four_point, whale) == q("446389/266112"));
    CHECK(exact_centroid<sm::four_point_scheme>(whale) ==
          std::array<mpq_class, 2>{q("7692606932638356977/6491763064547046864"),
                                   q("5697393899777829797/17311368172125458304")});
    const mpq_class w4 = frac(1, 16);
    CHECK(*sm::area(sm::four_point, unit_square) ==
          (3 + 7 * w4 + 11 * w4 * w4 + 16 * w4 * w4 * w4) /
              (3 - 9 * w4 + 27 * w4 * w4 - 24 * w4 * w4 * w4 + 48 * w4 * w4 * w4 * w4));

    // Dual C2 four-point, tension 1/128
    CHECK(*sm::area(sm::dual_c2_four_point, whale) == q("1039624553635/653968982016"));
    CHECK(exact_centroid<sm::dual_c2_four_point_scheme>(whale) ==
          std::array<mpq_class, 2>{q("450509098442668672336597625038810289839103/389642527795896514871877005174261012835780"),
                                   q("2706172510094823837432727436746091081555329/8312373926312458983933376110384234940496640")});
    CHECK(*sm::area(sm::dual_c2_four_point, unit_square) == q("133808579579/102182653440"));

    // Six-point, tension 1/96: the centroid is printed to 28 decimals.
    CHECK(*sm::area(sm::six_point, whale) == q("9289987092625307/5099514025231584"));
    const auto c6 = exact_centroid<sm::six_point_scheme>(whale);
    const mpq_class tolerance(1, mpz_class("10000000000000000000000000000"));
    CHECK(abs(c6[0] - q("11968140670298726921163719109/10000000000000000000000000000")) < tolerance);
    CHECK(abs(c6[1] - q("3204095150018018167480889714/10000000000000000000000000000")) < tolerance);
}

TEST_CASE("rational: the paper's Chaikin example with repeated points") {
    const std::vector<qpoint> p = {{0, -1}, {0, -1}, {1, 0}, {frac(1, 2), frac(1, 2)},
                                   {0, 0},  {0, 0},  {frac(-1, 2), frac(1, 2)}, {-1, 0}};
    const auto m = sm::moments<2>(sm::chaikin, p);
    REQUIRE(m);
    CHECK((*m)(0, 0) == frac(11, 8));
    CHECK((*m)(1, 0) / (*m)(0, 0) == 0);
    CHECK((*m)(0, 1) / (*m)(0, 0) == frac(-21, 110));
    CHECK((*m)(2, 0) == frac(2161, 8960));
    CHECK((*m)(1, 1) == 0);
    CHECK((*m)(0, 2) == frac(1607, 8960));
    const auto mp = sm::mass_properties(sm::chaikin, p);
    REQUIRE(mp);
    CHECK(mp->mu20 == frac(118855, 492800));
    CHECK(mp->mu11 == 0);
    CHECK(mp->mu02 == frac(63689, 492800));
    CHECK(mp->mass == frac(11, 8));
    CHECK(mp->rotational_inertia == mp->mu20 + mp->mu02);
    CHECK(sm::principal_axes(*mp).moments[0] >= sm::principal_axes(*mp).moments[1]);
}

TEST_CASE("rational: moments(subdivide(P)) == moments(P) exactly, every scheme and degree") {
    std::mt19937_64 rng(61);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        constexpr int D = scheme::exact_max_degree;
        for (std::size_t n : {1u, 2u, 3u, 5u, 8u}) {
            const auto p = test::random_rational_polygon(rng, n);
            const auto a = sm::moments<D>(tag, p);
            const auto once = sm::subdivide(tag, p);
            const auto b = sm::moments<D>(tag, once);
            REQUIRE(a);
            REQUIRE(b);
            INFO(scheme::name << ", n = " << n);
            for (int d = 0; d <= D; ++d)
                for (int k = 0; k <= d; ++k) CHECK((*b)(d - k, k) == (*a)(d - k, k));
            if (n <= 3) {
                const auto c = sm::moments<D>(tag, sm::subdivide(scheme{}, once));
                CHECK((*c)(D, 0) == (*a)(D, 0));
                CHECK((*c)(0, D) == (*a)(0, D));
            }
        }
    });
}

namespace {

/// Every moment through degree 3 of the three B-spline schemes against the exact integral over
/// their polynomial segments, for the polygons make(n), n in `sizes`.
template <class Make>
void check_against_segments(Make&& make, std::initializer_list<std::size_t> sizes) {
    const auto check = [&](auto tag, int m) {
        using scheme = decltype(tag);
        for (std::size_t n : sizes) {
            const auto p = make(n);
            const auto segments = test::bspline_segments(p, m);
            const auto moments = sm::moments<3>(scheme{}, p);
            REQUIRE(moments);
            INFO(scheme::name << ", n = " << n);
            for (int d = 0; d <= 3; ++d)
                for (int k = 0; k <= d; ++k) CHECK((*moments)(d - k, k) == test::segment_moment(segments, d - k, k));
        }
    };
    check(sm::linear, 2);
    check(sm::chaikin, 3);
    check(sm::cubic_bspline, 4);
}

}  // namespace

TEST_CASE("rational: B-spline schemes equal the exact integral over their polynomial segments") {
    std::mt19937_64 rng(62);
    check_against_segments([&](std::size_t n) { return test::random_rational_polygon(rng, n); }, {1u, 2u, 3u, 6u});
}

TEST_CASE("rational: translation, rotation, reversal and scaling follow the formulas") {
    std::mt19937_64 rng(63);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        constexpr int D = scheme::exact_max_degree < 3 ? scheme::exact_max_degree : 3;
        const auto p = test::random_rational_polygon(rng, 7);
        const auto m = sm::moments<D>(tag, p);
        REQUIRE(m);
        INFO(scheme::name);

        // Translation by t: the binomial formula.
        const mpq_class tx = frac(7, 3);
        const mpq_class ty = frac(-5, 4);
        std::vector<qpoint> moved = p;
        for (auto& v : moved) v = {v[0] + tx, v[1] + ty};
        const auto mt = sm::moments<D>(tag, moved);
        for (int d = 0; d <= D; ++d)
            for (int k = 0; k <= d; ++k) CHECK((*mt)(d - k, k) == translated_moment(*m, d - k, k, tx, ty));
        CHECK((*mt)(1, 1) == (*m)(1, 1) + tx * (*m)(0, 1) + ty * (*m)(1, 0) + tx * ty * (*m)(0, 0));

        // Rotation by 90 degrees: (x, y) -> (-y, x) gives M'_{p,q} = (-1)^p M_{q,p}.
        std::vector<qpoint> turned = p;
        for (auto& v : turned) v = {-v[1], v[0]};
        const auto mr = sm::moments<D>(tag, turned);
        for (int d = 0; d <= D; ++d)
            for (int k = 0; k <= d; ++k) CHECK((*mr)(d - k, k) == ((d - k) % 2 ? -1 : 1) * (*m)(k, d - k));

        // Rotation with cos = 3/5, sin = 4/5, degree <= 2 written out.
        const mpq_class c = frac(3, 5);
        const mpq_class s = frac(4, 5);
        std::vector<qpoint> rotated = p;
        for (auto& v : rotated) v = {c * v[0] - s * v[1], s * v[0] + c * v[1]};
        const auto mq = sm::moments<2>(tag, rotated);
        CHECK((*mq)(0, 0) == (*m)(0, 0));
        CHECK((*mq)(1, 0) == c * (*m)(1, 0) - s * (*m)(0, 1));
        CHECK((*mq)(0, 1) == s * (*m)(1, 0) + c * (*m)(0, 1));
        CHECK((*mq)(2, 0) == c * c * (*m)(2, 0) - 2 * c * s * (*m)(1, 1) + s * s * (*m)(0, 2));
        CHECK((*mq)(1, 1) == c * s * (*m)(2, 0) + (c * c - s * s) * (*m)(1, 1) - c * s * (*m)(0, 2));
        CHECK((*mq)(0, 2) == s * s * (*m)(2, 0) + 2 * c * s * (*m)(1, 1) + c * c * (*m)(0, 2));

        // Reversal negates, scaling by 3 multiplies by 3^(p+q+2).
        const auto mv = sm::moments<D>(tag, test::reversed(p));
        std::vector<qpoint> big = p;
        for (auto& v : big) v = {3 * v[0], 3 * v[1]};
        const auto mb = sm::moments<D>(tag, big);
        for (int d = 0; d <= D; ++d) {
            mpq_class factor = 9;
            for (int i = 0; i < d; ++i) factor *= 3;
            for (int k = 0; k <= d; ++k) {
                CHECK((*mv)(d - k, k) == -(*m)(d - k, k));
                CHECK((*mb)(d - k, k) == factor * (*m)(d - k, k));
            }
        }
    });
}

TEST_CASE("rational: n = 1, n = 2 and n < m") {
    std::mt19937_64 rng(64);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        INFO(scheme::name);
        // One point, or two points there and back: every moment is zero.
        for (std::size_t n : {1u, 2u}) {
            const auto p = test::random_rational_polygon(rng, n);
            const auto m = sm::moments<2>(tag, p);
            REQUIRE(m);
            for (int d = 0; d <= 2; ++d)
                for (int k = 0; k <= d; ++k) CHECK((*m)(d - k, k) == 0);
            CHECK(sm::centroid(tag, p).status() == sm::status::zero_area);
        }
        // n < m: the doubled sequence runs the same curve twice.
        const auto p = test::random_rational_polygon(rng, 3);
        auto twice = p;
        twice.insert(twice.end(), p.begin(), p.end());
        const auto a = sm::moments<2>(tag, p);
        const auto b = sm::moments<2>(tag, twice);
        for (int d = 0; d <= 2; ++d)
            for (int k = 0; k <= d; ++k) CHECK((*b)(d - k, k) == 2 * (*a)(d - k, k));
    });
    CHECK(sm::moments<1>(sm::chaikin, std::vector<qpoint>{}).status() == sm::status::no_points);
}

TEST_CASE("rational: mass_properties of huge and tiny exact coordinates") {
    // A 3s x s rectangle rotated by (cos, sin) = (3/5, 4/5), exact for any rational s:
    // mass 3 s^2, principal moments 27 s^4 / 12 and 3 s^4 / 12, angle atan2(4, 3).
    mpz_class ten_200;
    mpz_ui_pow_ui(ten_200.get_mpz_t(), 10, 200);
    for (const mpq_class& s : {mpq_class(ten_200), mpq_class(mpz_class(1), ten_200), mpq_class(1)}) {
        const mpq_class c = frac(3, 5);
        const mpq_class n = frac(4, 5);
        std::vector<qpoint> rect;
        for (const auto& v : std::vector<std::array<mpq_class, 2>>{{0, 0}, {3 * s, 0}, {3 * s, s}, {0, s}})
            rect.push_back({c * v[0] - n * v[1], n * v[0] + c * v[1]});
        const auto m = sm::mass_properties(sm::linear, rect);
        REQUIRE(m);
        const mpq_class s4 = s * s * s * s;
        CHECK(m->mass == 3 * s * s);
        CHECK(m->mu20 + m->mu02 == 30 * s4 / 12);
        const mpq_class major = sm::principal_axes(*m).moments[0] / (27 * s4 / 12) - 1;
        const mpq_class minor = sm::principal_axes(*m).moments[1] / (3 * s4 / 12) - 1;
        CHECK(std::fabs(major.get_d()) <= 1e-15);
        CHECK(std::fabs(minor.get_d()) <= 1e-14);
        CHECK(sm::principal_axes(*m).angle.get_d() == Approx(std::atan2(4.0, 3.0)).epsilon(1e-15));
    }
    // Every scheme: scaling the whale by s scales the principal moments by s^4.
    sm::for_each_scheme([&](auto tag) {
        const auto unit = sm::mass_properties(tag, whale);
        REQUIRE(unit);
        for (const mpq_class& s : {mpq_class(ten_200), mpq_class(mpz_class(1), ten_200)}) {
            std::vector<qpoint> scaled;
            for (const auto& v : whale) scaled.push_back({s * v[0], s * v[1]});
            const auto m = sm::mass_properties(tag, scaled);
            REQUIRE(m);
            const mpq_class s4 = s * s * s * s;
            CHECK(m->mu20 == s4 * unit->mu20);
            for (int i = 0; i < 2; ++i) {
                const mpq_class ratio = sm::principal_axes(*m).moments[i] / (s4 * sm::principal_axes(*unit).moments[i]) - 1;
                CHECK(std::fabs(ratio.get_d()) <= 1e-14);
            }
            CHECK(sm::principal_axes(*m).angle.get_d() == Approx(sm::principal_axes(*unit).angle.get_d()).epsilon(1e-14));
        }
    });
}

TEST_CASE("rational: central_moments and the other functions take (pointer, int) too") {
    std::vector<mpq_class> xy;
    for (const auto& v : whale) xy.insert(xy.end(), {v[0], v[1]});
    const int n = static_cast<int>(whale.size());
    CHECK(*sm::area(sm::linear, sm::interleaved(xy.data(), n)) == frac(5, 4));
    CHECK((*sm::centroid(sm::linear, sm::interleaved(xy.data(), n)))[0] == frac(17, 15));
    CHECK(sm::mass_properties(sm::linear, sm::interleaved(xy.data(), n))->mu20 == frac(167, 360));
    CHECK((*sm::central_moments<2>(sm::linear, sm::interleaved(xy.data(), n)))(0, 2) == frac(131, 1920));
}

TEST_CASE("rational: many distinct prime denominators, exact and fast") {
    // The B-spline schemes against direct integration of their segments.
    check_against_segments([](std::size_t n) { return test::prime_denominator_polygon(n); }, {2u, 3u, 40u});
    // Every scheme: invariance under subdivision, which keeps the denominators distinct.
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        constexpr int D = scheme::exact_max_degree;
        const auto p = test::prime_denominator_polygon(12, 211);
        const auto a = sm::moments<D>(tag, p);
        const auto b = sm::moments<D>(tag, sm::subdivide(scheme{}, p));
        for (int d = 0; d <= D; ++d)
            for (int k = 0; k <= d; ++k) CHECK((*b)(d - k, k) == (*a)(d - k, k));
    });
    // Many distinct denominators (n = 800: one common denominator of about 20000 bits); how long
    // it takes is the benchmark row exact_moments_distinct_denominators/.../n:800.
    const auto big = test::prime_denominator_polygon(800);
    const auto m = sm::moments<2>(sm::cubic_bspline, big);
    REQUIRE(m);
    CHECK((*m)(0, 0) == test::segment_moment(test::bspline_segments(big, 4), 0, 0));
}
