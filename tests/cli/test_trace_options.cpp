// SPDX-License-Identifier: MIT
// parse_trace_options: the options of `submoments trace`, the families' defaults (the paper's
// figures) and the messages for what does not fit.
#include "trace/trace_options.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using submoments_cli::parse_trace_options;
using submoments_cli::trace_options;

namespace {

mpq_class fraction(long a, long b) {
    mpq_class q(a, b);
    q.canonicalize();
    return q;
}

bool parse(std::vector<std::string> args, trace_options& o, std::string& error) {
    args.insert(args.begin(), "trace");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return parse_trace_options(static_cast<int>(argv.size()), argv.data(), o, error);
}

std::string error_for(std::vector<std::string> args) {
    trace_options o;
    std::string error;
    CHECK_FALSE(parse(std::move(args), o, error));
    return error;
}

}  // namespace

TEST_CASE("parse_trace_options: a family's defaults are the paper's figure") {
    trace_options o;
    std::string error;
    REQUIRE(parse({"--scheme", "four-point"}, o, error));
    CHECK(o.family == "four-point");
    CHECK(o.range.low == fraction(-5, 8));
    CHECK(o.range.high == fraction(19, 40));
    CHECK_FALSE(o.range.contains(fraction(-5, 8)));
    CHECK(o.valid.contains(0));
    CHECK_FALSE(o.valid.contains(fraction(30139, 156380)));
    CHECK(o.valid.text() == "0 <= w < 30139/156380");
    CHECK(o.exhibits == std::vector<mpq_class>{fraction(-1, 6), fraction(1, 32), fraction(1, 8), fraction(1, 3)});
    CHECK(o.samples == 200);
    CHECK(o.file.empty());  // the paper's whale

    trace_options d;
    REQUIRE(parse({"--scheme", "dual-c2-four-point"}, d, error));
    CHECK_FALSE(d.valid.contains(0));
    CHECK(d.valid.contains(fraction(1, 48)));
    CHECK(d.range.text() == "-3/64 < w < 1/8");
}

TEST_CASE("parse_trace_options: what is given replaces the defaults") {
    trace_options o;
    std::string error;
    REQUIRE(parse({"--scheme=six-point", "--range", "-0.01,1/20", "--samples", "17", "--exhibits", "1/48,0",
                   "--valid", "0,0", "--exact", "--json", "--svg", "t.svg", "curve.txt"},
                  o, error));
    CHECK(o.range.low == fraction(-1, 100));
    CHECK(o.range.high == fraction(1, 20));
    CHECK(o.samples == 17);
    CHECK(o.exhibits == std::vector<mpq_class>{0, fraction(1, 48)});  // sorted
    CHECK(o.valid.contains(0));  // --valid is closed
    CHECK(o.exact);
    CHECK(o.json);
    CHECK(o.svg == "t.svg");
    CHECK(o.file == "curve.txt");

    trace_options none;
    REQUIRE(parse({"--scheme", "four-point", "--exhibits", "none", "-"}, none, error));
    CHECK(none.exhibits.empty());
    CHECK(none.file == "-");

    trace_options symbolic;
    REQUIRE(parse({"--scheme", "four-point", "--symbolic", "--json"}, symbolic, error));
    CHECK(symbolic.symbolic);
}

TEST_CASE("parse_trace_options: one-line messages for what does not fit") {
    CHECK(error_for({}) == "trace needs --scheme FAMILY; the families are dual-three-point, four-point, "
                           "dual-c2-four-point, six-point");
    CHECK(error_for({"--scheme", "chaikin"}).find("trace: unknown family \"chaikin\"") == 0);
    CHECK(error_for({"--scheme", "four-point", "--range", "1/2,1/4"}) ==
          "--range expects two numbers LO,HI with LO < HI, got \"1/2,1/4\"");
    CHECK(error_for({"--scheme", "four-point", "--range", "1,1"}).find("LO < HI") != std::string::npos);
    CHECK(error_for({"--scheme", "four-point", "--range", "1"}).find("two numbers") != std::string::npos);
    CHECK(error_for({"--scheme", "four-point", "--range", "0,x"}) == "--range: \"x\" is not a number "
                                                                      "(an integer, a decimal or a fraction)");
    CHECK(error_for({"--scheme", "four-point", "--valid", "1,0"}).find("LO <= HI") != std::string::npos);
    CHECK(error_for({"--scheme", "four-point", "--samples", "-3"}) ==
          "--samples expects a whole number from 0 to 100000, got \"-3\"");
    CHECK(error_for({"--scheme", "four-point", "--samples", "100001"}).find("from 0 to 100000") != std::string::npos);
    CHECK(error_for({"--scheme", "four-point", "--samples", "0", "--exhibits", "none"}) ==
          "nothing to trace: --samples 0 and no exhibits");
    CHECK(error_for({"--scheme", "four-point", "--symbolic", "--range", "0,1"}).find("--symbolic") == 0);
    CHECK(error_for({"--scheme", "four-point", "--svg"}) == "--svg needs a value");
    CHECK(error_for({"--scheme", "four-point", "--json=yes"}) == "--json takes no value");
    CHECK(error_for({"--scheme", "four-point", "--tension", "1/8"}) ==
          "unknown option \"--tension\" for trace (see submoments trace --help)");
    CHECK(error_for({"--scheme", "four-point", "a.txt", "b.txt"}) == "more than one input file: \"a.txt\" and \"b.txt\"");
    // An empty FILE is not "none given" (the paper's whale).
    const std::string empty_file = "an empty FILE argument: give a point file, or - for standard input";
    CHECK(error_for({"--scheme", "four-point", ""}) == empty_file);
    CHECK(error_for({"--scheme", "four-point", "--", ""}) == empty_file);
}
