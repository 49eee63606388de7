// SPDX-License-Identifier: MIT
// The command itself: the moments of a curve (or of the curves of one region) under the built-in
// schemes or one solved when it runs; its options, its table, JSON and picture.
#include "moments/moments_command.hpp"

#include "moments/analysis.hpp"
#include "common/command_status.hpp"
#include "common/arguments.hpp"
#include "common/number.hpp"
#include "common/option_values.hpp"
#include "common/output.hpp"
#include "common/output_file.hpp"
#include "common/points.hpp"
#include "moments/svg.hpp"
#include "common/usage_text.hpp"

#include <submoments/rational.hpp>
#include <submoments/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace {

using namespace submoments_cli;

struct options {
    std::string scheme = "all";
    bool scheme_given = false;
    std::string tension, mask;  // as written, for messages
    mpq_class tension_value;
    std::vector<mpq_class> mask_value;
    bool tension_given = false, mask_given = false;
    std::string name = "custom";
    bool name_given = false;
    int degree = 2;
    bool exact = false, json = false, help = false, version = false;
    std::string svg;
    bool extrude = false;  // --extrude Z0,Z1
    mpq_class z0, z1;
    std::string file = "-";
    bool file_given = false;
};

// The scheme is solved when the command runs: a family at another tension, or a mask.
bool run_time(const options& o) { return o.tension_given || o.mask_given; }

std::string scheme_names() { return builtin_scheme_names() + ", all"; }

// The scheme names come from the registry of built-in schemes and the list of families.
std::string usage() {
    std::string families;
    for (const auto& f : submoments::scheme_families())
        families += (families.empty() ? "" : ", ") + std::string(f.name) + " " + std::string(f.tension);
    return "usage: submoments [--scheme NAME|all] [--tension W] [--mask LIST [--name NAME]]\n"
           "                  [--degree D] [--exact] [--json] [--svg FILE] [--extrude Z0,Z1] [FILE]\n"
           "       submoments trace --scheme FAMILY ... (see submoments trace --help)\n"
           "       submoments edit --drag K:X,Y ... (see submoments edit --help)\n"
           "       submoments surface --scheme NAME FILE.obj (see submoments surface --help)\n"
           "\n"
           "Area, centroid and moments of the region enclosed by the closed subdivision curves\n"
           "whose control points are read from FILE (or standard input, also as \"-\").\n"
           "One point per line: two numbers separated by white space or a comma. A number is\n"
           "an integer, a decimal (-0.25, 1e-3) or a fraction (1/3). Blank lines and lines\n"
           "starting with # are skipped. Counter-clockwise curves have positive area.\n"
           "\n"
           "A line holding only --- ends one curve and starts the next. The region is that of\n"
           "all the curves together, each counted with its orientation, so that a clockwise\n"
           "curve inside a counter-clockwise one is a hole. A 4 x 4 square with a hole, area 15:\n"
           "  printf '0 0\\n4 0\\n4 4\\n0 4\\n---\\n1 1\\n1 2\\n2 2\\n2 1\\n' | submoments --scheme linear\n"
           "\n" +
           option_help("--scheme NAME", builtin_scheme_names() + ", or all (the default)") +
           option_help("--tension W", "with --scheme FAMILY: that family at tension W instead of its usual one, "
                                      "solved when the command runs; the families and usual tensions are " +
                                          families) +
           option_help("--mask LIST", "a scheme of your own instead of --scheme: the weights a0,..,am of its "
                                      "symmetric binary mask, numbers separated by commas (such as 1/4,3/4,3/4,1/4), "
                                      "solved when the command runs") +
           option_help("--name NAME", "what the --mask scheme is called in the output (default \"custom\")") +
           option_help("--degree D", "print the moments m_pq with p + q <= D (default 2); up to " +
                                         std::to_string(run_time_max_degree) +
                                         " with --tension or --mask, where longer masks and higher degrees "
                                         "take longer to solve: from milliseconds to minutes") +
           option_help("--exact", "rational arithmetic; decimals are read exactly (0.1 is 1/10); the table "
                                  "shortens very long fractions, --json has them in full") +
           option_help("--json", "one JSON object per scheme and line instead of a table") +
           option_help("--svg FILE", "also draw the curves, centroids and principal axes into FILE; the region "
                                     "is filled by the curves' winding, so holes show") +
           option_help("--extrude Z0,Z1", "also the mass properties of the prism region x [Z0, Z1] (unit density): "
                                          "mass, 3D center, inertia tensor about it as PhysX and Jolt take it, "
                                          "principal moments") +
           "  --help, --version\n"
           "\n"
           "Exit status: 0 on success; 2 for bad options or input (an --svg FILE that cannot be\n"
           "written too), with a one-line message on standard error and nothing on standard\n"
           "output; 1 when standard output cannot be written.\n";
}

bool known_scheme(const std::string& name) { return name == "all" || is_builtin_scheme(name); }

// A built-in scheme is chosen; none is when the scheme is solved at run time.
bool selected(const options& o, std::string_view name) {
    return !run_time(o) && (o.scheme == "all" || o.scheme == name);
}

bool parse_degree(const std::string& text, int& degree) {
    if (text.empty() || text.size() > 3) return false;
    degree = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return false;
        degree = degree * 10 + (c - '0');
    }
    return true;
}

// Options that contradict each other, and a degree beyond what a chosen scheme's tables hold.
bool combination_fits(const options& o, std::string& error) {
    if (o.mask_given && o.scheme_given)
        error = "--mask is a scheme of its own: give --scheme or --mask, not both";
    else if (o.tension_given && o.mask_given)
        error = "--tension goes with --scheme FAMILY, not with --mask";
    else if (o.tension_given && !o.scheme_given)
        error = "--tension needs --scheme FAMILY; the families are " + family_names();
    else if (o.tension_given && !submoments::find_family(o.scheme))
        error = "--tension with --scheme " + o.scheme + ": only the families " + family_names() +
                " have a tension";
    else if (o.name_given && !o.mask_given)
        error = "--name names a --mask scheme, and there is no --mask";
    else if (run_time(o) && o.degree > run_time_max_degree)
        error = "--degree " + std::to_string(o.degree) + " is beyond what schemes solved at run time (" +
                (o.tension_given ? "--tension" : "--mask") + ") reach: they go up to degree " +
                std::to_string(run_time_max_degree);
    submoments::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        const int top = o.exact ? scheme::exact_max_degree : scheme::max_degree;
        if (error.empty() && selected(o, scheme::name) && o.degree > top)
            error = "--degree " + std::to_string(o.degree) + " is beyond the " + (o.exact ? "exact " : "") +
                    "tables of " + std::string(scheme::name) + ", which go up to degree " + std::to_string(top) +
                    (o.exact && top < scheme::max_degree ? " (without --exact: " + std::to_string(scheme::max_degree) + ")"
                                                         : "") +
                    (o.scheme == "all" ? "; choose a --scheme that has them" : "");
    });
    return error.empty();
}

bool parse_options(int argc, char** argv, options& o, std::string& error) {
    argument_reader args(argc, argv);
    std::string value;
    while (args.next(error)) {
        const std::string& arg = args.option();
        if (arg == "--scheme") {
            if (!args.value(value, error)) return false;
            if (!known_scheme(value)) {
                error = "unknown scheme " + quoted(value) + "; the schemes are " + scheme_names();
                return false;
            }
            o.scheme = value;
            o.scheme_given = true;
        } else if (arg == "--tension") {
            if (!args.value(value, error) || !parse_option_number("--tension", value, o.tension_value, error))
                return false;
            o.tension = value;
            o.tension_given = true;
        } else if (arg == "--mask") {
            if (!args.value(value, error) || !parse_option_numbers("--mask", value, o.mask_value, error)) return false;
            o.mask = value;
            o.mask_given = true;
        } else if (arg == "--name") {
            if (!args.value(value, error)) return false;
            if (value.empty()) {
                error = "--name needs a name";
                return false;
            }
            o.name = value;
            o.name_given = true;
        } else if (arg == "--degree") {
            if (!args.value(value, error)) return false;
            if (!parse_degree(value, o.degree)) {
                error = "--degree expects a whole number, got " + quoted(value);
                return false;
            }
        } else if (arg == "--svg") {
            if (!args.file_name(o.svg, error)) return false;
        } else if (arg == "--extrude") {
            std::vector<mpq_class> z;
            if (!args.value(value, error) || !parse_option_numbers("--extrude", value, z, error)) return false;
            if (z.size() != 2 || !(z[0] < z[1])) {
                error = "--extrude expects Z0,Z1 with Z0 < Z1, got " + quoted(value);
                return false;
            }
            o.extrude = true;
            o.z0 = z[0];
            o.z1 = z[1];
        } else if (arg == "--exact") {
            if (!args.no_value(error)) return false;
            o.exact = true;
        } else if (arg == "--json") {
            if (!args.no_value(error)) return false;
            o.json = true;
        } else if (arg == "--help" || arg == "-h") {
            o.help = true;
        } else if (arg == "--version") {
            o.version = true;
        } else {
            error = "unknown option " + quoted(arg) + " (see submoments --help)";
            return false;
        }
    }
    if (!error.empty()) return false;
    if (args.file_given()) {
        o.file = args.file();
        o.file_given = true;
    }
    return combination_fits(o, error);
}

std::string base_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The --tension or --mask scheme, solved as far as the output needs; false with a one-line
// message when the tension or the mask gives no scheme.
bool solve(const options& o, run_time_scheme& s, std::string& error) {
    const int degree = std::max({o.degree, 1, o.svg.empty() ? 0 : 2});  // the centroid; the axes
    if (o.tension_given) {
        s.tension = o.tension_value.get_str();
        auto solved = submoments::solve_scheme(submoments::family_mask(o.scheme, o.tension_value), degree, o.scheme);
        if (!solved) error = "--tension " + o.tension + " for " + o.scheme + ": " + std::string(solved.message());
        s.scheme = *std::move(solved);
    } else {
        for (const auto& a : o.mask_value) s.mask.push_back(a.get_str());
        auto solved = submoments::solve_scheme(o.mask_value, degree, o.name);
        if (!solved) error = "--mask " + o.mask + ": " + std::string(solved.message());
        s.scheme = *std::move(solved);
    }
    return error.empty();
}

// Everything is computed before anything is printed, so that an error leaves stdout empty.
// `custom` is the scheme solved at run time, or null for the chosen built-in schemes. The
// curves bound one region together; `drawn` are the same in double.
template <class T>
int run(const options& o, const run_time_scheme* custom, const curve_list<T>& curves,
        const curve_list<double>& drawn) {
    std::vector<scheme_report> reports;
    extent<T> z{T(0), T(0)};
    if constexpr (std::is_floating_point_v<T>) {
        z = {to_double(o.z0), to_double(o.z1)};
    } else {
        z = {o.z0, o.z1};
    }
    const extent<T>* extrude = o.extrude ? &z : nullptr;
    if (custom) reports.push_back(analyse(*custom, curves, o.degree, extrude));
    submoments::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if (selected(o, scheme::name)) reports.push_back(analyse<scheme>(curves, o.degree, extrude));
    });
    for (const auto& r : reports)
        if (r.overflow) {
            complain("the moments of " + r.scheme + " overflow double precision; try --exact");
            return exit_bad_input;
        }

    if (!o.svg.empty()) {
        std::vector<panel> panels;
        if (custom) panels.push_back(make_panel(custom->scheme, reports[0], drawn));
        submoments::for_each_scheme([&](auto tag) {
            using scheme = decltype(tag);
            if (selected(o, scheme::name))
                panels.push_back(make_panel<scheme>(reports[panels.size()], drawn));
        });
        const std::size_t n = point_count(curves);
        const std::string title = (o.file_given && o.file != "-" ? base_name(o.file) : "standard input") +
                                  ": " + std::to_string(n) + (n == 1 ? " control point" : " control points") +
                                  (curves.size() > 1 ? " in " + std::to_string(curves.size()) + " curves" : "") +
                                  (o.exact ? ", exact" : "");
        std::string error;
        if (!write_file(o.svg, svg_picture(title, panels), error)) {
            complain(error);
            return exit_bad_input;
        }
    }

    std::string error;
    if (!write_standard_output(o.json ? json_output(reports) : text_output(reports), error)) {
        complain(error);
        return exit_output_failed;
    }
    return exit_ok;
}

}  // namespace

namespace submoments_cli {

int moments_command(int argc, char** argv) {
    options o;
    std::string error;
    if (!parse_options(argc, argv, o, error)) {
        complain(error);
        return exit_bad_input;
    }
    if (o.help) {
        std::fputs(usage().c_str(), stdout);
        return exit_ok;
    }
    if (o.version) {
        std::printf("submoments %d.%d.%d\n", SUBMOMENTS_VERSION_MAJOR, SUBMOMENTS_VERSION_MINOR,
                    SUBMOMENTS_VERSION_PATCH);
        return exit_ok;
    }

    run_time_scheme custom;
    if (run_time(o) && !solve(o, custom, error)) {
        complain(error);
        return exit_bad_input;
    }

    point_list input;
    if (!read_points(o.file, input, error)) {
        complain(error);
        return exit_bad_input;
    }
    const std::string source = o.file != "-" ? o.file + ", " : "";

    // The curves, one after the other as the file has them, exactly and in double.
    std::vector<std::array<double, 2>> all_doubles;
    std::string too_large;
    if (!points_in_double(input, all_doubles, too_large) && !o.exact) {
        complain(source + too_large + "; try --exact");
        return exit_bad_input;
    }
    curve_list<mpq_class> exact;
    curve_list<double> doubles;
    std::size_t i = 0;
    for (const std::size_t size : input.curve_sizes) {
        exact.emplace_back(input.points.begin() + static_cast<std::ptrdiff_t>(i),
                           input.points.begin() + static_cast<std::ptrdiff_t>(i + size));
        doubles.emplace_back(all_doubles.begin() + static_cast<std::ptrdiff_t>(i),
                             all_doubles.begin() + static_cast<std::ptrdiff_t>(i + size));
        i += size;
    }
    const run_time_scheme* chosen = run_time(o) ? &custom : nullptr;
    return o.exact ? run(o, chosen, exact, doubles) : run(o, chosen, doubles, doubles);
}

}  // namespace submoments_cli
