// SPDX-License-Identifier: MIT
#include "trace/trace_command.hpp"

#include "common/command_status.hpp"
#include "common/number.hpp"
#include "common/output_file.hpp"
#include "common/points.hpp"
#include "trace/trace.hpp"
#include "trace/trace_options.hpp"
#include "trace/trace_output.hpp"
#include "trace/trace_svg.hpp"
#include "trace/tension_samples.hpp"

#include <submoments/tension_function.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace submoments_cli {
namespace {

// The curve of the paper's figures.
const char* const paper_whale = "0 0\n2 0\n2 1\n1/3 1/4\n0 1\n";

// The samples, then the exhibits merged in by tension (a sample first where they coincide).
std::vector<traced_tension> tensions_of(const trace_options& o) {
    std::vector<traced_tension> tensions;
    const auto add = [&](const mpq_class& w, bool exhibit) {
        tensions.emplace_back();
        tensions.back().tension = w;
        tensions.back().exhibit = exhibit;
    };
    for (const auto& w : sample_tensions(o.range.low, o.range.high, o.samples)) add(w, false);
    for (const auto& w : o.exhibits) add(w, true);
    std::stable_sort(tensions.begin(), tensions.end(),
                     [](const traced_tension& a, const traced_tension& b) { return a.tension < b.tension; });
    for (auto& t : tensions) t.valid = o.valid.contains(t.tension);
    return tensions;
}

// One line about the tensions without a scheme; "" when every tension has one.
std::string skipped_message(const trace_options& o, const std::vector<traced_tension>& tensions) {
    constexpr std::size_t most_named = 8;
    std::size_t count = 0;
    std::string named;
    const traced_tension* first = nullptr;
    for (const auto& t : tensions) {
        if (t.no_scheme.empty()) continue;
        if (!first) first = &t;
        if (count++ < most_named) named += (named.empty() ? "" : ", ") + t.tension.get_str();
    }
    if (count == 0) return "";
    if (count > most_named) named += " and " + std::to_string(count - most_named) + " more";
    const std::string why = " (at " + first->tension.get_str() + ": " + first->no_scheme + ")";
    if (count == tensions.size())
        return "trace: the algebra gives no scheme of " + o.family + " at any of the " +
               std::to_string(tensions.size()) + " tensions" + why;
    return "trace: skipped " + std::to_string(count) + " of " + std::to_string(tensions.size()) +
           " tensions, where the algebra gives no scheme of " + o.family + ": w = " + named + why;
}

}  // namespace

int trace_command(int argc, char** argv) {
    trace_options o;
    std::string error;
    if (!parse_trace_options(argc, argv, o, error)) {
        complain(error);
        return exit_bad_input;
    }
    if (o.help) return print_output(trace_usage());

    point_list input;
    if (o.file.empty() ? !parse_points(paper_whale, input, error) : !read_points(o.file, input, error)) {
        complain(error);
        return exit_bad_input;
    }
    const std::string source = !o.file.empty() && o.file != "-" ? o.file + ", " : "";
    // The library would take several curves, but the trace follows and draws one.
    if (input.curve_sizes.size() > 1) {
        complain(source + "trace follows one curve, and the input has " + std::to_string(input.curve_sizes.size()) +
                 " curves (separated by \"" + std::string(curve_separator) + "\" lines)");
        return exit_bad_input;
    }

    if (o.symbolic) {
        const auto f = submoments::moments_in_tension(o.family, input.points, 1);
        if (!f) {
            complain("trace --symbolic: " + std::string(f.message()));
            return exit_bad_input;
        }
        const std::size_t n = input.points.size();
        return print_output(o.json ? symbolic_json(o, n, *f) : symbolic_text(o, n, *f));
    }

    // The samples are evaluated in double, also in exact mode.
    std::vector<std::array<double, 2>> doubles;
    std::string too_large;
    if (!points_in_double(input, doubles, too_large)) {
        complain(source + too_large + ", which the trace's samples use");
        return exit_bad_input;
    }

    std::vector<traced_tension> tensions = tensions_of(o);
    trace({o.family, o.exact, !o.svg.empty()}, input.points, doubles, tensions);
    for (const auto& t : tensions)
        if (t.overflow) {
            complain("trace: the moments of " + o.family + " at w = " + t.tension.get_str() +
                     " overflow double precision");
            return exit_bad_input;
        }
    const std::string skipped = skipped_message(o, tensions);
    const bool none_left =
        std::all_of(tensions.begin(), tensions.end(), [](const traced_tension& t) { return !t.no_scheme.empty(); });
    if (none_left) {
        complain(skipped);
        return exit_bad_input;
    }

    if (!o.svg.empty()) {
        const std::string title = (o.file.empty() ? std::string("the paper's whale")
                                   : o.file == "-" ? std::string("standard input")
                                                   : o.file.substr(o.file.find_last_of('/') + 1)) +
                                  " under " + o.family;
        if (!write_file(o.svg, trace_picture(title, o, doubles, tensions), error)) {
            complain(error);
            return exit_bad_input;
        }
    }
    if (!skipped.empty()) complain(skipped);
    return print_output(o.json ? trace_json(o, tensions) : trace_text(o, input.points.size(), tensions));
}

}  // namespace submoments_cli
