// SPDX-License-Identifier: MIT
#include "trace/trace_options.hpp"

#include "common/arguments.hpp"
#include "trace/family_figures.hpp"
#include "common/option_values.hpp"
#include "common/points.hpp"
#include "common/usage_text.hpp"

#include <submoments/masks.hpp>

#include <algorithm>

namespace submoments_cli {
namespace {

// The family's tables hold exact rationals, so parse_rational cannot fail on them.
mpq_class rational(std::string_view text) { return *submoments::parse_rational(text); }

tension_range range_of(const tension_interval& i) {
    return {rational(i.low), rational(i.high), i.low_included, i.high_included};
}

// "--range LO,HI": two numbers, LO < HI (or LO <= HI when `equal_ends` is allowed).
bool parse_pair(const std::string& option, const std::string& value, bool equal_ends, tension_range& r,
                std::string& error) {
    std::vector<mpq_class> ends;
    if (!parse_option_numbers(option, value, ends, error)) return false;
    if (ends.size() != 2 || ends[0] > ends[1] || (!equal_ends && ends[0] == ends[1])) {
        error = option + " expects two numbers LO,HI with LO " + (equal_ends ? "<=" : "<") + " HI, got " +
                quoted(value);
        return false;
    }
    r.low = ends[0];
    r.high = ends[1];
    return true;
}

bool parse_count(const std::string& text, int& n) {
    if (text.empty() || text.size() > 6) return false;
    n = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return false;
        n = n * 10 + (c - '0');
    }
    return n <= most_samples;
}

}  // namespace

std::string tension_range::text(std::string_view variable) const {
    return low.get_str() + (low_included ? " <= " : " < ") + std::string(variable) +
           (high_included ? " <= " : " < ") + high.get_str();
}

bool parse_trace_options(int argc, char** argv, trace_options& o, std::string& error) {
    bool range_given = false, valid_given = false, exhibits_given = false, samples_given = false;
    argument_reader args(argc, argv);
    std::string value;
    while (args.next(error)) {
        const std::string& arg = args.option();
        if (arg == "--scheme") {
            if (!args.value(value, error)) return false;
            if (!submoments::find_family(value)) {
                error = "trace: unknown family " + quoted(value) + "; the families are " + family_names();
                return false;
            }
            o.family = value;
        } else if (arg == "--range") {
            if (!args.value(value, error) || !parse_pair("--range", value, false, o.range, error)) return false;
            range_given = true;
        } else if (arg == "--valid") {
            if (!args.value(value, error) || !parse_pair("--valid", value, true, o.valid, error)) return false;
            o.valid.low_included = o.valid.high_included = true;
            valid_given = true;
        } else if (arg == "--exhibits") {
            if (!args.value(value, error)) return false;
            o.exhibits.clear();
            if (value != "none" && !parse_option_numbers("--exhibits", value, o.exhibits, error)) return false;
            exhibits_given = true;
        } else if (arg == "--samples") {
            if (!args.value(value, error)) return false;
            if (!parse_count(value, o.samples)) {
                error = "--samples expects a whole number from 0 to " + std::to_string(most_samples) + ", got " +
                        quoted(value);
                return false;
            }
            samples_given = true;
        } else if (arg == "--svg") {
            if (!args.file_name(o.svg, error)) return false;
        } else if (arg == "--exact") {
            if (!args.no_value(error)) return false;
            o.exact = true;
        } else if (arg == "--json") {
            if (!args.no_value(error)) return false;
            o.json = true;
        } else if (arg == "--symbolic") {
            if (!args.no_value(error)) return false;
            o.symbolic = true;
        } else if (arg == "--help" || arg == "-h") {
            o.help = true;
        } else {
            error = "unknown option " + quoted(arg) + " for trace (see submoments trace --help)";
            return false;
        }
    }
    if (!error.empty()) return false;
    if (args.file_given()) o.file = args.file();
    if (o.help) return true;
    if (o.family.empty()) {
        error = "trace needs --scheme FAMILY; the families are " + family_names();
        return false;
    }
    if (o.symbolic && (range_given || valid_given || exhibits_given || samples_given || !o.svg.empty())) {
        error = "--symbolic gives the moments as functions of the tension and takes none of --range, --valid, "
                "--exhibits, --samples, --svg";
        return false;
    }
    const family_figure& f = *figure_of(o.family);
    if (!range_given) o.range = range_of(f.traced);
    o.range.low_included = o.range.high_included = false;
    if (!valid_given) o.valid = range_of(f.valid);
    if (!exhibits_given)
        for (std::string_view w : f.exhibits) o.exhibits.push_back(rational(w));
    std::sort(o.exhibits.begin(), o.exhibits.end());
    if (!o.symbolic && o.samples == 0 && o.exhibits.empty()) {
        error = "nothing to trace: --samples 0 and no exhibits";
        return false;
    }
    return true;
}

std::string trace_usage() {
    std::string defaults;
    for (const auto& family : submoments::scheme_families()) {
        const family_figure& f = *figure_of(family.name);
        std::string exhibits;
        for (std::string_view w : f.exhibits) exhibits += (exhibits.empty() ? "" : ",") + std::string(w);
        defaults += option_help(std::string(f.family), "--range " + std::string(f.traced.low) + "," +
                                                         std::string(f.traced.high) + ", valid " +
                                                         range_of(f.valid).text() + ", --exhibits " + exhibits);
    }
    return "usage: submoments trace --scheme FAMILY [--range LO,HI] [--samples N] [--exhibits W1,W2,..]\n"
           "                        [--valid A,B] [--exact] [--json] [--svg FILE] [FILE]\n"
           "       submoments trace --scheme FAMILY --symbolic [--json] [FILE]\n"
           "\n"
           "How the area and the centroid of the curve in FILE (the paper's whale\n"
           "(0,0),(2,0),(2,1),(1/3,1/4),(0,1) when none is given; \"-\" is standard input)\n"
           "move as the tension w of a family of schemes changes. Each tension is solved\n"
           "when the command runs, to degree 1; a tension at which the algebra gives no\n"
           "scheme is skipped, and said so on standard error. FILE holds one curve: a file\n"
           "of several (separated by --- lines) is refused.\n"
           "\n" +
           option_help("--scheme FAMILY", "one of " + family_names()) +
           option_help("--range LO,HI", "the tensions traced, LO < w < HI (default: the family's, below)") +
           option_help("--samples N", "N tensions strictly inside the range (default 200): near equally spaced, "
                                      "each the fraction with the smallest denominator within half a step") +
           option_help("--exhibits LIST", "tensions evaluated besides, marked, and drawn as their own curves in "
                                          "the picture (default: the family's; none for none)") +
           option_help("--valid A,B", "A <= w <= B is drawn thick and is \"valid\" in the JSON (default: where "
                                      "the family is known to be smooth)") +
           option_help("--exact", "the exhibits in exact rational arithmetic (the samples stay double)") +
           option_help("--json", "one JSON object per tension and line: \"tension\" (an exact fraction), "
                                 "\"exhibit\", \"valid\", \"area\", \"centroid\"") +
           option_help("--svg FILE", "draw the centroid's path, thick where valid, with the exhibits' curves") +
           option_help("--symbolic", "instead: the area, m10 and m01 as exact rational functions of w") +
           "\n"
           "The families' defaults (the paper's figures; six-point has none there):\n" +
           defaults +
           "\n"
           "Exit status: 0 on success; 2 for bad options or input (an --svg FILE that cannot be\n"
           "written too), or when no tension of the range has a scheme, with a one-line message\n"
           "on standard error and nothing on standard output; 1 when standard output cannot be\n"
           "written.\n";
}

}  // namespace submoments_cli
