// SPDX-License-Identifier: MIT
// argument_reader: how the command and its subcommands split their words into options, their
// values and the point file.
#include "common/arguments.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

using submoments_cli::argument_reader;

namespace {

/// The options read, each as "NAME" or "NAME=VALUE" (value() asked for the names in
/// `with_value`), then "file:NAME" when a file was given, or "error:MESSAGE".
std::vector<std::string> read(std::vector<std::string> words, const std::vector<std::string>& with_value = {}) {
    words.insert(words.begin(), "submoments");
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argument_reader args(static_cast<int>(argv.size()), argv.data());
    std::vector<std::string> seen;
    std::string error;
    while (args.next(error)) {
        bool wants_value = false;
        for (const auto& name : with_value) wants_value = wants_value || name == args.option();
        std::string value;
        if (wants_value ? !args.value(value, error) : !args.no_value(error)) break;
        seen.push_back(args.option() + (wants_value ? "=" + value : ""));
    }
    if (!error.empty()) seen.push_back("error:" + error);
    else if (args.file_given()) seen.push_back("file:" + args.file());
    return seen;
}

using words = std::vector<std::string>;

}  // namespace

TEST_CASE("argument_reader: values after '=' or as the next word, flags, the file anywhere") {
    CHECK(read({"--scheme", "chaikin", "f.txt", "--json"}, {"--scheme"}) == words{"--scheme=chaikin", "--json", "file:f.txt"});
    CHECK(read({"--scheme=chaikin", "-h"}, {"--scheme"}) == words{"--scheme=chaikin", "-h"});
    // A value may start with '-' (a negative tension) and may be empty after '='.
    CHECK(read({"--tension", "-1/16"}, {"--tension"}) == words{"--tension=-1/16"});
    CHECK(read({"--svg="}, {"--svg"}) == words{"--svg="});
    CHECK(read({"-"}) == words{"file:-"});
    CHECK(read({}).empty());
}

TEST_CASE("argument_reader: after -- every word is the file") {
    CHECK(read({"--json", "--", "--odd-name.txt"}) == words{"--json", "file:--odd-name.txt"});
    CHECK(read({"--", "--"}) == words{"file:--"});
}

TEST_CASE("argument_reader: one-line messages") {
    CHECK(read({"--scheme"}, {"--scheme"}) == words{"error:--scheme needs a value"});
    CHECK(read({"--json=yes"}) == words{"error:--json takes no value"});
    CHECK(read({"a.txt", "b.txt"}) == words{"error:more than one input file: \"a.txt\" and \"b.txt\""});
    CHECK(read({""}) == words{"error:an empty FILE argument: give a point file, or - for standard input"});
}

TEST_CASE("argument_reader: a file name as an option's value") {
    std::vector<std::string> words = {"submoments", "--svg=", "--svg", "out.svg"};
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argument_reader args(static_cast<int>(argv.size()), argv.data());
    std::string error, name = "unchanged";
    REQUIRE(args.next(error));
    CHECK_FALSE(args.file_name(name, error));
    CHECK(error == "--svg needs a file name");
    CHECK(name == "unchanged");
    error.clear();
    REQUIRE(args.next(error));
    CHECK(args.file_name(name, error));
    CHECK(name == "out.svg");
}
