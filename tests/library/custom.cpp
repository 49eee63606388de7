// SPDX-License-Identifier: MIT
// custom.hpp: schemes solved at run time, tied to what is known independently of the solver:
// the unit-square areas of the paper's notes as functions of the tension, the special tensions
// at which a family is another scheme, direct integration of the quartic B-spline's polynomial
// segments, and the generated tables of the built-in schemes.
#include <submoments/custom.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "allocations.hpp"
#include "curves.hpp"

namespace sm = submoments;
using test::qpoint;

namespace {

mpq_class frac(long a, long b) {
    mpq_class v(a, b);
    v.canonicalize();
    return v;
}

const std::vector<qpoint> unit_square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// The unit-square areas as rational functions of the tension w: the paper's formulas, with the
// dual three-point one corrected (docs/method.md, errata).
mpq_class square_area(const std::string& family, const mpq_class& w) {
    const mpq_class w2 = w * w, w3 = w2 * w, w4 = w3 * w, w5 = w4 * w, w6 = w5 * w, w7 = w6 * w, w8 = w7 * w;
    if (family == "dual-three-point")
        return (50 + 1003 * w + 8568 * w2 + 42048 * w3 + 96768 * w4) / (60 + 90 * w + 2160 * w2);
    if (family == "four-point") return (3 + 7 * w + 11 * w2 + 16 * w3) / (3 - 9 * w + 27 * w2 - 24 * w3 + 48 * w4);
    if (family == "dual-c2-four-point")
        return (50 + 2997 * w + 67118 * w2 + 748744 * w3 + 4996096 * w4 + 19599872 * w5 + 53772288 * w6 +
                347996160 * w7 + 880803840 * w8) /
               (30 * (2 - 3 * w + 94 * w2 + 552 * w3 + 10752 * w4 + 40960 * w5 + 655360 * w6));
    // six-point
    return 64 *
           (-454920 - 21169 * w - 9615666 * w2 + 14971600 * w3 + 133902592 * w4 + 188862976 * w5 + 965378048 * w6 +
            355991552 * w7) /
           (945 * (-22440 + 160395 * w - 1405296 * w2 + 4406704 * w3 - 8696832 * w4 - 3620864 * w5 +
                   104857600 * w6 - 100663296 * w7 + 536870912 * w8));
}

mpq_class exact_area(const sm::custom_scheme& s, const std::vector<qpoint>& p) {
    const auto a = sm::area(s, p);
    REQUIRE(a);
    return *a;
}

// Every raw moment through degree D of two evaluations, exactly equal.
template <int D, class A, class B>
void require_same_moments(const A& a, const B& b) {
    REQUIRE(a);
    REQUIRE(b);
    for (int d = 0; d <= D; ++d)
        for (int q = 0; q <= d; ++q) {
            INFO("M_{" << d - q << "," << q << "}");
            CHECK((*a)(d - q, q) == (*b)(d - q, q));
        }
}

}  // namespace

TEST_CASE("custom: the unit-square areas of the four families as functions of the tension") {
    const std::vector<mpq_class> tensions = {frac(-1, 48), frac(-1, 100), frac(1, 64), frac(1, 10), frac(3, 7)};
    for (const auto& family : sm::scheme_families()) {
        for (const auto& w : tensions) {
            const std::string name(family.name);
            INFO(name << " at " << w.get_str());
            const auto s = sm::solve_scheme(sm::family_mask(name, w), 0, name);
            if (!s) {
                // The algebra may have no forms at some tension; then the solver must say so.
                INFO(s.message());
                CHECK(s.status() == sm::status::no_scheme);
                CHECK(std::string(s.message()).find("nullspace") != std::string::npos);
                continue;
            }
            CHECK(exact_area(*s, unit_square) == square_area(name, w));
        }
    }
}

TEST_CASE("custom: special tensions give the schemes they are known to be") {
    std::mt19937_64 rng(8);
    const auto p = test::random_rational_polygon(rng, 9);
    // dual three-point at 0: Chaikin; dual C2 four-point at 0: Chaikin; four-point at 0: linear;
    // six-point at 0: the four-point scheme at 1/16.
    const auto chaikin_a_solved = sm::solve_scheme(sm::family_mask("dual-three-point", 0), 3);
    const auto chaikin_b_solved = sm::solve_scheme(sm::family_mask("dual-c2-four-point", 0), 3);
    const auto linear_solved = sm::solve_scheme(sm::family_mask("four-point", 0), 3);
    const auto four_point_solved = sm::solve_scheme(sm::family_mask("six-point", 0), 3);
    REQUIRE(chaikin_a_solved);
    const sm::custom_scheme& chaikin_a = *chaikin_a_solved;
    REQUIRE(chaikin_b_solved);
    const sm::custom_scheme& chaikin_b = *chaikin_b_solved;
    REQUIRE(linear_solved);
    const sm::custom_scheme& linear = *linear_solved;
    REQUIRE(four_point_solved);
    const sm::custom_scheme& four_point = *four_point_solved;
    CHECK(chaikin_a.support() == 3);
    CHECK(linear.support() == 2);
    CHECK(four_point.support() == 6);
    CHECK(chaikin_a.bspline_order() == 3);
    require_same_moments<3>(sm::moments<3>(chaikin_a, p), sm::moments<3>(sm::chaikin, p));
    require_same_moments<3>(sm::moments<3>(chaikin_b, p), sm::moments<3>(sm::chaikin, p));
    require_same_moments<3>(sm::moments<3>(linear, p), sm::moments<3>(sm::linear, p));
    require_same_moments<3>(sm::moments<3>(four_point, p), sm::moments<3>(sm::four_point, p));
}

TEST_CASE("custom: the dual three-point scheme at -1/48 is the quartic B-spline (its segments integrated)") {
    const auto quartic_solved = sm::solve_scheme(sm::family_mask("dual-three-point", frac(-1, 48)), 3);
    REQUIRE(quartic_solved);
    const sm::custom_scheme& quartic = *quartic_solved;
    CHECK(quartic.bspline_order() == 5);
    std::mt19937_64 rng(48);
    for (std::size_t n : {1, 2, 5, 6, 11}) {
        const auto p = test::random_rational_polygon(rng, n);
        const auto segments = test::bspline_segments(p, 5);
        const auto m = sm::moments<3>(quartic, p);
        REQUIRE(m);
        for (int d = 0; d <= 3; ++d)
            for (int q = 0; q <= d; ++q) {
                INFO("n = " << n << ", M_{" << d - q << "," << q << "}");
                CHECK((*m)(d - q, q) == test::segment_moment(segments, d - q, q));
            }
    }
}

TEST_CASE("custom: run-time forms equal the built-in tables at the default tensions") {
    std::mt19937_64 rng(16);
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        if constexpr (S::max_degree >= 2) {
            INFO(S::name);
            const auto family = sm::find_family(S::name);
            const std::vector<mpq_class> mask =
                family ? *sm::family_mask(S::name, *sm::parse_rational(S::tension)) : [] {
                    std::vector<mpq_class> a;
                    for (int j = 0; j <= S::support; ++j) a.push_back(frac(S::mask_numerators[j], S::mask_denominator));
                    return a;
                }();
            const auto s_solved = sm::solve_scheme(mask, 2, std::string(S::name));
            REQUIRE(s_solved);
            const sm::custom_scheme& s = *s_solved;
            CHECK(s.support() == S::support);
            CHECK(s.bspline_order() == S::bspline_order);
            // The same table, term for term: the double coefficients and the exact numbers.
            const auto& t = s.tables().table;
            CHECK(t.area_terms == S::term_begin[1] - S::term_begin[0]);
            const auto view = s.tables().exact_form();
            for (std::size_t k = 0; k < S::term_begin[sm::detail::moment_count(2)]; ++k) {
                for (int slot = 0; slot < 4; ++slot) REQUIRE(view.offsets(k)[slot] == S::term_offsets[k * S::term_width + slot]);
            }
            const auto p = test::random_rational_polygon(rng, 7);
            require_same_moments<2>(sm::moments<2>(s, p), sm::moments<2>(S{}, p));
            // Double: the same kernels' arithmetic on the same coefficients.
            const auto curve = test::translated(test::random_star(rng, 300), 1e6, -3e5);
            const auto a = sm::moments<2>(s, curve);
            const auto b = sm::moments<2>(S{}, curve);
            REQUIRE(a);
            REQUIRE(b);
            // Relative to |A| R^(p+q), R the distance from the origin (about 1.04e6).
            for (int d = 0; d <= 2; ++d)
                for (int q = 0; q <= d; ++q)
                    CHECK(std::fabs((*a)(d - q, q) - (*b)(d - q, q)) <= 1e-13 * std::fabs((*b)(0, 0)) * std::pow(1.2e6, d));
        }
    });
}

TEST_CASE("custom: every evaluator takes a run-time scheme, in every coordinate type") {
    const auto s_solved = sm::solve_scheme(sm::family_mask("four-point", frac(1, 10)), 2, "four-point-1/10");
    REQUIRE(s_solved);
    const sm::custom_scheme& s = *s_solved;
    CHECK(s.name() == "four-point-1/10");
    const std::vector<qpoint> whale = {{0, 0}, {2, 0}, {2, 1}, {frac(1, 3), frac(1, 4)}, {0, 1}};
    const auto exact = sm::central_moments<2>(s, whale);
    REQUIRE(exact);
    std::vector<std::array<double, 2>> d;
    std::vector<std::array<float, 2>> f;
    std::vector<std::array<long double, 2>> l;
    for (const auto& v : whale) {
        d.push_back({v[0].get_d(), v[1].get_d()});
        f.push_back({static_cast<float>(v[0].get_d()), static_cast<float>(v[1].get_d())});
        l.push_back({static_cast<long double>(v[0].get_d()), static_cast<long double>(v[1].get_d())});
    }
    const double area = exact->area.get_d();
    const auto md = sm::mass_properties(s, d);
    const auto mf = sm::mass_properties(s, f);
    const auto ml = sm::mass_properties(s, l);
    const auto mq = sm::mass_properties(s, whale);
    REQUIRE(md);
    REQUIRE(mf);
    REQUIRE(ml);
    REQUIRE(mq);
    // d and l hold 1/3 and 1/4 rounded; the area moves by about that rounding.
    CHECK(md->mass == Approx(area).epsilon(1e-15));
    CHECK(static_cast<double>(ml->mass) == Approx(area).epsilon(1e-15));
    CHECK(mf->mass == Approx(area).epsilon(1e-7));
    CHECK(mq->mass == exact->area);
    CHECK(mq->center == exact->center);
    CHECK(mq->mu20 == (*exact)(2, 0));
    const auto c = sm::centroid(s, d);
    REQUIRE(c);
    CHECK((*c)[0] == Approx(exact->center[0].get_d()).epsilon(1e-15));
    CHECK((*c)[1] == Approx(exact->center[1].get_d()).epsilon(1e-15));
    // Subdivision keeps every moment, exactly.
    const auto finer = sm::subdivide(s, whale);
    REQUIRE(finer.size() == 2 * whale.size());
    require_same_moments<2>(sm::moments<2>(s, finer), sm::moments<2>(s, whale));
}

TEST_CASE("custom: shape_moments and extruded_mass_properties take a run-time scheme") {
    // The four-point scheme at its default tension 1/16, solved through degree 3: the same
    // values as the tag, exactly.
    const auto s_solved = sm::solve_scheme(sm::family_mask("four-point", frac(1, 16)), 3);
    REQUIRE(s_solved);
    const sm::custom_scheme& s = *s_solved;
    const std::vector<qpoint> whale = {{0, 0}, {2, 0}, {2, 1}, {frac(1, 3), frac(1, 4)}, {0, 1}};
    const auto a = sm::shape_moments(s, test::reversed(whale));
    const auto b = sm::shape_moments(sm::four_point, test::reversed(whale));
    REQUIRE(a);
    REQUIRE(b);
    CHECK(a->m00 > 0);
    CHECK(a->m21 == b->m21);
    CHECK(a->mu03 == b->mu03);
    CHECK(a->nu11 == b->nu11);
    CHECK(a->nu30 == b->nu30);
    CHECK(a->hu == b->hu);
    const auto e = sm::extruded_mass_properties(s, whale, frac(-1, 2), 1, 3);
    const auto f = sm::extruded_mass_properties(sm::four_point, whale, frac(-1, 2), 1, 3);
    REQUIRE(e);
    REQUIRE(f);
    CHECK(e->mass == f->mass);
    CHECK(e->center == f->center);
    CHECK(e->inertia == f->inertia);
    const auto em = sm::extruded_moments<2>(s, whale, frac(-1, 2), 1);
    const auto fm = sm::extruded_moments<2>(sm::four_point, whale, frac(-1, 2), 1);
    REQUIRE(em);
    REQUIRE(fm);
    for (int d = 0; d <= 2; ++d)
        for (int q = 0; q <= d; ++q)
            for (int r = 0; r <= 2; ++r) CHECK((*em)(d - q, q, r) == (*fm)(d - q, q, r));
    std::vector<std::array<double, 2>> d;
    for (const auto& v : whale) d.push_back({v[0].get_d(), v[1].get_d()});
    const auto ed = sm::extruded_mass_properties(s, d, -0.5, 1.0, 3.0);
    const auto sd = sm::shape_moments(s, d);
    REQUIRE(ed);
    REQUIRE(sd);
    CHECK(ed->principal_moments[0] == Approx(f->principal_moments[0].get_d()).epsilon(1e-14));
    CHECK(sd->hu[0] == Approx(b->hu[0].get_d()).epsilon(1e-14));
    // Solved to degree 2: extrusion works, shape descriptors report the missing degree.
    const auto low_solved = sm::solve_scheme(sm::family_mask("four-point", frac(1, 16)), 2);
    REQUIRE(low_solved);
    const sm::custom_scheme& low = *low_solved;
    CHECK(sm::shape_moments(low, d).status() == sm::status::no_table);
    CHECK(sm::extruded_mass_properties(low, d, 0.0, 1.0));
    CHECK(sm::shape_moments(sm::custom_scheme{}, d).status() == sm::status::no_table);
    CHECK(sm::extruded_mass_properties(sm::custom_scheme{}, d, 0.0, 1.0).status() == sm::status::no_table);
}

TEST_CASE("custom: bad masks and missing degrees are reported, never thrown") {
    const auto check_error = [](const std::vector<mpq_class>& mask, int degree, const char* phrase) {
        const auto s = sm::solve_scheme(mask, degree);
        CHECK_FALSE(s);
        CHECK(s.status() == sm::status::no_scheme);
        INFO(s.message());
        CHECK(std::string(s.message()).find(phrase) != std::string::npos);
        CHECK(s->max_degree() == -1);
        // Every evaluator answers no_table for the scheme a failed result holds.
        const std::vector<std::array<double, 2>> p = {{0, 0}, {1, 0}, {0, 1}};
        CHECK(sm::area(*s, p).status() == sm::status::no_table);
        CHECK(sm::mass_properties(*s, p).status() == sm::status::no_table);
        CHECK(sm::subdivide(*s, p).empty());
    };
    check_error({}, 2, "empty");
    check_error({frac(1, 2), 1}, 2, "fewer than 3");
    check_error({frac(1, 4), frac(3, 4), frac(3, 4), frac(1, 8)}, 2, "sum to");
    check_error({frac(1, 8), frac(3, 4), frac(7, 8), frac(1, 4)}, 2, "not symmetric");
    check_error({1, 0, 0, 1}, 1, "nullspace");
    check_error(*sm::family_mask("four-point", frac(1, 16)), 4, "degree must be 0 to 3");
    const auto unknown = sm::family_mask("no-such-family", 0);
    CHECK(unknown.status() == sm::status::no_scheme);
    CHECK(std::string(unknown.message()).find("no-such-family") != std::string::npos);
    // A failed family passes its failure on to solve_scheme.
    const auto unsolved = sm::solve_scheme(unknown, 2);
    CHECK(unsolved.status() == sm::status::no_scheme);
    CHECK(unsolved.message() == unknown.message());
    CHECK(sm::custom_scheme{}.max_degree() == -1);
    CHECK(sm::describe(sm::status::no_table) != std::string("unknown status"));

    // Solved to degree 1: degree 2 calls report no_table, degree 1 calls work.
    const auto low_solved = sm::solve_scheme(sm::family_mask("four-point", frac(1, 16)), 1);
    REQUIRE(low_solved);
    const sm::custom_scheme& low = *low_solved;
    const std::vector<std::array<double, 2>> p = {{0, 0}, {1, 0}, {0, 1}};
    CHECK(sm::centroid(low, p));
    CHECK(sm::mass_properties(low, p).status() == sm::status::no_table);
    CHECK(sm::central_moments<2>(low, p).status() == sm::status::no_table);
}

TEST_CASE("custom: float and double evaluation allocates nothing") {
    const auto s_solved = sm::solve_scheme(sm::family_mask("dual-c2-four-point", frac(1, 100)), 2);
    REQUIRE(s_solved);
    const sm::custom_scheme& s = *s_solved;
    const std::size_t allocations = test::allocations_while([&](const auto& p, const auto& q) {
        CHECK(sm::moments<2>(s, p));
        CHECK(sm::mass_properties(s, p));
        CHECK(sm::mass_properties(s, q));
        CHECK(sm::centroid(s, q));
        CHECK(sm::central_moments<2>(s, p));
    });
    CHECK(allocations == 0);
}

TEST_CASE("custom: every family solves at its default tension, with the support of its mask") {
    // (How long it takes: the benchmark rows solve_scheme/family:*/D:2.)
    for (const auto& family : sm::scheme_families()) {
        INFO(family.name);
        const auto mask = sm::family_mask(family.name, *sm::parse_rational(family.tension));
        REQUIRE(mask);
        const auto s = sm::solve_scheme(mask, 2);
        REQUIRE(s);
        CHECK(s->support() == static_cast<int>(mask->size()) - 1);
        CHECK(s->max_degree() == 2);
    }
}

namespace {

// The ternary interpolatory four-point scheme of Hassan, Ivrissimtzis, Dodgson and Sabin:
// Q[3i] = P[i], Q[3i+1] = a0 P[i-1] + a1 P[i] + a2 P[i+1] + a3 P[i+2], Q[3i+2] its mirror, with
// a0 = -1/18 - mu/6, a1 = 13/18 + mu/2, a2 = 7/18 - mu/2, a3 = -1/18 + mu/6; as a mask a_0 .. a_10.
std::vector<mpq_class> ternary_four_point(const mpq_class& mu) {
    const mpq_class a0 = frac(-1, 18) - mu / 6, a1 = frac(13, 18) + mu / 2, a2 = frac(7, 18) - mu / 2,
                    a3 = frac(-1, 18) + mu / 6;
    return {a3, a0, 0, a2, a1, 1, a1, a2, 0, a0, a3};
}

// (1 + z + z^2)^M / 3^(M-1): the ternary B-spline of order M.
std::vector<mpq_class> ternary_bspline(int order) {
    std::vector<mpz_class> c{1};
    for (int e = 0; e < order; ++e) {
        std::vector<mpz_class> next(c.size() + 2, 0);
        for (std::size_t i = 0; i < c.size(); ++i)
            for (std::size_t j = 0; j < 3; ++j) next[i + j] += c[i];
        c = next;
    }
    mpz_class scale;
    mpz_ui_pow_ui(scale.get_mpz_t(), 3, static_cast<unsigned long>(order - 1));
    std::vector<mpq_class> mask;
    for (const auto& v : c) {
        mask.emplace_back(v, scale);
        mask.back().canonicalize();
    }
    return mask;
}

}  // namespace

TEST_CASE("custom: ternary B-splines have the binary B-splines' limit curves (and their segments)") {
    std::mt19937_64 rng(3);
    const auto quadratic_solved = sm::solve_scheme(ternary_bspline(3), 3, "ternary-quadratic");
    const auto cubic_solved = sm::solve_scheme(ternary_bspline(4), 3, "ternary-cubic");
    REQUIRE(quadratic_solved);
    REQUIRE(cubic_solved);
    const sm::custom_scheme& quadratic = *quadratic_solved;
    const sm::custom_scheme& cubic = *cubic_solved;
    CHECK(quadratic.arity() == 3);
    CHECK(quadratic.support() == 3);
    CHECK(quadratic.bspline_order() == 3);
    CHECK(cubic.support() == 4);
    CHECK(cubic.bspline_order() == 4);
    for (std::size_t n : {1, 3, 8}) {
        const auto p = test::random_rational_polygon(rng, n);
        require_same_moments<3>(sm::moments<3>(quadratic, p), sm::moments<3>(sm::chaikin, p));
        require_same_moments<3>(sm::moments<3>(cubic, p), sm::moments<3>(sm::cubic_bspline, p));
        const auto segments = test::bspline_segments(p, 4);
        const auto m = sm::moments<3>(cubic, p);
        for (int d = 0; d <= 3; ++d)
            for (int q = 0; q <= d; ++q) CHECK((*m)(d - q, q) == test::segment_moment(segments, d - q, q));
        // One ternary step: 3n points, the same moments exactly.
        const auto finer = sm::subdivide(cubic, p);
        REQUIRE(finer.size() == 3 * n);
        require_same_moments<3>(sm::moments<3>(cubic, finer), sm::moments<3>(cubic, p));
    }
}

TEST_CASE("custom: the ternary interpolatory four-point scheme: invariance, calibration, limit polygons") {
    const auto s_solved = sm::solve_scheme(ternary_four_point(frac(1, 11)), 2, "ternary-four-point");
    REQUIRE(s_solved);
    const sm::custom_scheme& s = *s_solved;
    CHECK(s.arity() == 3);
    CHECK(s.support() == 5);
    CHECK(s.bspline_order() == 0);
    std::mt19937_64 rng(31);
    const auto p = test::random_rational_polygon(rng, 7);
    // Exact invariance under one ternary step, which keeps the old points.
    const auto finer = sm::subdivide(s, p);
    REQUIRE(finer.size() == 21);
    for (std::size_t i = 0; i < p.size(); ++i) CHECK(finer[3 * i] == p[i]);
    require_same_moments<2>(sm::moments<2>(s, finer), sm::moments<2>(s, p));
    // The calibration polygon: the unit square with each corner M - 1 = 4 times encloses exactly it.
    std::vector<qpoint> square;
    for (const auto& corner : unit_square)
        for (int r = 0; r < 4; ++r) square.push_back(corner);
    const auto m = sm::moments<2>(s, square);
    REQUIRE(m);
    CHECK((*m)(0, 0) == 1);
    CHECK((*m)(1, 0) == frac(1, 2));
    CHECK((*m)(1, 1) == frac(1, 4));
    // The limit of subdivided polygons: the polygon's own moments converge to the scheme's.
    std::vector<std::array<double, 2>> curve;
    for (const auto& v : p) curve.push_back({v[0].get_d(), v[1].get_d()});
    const auto target = sm::moments<2>(s, curve);
    REQUIRE(target);
    for (int step = 0; step < 7; ++step) curve = sm::subdivide(s, curve);
    const auto polygon = sm::moments<2>(sm::linear, curve);
    REQUIRE(polygon);
    for (int d = 0; d <= 2; ++d)
        for (int q = 0; q <= d; ++q)
            CHECK((*polygon)(d - q, q) == Approx((*target)(d - q, q)).epsilon(1e-6).margin(1e-6));
}
