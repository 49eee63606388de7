// SPDX-License-Identifier: MIT
#include "moments/svg.hpp"

#include "common/svg_basics.hpp"

#include <algorithm>
#include <cmath>

namespace submoments_cli {
namespace {

constexpr double cell_width = 320, caption_height = 70;
constexpr double max_plot_height = 280, min_plot_height = 150;
constexpr double padding = 14, title_height = 40;
constexpr int max_columns = 4;

using svg_basics::approx;
using svg_basics::axis_overshoot;
using svg_basics::box;
using svg_basics::curve_color;
using svg_basics::escaped;
using svg_basics::fill_color;
using svg_basics::moment_color;
using svg_basics::num;
using svg_basics::pi;
using svg_basics::point_list;
using svg_basics::polygon_color;
using svg_basics::view;

// "17/16 ≈ 1.0625" when the exact value is short, otherwise the approximation alone.
std::string caption_value(const quantity& v, bool exact) {
    if (exact && !v.exact.empty()) {
        if (v.exact == approx(v.value)) return v.exact;
        if (v.exact.size() <= 16) return v.exact + " \u2248 " + approx(v.value);
        return "\u2248 " + approx(v.value);
    }
    return approx(v.value);
}

bool all_finite(const curve_list<double>& curves) {
    return std::all_of(curves.begin(), curves.end(), [](const auto& pts) { return svg_basics::all_finite(pts); });
}

// One closed subpath per curve: "M x,y L x,y x,y ... Z M ...".
std::string path_data(const curve_list<double>& curves, const view& v) {
    std::string d;
    for (const auto& pts : curves) {
        for (std::size_t i = 0; i < pts.size(); ++i)
            d += std::string(d.empty() ? "" : " ") + (i == 0 ? "M " : i == 1 ? "L " : "") + num(v.x(pts[i][0])) +
                 "," + num(v.y(pts[i][1]));
        if (!pts.empty()) d += " Z";
    }
    return d;
}

// What a panel shows, in world coordinates: polygon, curve and the drawn axes.
box content_box(const panel& pn) {
    const principal_axes axes = principal_axes_of(pn);
    const double cx = axes.cx, cy = axes.cy;
    const double ux = std::cos(axes.angle), uy = std::sin(axes.angle);
    box b;
    for (const auto* curves : {&pn.control, &pn.curve})
        for (const auto& pts : *curves)
            for (const auto& p : pts) b.add(p[0], p[1]);
    if (axes.valid) {
        for (double s : {-axis_overshoot, axis_overshoot}) {
            b.add(cx + s * axes.major * ux, cy + s * axes.major * uy);
            b.add(cx - s * axes.minor * uy, cy + s * axes.minor * ux);
        }
    }
    return b;
}

void draw_panel(std::string& out, const panel& pn, double left, double top, double plot_height) {
    const scheme_report& r = *pn.report;
    const principal_axes axes = principal_axes_of(pn);
    const double cx = r.centroid[0].value, cy = r.centroid[1].value;  // the centroid reported
    const double ax = axes.cx, ay = axes.cy;                           // the same, in double
    const double ux = std::cos(axes.angle), uy = std::sin(axes.angle);
    const double cell_height = plot_height + caption_height;

    out += "<g class=\"panel\" data-scheme=\"" + escaped(r.scheme) + "\">\n";
    if (!r.mask.empty()) {  // the caption has room for the name only
        std::string weights;
        for (const auto& a : r.mask) weights += (weights.empty() ? "" : ", ") + a;
        out += "<title>" + escaped(r.scheme + ": mask " + weights) + "</title>\n";
    }
    out += "<rect x=\"" + num(left + 4) + "\" y=\"" + num(top + 4) + "\" width=\"" +
           num(cell_width - 8) + "\" height=\"" + num(cell_height - 8) +
           "\" rx=\"6\" fill=\"none\" stroke=\"#e2e2e2\"/>\n";

    const bool drawable = all_finite(pn.control) && all_finite(pn.curve) &&
                          (!r.has_centroid || (std::isfinite(cx) && std::isfinite(cy)));
    if (drawable) {
        const box b = content_box(pn);
        const double w = std::max(b.width(), 0.0), h = std::max(b.height(), 0.0);
        const double room_x = cell_width - 2 * padding, room_y = plot_height - 2 * padding;
        view v;
        const double extent = std::max(w / room_x, h / room_y);
        v.scale = extent > 0 ? 1 / extent : 1;
        v.cx = (b.x0 + b.x1) / 2;
        v.cy = (b.y0 + b.y1) / 2;
        v.sx = left + cell_width / 2;
        v.sy = top + plot_height / 2 + 4;

        // The region: every limit curve, filled together by their winding.
        out += "<path class=\"limit-curve\" d=\"" + path_data(pn.curve, v) + "\" fill=\"" + fill_color +
               "\" fill-rule=\"nonzero\" stroke=\"" + curve_color +
               "\" stroke-width=\"2\" stroke-linejoin=\"round\"/>\n";
        for (const auto& c : pn.control)
            out += "<polygon class=\"control-polygon\" points=\"" + point_list(c, v) + "\" fill=\"none\" stroke=\"" +
                   polygon_color + "\" stroke-width=\"1\" stroke-dasharray=\"5 3\"/>\n";
        for (const auto& c : pn.control)
            for (const auto& p : c)
                out += "<circle class=\"control-point\" cx=\"" + num(v.x(p[0])) + "\" cy=\"" +
                       num(v.y(p[1])) + "\" r=\"2.5\" fill=\"" + polygon_color + "\"/>\n";
        if (axes.valid) {
            const double deg = -axes.angle * 180 / pi;  // y is flipped
            out += "<ellipse class=\"inertia-ellipse\" cx=\"" + num(v.x(ax)) + "\" cy=\"" +
                   num(v.y(ay)) + "\" rx=\"" + num(axes.major * v.scale) + "\" ry=\"" +
                   num(axes.minor * v.scale) + "\" transform=\"rotate(" + num(deg) + " " +
                   num(v.x(ax)) + " " + num(v.y(ay)) + ")\" fill=\"none\" stroke=\"" +
                   moment_color + "\" stroke-width=\"1.3\"/>\n";
            auto line = [&](const char* which, double dx, double dy) {
                out += std::string("<line class=\"principal-axis ") + which + "\" x1=\"" +
                       num(v.x(ax - dx)) + "\" y1=\"" + num(v.y(ay - dy)) + "\" x2=\"" +
                       num(v.x(ax + dx)) + "\" y2=\"" + num(v.y(ay + dy)) + "\" stroke=\"" +
                       moment_color + "\" stroke-width=\"1.3\" stroke-dasharray=\"7 3 2 3\"/>\n";
            };
            line("major", axis_overshoot * axes.major * ux, axis_overshoot * axes.major * uy);
            line("minor", -axis_overshoot * axes.minor * uy, axis_overshoot * axes.minor * ux);
        }
        if (r.has_centroid)
            out += "<circle class=\"centroid\" cx=\"" + num(v.x(cx)) + "\" cy=\"" + num(v.y(cy)) +
                   "\" r=\"4.5\" fill=\"" + moment_color + "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
    } else {
        out += "<text x=\"" + num(left + cell_width / 2) + "\" y=\"" + num(top + plot_height / 2) +
               "\" text-anchor=\"middle\" font-size=\"12\">coordinates beyond double range</text>\n";
    }

    // Caption: scheme, area, centroid.
    const double base = top + plot_height + 16;
    std::string name(r.scheme);
    if (!r.tension.empty()) name += " (\u03c9 = " + std::string(r.tension) + ")";
    out += "<text class=\"caption\" x=\"" + num(left + cell_width / 2) + "\" y=\"" + num(base) +
           "\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" + escaped(name) +
           "</text>\n";
    out += "<text class=\"caption\" x=\"" + num(left + cell_width / 2) + "\" y=\"" + num(base + 19) +
           "\" text-anchor=\"middle\" font-size=\"12.5\">area " +
           escaped(caption_value(r.area, r.exact)) + "</text>\n";
    const std::string centroid =
        r.has_centroid ? "centroid (" + approx(cx) + ", " + approx(cy) + ")"
                       : std::string("zero area: no centroid");
    out += "<text class=\"caption\" x=\"" + num(left + cell_width / 2) + "\" y=\"" + num(base + 36) +
           "\" text-anchor=\"middle\" font-size=\"12.5\" fill=\"#555\">" + escaped(centroid) +
           "</text>\n";
    out += "</g>\n";
}

void draw_legend(std::string& out, double left, double top, double cell_height) {
    out += "<g class=\"legend\" font-size=\"13\">\n";
    double y = top + cell_height / 2 - 68;
    const double x = left + 40, text_x = left + 100;
    auto label = [&](const char* text) {
        out += "<text x=\"" + num(text_x) + "\" y=\"" + num(y + 4.5) + "\">" + text + "</text>\n";
        y += 34;
    };
    out += "<line x1=\"" + num(x) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + 44) + "\" y2=\"" +
           num(y) + "\" stroke=\"" + polygon_color + "\" stroke-dasharray=\"5 3\"/>\n";
    out += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"2.5\" fill=\"" + polygon_color +
           "\"/><circle cx=\"" + num(x + 44) + "\" cy=\"" + num(y) + "\" r=\"2.5\" fill=\"" +
           polygon_color + "\"/>\n";
    label("control polygon");
    out += "<rect x=\"" + num(x) + "\" y=\"" + num(y - 7) + "\" width=\"44\" height=\"14\" fill=\"" +
           fill_color + "\" stroke=\"" + curve_color + "\" stroke-width=\"2\"/>\n";
    label("limit curve");
    out += "<circle cx=\"" + num(x + 22) + "\" cy=\"" + num(y) + "\" r=\"4.5\" fill=\"" + moment_color +
           "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
    label("centroid");
    out += "<line x1=\"" + num(x) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + 44) + "\" y2=\"" +
           num(y) + "\" stroke=\"" + moment_color + "\" stroke-width=\"1.3\" stroke-dasharray=\"7 3 2 3\"/>\n";
    label("principal axes");
    out += "<ellipse cx=\"" + num(x + 22) + "\" cy=\"" + num(y) + "\" rx=\"22\" ry=\"9\" fill=\"none\" stroke=\"" +
           moment_color + "\" stroke-width=\"1.3\"/>\n";
    label("ellipse of equal inertia");
    out += "</g>\n";
}

}  // namespace

principal_axes principal_axes_of(const panel& pn) {
    principal_axes a;
    if (!pn.mass || !pn.report->has_centroid) return a;
    const submoments::mass_data<double>& m = *pn.mass;
    const auto axes = submoments::principal_axes(m);
    const double lambda1 = axes.moments[0], lambda2 = axes.moments[1];
    if (!(lambda1 > 0) || !(m.mass > 0)) return a;
    a.valid = true;
    a.cx = m.center[0];
    a.cy = m.center[1];
    a.angle = axes.angle;
    a.major = 2 * std::sqrt(lambda1 / m.mass);
    a.minor = lambda2 > 0 ? 2 * std::sqrt(lambda2 / m.mass) : 0;
    return a;
}

std::string svg_picture(std::string_view title, const std::vector<panel>& panels) {
    const int cells = static_cast<int>(panels.size()) + 1;  // the last one is the legend
    const int columns = std::min(cells, max_columns);
    const int rows = (cells + columns - 1) / columns;
    // As tall as the most upright panel needs, so that wide curves leave no empty band.
    double plot_height = min_plot_height;
    for (const panel& pn : panels) {
        if (!all_finite(pn.control) || !all_finite(pn.curve)) continue;
        const box b = content_box(pn);
        const double w = b.width(), h = b.height();
        const double room_x = cell_width - 2 * padding;
        const double needed = w > 0 ? h / w * room_x + 2 * padding : max_plot_height;
        plot_height = std::max(plot_height, std::min(needed, max_plot_height));
    }
    const double cell_height = plot_height + caption_height;
    const double width = columns * cell_width, height = title_height + rows * cell_height;

    std::string out = svg_basics::document_start(width, height);
    out += "<text class=\"title\" x=\"16\" y=\"27\" font-size=\"17\">" + escaped(title) + "</text>\n";
    for (int i = 0; i < cells; ++i) {
        const double left = (i % columns) * cell_width;
        const double top = title_height + (i / columns) * cell_height;
        if (i + 1 < cells) draw_panel(out, panels[static_cast<std::size_t>(i)], left, top, plot_height);
        else draw_legend(out, left, top, cell_height);
    }
    out += "</svg>\n";
    return out;
}

}  // namespace submoments_cli
