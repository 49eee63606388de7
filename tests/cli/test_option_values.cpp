// SPDX-License-Identifier: MIT
// parse_option_number(s): --tension and --mask read numbers as the point files do, and their
// messages name the option; the scheme and family names that --scheme takes.
#include "common/option_values.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using submoments_cli::parse_option_number;
using submoments_cli::parse_option_numbers;

namespace {

mpq_class fraction(long a, long b) {
    mpq_class q(a, b);
    q.canonicalize();
    return q;
}

std::string number_error_for(const char* text) {
    mpq_class value;
    std::string error;
    INFO(text);
    CHECK_FALSE(parse_option_number("--tension", text, value, error));
    return error;
}

std::string list_error_for(const char* text) {
    std::vector<mpq_class> values;
    std::string error;
    INFO(text);
    CHECK_FALSE(parse_option_numbers("--mask", text, values, error));
    return error;
}

}  // namespace

TEST_CASE("parse_option_number: integers, decimals (exactly) and fractions") {
    mpq_class value;
    std::string error;
    REQUIRE(parse_option_number("--tension", "1/10", value, error));
    CHECK(value == fraction(1, 10));
    REQUIRE(parse_option_number("--tension", "0.1", value, error));
    CHECK(value == fraction(1, 10));
    REQUIRE(parse_option_number("--tension", "-1/48", value, error));
    CHECK(value == fraction(-1, 48));
    REQUIRE(parse_option_number("--tension", " 6.25e-2 ", value, error));
    CHECK(value == fraction(1, 16));
    REQUIRE(parse_option_number("--tension", "0", value, error));
    CHECK(value == 0);
}

TEST_CASE("parse_option_number: messages") {
    CHECK(number_error_for("abc") == "--tension: \"abc\" is not a number (an integer, a decimal or a fraction)");
    CHECK(number_error_for("") == "--tension: \"\" is not a number (an integer, a decimal or a fraction)");
    CHECK(number_error_for("1/0") == "--tension: \"1/0\" divides by zero");
    CHECK(number_error_for("nan") == "--tension: non-finite value \"nan\"");
    CHECK(number_error_for("1e20000") == "--tension: \"1e20000\" has an exponent beyond +-10000");
}

TEST_CASE("parse_option_numbers: numbers separated by commas") {
    std::vector<mpq_class> values;
    std::string error;
    REQUIRE(parse_option_numbers("--mask", "1/4,3/4,3/4,1/4", values, error));
    CHECK(values == std::vector<mpq_class>{fraction(1, 4), fraction(3, 4), fraction(3, 4), fraction(1, 4)});
    REQUIRE(parse_option_numbers("--mask", " 0.25 , 0.75,0.75,\t0.25", values, error));
    CHECK(values == std::vector<mpq_class>{fraction(1, 4), fraction(3, 4), fraction(3, 4), fraction(1, 4)});
    REQUIRE(parse_option_numbers("--mask", "2", values, error));
    CHECK(values == std::vector<mpq_class>{2});
}

TEST_CASE("parse_option_numbers: messages") {
    const std::string separated = "--mask: expected numbers separated by commas, got ";
    CHECK(list_error_for("") == separated + "\"\"");
    CHECK(list_error_for("1,,2") == separated + "\"1,,2\"");
    CHECK(list_error_for(",1") == separated + "\",1\"");
    CHECK(list_error_for("1,2,") == separated + "\"1,2,\"");
    CHECK(list_error_for("1, ,2") == separated + "\"1, ,2\"");
    CHECK(list_error_for("1/4,x,1/4") == "--mask: \"x\" is not a number (an integer, a decimal or a fraction)");
    CHECK(list_error_for("1/4;3/4") == "--mask: \"1/4;3/4\" is not a number (an integer, a decimal or a fraction)");
    CHECK(list_error_for("1,1/0") == "--mask: \"1/0\" divides by zero");
}

TEST_CASE("scheme names: the built-in schemes in the registry's order, and the families") {
    using submoments_cli::builtin_scheme_names;
    using submoments_cli::family_names;
    using submoments_cli::is_builtin_scheme;
    CHECK(builtin_scheme_names() ==
          "linear, chaikin, cubic-bspline, dual-three-point, four-point, dual-c2-four-point, six-point");
    CHECK(family_names() == "dual-three-point, four-point, dual-c2-four-point, six-point");
    CHECK(is_builtin_scheme("linear"));
    CHECK(is_builtin_scheme("six-point"));
    CHECK_FALSE(is_builtin_scheme("all"));
    CHECK_FALSE(is_builtin_scheme("four"));
    CHECK_FALSE(is_builtin_scheme(""));
}
