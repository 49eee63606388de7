// SPDX-License-Identifier: MIT
// parse_points: the point-file format and its one-line error messages.
#include "common/points.hpp"

#include <catch2/catch.hpp>

#include <string>

using submoments_cli::parse_points;
using submoments_cli::point_list;

namespace {

std::string error_for(const std::string& text) {
    point_list points;
    std::string error;
    INFO(text);
    CHECK_FALSE(parse_points(text, points, error));
    return error;
}

}  // namespace

TEST_CASE("parse_points: separators, comments, blank lines, line numbers") {
    point_list p;
    std::string error;
    const std::string text = "# the whale\n\n0 0\n2,0\n  2 ,\t1  \r\n1/3, 1/4\n   # indented comment\n0\t1";
    REQUIRE(parse_points(text, p, error));
    REQUIRE(p.points.size() == 5);
    CHECK(p.points[3][0] == mpq_class(1, 3));
    CHECK(p.points[3][1] == mpq_class(1, 4));
    CHECK(p.points[4][1] == 1);
    CHECK(p.lines == std::vector<long>{3, 4, 5, 6, 8});
}

TEST_CASE("parse_points: messages name the line and what is wrong") {
    CHECK(error_for("0 0\n\n1.5 x\n") == "line 3: expected two numbers, got \"1.5 x\" (\"x\" is not a number)");
    CHECK(error_for("0 0\n1.5\n") == "line 2: expected two numbers, got one: \"1.5\"");
    CHECK(error_for("1 2 3\n") == "line 1: expected two numbers, got three: \"1 2 3\"");
    CHECK(error_for("1 2 3 4 5\n") == "line 1: expected two numbers, got 5 fields: \"1 2 3 4 5\"");
    CHECK(error_for("1,,2\n") == "line 1: expected two numbers, got \"1,,2\"");
    CHECK(error_for("1, 2,\n") == "line 1: expected two numbers, got \"1, 2,\"");
    CHECK(error_for(",1 2\n") == "line 1: expected two numbers, got \",1 2\"");
    CHECK(error_for("1/0 2\n") == "line 1: \"1/0\" divides by zero");
    CHECK(error_for("# c\n0 inf\n") == "line 2: non-finite value \"inf\"");
    CHECK(error_for("NaN 0\n") == "line 1: non-finite value \"NaN\"");
    CHECK(error_for("1e20000 0\n") == "line 1: \"1e20000\" has an exponent beyond +-10000");
    CHECK(error_for("") == "no points: the input is empty");
    CHECK(error_for("# nothing\n\n") == "no points: all 2 lines are blank or comments");
    CHECK(error_for("1 \x01\n").find("\"?\" is not a number") != std::string::npos);
    const std::string long_line = "0 " + std::string(100, 'x');
    CHECK(error_for(long_line).find("...\"") != std::string::npos);
}

TEST_CASE("parse_points: a UTF-8 byte-order mark is skipped at the start only") {
    point_list p;
    std::string error;
    REQUIRE(parse_points("\xEF\xBB\xBF" "0 0\n1 0\n0 1\n", p, error));
    CHECK(p.points.size() == 3);
    CHECK(p.lines == std::vector<long>{1, 2, 3});
    REQUIRE(parse_points("\xEF\xBB\xBF# comment\n0 0\n", p, error));
    CHECK(p.lines == std::vector<long>{2});
    CHECK(error_for("\xEF\xBB\xBF").find("no points: the input is empty") == 0);
    CHECK(error_for("0 0\n\xEF\xBB\xBF" "1 0\n").find("line 2: expected two numbers") == 0);
    CHECK(error_for("\xEF\xBB\xBF\xEF\xBB\xBF" "0 0\n").find("line 1: expected two numbers") == 0);
}

TEST_CASE("parse_points: a line holding only --- separates curves") {
    point_list p;
    std::string error;
    const std::string text = "# outer\n0 0\n4 0\n4 4\n0 4\n  ---\t\n1 1\n1 2\n\n2 2\n2 1\r\n---\r\n5 5\n";
    REQUIRE(parse_points(text, p, error));
    CHECK(p.curve_sizes == std::vector<std::size_t>{4, 4, 1});
    CHECK(p.lines == std::vector<long>{2, 3, 4, 5, 7, 8, 10, 11, 13});
    REQUIRE(p.points.size() == 9);
    CHECK(p.points[4][0] == 1);
    CHECK(p.points[4][1] == 1);
    CHECK(p.points[8][0] == 5);
    // Without a separator, one curve of every point; the sizes of an earlier parse are gone.
    REQUIRE(parse_points("0 0\n1 0\n0 1\n", p, error));
    CHECK(p.curve_sizes == std::vector<std::size_t>{3});
    // A curve of one point is a curve.
    REQUIRE(parse_points("0 0\n---\n1 1\n2 1\n", p, error));
    CHECK(p.curve_sizes == std::vector<std::size_t>{1, 2});
    CHECK(p.lines == std::vector<long>{1, 3, 4});
}

TEST_CASE("parse_points: a separator before the first point, after the last or after another") {
    const std::string before = "\"---\" before the first point (a separator goes between two curves)";
    const std::string after = "\"---\" after the last point (a separator goes between two curves)";
    CHECK(error_for("---\n0 0\n1 0\n") == "line 1: " + before);
    CHECK(error_for("---") == "line 1: " + before);
    CHECK(error_for("# c\n\n  ---\n---\n0 0\n") == "line 3: " + before);
    CHECK(error_for("0 0\n---\n\n# c\n---\n1 1\n") ==
          "line 5: \"---\" with no point since the one on line 2 (a curve needs at least one point)");
    CHECK(error_for("0 0\n1 1\n---\n# c\n\n") == "line 3: " + after);
    CHECK(error_for("0 0\n1 1\n---") == "line 3: " + after);
    CHECK(error_for("0 0\n---\n1 1\n---\n") == "line 4: " + after);
    // Only the line "---" separates.
    CHECK(error_for("0 0\n----\n1 1\n") == "line 2: expected two numbers, got one: \"----\"");
    CHECK(error_for("0 0\n--- # hole\n1 1\n") == "line 2: expected two numbers, got three: \"--- # hole\"");
}
