// SPDX-License-Identifier: MIT
// parse_edit_options: the options of `submoments edit`, their defaults and the one-line
// messages for what does not fit.
#include "edit/edit_command.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using submoments_cli::edit_options;
using submoments_cli::parse_edit_options;

namespace {

bool parse(std::vector<std::string> args, edit_options& o, std::string& error) {
    args.insert(args.begin(), "edit");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return parse_edit_options(static_cast<int>(argv.size()), argv.data(), o, error);
}

std::string error_for(std::vector<std::string> args) {
    edit_options o;
    std::string error;
    CHECK_FALSE(parse(std::move(args), o, error));
    CHECK(error.find('\n') == std::string::npos);
    return error;
}

}  // namespace

TEST_CASE("parse_edit_options: a drag, and the defaults") {
    edit_options o;
    std::string error;
    REQUIRE(parse({"--drag", "3:0.6,1/3"}, o, error));
    REQUIRE(o.drags.size() == 1);
    CHECK(o.drags[0].index == 3);
    CHECK(o.drags[0].x == mpq_class(3, 5));
    CHECK(o.drags[0].y == mpq_class(1, 3));
    CHECK(o.drags[0].text == "3:0.6,1/3");
    CHECK(o.keep_area);
    CHECK(o.keep_centroid);
    CHECK(o.keep_second_moments);
    CHECK(o.scheme == "cubic-bspline");
    CHECK(o.file.empty());  // the paper's whale
    CHECK_FALSE(o.json);
    CHECK(o.svg.empty());
}

TEST_CASE("parse_edit_options: what is given replaces the defaults") {
    edit_options o;
    std::string error;
    REQUIRE(parse({"--drag=007:-1,2", "--drag", "0: 1 , 2 ", "--keep", "centroid,area,centroid", "--scheme",
                   "four-point", "--json", "--svg", "e.svg", "--", "-"},
                  o, error));
    REQUIRE(o.drags.size() == 2);
    CHECK(o.drags[0].index == 7);  // leading zeros are still a whole number
    CHECK(o.drags[1].index == 0);
    CHECK(o.drags[1].x == 1);
    CHECK(o.keep_area);
    CHECK(o.keep_centroid);
    CHECK_FALSE(o.keep_second_moments);
    CHECK(o.scheme == "four-point");
    CHECK(o.json);
    CHECK(o.svg == "e.svg");
    CHECK(o.file == "-");
}

TEST_CASE("parse_edit_options: one-line messages for what does not fit") {
    CHECK(error_for({}) == "edit needs at least one --drag K:X,Y (control point K, counted from 0, moved to X,Y)");
    CHECK(error_for({"--drag", "x:1,1"}) ==
          "--drag \"x:1,1\": the point number \"x\" is not a whole number (K:X,Y, K counted from 0)");
    CHECK(error_for({"--drag", "-1:1,1"}).find("the point number \"-1\" is not a whole number") != std::string::npos);
    CHECK(error_for({"--drag", "1234567890:1,1"}) ==
          "--drag \"1234567890:1,1\": the point number \"1234567890\" is too large");
    CHECK(error_for({"--drag", "1:1"}) ==
          "--drag expects K:X,Y (K the number of a control point, counted from 0), got \"1:1\"");
    CHECK(error_for({"--drag", "1:1e400,0"}).find("too large for double precision") != std::string::npos);
    CHECK(error_for({"--drag", "1:1,2", "--drag", "01:2,3"}) ==
          "--drag: point 1 is dragged twice (\"1:1,2\" and \"01:2,3\")");
    CHECK(error_for({"--drag", "1:1,2", "--keep", "area,shape"}) ==
          "--keep: unknown \"shape\"; the words are area, centroid, second-moments");
    CHECK(error_for({"--drag", "1:1,2", "--keep", ""}).find("--keep expects words separated by commas") == 0);
    CHECK(error_for({"--drag", "1:1,2", "--scheme", "all"}).find("edit: unknown scheme \"all\"") == 0);
    CHECK(error_for({"--drag", "1:1,2", "--json=yes"}) == "--json takes no value");
    CHECK(error_for({"--drag", "1:1,2", "a.txt", "b.txt"}) == "more than one input file: \"a.txt\" and \"b.txt\"");
    // An empty FILE is not "none given" (the paper's whale).
    const std::string empty_file = "an empty FILE argument: give a point file, or - for standard input";
    CHECK(error_for({"--drag", "1:1,2", ""}) == empty_file);
    CHECK(error_for({"--drag", "1:1,2", "--", ""}) == empty_file);
}
