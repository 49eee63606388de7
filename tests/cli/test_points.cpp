// parse_points: the point-file format and its one-line error messages.
#include "points.hpp"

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
