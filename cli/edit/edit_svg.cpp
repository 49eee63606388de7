// SPDX-License-Identifier: MIT
#include "edit/edit_svg.hpp"

#include "common/svg_basics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace submoments_cli {
namespace {

using svg_basics::all_finite;
using svg_basics::approx;
using svg_basics::axis_overshoot;
using svg_basics::box;
using svg_basics::curve_color;
using svg_basics::escaped;
using svg_basics::legend_entry;
using svg_basics::legend_rows;
using svg_basics::fill_color;
using svg_basics::moment_color;
using svg_basics::num;
using svg_basics::pi;
using svg_basics::point_list;
using svg_basics::polygon_color;
using svg_basics::view;

constexpr double width = 760, margin = 24, title_height = 64;
constexpr double min_plot_height = 280, max_plot_height = 560;
constexpr double caption_height = 96;
constexpr const char* drag_color = "#d35400";
constexpr const char* before_color = "#7d98bb";  // the curve's colour, faded
constexpr const char* move_color = "#555555";

// The half-lengths of the drawn axes (major, minor) and the major axis's direction.
struct axes {
    bool valid = false;
    double cx = 0, cy = 0, ux = 1, uy = 0, major = 0, minor = 0;
};

axes axes_of(const edit_quantities& q) {
    axes a;
    if (!q.axes) return a;
    a.valid = true;
    a.cx = q.centroid[0];
    a.cy = q.centroid[1];
    a.ux = std::cos(q.principal_angle);
    a.uy = std::sin(q.principal_angle);
    // The ellipse with the region's moments has semi-axes 2 sqrt(lambda / area).
    a.major = axis_overshoot * 2 * std::sqrt(q.principal_moments[0] / q.mass);
    a.minor = axis_overshoot * 2 * std::sqrt(std::max(q.principal_moments[1], 0.0) / q.mass);
    return a;
}

void add_curve(box& b, const edit_curve& c) {
    for (const auto& p : c.control) b.add(p[0], p[1]);
    for (const auto& p : c.limit) b.add(p[0], p[1]);
    const axes a = axes_of(c.moments);
    if (!a.valid) return;
    for (double s : {-1.0, 1.0}) {
        b.add(a.cx + s * a.major * a.ux, a.cy + s * a.major * a.uy);
        b.add(a.cx - s * a.minor * a.uy, a.cy + s * a.minor * a.ux);
    }
}

// A number for the caption, 0 when it is below `negligible` (a rounding error of a kept 0).
std::string shown(double v, double negligible) { return std::abs(v) < negligible ? "0" : approx(v); }

std::string centroid_text(const edit_quantities& q, double negligible) {
    return "(" + shown(q.centroid[0], negligible) + ", " + shown(q.centroid[1], negligible) + ")";
}

std::string angle_text(const edit_quantities& q) {
    return q.axes ? shown(q.principal_angle * 180 / pi, 1e-9) + "\u00b0" : std::string("none");
}

void draw_axes(std::string& out, const edit_quantities& q, const view& v, bool before) {
    const axes a = axes_of(q);
    if (!a.valid) return;
    const auto line = [&](const char* which, double dx, double dy) {
        out += std::string("<line class=\"principal-axis ") + which + (before ? " before" : " after") + "\" x1=\"" +
               num(v.x(a.cx - dx)) + "\" y1=\"" + num(v.y(a.cy - dy)) + "\" x2=\"" + num(v.x(a.cx + dx)) +
               "\" y2=\"" + num(v.y(a.cy + dy)) + "\" stroke=\"" + moment_color +
               (before ? "\" stroke-opacity=\"0.3\" stroke-width=\"5\" stroke-linecap=\"round\"/>\n"
                       : "\" stroke-width=\"1.4\" stroke-dasharray=\"7 3 2 3\"/>\n");
    };
    line("major", a.major * a.ux, a.major * a.uy);
    line("minor", -a.minor * a.uy, a.minor * a.ux);
}

// An arrow from (x0, y0) to (x1, y1) on the screen, its head at the end; none when too short.
void draw_arrow(std::string& out, double x0, double y0, double x1, double y1) {
    const double length = std::hypot(x1 - x0, y1 - y0);
    if (length < 1) return;
    const double ux = (x1 - x0) / length, uy = (y1 - y0) / length;
    const double head = std::min(11.0, 0.6 * length), half = head * 0.45;
    const double bx = x1 - ux * head, by = y1 - uy * head;  // the base of the head
    out += "<g class=\"drag-arrow\">\n";
    out += "<line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(bx) + "\" y2=\"" + num(by) +
           "\" stroke=\"" + drag_color + "\" stroke-width=\"2\"/>\n";
    out += "<polygon points=\"" + num(x1) + "," + num(y1) + " " + num(bx - uy * half) + "," + num(by + ux * half) +
           " " + num(bx + uy * half) + "," + num(by - ux * half) + "\" fill=\"" + drag_color + "\"/>\n";
    out += "</g>\n";
}

// The legend in as many rows as the width needs; returns its height.
double draw_legend(std::string& out, double top) {
    const std::vector<legend_entry> entries = {
        {"<line x1=\"0\" y1=\"0\" x2=\"36\" y2=\"0\" stroke=\"" + std::string(before_color) +
             "\" stroke-width=\"1.6\" stroke-dasharray=\"6 4\"/>",
         "before"},
        {"<rect x=\"0\" y=\"-6\" width=\"36\" height=\"12\" fill=\"" + std::string(fill_color) + "\" stroke=\"" +
             curve_color + "\" stroke-width=\"2\"/>",
         "after"},
        {"<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"" + std::string(drag_color) +
             "\" stroke-width=\"2\"/><polygon points=\"36,0 26,4.5 26,-4.5\" fill=\"" + drag_color + "\"/>",
         "dragged point"},
        {"<circle cx=\"0\" cy=\"0\" r=\"2.5\" fill=\"white\" stroke=\"" + std::string(polygon_color) +
             "\"/><line x1=\"3\" y1=\"0\" x2=\"34\" y2=\"0\" stroke=\"" + move_color +
             "\" stroke-width=\"1.3\" stroke-dasharray=\"1.5 2\"/><circle cx=\"36\" cy=\"0\" r=\"2.8\" fill=\"" +
             polygon_color + "\"/>",
         "control points moved"},
        {"<circle cx=\"18\" cy=\"0\" r=\"7\" fill=\"none\" stroke=\"" + std::string(moment_color) +
             "\" stroke-width=\"1.5\"/><circle cx=\"18\" cy=\"0\" r=\"3.5\" fill=\"" + moment_color + "\"/>",
         "centroid before, after"},
        {"<line x1=\"0\" y1=\"0\" x2=\"36\" y2=\"0\" stroke=\"" + std::string(moment_color) +
             "\" stroke-opacity=\"0.3\" stroke-width=\"5\" stroke-linecap=\"round\"/><line x1=\"0\" y1=\"0\" "
             "x2=\"36\" y2=\"0\" stroke=\"" +
             moment_color + "\" stroke-width=\"1.4\" stroke-dasharray=\"7 3 2 3\"/>",
         "principal axes before, after"},
    };
    constexpr double half_row = 12;
    return legend_rows(out, entries, margin, width - margin, top + half_row, 20) - top + half_row + 8;
}

// The plot's height and its map from the plane: both curves, their polygons and their axes
// fill the frame below the title, with room for the marks and labels at the edge.
struct plot_layout {
    double height = min_plot_height;
    view v;
};

plot_layout layout_of(const box& world) {
    plot_layout l;
    const double room = width - 2 * margin;
    if (world.width() > 0)
        l.height = std::clamp(world.height() / world.width() * room, min_plot_height, max_plot_height);
    const double inner_x = room - 48, inner_y = l.height - 48;
    const double extent = std::max(world.width() / inner_x, world.height() / inner_y);
    l.v.scale = extent > 0 ? 1 / extent : 1;
    l.v.cx = (world.x0 + world.x1) / 2;
    l.v.cy = (world.y0 + world.y1) / 2;
    l.v.sx = width / 2;
    l.v.sy = title_height + l.height / 2;
    return l;
}

// The limit curves and control polygons: after, filled, under everything; before, dashed, over it.
void draw_curves(std::string& out, const edit_picture& p, const view& v) {
    out += "<polygon class=\"limit-curve after\" points=\"" + point_list(p.after.limit, v) + "\" fill=\"" +
           fill_color + "\" stroke=\"" + curve_color + "\" stroke-width=\"2.2\" stroke-linejoin=\"round\"/>\n";
    out += "<polygon class=\"limit-curve before\" points=\"" + point_list(p.before.limit, v) +
           "\" fill=\"none\" stroke=\"" + before_color +
           "\" stroke-width=\"1.6\" stroke-dasharray=\"6 4\" stroke-linejoin=\"round\"/>\n";
    out += "<polygon class=\"control-polygon before\" points=\"" + point_list(p.before.control, v) +
           "\" fill=\"none\" stroke=\"" + polygon_color +
           "\" stroke-opacity=\"0.55\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n";
    out += "<polygon class=\"control-polygon after\" points=\"" + point_list(p.after.control, v) +
           "\" fill=\"none\" stroke=\"" + polygon_color + "\" stroke-width=\"1\"/>\n";
}

// Where the free control points went: each from a hollow dot (before) along a thin line to a
// filled one (after).
void draw_free_points(std::string& out, const edit_picture& p, const std::vector<bool>& dragged, const view& v) {
    for (std::size_t k = 0; k < p.after.control.size() && k < p.before.control.size(); ++k) {
        const double x0 = v.x(p.before.control[k][0]), y0 = v.y(p.before.control[k][1]);
        const double x1 = v.x(p.after.control[k][0]), y1 = v.y(p.after.control[k][1]);
        out += "<circle class=\"control-point before\" cx=\"" + num(x0) + "\" cy=\"" + num(y0) +
               "\" r=\"2.5\" fill=\"white\" stroke=\"" + polygon_color + "\" stroke-width=\"1\"/>\n";
        if (!dragged[k] && std::hypot(x1 - x0, y1 - y0) >= 0.5)
            out += "<line class=\"point-move\" x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x1) +
                   "\" y2=\"" + num(y1) + "\" stroke=\"" + move_color +
                   "\" stroke-width=\"1.3\" stroke-dasharray=\"1.5 2\"/>\n";
    }
    for (std::size_t k = 0; k < p.after.control.size(); ++k)
        if (!dragged[k])
            out += "<circle class=\"control-point after\" cx=\"" + num(v.x(p.after.control[k][0])) + "\" cy=\"" +
                   num(v.y(p.after.control[k][1])) + "\" r=\"2.8\" fill=\"" + polygon_color + "\"/>\n";
}

// The dragged points: an arrow from where each was, a dot where it is, and its number.
void draw_dragged_points(std::string& out, const edit_picture& p, const view& v) {
    for (std::size_t k : p.dragged) {
        if (k >= p.after.control.size() || k >= p.before.control.size()) continue;
        const double x0 = v.x(p.before.control[k][0]), y0 = v.y(p.before.control[k][1]);
        const double x1 = v.x(p.after.control[k][0]), y1 = v.y(p.after.control[k][1]);
        draw_arrow(out, x0, y0, x1, y1);
        out += "<circle class=\"dragged-point\" data-index=\"" + std::to_string(k) + "\" cx=\"" + num(x1) +
               "\" cy=\"" + num(y1) + "\" r=\"5\" fill=\"" + drag_color + "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
        out += "<text class=\"point-label\" x=\"" + num(x1 + 8) + "\" y=\"" + num(y1 - 8) + "\" font-size=\"12\" fill=\"" +
               drag_color + "\">" + std::to_string(k) + "</text>\n";
    }
}

// The centroids: a ring before, a dot after (inside the ring when the centroid is kept).
void draw_centroids(std::string& out, const edit_picture& p, const view& v) {
    const auto& b = p.before.moments.centroid;
    const auto& a = p.after.moments.centroid;
    out += "<circle class=\"centroid before\" cx=\"" + num(v.x(b[0])) + "\" cy=\"" + num(v.y(b[1])) +
           "\" r=\"7\" fill=\"none\" stroke=\"" + moment_color + "\" stroke-width=\"1.5\"/>\n";
    out += "<circle class=\"centroid after\" cx=\"" + num(v.x(a[0])) + "\" cy=\"" + num(v.y(a[1])) +
           "\" r=\"3.5\" fill=\"" + moment_color + "\"/>\n";
}

// The caption below the plot at `top`: a small table of the area, the centroid and the major
// axis before, after, and as the drag alone left them. `size` is that of the drawing, for
// what counts as a rounding error of 0.
void draw_caption(std::string& out, const edit_picture& p, double top, double size) {
    const double negligible = 1e-9 * (size > 0 ? size : 1);
    const double row = 19, base = top + 22;
    const double column[] = {margin, margin + 200, margin + 320, margin + 520};
    const auto cell = [&](int c, int r, const std::string& text, const char* style) {
        out += "<text class=\"caption\" x=\"" + num(column[c]) + "\" y=\"" + num(base + r * row) +
               "\" font-size=\"13\"" + style + ">" + escaped(text) + "</text>\n";
    };
    const auto table_row = [&](int r, const std::string& label, const edit_quantities& q, const char* style) {
        cell(0, r, label, style);
        cell(1, r, shown(q.area, negligible * negligible), style);
        cell(2, r, centroid_text(q, negligible), style);
        cell(3, r, angle_text(q), style);
    };
    const char* const header = " fill=\"#777\" font-style=\"italic\"";
    cell(1, 0, "area", header);
    cell(2, 0, "centroid", header);
    cell(3, 0, "major axis", header);
    table_row(1, "before", p.before.moments, "");
    table_row(2, "after", p.after.moments, " font-weight=\"bold\"");
    if (p.has_dragged_only) table_row(3, "dragged, not restored", p.dragged_only, " fill=\"#777\"");
}

}  // namespace

std::string edit_svg(const edit_picture& p) {
    box world;
    add_curve(world, p.before);
    add_curve(world, p.after);
    const plot_layout plot = layout_of(world);
    const view& v = plot.v;

    std::string out = "<rect class=\"frame\" x=\"" + num(margin) + "\" y=\"" + num(title_height) +
                      "\" width=\"" + num(width - 2 * margin) + "\" height=\"" + num(plot.height) +
                      "\" rx=\"6\" fill=\"none\" stroke=\"#e2e2e2\"/>\n";
    if (all_finite(p.before.control) && all_finite(p.before.limit) && all_finite(p.after.control) &&
        all_finite(p.after.limit)) {
        std::vector<bool> dragged(p.after.control.size(), false);
        for (std::size_t k : p.dragged)
            if (k < dragged.size()) dragged[k] = true;
        draw_curves(out, p, v);
        draw_free_points(out, p, dragged, v);
        draw_axes(out, p.before.moments, v, true);
        draw_axes(out, p.after.moments, v, false);
        draw_dragged_points(out, p, v);
        draw_centroids(out, p, v);
    } else {
        out += "<text x=\"" + num(width / 2) + "\" y=\"" + num(title_height + plot.height / 2) +
               "\" text-anchor=\"middle\" font-size=\"12\">coordinates beyond double range</text>\n";
    }
    draw_caption(out, p, title_height + plot.height, std::max(world.width(), world.height()));
    std::string legend;
    const double legend_height = draw_legend(legend, title_height + plot.height + caption_height);
    const double height = title_height + plot.height + caption_height + legend_height;

    return svg_basics::document_start(width, height) + "<text class=\"title\" x=\"" + num(margin) +
           "\" y=\"28\" font-size=\"17\">" + escaped(p.title) + "</text>\n" + "<text class=\"kept\" x=\"" +
           num(margin) + "\" y=\"50\" font-size=\"13.5\" font-weight=\"bold\" fill=\"" + moment_color + "\">" +
           escaped(p.kept) + "</text>\n" + out + legend + "</svg>\n";
}

}  // namespace submoments_cli
