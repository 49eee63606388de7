#include "edit_svg.hpp"

#include "svg_basics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace submoments_cli {
namespace {

using svg_basics::approx;
using svg_basics::curve_color;
using svg_basics::escaped;
using svg_basics::fill_color;
using svg_basics::moment_color;
using svg_basics::num;
using svg_basics::polygon_color;

constexpr double width = 760, margin = 24, title_height = 64;
constexpr double min_plot_height = 280, max_plot_height = 560;
constexpr double caption_height = 96;
constexpr const char* drag_color = "#d35400";
constexpr const char* before_color = "#7d98bb";  // the curve's colour, faded
constexpr const char* move_color = "#555555";
constexpr double axis_overshoot = 1.3;          // axes a little longer than the ellipse of equal inertia
constexpr double pi = 3.14159265358979323846;

struct box {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    void add(double x, double y) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    }
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
};

// World to screen: one scale on both axes, y up, the world's box centred on the screen's.
struct view {
    double scale = 1, cx = 0, cy = 0, sx = 0, sy = 0;
    double x(double wx) const { return sx + (wx - cx) * scale; }
    double y(double wy) const { return sy - (wy - cy) * scale; }
};

bool finite(const std::vector<std::array<double, 2>>& points) {
    return std::all_of(points.begin(), points.end(),
                       [](const auto& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); });
}

std::string point_list(const std::vector<std::array<double, 2>>& points, const view& v) {
    std::string s;
    for (const auto& p : points) s += (s.empty() ? "" : " ") + num(v.x(p[0])) + "," + num(v.y(p[1]));
    return s;
}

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
    struct entry {
        std::string sample, text;  // the sample drawn from (0, 0) to (36, 0)
    };
    const entry entries[] = {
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
    constexpr double line_height = 24, character = 7.2;  // about DejaVu Sans at 12.5
    out += "<g class=\"legend\" font-size=\"12.5\">\n";
    double x = margin, y = top + line_height / 2;
    for (const entry& e : entries) {
        const double entry_width = 44 + character * static_cast<double>(e.text.size()) + 20;
        if (x > margin && x + entry_width > width - margin) {
            x = margin;
            y += line_height;
        }
        out += "<g transform=\"translate(" + num(x) + " " + num(y) + ")\">" + e.sample + "<text x=\"44\" y=\"4.5\">" +
               escaped(e.text) + "</text></g>\n";
        x += entry_width;
    }
    out += "</g>\n";
    return y - top + line_height / 2 + 8;
}

}  // namespace

std::string edit_svg(const edit_picture& p) {
    std::string out;
    const bool drawable = finite(p.before.control) && finite(p.before.limit) && finite(p.after.control) &&
                          finite(p.after.limit);
    box world;
    add_curve(world, p.before);
    add_curve(world, p.after);
    const double room = width - 2 * margin;
    const double plot_height =
        world.width() > 0 ? std::clamp(world.height() / world.width() * room, min_plot_height, max_plot_height)
                          : min_plot_height;
    const double size = std::max(world.width(), world.height());

    view v;
    const double inner_x = room - 48, inner_y = plot_height - 48;  // room for the marks and labels at the edge
    const double extent = std::max(world.width() / inner_x, world.height() / inner_y);
    v.scale = extent > 0 ? 1 / extent : 1;
    v.cx = (world.x0 + world.x1) / 2;
    v.cy = (world.y0 + world.y1) / 2;
    v.sx = width / 2;
    v.sy = title_height + plot_height / 2;

    out += "<rect class=\"frame\" x=\"" + num(margin) + "\" y=\"" + num(title_height) + "\" width=\"" + num(room) +
           "\" height=\"" + num(plot_height) + "\" rx=\"6\" fill=\"none\" stroke=\"#e2e2e2\"/>\n";
    if (drawable) {
        // After, filled, under everything; before, dashed, over it.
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

        // Where each point went: the dragged ones with an arrow, the others with a thin line.
        std::vector<bool> dragged(p.after.control.size(), false);
        for (std::size_t k : p.dragged)
            if (k < dragged.size()) dragged[k] = true;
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

        draw_axes(out, p.before.moments, v, true);
        draw_axes(out, p.after.moments, v, false);

        for (std::size_t k : p.dragged) {
            if (k >= p.after.control.size() || k >= p.before.control.size()) continue;
            const double x0 = v.x(p.before.control[k][0]), y0 = v.y(p.before.control[k][1]);
            const double x1 = v.x(p.after.control[k][0]), y1 = v.y(p.after.control[k][1]);
            draw_arrow(out, x0, y0, x1, y1);
            out += "<circle class=\"dragged-point\" data-index=\"" + std::to_string(k) + "\" cx=\"" + num(x1) +
                   "\" cy=\"" + num(y1) + "\" r=\"5\" fill=\"" + drag_color +
                   "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
            out += "<text class=\"point-label\" x=\"" + num(x1 + 8) + "\" y=\"" + num(y1 - 8) + "\" font-size=\"12\" fill=\"" +
                   drag_color + "\">" + std::to_string(k) + "</text>\n";
        }

        const auto& b = p.before.moments.centroid;
        const auto& a = p.after.moments.centroid;
        out += "<circle class=\"centroid before\" cx=\"" + num(v.x(b[0])) + "\" cy=\"" + num(v.y(b[1])) +
               "\" r=\"7\" fill=\"none\" stroke=\"" + moment_color + "\" stroke-width=\"1.5\"/>\n";
        out += "<circle class=\"centroid after\" cx=\"" + num(v.x(a[0])) + "\" cy=\"" + num(v.y(a[1])) +
               "\" r=\"3.5\" fill=\"" + moment_color + "\"/>\n";
    } else {
        out += "<text x=\"" + num(width / 2) + "\" y=\"" + num(title_height + plot_height / 2) +
               "\" text-anchor=\"middle\" font-size=\"12\">coordinates beyond double range</text>\n";
    }

    // The caption: a small table of the area, the centroid and the major axis before, after,
    // and as the drag alone left them.
    const double negligible = 1e-9 * (size > 0 ? size : 1);
    const double row = 19, base = title_height + plot_height + 22;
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
    std::string legend;
    const double legend_height = draw_legend(legend, title_height + plot_height + caption_height);
    const double height = title_height + plot_height + caption_height + legend_height;

    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" + num(height) +
           "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
           "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += "<text class=\"title\" x=\"" + num(margin) + "\" y=\"28\" font-size=\"17\">" + escaped(p.title) + "</text>\n";
    svg += "<text class=\"kept\" x=\"" + num(margin) + "\" y=\"50\" font-size=\"13.5\" font-weight=\"bold\" fill=\"" +
           moment_color + "\">" + escaped(p.kept) + "</text>\n";
    return svg + out + legend + "</svg>\n";
}

}  // namespace submoments_cli
