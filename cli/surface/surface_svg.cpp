// SPDX-License-Identifier: MIT
#include "surface/surface_svg.hpp"

#include "common/svg_basics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace submoments_cli {
namespace {

using vec = std::array<double, 3>;

vec cross(const vec& a, const vec& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const vec& a, const vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
vec unit(const vec& a) {
    const double n = std::sqrt(dot(a, a));
    return n > 0 ? vec{a[0] / n, a[1] / n, a[2] / n} : vec{0, 0, 0};
}

std::string color(double t) {  // from the curves' dark blue to their fill, t in [0, 1]
    const double dark[3] = {0x1f, 0x4e, 0x8c}, light[3] = {0xe8, 0xf0, 0xfa};
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(dark[0] + t * (light[0] - dark[0])),
                  static_cast<int>(dark[1] + t * (light[1] - dark[1])), static_cast<int>(dark[2] + t * (light[2] - dark[2])));
    return text;
}

}  // namespace

std::string surface_picture(const surface_picture_input& in) {
    using namespace svg_basics;
    // The viewer looks along -toward; x to the right, z up as far as the view allows.
    const vec toward = unit({2, -3, 2});
    const vec right = unit(cross({0, 0, 1}, toward));
    const vec up = cross(toward, right);
    const vec light = unit({1, -2, 4});
    const double width = 640, height = 560, margin = 36, top = 56;

    struct face {
        double depth;
        std::string points;
        double shade;
    };
    // The principal axes: semi-axes of the solid ellipsoid of the same mass and inertia,
    // a_k^2 = 5 (I_i + I_j - I_k) / (2 m), times the overshoot of the curves' pictures.
    std::array<std::array<vec, 2>, 3> ends{};
    const auto& I = in.principal_moments;
    for (int k = 0; k < 3; ++k) {
        const double s = in.mass > 0 ? 5 * (I[(k + 1) % 3] + I[(k + 2) % 3] - I[k]) / (2 * in.mass) : 0;
        const double length = axis_overshoot * std::sqrt(std::max(0.0, s));
        for (std::size_t i = 0; i < 3; ++i) {
            const double d = in.principal_axes[i][static_cast<std::size_t>(k)] * length;
            ends[static_cast<std::size_t>(k)][0][i] = in.centroid[i] - d;
            ends[static_cast<std::size_t>(k)][1][i] = in.centroid[i] + d;
        }
    }
    box bounds;
    for (const auto& p : in.vertices) bounds.add(dot(p, right), dot(p, up));
    for (const auto& e : ends)
        for (const auto& p : e) bounds.add(dot(p, right), dot(p, up));
    if (bounds.empty()) bounds.add(0, 0);
    const double span = std::max({bounds.width(), bounds.height(), 1e-300});
    view v;
    v.scale = std::min((width - 2 * margin) / std::max(bounds.width(), span * 1e-3),
                       (height - top - margin) / std::max(bounds.height(), span * 1e-3));
    v.cx = (bounds.x0 + bounds.x1) / 2;
    v.cy = (bounds.y0 + bounds.y1) / 2;
    v.sx = width / 2;
    v.sy = top + (height - top - margin) / 2;
    std::vector<face> visible;
    for (const auto& f : in.faces) {
        vec normal{0, 0, 0}, center{0, 0, 0};
        for (std::size_t k = 0; k < f.size(); ++k) {  // Newell's normal, outward for counter-clockwise faces
            const vec& a = in.vertices[static_cast<std::size_t>(f[k])];
            const vec& b = in.vertices[static_cast<std::size_t>(f[(k + 1) % f.size()])];
            normal = {normal[0] + (a[1] - b[1]) * (a[2] + b[2]), normal[1] + (a[2] - b[2]) * (a[0] + b[0]),
                      normal[2] + (a[0] - b[0]) * (a[1] + b[1])};
            for (int i = 0; i < 3; ++i) center[static_cast<std::size_t>(i)] += a[static_cast<std::size_t>(i)] / f.size();
        }
        normal = unit(normal);
        if (dot(normal, toward) <= 0) continue;  // facing away
        face g;
        g.depth = dot(center, toward);
        g.shade = 0.25 + 0.75 * std::max(0.0, dot(normal, light));
        for (int k : f) {
            const vec& p = in.vertices[static_cast<std::size_t>(k)];
            g.points += num(v.x(dot(p, right))) + "," + num(v.y(dot(p, up))) + " ";
        }
        visible.push_back(std::move(g));
    }
    std::sort(visible.begin(), visible.end(), [](const face& a, const face& b) { return a.depth < b.depth; });

    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" + num(height) +
                      "\" viewBox=\"0 0 " + num(width) + " " + num(height) + "\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += "<text x=\"" + num(width / 2) + "\" y=\"24\" font-family=\"sans-serif\" font-size=\"14\" text-anchor=\"middle\">" +
           escaped(in.title) + "</text>\n";
    svg += "<g stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
    for (const auto& g : visible) {
        const std::string c = color(g.shade);
        svg += "<polygon points=\"" + g.points + "\" fill=\"" + c + "\" stroke=\"" + c + "\"/>\n";
    }
    svg += "</g>\n";
    const char* axis_color[3] = {"#c0392b", "#27ae60", "#8e44ad"};
    for (int k = 0; k < 3; ++k) {
        const vec& a = ends[static_cast<std::size_t>(k)][0];
        const vec& b = ends[static_cast<std::size_t>(k)][1];
        svg += "<line x1=\"" + num(v.x(dot(a, right))) + "\" y1=\"" + num(v.y(dot(a, up))) + "\" x2=\"" +
               num(v.x(dot(b, right))) + "\" y2=\"" + num(v.y(dot(b, up))) + "\" stroke=\"" + axis_color[k] +
               "\" stroke-width=\"2\" stroke-dasharray=\"7,4\"/>\n";
    }
    const double cx = v.x(dot(in.centroid, right)), cy = v.y(dot(in.centroid, up));
    svg += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"4.5\" fill=\"" + moment_color +
           "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
    svg += "<text x=\"" + num(width / 2) + "\" y=\"" + num(height - 12) +
           "\" font-family=\"sans-serif\" font-size=\"12\" text-anchor=\"middle\" fill=\"#555\">centroid (dot) and "
           "principal axes, largest moment red, then green, purple</text>\n";
    svg += "</svg>\n";
    return svg;
}

}  // namespace submoments_cli
