// SPDX-License-Identifier: MIT
// tension_function.hpp: moments as rational functions of the tension, tied to the unit-square
// areas of the paper's notes, to direct evaluation at tensions it was not fitted to, and to its
// normal form.
#include <submoments/custom.hpp>
#include <submoments/tension_function.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <string>
#include <vector>

namespace sm = submoments;
using qpoint = std::array<mpq_class, 2>;

namespace {

using coefficients = std::vector<mpq_class>;

mpq_class frac(long a, long b) {
    mpq_class v(a, b);
    v.canonicalize();
    return v;
}

coefficients times(const coefficients& a, const coefficients& b) {
    coefficients c(a.size() + b.size() - 1);
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
    while (!c.empty() && c.back() == 0) c.pop_back();
    return c;
}

// p / q == f as rational functions: p f.denominator == q f.numerator, coefficient by coefficient.
void require_equal(const sm::rational_function& f, const coefficients& p, const coefficients& q) {
    INFO(f.to_string());
    CHECK(times(p, f.denominator) == times(q, f.numerator));
}

const std::vector<qpoint> unit_square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
const std::vector<qpoint> whale = {{0, 0}, {2, 0}, {2, 1}, {frac(1, 3), frac(1, 4)}, {0, 1}};

}  // namespace

TEST_CASE("tension_function: the unit-square areas of the notes, for the four families") {
    struct formula {
        const char* family;
        coefficients numerator, denominator;
    };
    const std::vector<formula> notes = {
        {"dual-three-point", {50, 1003, 8568, 42048, 96768}, {60, 90, 2160}},
        {"four-point", {3, 7, 11, 16}, {3, -9, 27, -24, 48}},
        {"dual-c2-four-point", {50, 2997, 67118, 748744, 4996096, 19599872, 53772288, 347996160, 880803840},
         {30 * 2, 30 * -3, 30 * 94, 30 * 552, 30 * 10752, 30 * 40960, 30 * 655360}},
        {"six-point",
         {64L * -454920, 64L * -21169, 64L * -9615666, 64L * 14971600, 64L * 133902592, 64L * 188862976, 64L * 965378048,
          64L * 355991552},
         {945L * -22440, 945L * 160395, 945L * -1405296, 945L * 4406704, 945L * -8696832, 945L * -3620864,
          945L * 104857600, 945L * -100663296, 945L * 536870912}},
    };
    for (const formula& f : notes) {
        INFO(f.family);
        const auto r = sm::moments_in_tension(f.family, unit_square, 0);
        INFO(r.message());
        REQUIRE(r);
        require_equal(r->area, f.numerator, f.denominator);
    }
}

TEST_CASE("tension_function: the whale's first moments agree with direct evaluation at other tensions") {
    const auto r = sm::moments_in_tension("four-point", whale, 1);
    INFO(r.message());
    REQUIRE(r);
    // The built-in scheme at 1/16 and schemes solved at tensions it was not fitted to (only
    // integers are); 1/2 has no scheme, -1/6 and 1/3 are the paper's exhibits.
    const auto built_in = sm::moments<1>(sm::four_point, whale);
    REQUIRE(built_in);
    CHECK(r->area(frac(1, 16)) == (*built_in)(0, 0));
    CHECK(r->m10(frac(1, 16)) == (*built_in)(1, 0));
    CHECK(r->m01(frac(1, 16)) == (*built_in)(0, 1));
    CHECK(r->area(frac(1, 16)) == frac(446389, 266112));  // the paper's value
    for (const mpq_class& w : {frac(-1, 6), frac(1, 3), frac(3, 7), frac(-5, 8)}) {
        INFO("w = " << w.get_str());
        const auto s_solved = sm::solve_scheme(sm::family_mask("four-point", w), 1);
        REQUIRE(s_solved);
        const sm::custom_scheme& s = *s_solved;
        const auto m = sm::moments<1>(s, whale);
        REQUIRE(m);
        CHECK(r->area(w) == (*m)(0, 0));
        CHECK(r->m10(w) == (*m)(1, 0));
        CHECK(r->m01(w) == (*m)(0, 1));
    }
}

TEST_CASE("tension_function: the unit square's first moments are half its area, by symmetry") {
    for (const char* family : {"dual-three-point", "four-point"}) {
        INFO(family);
        const auto r = sm::moments_in_tension(family, unit_square, 1);
        REQUIRE(r);
        coefficients half_area = r->area.numerator;
        for (auto& c : half_area) c /= 2;
        require_equal(r->m10, half_area, r->area.denominator);
        require_equal(r->m01, half_area, r->area.denominator);
    }
}

TEST_CASE("tension_function: the normal form and its text") {
    const auto dual = sm::moments_in_tension("dual-three-point", unit_square, 0);
    REQUIRE(dual);
    CHECK(dual->area.to_string() == "(50 + 1003 w + 8568 w^2 + 42048 w^3 + 96768 w^4) / (60 + 90 w + 2160 w^2)");
    CHECK(dual->area.to_string("t").find("2160 t^2") != std::string::npos);
    // The notes write the six-point denominator with a negative constant term; the normal
    // form has it positive, and integer coefficients without a common factor.
    const auto six = sm::moments_in_tension("six-point", unit_square, 0);
    REQUIRE(six);
    CHECK(sgn(six->area.denominator[0]) > 0);
    mpz_class common = 0;
    for (const auto* p : {&six->area.numerator, &six->area.denominator})
        for (const mpq_class& c : *p) {
            CHECK(c.get_den() == 1);
            mpz_gcd(common.get_mpz_t(), common.get_mpz_t(), c.get_num_mpz_t());
        }
    CHECK(common == 1);
    CHECK(six->area(0) == frac(14272, 10395));  // the notes: the four-point scheme at 1/16
    // The linear scheme's square (four-point at 0) is the square: 1 = 3 / 3.
    const auto four = sm::moments_in_tension("four-point", unit_square, 0);
    REQUIRE(four);
    CHECK(four->area(0) == 1);
    // Constant functions print without a denominator.
    sm::rational_function constant;
    constant.numerator = {frac(-5, 1)};
    CHECK(constant.to_string() == "-5");
    CHECK(sm::rational_function{}.to_string() == "0");
}

TEST_CASE("tension_function: what it cannot do is an error, not an answer") {
    const auto unknown = sm::moments_in_tension("chaikin", unit_square, 0);
    CHECK(!unknown);
    CHECK(unknown.status() == sm::status::no_scheme);
    CHECK(unknown.message() == "unknown family \"chaikin\"");
    // The dual C2 four-point area has degrees 8 and 6: a bound of 10 is not enough.
    const auto bounded = sm::moments_in_tension("dual-c2-four-point", unit_square, 0, 10);
    CHECK(!bounded);
    CHECK(bounded.status() == sm::status::not_converged);
    CHECK(std::string(bounded.message()).find("at most 10 fits the area under dual-c2-four-point") != std::string::npos);
    const std::vector<qpoint> none;
    const auto empty = sm::moments_in_tension("four-point", none, 0);
    CHECK(!empty);
    CHECK(empty.status() == sm::status::no_points);
    CHECK(std::string(empty.message()).find(sm::describe(sm::status::no_points)) != std::string::npos);
}

TEST_CASE("tension_function: every family's area and first moments are found, for the square and the whale") {
    // (How long it takes: the benchmark rows moments_in_tension/family:*.) The six-point whale
    // takes tens of seconds and is left to the benchmark.
    for (const auto& family : sm::scheme_families()) {
        for (const auto* curve : {&unit_square, &whale}) {
            if (family.name == "six-point" && curve == &whale) continue;
            INFO(family.name << (curve == &whale ? ", whale" : ", unit square"));
            const auto r = sm::moments_in_tension(family.name, *curve, 1);
            REQUIRE(r);
            // At the default tension the functions give the moments of the scheme solved there.
            const mpq_class w = *sm::parse_rational(family.tension);
            const auto s = sm::solve_scheme(sm::family_mask(family.name, w), 1);
            REQUIRE(s);
            const auto m = sm::moments<1>(*s, *curve);
            REQUIRE(m);
            CHECK(r->area(w) == (*m)(0, 0));
            CHECK(r->m10(w) == (*m)(1, 0));
            CHECK(r->m01(w) == (*m)(0, 1));
        }
    }
}
