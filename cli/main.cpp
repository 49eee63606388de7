// The submoments command: moments of the region bounded by a subdivision curve,
// read from a point file, printed as a table or JSON, optionally drawn as SVG.

#include "analysis.hpp"
#include "number.hpp"
#include "output.hpp"
#include "points.hpp"
#include "svg.hpp"

#include <submoments/rational.hpp>
#include <submoments/version.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace {

using namespace submoments_cli;

constexpr int exit_ok = 0, exit_output_failed = 1, exit_bad_input = 2;

constexpr const char* usage =
    "usage: submoments [--scheme NAME|all] [--degree D] [--exact] [--json] [--svg FILE] [FILE]\n"
    "\n"
    "Area, centroid and moments of the region enclosed by the closed subdivision curve\n"
    "whose control points are read from FILE (or standard input, also as \"-\").\n"
    "One point per line: two numbers separated by white space or a comma. A number is\n"
    "an integer, a decimal (-0.25, 1e-3) or a fraction (1/3). Blank lines and lines\n"
    "starting with # are skipped. Counter-clockwise curves have positive area.\n"
    "\n"
    "  --scheme NAME  linear, chaikin, cubic-bspline, dual-three-point, four-point,\n"
    "                 dual-c2-four-point, six-point, or all (the default)\n"
    "  --degree D     print the moments m_pq with p + q <= D (default 2)\n"
    "  --exact        rational arithmetic; decimals are read exactly (0.1 is 1/10);\n"
    "                 the table shortens very long fractions, --json has them in full\n"
    "  --json         one JSON object per scheme and line instead of a table\n"
    "  --svg FILE     also draw the curves, centroids and principal axes into FILE\n"
    "  --help, --version\n"
    "\n"
    "Exit status: 0 on success; 2 for bad options or input, with a one-line message on\n"
    "standard error and nothing on standard output; 1 when the output cannot be written.\n";

struct options {
    std::string scheme = "all";
    int degree = 2;
    bool exact = false, json = false, help = false, version = false;
    std::string svg;
    std::string file = "-";
    bool file_given = false;
};

std::string scheme_names() {
    std::string names;
    submoments::for_each_scheme([&](auto tag) {
        names += std::string(decltype(tag)::name) + ", ";
    });
    return names + "all";
}

bool known_scheme(const std::string& name) {
    bool known = name == "all";
    submoments::for_each_scheme([&](auto tag) { known = known || name == decltype(tag)::name; });
    return known;
}

bool selected(const options& o, std::string_view name) { return o.scheme == "all" || o.scheme == name; }

bool parse_degree(const std::string& text, int& degree) {
    if (text.empty() || text.size() > 3) return false;
    degree = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return false;
        degree = degree * 10 + (c - '0');
    }
    return true;
}

bool parse_options(int argc, char** argv, options& o, std::string& error) {
    bool only_files = false;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (!only_files && arg.size() > 1 && arg[0] == '-') {
            if (arg == "--") { only_files = true; continue; }
            std::string value;
            bool has_value = false;
            if (const auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
                value = arg.substr(eq + 1);
                arg.resize(eq);
                has_value = true;
            }
            auto take_value = [&]() {
                if (has_value) return true;
                if (i + 1 >= argc) {
                    error = arg + " needs a value";
                    return false;
                }
                value = argv[++i];
                return true;
            };
            auto no_value = [&]() {
                if (has_value) error = arg + " takes no value";
                return !has_value;
            };
            if (arg == "--scheme") {
                if (!take_value()) return false;
                if (!known_scheme(value)) {
                    error = "unknown scheme " + quoted(value) + "; the schemes are " + scheme_names();
                    return false;
                }
                o.scheme = value;
            } else if (arg == "--degree") {
                if (!take_value()) return false;
                if (!parse_degree(value, o.degree)) {
                    error = "--degree expects a whole number, got " + quoted(value);
                    return false;
                }
            } else if (arg == "--svg") {
                if (!take_value()) return false;
                if (value.empty()) {
                    error = "--svg needs a file name";
                    return false;
                }
                o.svg = value;
            } else if (arg == "--exact") {
                if (!no_value()) return false;
                o.exact = true;
            } else if (arg == "--json") {
                if (!no_value()) return false;
                o.json = true;
            } else if (arg == "--help" || arg == "-h") {
                o.help = true;
            } else if (arg == "--version") {
                o.version = true;
            } else {
                error = "unknown option " + quoted(arg) + " (see submoments --help)";
                return false;
            }
        } else {
            if (o.file_given) {
                error = "more than one input file: " + quoted_path(o.file) + " and " + quoted_path(arg);
                return false;
            }
            o.file = arg;
            o.file_given = true;
        }
    }
    // A degree beyond what a chosen scheme's tables hold.
    submoments::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if (error.empty() && selected(o, scheme::name) && o.degree > scheme::max_degree)
            error = "--degree " + std::to_string(o.degree) + " is beyond the tables of " +
                    std::string(scheme::name) + ", which go up to degree " +
                    std::to_string(scheme::max_degree) +
                    (o.scheme == "all" ? "; choose a --scheme that has them" : "");
    });
    return error.empty();
}

void complain(const std::string& message) {
    std::fprintf(stderr, "submoments: %s\n", message.c_str());
}

std::string base_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Everything is computed before anything is printed, so that an error leaves stdout empty.
template <class T>
int run(const options& o, const std::vector<std::array<T, 2>>& points,
        const std::vector<std::array<double, 2>>& drawn_points) {
    std::vector<scheme_report> reports;
    submoments::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if (selected(o, scheme::name)) reports.push_back(analyse<scheme>(points, o.degree));
    });
    for (const auto& r : reports)
        if (r.overflow) {
            complain("the moments of " + std::string(r.scheme) +
                     " overflow double precision; try --exact");
            return exit_bad_input;
        }

    if (!o.svg.empty()) {
        std::vector<panel> panels;
        submoments::for_each_scheme([&](auto tag) {
            using scheme = decltype(tag);
            if (selected(o, scheme::name))
                panels.push_back(make_panel<scheme>(reports[panels.size()], drawn_points));
        });
        const std::string title = (o.file_given && o.file != "-" ? base_name(o.file) : "standard input") +
                                  ": " + std::to_string(points.size()) +
                                  (points.size() == 1 ? " control point" : " control points") +
                                  (o.exact ? ", exact" : "");
        const std::string picture = svg_picture(title, panels);
        std::FILE* file = std::fopen(o.svg.c_str(), "wb");
        bool written = file && std::fwrite(picture.data(), 1, picture.size(), file) == picture.size();
        const int saved_errno = errno;
        if (file && std::fclose(file) != 0) written = false;
        if (!written) {
            complain("cannot write " + quoted_path(o.svg) + ": " + std::strerror(saved_errno ? saved_errno : errno));
            return exit_bad_input;
        }
    }

    const std::string text = o.json ? json_output(reports) : text_output(reports);
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
        complain(std::string("cannot write the output: ") + std::strerror(errno));
        return exit_output_failed;
    }
    return exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
    options o;
    std::string error;
    if (!parse_options(argc, argv, o, error)) {
        complain(error);
        return exit_bad_input;
    }
    if (o.help) {
        std::fputs(usage, stdout);
        return exit_ok;
    }
    if (o.version) {
        std::printf("submoments %d.%d.%d\n", SUBMOMENTS_VERSION_MAJOR, SUBMOMENTS_VERSION_MINOR,
                    SUBMOMENTS_VERSION_PATCH);
        return exit_ok;
    }

    if (o.file == "-" && isatty(STDIN_FILENO))
        std::fputs("submoments: reading points from the terminal; end with Ctrl-D (see --help)\n", stderr);
    std::string text;
    if (!read_text(o.file, text, error)) {
        complain(error);
        return exit_bad_input;
    }
    const std::string source = o.file_given && o.file != "-" ? o.file + ", " : "";
    point_list input;
    if (!parse_points(text, input, error)) {
        complain(source + error);
        return exit_bad_input;
    }

    std::vector<std::array<double, 2>> doubles(input.points.size());
    for (std::size_t i = 0; i < doubles.size(); ++i) {
        doubles[i] = {to_double(input.points[i][0]), to_double(input.points[i][1])};
        if (!o.exact && !(std::isfinite(doubles[i][0]) && std::isfinite(doubles[i][1]))) {
            complain(source + "line " + std::to_string(input.lines[i]) +
                     ": a coordinate is too large for double precision; try --exact");
            return exit_bad_input;
        }
    }
    return o.exact ? run(o, input.points, doubles) : run(o, doubles, doubles);
}
