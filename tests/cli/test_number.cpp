// SPDX-License-Identifier: MIT
// parse_number reads integers, decimals and fractions exactly; to_double rounds once.
#include "common/number.hpp"

#include "support/fp_traps.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

using submoments_cli::number_error;
using submoments_cli::parse_number;
using submoments_cli::to_double;

namespace {

mpq_class value_of(const char* text) {
    const auto r = parse_number(text);
    INFO(text);
    REQUIRE(r.error == number_error::none);
    return r.value;
}

number_error error_of(const char* text) { return parse_number(text).error; }

}  // namespace

TEST_CASE("parse_number: integers, decimals and fractions are exact") {
    CHECK(value_of("0") == 0);
    CHECK(value_of("-0") == 0);
    CHECK(value_of("+7") == 7);
    CHECK(value_of("123456789012345678901234567890") == mpq_class("123456789012345678901234567890"));
    CHECK(value_of("0.1") == mpq_class(1, 10));
    CHECK(value_of("-0.25") == mpq_class(-1, 4));
    CHECK(value_of("1e-3") == mpq_class(1, 1000));
    CHECK(value_of("-1.5E+2") == -150);
    CHECK(value_of(".5") == mpq_class(1, 2));
    CHECK(value_of("5.") == 5);
    CHECK(value_of("1/3") == mpq_class(1, 3));
    CHECK(value_of("-21/110") == mpq_class(-21, 110));
    CHECK(value_of("6/4") == mpq_class(3, 2));  // canonical
    CHECK(value_of("1e10000") > 0);
}

TEST_CASE("parse_number: what is not a number") {
    for (const char* text : {"", "-", "+", ".", "-.", "e5", "1e", "1e+", "1/", "/2", "1/-2", "1/2/3",
                             "1.5/2", "0x10", "1,5", "1_000", " 1", "1 ", "1.2.3", "--1", "+-1",
                             "x", "infinite", "1e5.5", "1e99999x"}) {
        INFO('"' << text << '"');
        CHECK(error_of(text) == number_error::malformed);
    }
    CHECK(error_of("1/0") == number_error::zero_denominator);
    CHECK(error_of("-3/000") == number_error::zero_denominator);
    for (const char* text : {"inf", "-inf", "+INF", "Infinity", "nan", "-NaN"}) {
        INFO(text);
        CHECK(error_of(text) == number_error::non_finite);
    }
    CHECK(error_of("1e10001") == number_error::huge_exponent);
    CHECK(error_of("1e-99999") == number_error::huge_exponent);
}

TEST_CASE("to_double: decimals round like strtod") {
    submoments_test::fp_traps_off traps_off;  // strtod may raise overflow on the edge cases
    std::mt19937_64 random(20140601);
    std::vector<std::string> texts = {
        "0.1", "0.3", "1e23", "9007199254740993", "2.2250738585072011e-308", "2.2250738585072014e-308",
        "4.9406564584124654e-324", "2.4703282292062327e-324", "2.4703282292062328e-324", "1e-400",
        "1.7976931348623157e308", "1.7976931348623158e308", "1.7976931348623159e308", "1e309",
        "-123.456e-7", "0.000000000000000000000000000000000000001"};
    for (int i = 0; i < 2000; ++i) {
        std::uniform_int_distribution<int> digits(1, 25), exponent(-330, 310);
        std::string s = std::to_string(random() % 10);
        const int n = digits(random);
        s += '.';
        for (int k = 0; k < n; ++k) s += static_cast<char>('0' + random() % 10);
        s += 'e' + std::to_string(exponent(random));
        texts.push_back(s);
    }
    for (const auto& text : texts) {
        INFO(text);
        const double expected = std::strtod(text.c_str(), nullptr);
        const double got = to_double(value_of(text.c_str()));
        CHECK(std::memcmp(&expected, &got, sizeof got) == 0);
    }
}

TEST_CASE("to_double: fractions are rounded once") {
    std::mt19937_64 random(7);
    for (int i = 0; i < 2000; ++i) {
        // numerator and denominator exact in double, so the IEEE quotient is the nearest double
        const std::int64_t a = static_cast<std::int64_t>(random() >> 11) - (std::int64_t(1) << 52);
        const std::int64_t b = static_cast<std::int64_t>(random() >> (11 + random() % 50)) + 1;
        const mpq_class q(mpz_class(std::to_string(a)), mpz_class(std::to_string(b)));
        INFO(a << "/" << b);
        CHECK(to_double(q) == static_cast<double>(a) / static_cast<double>(b));
    }
    CHECK(to_double(mpq_class(1, 3)) == 1.0 / 3.0);
    CHECK(to_double(mpq_class(-21, 110)) == -21.0 / 110.0);
    // get_d truncates; to_double does not
    const mpq_class just_below_one(mpz_class("18446744073709551615"), mpz_class("18446744073709551616"));
    CHECK(to_double(just_below_one) == 1.0);
    CHECK(to_double(mpq_class(mpz_class(1) << 1100)) == std::numeric_limits<double>::infinity());
    CHECK(to_double(-mpq_class(mpz_class(1) << 1100)) == -std::numeric_limits<double>::infinity());
    CHECK(to_double(mpq_class(mpz_class(1), mpz_class(1) << 1100)) == 0.0);
}
