// SPDX-License-Identifier: MIT
#include "surface/surface_command.hpp"

#include "common/arguments.hpp"
#include "common/command_status.hpp"
#include "common/number.hpp"
#include "surface/obj_reader.hpp"
#include "common/option_values.hpp"
#include "common/output.hpp"
#include "common/output_file.hpp"
#include "common/points.hpp"
#include "surface/surface_svg.hpp"
#include "common/usage_text.hpp"

#include <submoments/rational.hpp>
#include <submoments/surface.hpp>
#include <submoments/surface_subdivision.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <regex>
#include <string>
#include <type_traits>
#include <vector>

namespace submoments_cli {
namespace {

struct surface_options {
    std::string scheme = "catmull-clark";
    bool exact = false, json = false, help = false;
    mpq_class density = 1;
    std::string svg;
    std::string file;
    bool file_given = false;
};

const char* const scheme_list = "catmull-clark, loop, doo-sabin";

std::string svg_approx(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

std::string usage() {
    return "usage: submoments surface [--scheme catmull-clark|loop|doo-sabin] [--exact] [--json]\n"
           "                          [--density RHO] [--svg FILE] FILE.obj\n"
           "\n"
           "Volume, centroid and inertia tensor of the body enclosed by the subdivision limit surface\n"
           "of a closed, oriented, manifold mesh read from a Wavefront OBJ file (or standard input,\n"
           "\"-\"): its v and f lines (f with v, v/vt, v/vt/vn, v//vn and negative numbers; other\n"
           "lines are skipped). Faces run counter-clockwise seen from outside.\n"
           "\n" +
           option_help("--scheme NAME", std::string(scheme_list) + " (default catmull-clark); Loop takes triangles") +
           option_help("--exact", "rational arithmetic, exact where the scheme's weights are rational (always for "
                                  "Catmull-Clark; valences and face sizes 3, 4, 6 for the others) and every piece of the "
                                  "surface is regular; decimals are read exactly (0.1 is 1/10)") +
           option_help("--json", "one JSON object instead of a table; with --exact every number as a string \"p/q\" (the "
                                 "principal moments and axes exact when the inertia is diagonal, else the rationals of "
                                 "their double values)") +
           option_help("--density RHO", "the body's density (default 1): mass and inertia scale with it") +
           option_help("--svg FILE", "also draw the limit surface, its centroid and principal axes into FILE") +
           "  --help\n"
           "\n"
           "The inertia tensor is about the centroid, as PhysX and Jolt take it: I_xx = integral of\n"
           "rho ((y - cy)^2 + (z - cz)^2), products of inertia negated off the diagonal. The\n"
           "principal moments come largest first, each with its axis (a rotation's columns).\n"
           "\n"
           "Exit status: 0 on success; 2 for bad options, a bad file or a mesh the scheme does not\n"
           "take, with one line on standard error naming the line and the problem; 1 when standard\n"
           "output cannot be written.\n";
}

bool parse_options(int argc, char** argv, surface_options& o, std::string& error) {
    argument_reader args(argc, argv);
    std::string value;
    while (args.next(error)) {
        const std::string& arg = args.option();
        if (arg == "--scheme") {
            if (!args.value(value, error)) return false;
            if (value != "catmull-clark" && value != "loop" && value != "doo-sabin") {
                error = "surface: unknown scheme " + quoted(value) + "; the schemes are " + scheme_list;
                return false;
            }
            o.scheme = value;
        } else if (arg == "--density") {
            if (!args.value(value, error) || !parse_option_number("--density", value, o.density, error)) return false;
        } else if (arg == "--svg") {
            if (!args.file_name(o.svg, error)) return false;
        } else if (arg == "--exact") {
            if (!args.no_value(error)) return false;
            o.exact = true;
        } else if (arg == "--json") {
            if (!args.no_value(error)) return false;
            o.json = true;
        } else if (arg == "--help" || arg == "-h") {
            o.help = true;
        } else {
            error = "surface: unknown option " + quoted(arg) + " (see submoments surface --help)";
            return false;
        }
    }
    if (!error.empty()) return false;
    if (args.file_given()) {
        o.file = args.file();
        o.file_given = true;
    }
    if (!o.help && !o.file_given) {
        error = "surface: no mesh file given (FILE.obj, or - for standard input)";
        return false;
    }
    return true;
}

// A value as the command prints it: the nearest double, and the exact fraction when exact.
struct value {
    double nearest = 0;
    std::string exact;
};

value value_of(double v) { return {v, ""}; }
value value_of(const mpq_class& v) { return {to_double(v), v.get_str()}; }

struct report {
    std::string scheme;
    std::size_t vertices = 0, faces = 0;
    bool exact = false;
    /// What an exact evaluation has: 2 everything, 1 the volume and the centroid, 0 the volume.
    int degree = 2;
    std::string missing;  // why not more, when degree < 2
    value density, volume, mass;
    std::array<value, 3> centroid;
    std::array<std::array<value, 3>, 3> inertia;
    std::array<value, 3> principal_moments{};
    std::array<std::array<value, 3>, 3> principal_axes{};  // [i][k]: component i of axis k
};

template <class Scheme, class T>
bool evaluate(Scheme scheme, const std::vector<std::array<T, 3>>& vertices, const std::vector<std::vector<int>>& faces,
              const T& density, report& r, submoments::solid_mass_data<T>& mass, std::string& error) {
    const auto m = submoments::surface_mass_properties(scheme, vertices, faces, density);
    if (!m && r.exact && m.status() == submoments::status::unsupported_mesh) {
        // Around extraordinary vertices the exact tables may hold the volume and the first
        // moments only: those, and why not the rest.
        r.missing = std::string(m.message());
        const auto first = submoments::surface_moments<1>(scheme, vertices, faces);
        const auto volume = submoments::surface_moments<0>(scheme, vertices, faces);
        if (!volume) {
            error = std::string(volume.message());
            return false;
        }
        const T v = (*volume)(0, 0, 0);
        r.volume = value_of(v);
        r.mass = value_of(T(density * v));
        r.degree = 0;
        if (first && v != 0) {
            r.degree = 1;
            r.centroid = {value_of(T((*first)(1, 0, 0) / v)), value_of(T((*first)(0, 1, 0) / v)),
                          value_of(T((*first)(0, 0, 1) / v))};
        } else if (!first) {
            r.missing = std::string(first.message());
        }
        return true;
    }
    if (!m) {
        error = std::string(m.message());
        return false;
    }
    mass = *m;
    r.mass = value_of(m->mass);
    r.volume = value_of(T(m->mass / density));
    for (std::size_t i = 0; i < 3; ++i) {
        r.centroid[i] = value_of(m->center[i]);
        for (std::size_t j = 0; j < 3; ++j) {
            r.inertia[i][j] = value_of(m->inertia[i][j]);
            r.principal_axes[i][j] = value_of(m->principal_axes[i][j]);
        }
        r.principal_moments[i] = value_of(m->principal_moments[i]);
    }
    return true;
}

std::string json_number(const value& v, bool exact) {
    return exact ? json_string(v.exact) : seventeen_digits(v.nearest);
}

std::string json_output(const report& r) {
    const auto list = [&](const auto& values, auto&& item) {
        std::string s = "[";
        for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + item(values[i]);
        return s + "]";
    };
    const auto number = [&](const value& v) { return json_number(v, r.exact); };
    std::array<std::array<value, 3>, 3> axes{};  // the axes one by one
    for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t i = 0; i < 3; ++i) axes[k][i] = r.principal_axes[i][k];
    const bool centroid = r.degree >= 1, inertia = r.degree >= 2;
    return "{\"scheme\": " + json_string(r.scheme) + ", \"vertices\": " + std::to_string(r.vertices) +
           ", \"faces\": " + std::to_string(r.faces) + ", \"exact\": " + (r.exact ? "true" : "false") +
           ", \"density\": " + number(r.density) + ", \"volume\": " + number(r.volume) + ", \"mass\": " + number(r.mass) +
           ", \"centroid\": " + (centroid ? list(r.centroid, number) : "null") + ", \"inertia\": " +
           (inertia ? list(r.inertia, [&](const auto& row) { return list(row, number); }) : "null") +
           ", \"principal_moments\": " + (inertia ? list(r.principal_moments, number) : "null") +
           ", \"principal_axes\": " + (inertia ? list(axes, [&](const auto& a) { return list(a, number); }) : "null") +
           (inertia ? "" : ", \"not_exact\": " + json_string(r.missing)) + "}\n";
}

std::string text_output(const report& r, const std::string& source) {
    std::string out = source + ": " + std::to_string(r.vertices) + " vertices, " + std::to_string(r.faces) +
                      " faces, " + r.scheme + (r.exact ? ", exact rational arithmetic\n" : ", double precision\n");
    const auto line = [&](const std::string& name, const std::vector<const value*>& values) {
        std::string doubles, exacts;
        for (std::size_t i = 0; i < values.size(); ++i) {
            doubles += (i ? "  " : "") + shortest(values[i]->nearest);
            if (r.exact) exacts += (i ? "  " : "") + values[i]->exact;
        }
        out += "  " + name + std::string(name.size() < 19 ? 19 - name.size() : 1, ' ') + doubles + '\n';
        if (r.exact) out += "  " + std::string(19, ' ') + "= " + exacts + '\n';
    };
    line("volume", {&r.volume});
    if (r.density.nearest != 1) line("mass", {&r.mass});
    if (r.degree < 2) {
        if (r.degree == 1) line("centroid", {&r.centroid[0], &r.centroid[1], &r.centroid[2]});
        out += "  (no exact " + std::string(r.degree == 1 ? "inertia" : "centroid nor inertia") + ": " + r.missing + ")\n";
        return out;
    }
    line("centroid", {&r.centroid[0], &r.centroid[1], &r.centroid[2]});
    for (std::size_t i = 0; i < 3; ++i)
        line(i == 0 ? "inertia" : "", {&r.inertia[i][0], &r.inertia[i][1], &r.inertia[i][2]});
    std::string moments;
    for (std::size_t k = 0; k < 3; ++k) moments += (k ? "  " : "") + shortest(r.principal_moments[k].nearest);
    out += "  principal moments  " + moments + '\n';
    for (std::size_t k = 0; k < 3; ++k)
        out += std::string(k == 0 ? "  principal axes     " : "                     ") +
               shortest(r.principal_axes[0][k].nearest) + "  " + shortest(r.principal_axes[1][k].nearest) + "  " +
               shortest(r.principal_axes[2][k].nearest) + '\n';
    if (r.exact) out += "  (principal moments and axes: exact when the inertia is diagonal, else computed in double)\n";
    return out;
}

std::string base_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

template <class T>
int run(const surface_options& o, const obj_mesh& mesh, const std::vector<std::array<T, 3>>& vertices, const T& density) {
    report r;
    r.scheme = o.scheme;
    r.vertices = mesh.vertices.size();
    r.faces = mesh.faces.size();
    r.exact = !std::is_floating_point_v<T>;
    r.density = value_of(density);
    submoments::solid_mass_data<T> mass;
    std::string error;
    bool ok = false;
    if (o.scheme == "catmull-clark") ok = evaluate(submoments::catmull_clark, vertices, mesh.faces, density, r, mass, error);
    else if (o.scheme == "loop") ok = evaluate(submoments::loop, vertices, mesh.faces, density, r, mass, error);
    else ok = evaluate(submoments::doo_sabin, vertices, mesh.faces, density, r, mass, error);
    const std::string source = o.file == "-" ? "standard input" : o.file;
    if (!ok) {
        complain((o.file == "-" ? "" : o.file + ", ") + o.scheme + ": " + in_file_terms(error, mesh.vertex_lines, mesh.face_lines));
        return exit_bad_input;
    }
    if (!std::isfinite(r.volume.nearest)) {
        complain(source + ": the moments overflow double precision; try --exact");
        return exit_bad_input;
    }
    if (!o.svg.empty() && r.degree < 2) {
        complain(source + ": --svg draws the principal axes, which --exact does not have here (" + r.missing +
                 "); draw it without --exact");
        return exit_bad_input;
    }
    if (!o.svg.empty()) {
        // The limit surface drawn as the mesh subdivided until it has some thousands of faces.
        std::vector<std::array<double, 3>> points;
        for (const auto& v : mesh.vertices) points.push_back({to_double(v[0]), to_double(v[1]), to_double(v[2])});
        int steps = 0;
        for (std::size_t n = mesh.faces.size(); n < 2000 && steps < 5; n *= 4) ++steps;
        surface_picture_input picture;
        const auto fill = [&](const auto& fine) {
            picture.vertices = fine->vertices;
            std::size_t at = 0;
            for (std::uint32_t size : fine->sizes) {
                picture.faces.emplace_back(fine->indices.begin() + static_cast<std::ptrdiff_t>(at),
                                           fine->indices.begin() + static_cast<std::ptrdiff_t>(at + size));
                at += size;
            }
        };
        if (o.scheme == "catmull-clark") fill(submoments::subdivide_surface(submoments::catmull_clark, points, mesh.faces, steps));
        else if (o.scheme == "loop") fill(submoments::subdivide_surface(submoments::loop, points, mesh.faces, steps));
        else fill(submoments::subdivide_surface(submoments::doo_sabin, points, mesh.faces, steps));
        for (std::size_t i = 0; i < 3; ++i) {
            picture.centroid[i] = r.centroid[i].nearest;
            picture.principal_moments[i] = r.principal_moments[i].nearest;
            for (std::size_t k = 0; k < 3; ++k) picture.principal_axes[i][k] = r.principal_axes[i][k].nearest;
        }
        picture.mass = r.mass.nearest;
        picture.title = (o.file == "-" ? std::string("standard input") : base_name(o.file)) + ": " + o.scheme + ", volume " +
                        svg_approx(r.volume.nearest) + ", centroid (" + svg_approx(r.centroid[0].nearest) + ", " +
                        svg_approx(r.centroid[1].nearest) + ", " + svg_approx(r.centroid[2].nearest) + ")";
        if (!write_file(o.svg, surface_picture(picture), error)) {
            complain(error);
            return exit_bad_input;
        }
    }
    if (!write_standard_output(o.json ? json_output(r) : text_output(r, source), error)) {
        complain(error);
        return exit_output_failed;
    }
    return exit_ok;
}

}  // namespace

std::string in_file_terms(const std::string& sentence, const std::vector<long>& vertex_lines,
                          const std::vector<long>& face_lines) {
    // The library's sentences name faces ("face 3", "faces 2 and 5", "faces: 0, 2 and 9"),
    // vertices ("vertex 4", "from 3 to 7") and edges ("edge (3, 7)") by 0-based index; a ", N",
    // " and N" or " to N" right after such a number continues its list.
    const auto line_of = [](const std::vector<long>& lines, long index) {
        return index >= 0 && static_cast<std::size_t>(index) < lines.size() ? lines[static_cast<std::size_t>(index)] : 0L;
    };
    enum class counted { none, face, vertex, plain };
    const std::regex item(R"((faces?:? |vertex |edge \(|from |, | and | to )(\d+))");
    std::string out;
    counted kind = counted::none;
    std::size_t last = 0;
    for (auto it = std::sregex_iterator(sentence.begin(), sentence.end(), item); it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        const std::string word = m[1].str();
        const auto at = static_cast<std::size_t>(m.position(0));
        if (word.rfind("face", 0) == 0) kind = counted::face;
        else if (word == "vertex ") kind = counted::vertex;
        else if (word == "edge (" || word == "from ") kind = counted::plain;
        else if (at != last || kind == counted::none) continue;
        const long index = std::stol(m[2].str());
        out += sentence.substr(last, at - last) + word + std::to_string(index + 1);
        if (kind == counted::face) out += " (line " + std::to_string(line_of(face_lines, index)) + ")";
        if (kind == counted::vertex) out += " (line " + std::to_string(line_of(vertex_lines, index)) + ")";
        last = at + static_cast<std::size_t>(m.length(0));
    }
    return out + sentence.substr(last);
}

int surface_command(int argc, char** argv) {
    surface_options o;
    std::string error;
    if (!parse_options(argc, argv, o, error)) {
        complain(error);
        return exit_bad_input;
    }
    if (o.help) return print_output(usage());
    obj_mesh mesh;
    if (!read_obj(o.file, mesh, error)) {
        complain(error);
        return exit_bad_input;
    }
    if (o.exact) return run(o, mesh, mesh.vertices, o.density);
    std::vector<std::array<double, 3>> vertices;
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
        std::array<double, 3> p;
        for (std::size_t i = 0; i < 3; ++i) p[i] = to_double(mesh.vertices[k][i]);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
            complain((o.file == "-" ? "" : o.file + ", ") + "line " + std::to_string(mesh.vertex_lines[k]) +
                     ": a coordinate is too large for double precision; try --exact");
            return exit_bad_input;
        }
        vertices.push_back(p);
    }
    const double density = to_double(o.density);
    if (!std::isfinite(density)) {
        complain("surface: --density is too large for double precision; try --exact");
        return exit_bad_input;
    }
    return run(o, mesh, vertices, density);
}

}  // namespace submoments_cli
