// SPDX-License-Identifier: MIT
#include "edit/edit_command.hpp"

#include "common/arguments.hpp"
#include "common/command_status.hpp"
#include "edit/edit_svg.hpp"
#include "common/number.hpp"
#include "common/option_values.hpp"
#include "common/output.hpp"
#include "common/output_file.hpp"
#include "common/points.hpp"
#include "common/svg_basics.hpp"
#include "common/usage_text.hpp"

#include <submoments/submoments.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace submoments_cli {
namespace {

// The curve of the paper's figures, also cli/examples/whale.txt.
const char* const paper_whale = "0 0\n2 0\n2 1\n1/3 1/4\n0 1\n";

using point = std::array<double, 2>;

const char* const keep_words = "area, centroid, second-moments";

// "--keep area,centroid": the words, each once or more; at least one.
bool parse_keep(const std::string& value, edit_options& o, std::string& error) {
    o.keep_area = o.keep_centroid = o.keep_second_moments = false;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = value.find(',', start);
        const std::string word = value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (word == "area") {
            o.keep_area = true;
        } else if (word == "centroid") {
            o.keep_centroid = true;
        } else if (word == "second-moments") {
            o.keep_second_moments = true;
        } else {
            error = word.empty() ? "--keep expects words separated by commas (" + std::string(keep_words) +
                                       "), got " + quoted(value)
                                 : "--keep: unknown " + quoted(word) + "; the words are " + keep_words;
            return false;
        }
        if (comma == std::string::npos) return true;
        start = comma + 1;
    }
}

// "--drag K:X,Y": K a whole number (0-based), X and Y numbers as in a point file, both within
// double range.
bool parse_drag(const std::string& value, drag& d, std::string& error) {
    const std::string form = "--drag expects K:X,Y (K the number of a control point, counted from 0), got " +
                             quoted(value);
    const std::size_t colon = value.find(':');
    if (colon == std::string::npos) {
        error = form;
        return false;
    }
    const std::string k = value.substr(0, colon);
    if (k.empty() || !std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        error = "--drag " + quoted(value) + ": the point number " + quoted(k) +
                " is not a whole number (K:X,Y, K counted from 0)";
        return false;
    }
    const std::string digits = k.substr(std::min(k.find_first_not_of('0'), k.size() - 1));  // "007" is 7
    constexpr std::size_t most_digits = 9;  // below a billion: std::stoul cannot overflow
    if (digits.size() > most_digits) {
        error = "--drag " + quoted(value) + ": the point number " + quoted(k) + " is too large";
        return false;
    }
    d.index = static_cast<std::size_t>(std::stoul(digits));
    std::vector<mpq_class> xy;
    if (!parse_option_numbers("--drag", value.substr(colon + 1), xy, error)) return false;
    if (xy.size() != 2) {
        error = form;
        return false;
    }
    if (!std::isfinite(to_double(xy[0])) || !std::isfinite(to_double(xy[1]))) {
        error = "--drag " + quoted(value) + ": a coordinate is too large for double precision, which the edit uses";
        return false;
    }
    d.x = xy[0];
    d.y = xy[1];
    d.text = value;
    return true;
}

std::string json_pair(const point& p) { return "[" + shortest(p[0]) + ", " + shortest(p[1]) + "]"; }

// The kept words, in their order.
std::vector<std::string> kept_list(const edit_options& o) {
    std::vector<std::string> words;
    if (o.keep_area) words.push_back("area");
    if (o.keep_centroid) words.push_back("centroid");
    if (o.keep_second_moments) words.push_back("second-moments");
    return words;
}

// "area, centroid and second moments kept".
std::string kept_sentence(const edit_options& o) {
    const std::vector<std::string> words = kept_list(o);
    std::string s;
    for (std::size_t i = 0; i < words.size(); ++i) {
        std::string word = words[i];
        std::replace(word.begin(), word.end(), '-', ' ');  // "second-moments" reads "second moments"
        s += (i == 0 ? "" : i + 1 == words.size() ? " and " : ", ") + word;
    }
    return s + " kept";
}

submoments::keep keep_set(const edit_options& o) {
    unsigned set = 0;
    if (o.keep_area) set |= static_cast<unsigned>(submoments::keep::area);
    if (o.keep_centroid) set |= static_cast<unsigned>(submoments::keep::centroid);
    if (o.keep_second_moments) set |= static_cast<unsigned>(submoments::keep::second_moments);
    return static_cast<submoments::keep>(set);
}

// The quantities of the `Scheme` curve on `points`; none when it has no centroid (zero area,
// overflow).
template <class Scheme>
std::optional<edit_quantities> quantities_of(const std::vector<point>& points) {
    const auto c = submoments::central_moments<2>(Scheme{}, points);
    if (!c) return std::nullopt;
    edit_quantities q;
    q.area = c->area;
    q.centroid = c->center;
    q.mu20 = (*c)(2, 0);
    q.mu11 = (*c)(1, 1);
    q.mu02 = (*c)(0, 2);
    if (const auto m = submoments::mass_properties(Scheme{}, points)) {
        const auto axes = submoments::principal_axes(*m);
        q.mass = m->mass;
        q.principal_angle = axes.angle;
        q.principal_moments = axes.moments;
        q.axes = axes.moments[0] > 0 && m->mass > 0;
    }
    return q;
}

struct edit_result {
    std::string error;  ///< "" on success
    std::vector<point> points;
    std::optional<edit_quantities> before, dragged, after;
    std::vector<point> before_limit, after_limit;  ///< with --svg
};

template <class Scheme>
edit_result edit_with(const edit_options& o, const std::vector<point>& reference, bool draw) {
    edit_result r;
    std::vector<point> edited = reference;
    submoments::preserve_options options;
    for (const drag& d : o.drags) {
        edited[d.index] = {to_double(d.x), to_double(d.y)};
        options.pinned.push_back(d.index);
    }
    const auto restored = submoments::preserve_moments(Scheme{}, reference, edited, keep_set(o), options);
    const std::string under = " under " + std::string(Scheme::name);
    if (!restored) {
        switch (restored.status()) {
        case submoments::status::zero_area:
            r.error = "edit: the curve encloses zero area" + under + ", so it has no moments to keep";
            break;
        case submoments::status::unreachable:
            r.error = "edit: the free control points cannot restore the kept moments" + under +
                      " (too few of them, or a degenerate curve)";
            break;
        case submoments::status::not_converged:
            r.error = "edit: the kept moments could not be restored" + under +
                      " by small moves of the free control points; try a shorter drag";
            break;
        default:
            r.error = "edit: " + std::string(restored.message());
        }
        return r;
    }
    r.points = *restored;
    r.before = quantities_of<Scheme>(reference);
    r.dragged = quantities_of<Scheme>(edited);
    r.after = quantities_of<Scheme>(r.points);
    if (!r.before || !r.after) {  // a guard: after a success both curves have moments
        r.error = "edit: the moments of the curve" + under + " overflow double precision";
        return r;
    }
    if (draw) {
        const auto step = [](const std::vector<point>& points) { return submoments::subdivide(Scheme{}, points); };
        r.before_limit = svg_basics::limit_curve(reference, step);
        r.after_limit = svg_basics::limit_curve(r.points, step);
    }
    return r;
}

std::string quantities_json(const std::optional<edit_quantities>& q) {
    if (!q) return "null";
    return "{\"area\": " + shortest(q->area) + ", \"centroid\": " + json_pair(q->centroid) +
           ", \"mu20\": " + shortest(q->mu20) + ", \"mu11\": " + shortest(q->mu11) +
           ", \"mu02\": " + shortest(q->mu02) +
           ", \"principal_angle\": " + (q->axes ? shortest(q->principal_angle) : std::string("null")) + "}";
}

std::string points_text(const std::vector<point>& points) {
    std::string s;
    for (const point& p : points) s += shortest(p[0]) + " " + shortest(p[1]) + "\n";
    return s;
}

std::string edit_json(const edit_options& o, const std::vector<point>& reference, const edit_result& r) {
    std::string keep;
    for (const std::string& w : kept_list(o)) keep += (keep.empty() ? "" : ", ") + json_string(w);
    std::string drags;
    for (const drag& d : o.drags)
        drags += std::string(drags.empty() ? "" : ", ") + "{\"index\": " + std::to_string(d.index) +
                 ", \"from\": " + json_pair(reference[d.index]) + ", \"to\": " + json_pair(r.points[d.index]) + "}";
    std::string points;
    for (const point& p : r.points) points += (points.empty() ? "" : ", ") + json_pair(p);
    return "{\"scheme\": " + json_string(o.scheme) + ", \"keep\": [" + keep + "], \"status\": \"ok\", \"n\": " +
           std::to_string(r.points.size()) + ", \"drags\": [" + drags + "], \"points\": [" + points +
           "], \"before\": " + quantities_json(r.before) + ", \"dragged\": " + quantities_json(r.dragged) +
           ", \"after\": " + quantities_json(r.after) + "}\n";
}

// The curve to edit, in double: the one curve of `file` ("" for the paper's whale, "-" for
// standard input).
bool read_reference(const std::string& file, std::vector<point>& reference, std::string& error) {
    point_list input;
    if (file.empty() ? !parse_points(paper_whale, input, error) : !read_points(file, input, error)) return false;
    const std::string source = !file.empty() && file != "-" ? file + ", " : "";
    // preserve_moments edits one curve.
    if (input.curve_sizes.size() > 1) {
        error = source + "edit moves the points of one curve, and the input has " +
                std::to_string(input.curve_sizes.size()) + " curves (separated by \"" +
                std::string(curve_separator) + "\" lines)";
        return false;
    }
    if (!points_in_double(input, reference, error)) {
        error = source + error + ", which the edit uses";
        return false;
    }
    return true;
}

// Every dragged point is one of the curve's `n`, and at least one is left free.
bool drags_fit(const edit_options& o, std::size_t n, std::string& error) {
    for (const drag& d : o.drags)
        if (d.index >= n) {
            error = "--drag " + quoted(d.text) + ": there is no point " + std::to_string(d.index) + "; the " +
                    std::to_string(n) +
                    (n == 1 ? " point is numbered 0" : " points are numbered 0 to " + std::to_string(n - 1));
            return false;
        }
    if (o.drags.size() == n) {
        error = "edit: every control point is dragged (" + std::to_string(n) + " of " + std::to_string(n) +
                "): none is left free to restore the kept moments";
        return false;
    }
    return true;
}

// "whale.txt under cubic-bspline: control point 3 dragged to (0.6,0.5)", or "control points
// 0 and 4 dragged".
std::string picture_title(const edit_options& o) {
    const std::string name = o.file.empty() ? std::string("the paper's whale")
                             : o.file == "-" ? std::string("standard input")
                                             : o.file.substr(o.file.find_last_of('/') + 1);
    std::string which;
    for (std::size_t i = 0; i < o.drags.size(); ++i)
        which += (i == 0 ? "" : i + 1 == o.drags.size() ? " and " : ", ") + std::to_string(o.drags[i].index);
    if (o.drags.size() > 1) return name + " under " + o.scheme + ": control points " + which + " dragged";
    const std::string& text = o.drags[0].text;  // K:X,Y as given
    return name + " under " + o.scheme + ": control point " + which + " dragged to (" +
           text.substr(text.find(':') + 1) + ")";
}

edit_picture picture_of(const edit_options& o, const std::vector<point>& reference, const edit_result& r) {
    edit_picture p;
    p.title = picture_title(o);
    p.kept = kept_sentence(o);
    p.before = {reference, r.before_limit, *r.before};
    p.after = {r.points, r.after_limit, *r.after};
    p.has_dragged_only = r.dragged.has_value();
    if (r.dragged) p.dragged_only = *r.dragged;
    for (const drag& d : o.drags) p.dragged.push_back(d.index);
    return p;
}

}  // namespace

bool parse_edit_options(int argc, char** argv, edit_options& o, std::string& error) {
    argument_reader args(argc, argv);
    std::string value;
    while (args.next(error)) {
        const std::string& arg = args.option();
        if (arg == "--drag") {
            drag d;
            if (!args.value(value, error) || !parse_drag(value, d, error)) return false;
            for (const drag& earlier : o.drags)
                if (earlier.index == d.index) {
                    error = "--drag: point " + std::to_string(d.index) + " is dragged twice (" + quoted(earlier.text) +
                            " and " + quoted(d.text) + ")";
                    return false;
                }
            o.drags.push_back(d);
        } else if (arg == "--keep") {
            if (!args.value(value, error) || !parse_keep(value, o, error)) return false;
        } else if (arg == "--scheme") {
            if (!args.value(value, error)) return false;
            if (!is_builtin_scheme(value)) {
                error = "edit: unknown scheme " + quoted(value) + "; the schemes are " + builtin_scheme_names();
                return false;
            }
            o.scheme = value;
        } else if (arg == "--svg") {
            if (!args.file_name(o.svg, error)) return false;
        } else if (arg == "--json") {
            if (!args.no_value(error)) return false;
            o.json = true;
        } else if (arg == "--help" || arg == "-h") {
            o.help = true;
        } else {
            error = "unknown option " + quoted(arg) + " for edit (see submoments edit --help)";
            return false;
        }
    }
    if (!error.empty()) return false;
    if (args.file_given()) o.file = args.file();
    if (o.help) return true;
    if (o.drags.empty()) {
        error = "edit needs at least one --drag K:X,Y (control point K, counted from 0, moved to X,Y)";
        return false;
    }
    return true;
}

std::string edit_usage() {
    return "usage: submoments edit --drag K:X,Y [--drag K:X,Y ...] [--keep WHAT] [--scheme NAME]\n"
           "                       [--svg FILE] [--json] [FILE]\n"
           "\n"
           "A moment-preserving edit of the curve in FILE (the paper's whale\n"
           "(0,0),(2,0),(2,1),(1/3,1/4),(0,1) when none is given; \"-\" is standard input):\n"
           "control point K moves to (X, Y) and stays there, and the other points move as\n"
           "little as possible (least squares, to first order) so that the kept moments are\n"
           "again those of the curve before the drag. In double precision. Prints the edited\n"
           "control points, one \"x y\" per line, each number the shortest that reads back as\n"
           "the same double: a point file for submoments itself. FILE holds one curve: a\n"
           "file of several (separated by --- lines) is refused.\n"
           "\n" +
           option_help("--drag K:X,Y", "move control point K (counted from 0, in the order of the file) to X,Y; "
                                       "X and Y as in a point file (1.5, -2, 1/3); give it again for more points") +
           option_help("--keep WHAT", "what stays as it was, words separated by commas: area, centroid, "
                                      "second-moments (the central ones, hence the principal axes and moments); "
                                      "default all three") +
           option_help("--scheme NAME",
                       "the scheme of the curve: " + builtin_scheme_names() + " (default cubic-bspline)") +
           option_help("--json", "one JSON object instead: \"points\", \"drags\" (index, from, to), \"status\", "
                                 "and the area, centroid, central second moments and principal angle "
                                 "\"before\", \"dragged\" (moved but not restored) and \"after\"") +
           option_help("--svg FILE", "also draw the curve before (dashed) and after (solid), the drag, the "
                                     "centroids and the principal axes into FILE") +
           "  --help\n"
           "\n"
           "Exit status: 0 on success; 2 for bad options or input, or when the kept moments\n"
           "cannot be restored (every point dragged, too few free points, a drag too far),\n"
           "or an --svg FILE that cannot be written, with a one-line message on standard error\n"
           "and nothing on standard output; 1 when standard output cannot be written.\n";
}

int edit_command(int argc, char** argv) {
    edit_options o;
    std::string error;
    if (!parse_edit_options(argc, argv, o, error)) {
        complain(error);
        return exit_bad_input;
    }
    if (o.help) return print_output(edit_usage());

    std::vector<point> reference;
    if (!read_reference(o.file, reference, error) || !drags_fit(o, reference.size(), error)) {
        complain(error);
        return exit_bad_input;
    }
    edit_result r;
    submoments::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        if (o.scheme == scheme::name) r = edit_with<scheme>(o, reference, !o.svg.empty());
    });
    if (!r.error.empty()) {
        complain(r.error);
        return exit_bad_input;
    }
    if (!o.svg.empty() && !write_file(o.svg, edit_svg(picture_of(o, reference, r)), error)) {
        complain(error);
        return exit_bad_input;
    }
    return print_output(o.json ? edit_json(o, reference, r) : points_text(r.points));
}

}  // namespace submoments_cli
