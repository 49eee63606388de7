// SPDX-License-Identifier: MIT
#include "trace/trace_svg.hpp"

#include "common/svg_basics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace submoments_cli {
namespace {

using svg_basics::approx;
using svg_basics::curve_color;
using svg_basics::escaped;
using svg_basics::legend_entry;
using svg_basics::legend_rows;
using svg_basics::fill_color;
using svg_basics::moment_color;
using svg_basics::num;
using svg_basics::polygon_color;

// A grid of cells: the path in the middle ones, the exhibits in those around it.
constexpr double cell_width = 220, cell_height = 170, title_height = 44;
constexpr double plot_padding = 18, caption_height = 36;
constexpr const char* path_color = "#1f4e8c";
constexpr const char* grid_color = "#e6e6e6";
constexpr const char* leader_color = "#b0b0b0";

struct point {
    double x = 0, y = 0;
};

using svg_basics::box;

// World to screen: the same scale on both axes, y up, `world` centred in `screen`.
struct view {
    double scale = 1, cx = 0, cy = 0, sx = 0, sy = 0;
    view() = default;
    view(const box& world, const box& screen) {
        const double w = std::max(world.width(), 0.0), h = std::max(world.height(), 0.0);
        const double extent = std::max(w / screen.width(), h / screen.height());
        scale = extent > 0 ? 1 / extent : 1;
        cx = (world.x0 + world.x1) / 2;
        cy = (world.y0 + world.y1) / 2;
        sx = (screen.x0 + screen.x1) / 2;
        sy = (screen.y0 + screen.y1) / 2;
    }
    point at(double wx, double wy) const { return {sx + (wx - cx) * scale, sy - (wy - cy) * scale}; }
    double world_x(double x) const { return cx + (x - sx) / scale; }
    double world_y(double y) const { return cy - (y - sy) / scale; }
};

// A tension for a label: the fraction when it is short, else five digits.
std::string tension_label(const mpq_class& w) {
    const std::string exact = w.get_str();
    if (exact.size() <= 8) return exact;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.5g", w.get_d());
    return buffer;
}

// "= 1/32", or "\u2248 0.19273" when the fraction is too long to show.
std::string tension_value(const mpq_class& w) {
    return (w.get_str().size() <= 8 ? "= " : "\u2248 ") + tension_label(w);
}

std::string range_label(const tension_range& r) {
    return tension_label(r.low) + (r.low_included ? " \u2264 " : " < ") + "\u03c9" +
           (r.high_included ? " \u2264 " : " < ") + tension_label(r.high);
}

std::string point_list(const std::vector<point>& points) {
    std::string s;
    for (const point& p : points) s += (s.empty() ? "" : " ") + num(p.x) + "," + num(p.y);
    return s;
}

bool finite(const traced_tension& t) {
    return t.has_centroid && std::isfinite(t.centroid[0].value) && std::isfinite(t.centroid[1].value);
}

// The part of the plane the plot shows: the whole path when it stays near the valid part and
// the exhibits, else those with a margin (a path that runs off to a pole is cut, as the
// paper cuts its last exhibit).
box plotted_region(const trace_options& o, const std::vector<traced_tension>& tensions) {
    box all, core;
    for (const auto& t : tensions) {
        if (!finite(t)) continue;
        const double x = t.centroid[0].value, y = t.centroid[1].value;
        all.add(x, y);
        if (t.valid || t.exhibit || !o.range.contains(t.tension)) core.add(x, y);
    }
    if (core.empty()) return all;
    constexpr double reach = 8;  // how far beyond the core the plot may reach, in its sizes
    const double size = std::max({core.width(), core.height(), 1e-9 * (std::abs(core.x0) + std::abs(core.y0) + 1)});
    box r;
    r.x0 = std::max(all.x0, core.x0 - reach * size);
    r.x1 = std::min(all.x1, core.x1 + reach * size);
    r.y0 = std::max(all.y0, core.y0 - reach * size);
    r.y1 = std::min(all.y1, core.y1 + reach * size);
    return r;
}

// About `count` round values in [low, high], at least two: multiples of 1, 2 or 5 times a
// power of ten.
std::vector<double> ticks(double low, double high, int count) {
    std::vector<double> r;
    if (!(high > low)) return r;
    for (; r.size() < 2 && count < 64; count *= 2) {
        r.clear();
        const double raw = (high - low) / count, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
        double step = magnitude;
        for (double m : {1.0, 2.0, 5.0, 10.0})
            if (m * magnitude >= raw) {
                step = m * magnitude;
                break;
            }
        for (double k = std::ceil(low / step); k * step <= high; ++k) r.push_back(k == 0 ? 0 : k * step);
    }
    return r;
}

struct grid {
    int columns = 4, rows = 4;
    bool exhibits = true;  ///< a ring of cells for them around the plot; else the plot fills it

    /// Cell (column, row), in screen coordinates.
    box cell(int column, int row) const {
        box b;
        b.add(column * cell_width, title_height + row * cell_height);
        b.add((column + 1) * cell_width, title_height + (row + 1) * cell_height);
        return b;
    }
    /// Where the path goes.
    box frame() const {
        const int ring = exhibits ? 1 : 0;
        box b;
        b.add(cell(ring, ring).x0 + plot_padding, cell(ring, ring).y0 + plot_padding);
        b.add(cell(columns - 1 - ring, rows - 1 - ring).x1 - plot_padding,
              cell(columns - 1 - ring, rows - 1 - ring).y1 - plot_padding);
        return b;
    }
    /// The cells around the plot, clockwise from the top left.
    std::vector<box> ring() const {
        std::vector<box> cells;
        if (!exhibits) return cells;
        for (int c = 0; c < columns; ++c) cells.push_back(cell(c, 0));
        for (int r = 1; r < rows - 1; ++r) cells.push_back(cell(columns - 1, r));
        for (int c = columns - 1; c >= 0; --c) cells.push_back(cell(c, rows - 1));
        for (int r = rows - 2; r >= 1; --r) cells.push_back(cell(0, r));
        return cells;
    }
};

// Of three grids with twelve cells around the plot, the one whose plot has the shape of the
// path: wide, square or tall.
grid grid_for(const box& region, bool exhibits) {
    grid best;
    double best_misfit = std::numeric_limits<double>::infinity();
    const double shape = region.height() > 0 ? region.width() / region.height() : 1e9;
    for (const grid g : {grid{5, 3, exhibits}, grid{4, 4, exhibits}, grid{3, 5, exhibits}}) {
        const box f = g.frame();
        const double misfit = std::abs(std::log(shape / (f.width() / f.height())));
        if (misfit < best_misfit) {
            best = g;
            best_misfit = misfit;
        }
    }
    return best;
}

double distance(const point& a, const box& b) {
    return std::hypot(a.x - (b.x0 + b.x1) / 2, a.y - (b.y0 + b.y1) / 2);
}

// Which cell shows which mark: the shortest lines in all, from a greedy start improved by
// swaps and moves until none shortens them (which also uncrosses them).
std::vector<std::size_t> assign_cells(const std::vector<point>& marks, const std::vector<box>& cells) {
    std::vector<std::size_t> slot(marks.size());
    std::vector<bool> used(cells.size(), false);
    for (std::size_t i = 0; i < marks.size(); ++i) {
        std::size_t best = 0;
        double best_distance = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < cells.size(); ++c)
            if (!used[c] && distance(marks[i], cells[c]) < best_distance) {
                best = c;
                best_distance = distance(marks[i], cells[c]);
            }
        slot[i] = best;
        used[best] = true;
    }
    for (bool improved = true; improved;) {
        improved = false;
        for (std::size_t i = 0; i < marks.size(); ++i) {
            for (std::size_t j = i + 1; j < marks.size(); ++j) {
                const double now = distance(marks[i], cells[slot[i]]) + distance(marks[j], cells[slot[j]]);
                const double swapped = distance(marks[i], cells[slot[j]]) + distance(marks[j], cells[slot[i]]);
                if (swapped < now - 1e-9) {
                    std::swap(slot[i], slot[j]);
                    improved = true;
                }
            }
            for (std::size_t c = 0; c < cells.size(); ++c)
                if (!used[c] && distance(marks[i], cells[c]) < distance(marks[i], cells[slot[i]]) - 1e-9) {
                    used[slot[i]] = false;
                    used[c] = true;
                    slot[i] = c;
                    improved = true;
                }
        }
    }
    return slot;
}

void draw_exhibit(std::string& out, const traced_tension& t, const box& c, const view& v, int id) {
    const std::string label = tension_value(t.tension);
    out += "<g class=\"exhibit\" data-tension=\"" + t.tension.get_str() + "\">\n";
    out += "<rect x=\"" + num(c.x0 + 6) + "\" y=\"" + num(c.y0 + 6) + "\" width=\"" + num(c.width() - 12) +
           "\" height=\"" + num(c.height() - 12) + "\" rx=\"6\" fill=\"white\" stroke=\"#d8d8d8\"/>\n";
    // The curve may leave its cell (outside the valid range it can be wild): it is cut there.
    const std::string clip = "exhibit-" + std::to_string(id);
    out += "<clipPath id=\"" + clip + "\"><rect x=\"" + num(c.x0 + 7) + "\" y=\"" + num(c.y0 + 7) + "\" width=\"" +
           num(c.width() - 14) + "\" height=\"" + num(c.height() - 14 - caption_height) + "\"/></clipPath>\n";
    out += "<g clip-path=\"url(#" + clip + ")\">\n";
    std::vector<point> curve;
    bool drawable = !t.curve.empty();
    for (const auto& p : t.curve) {
        drawable = drawable && std::isfinite(p[0]) && std::isfinite(p[1]);
        curve.push_back(v.at(p[0], p[1]));
    }
    if (drawable)
        out += "<polygon class=\"limit-curve\" points=\"" + point_list(curve) + "\" fill=\"" + fill_color +
               "\" stroke=\"" + curve_color + "\" stroke-width=\"1.6\" stroke-linejoin=\"round\"/>\n";
    if (finite(t)) {
        const point p = v.at(t.centroid[0].value, t.centroid[1].value);
        out += "<circle class=\"centroid\" cx=\"" + num(p.x) + "\" cy=\"" + num(p.y) + "\" r=\"3.5\" fill=\"" +
               moment_color + "\" stroke=\"white\" stroke-width=\"1.2\"/>\n";
    }
    out += "</g>\n";
    const double middle = (c.x0 + c.x1) / 2, base = c.y1 - caption_height + 6;
    out += "<text class=\"caption\" x=\"" + num(middle) + "\" y=\"" + num(base + 8) +
           "\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">\u03c9 " + escaped(label) + "</text>\n";
    out += "<text class=\"caption\" x=\"" + num(middle) + "\" y=\"" + num(base + 23) +
           "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555\">area " + escaped(approx(t.area.value)) +
           (t.valid ? "" : ", not valid") + "</text>\n";
    out += "</g>\n";
}

// The legend below the plot, its entries in as many lines as the width needs; its height.
double draw_legend(std::string& out, const trace_options& o, double top, double width) {
    const auto line_sample = [](double stroke) {
        return "<line x1=\"0\" y1=\"0\" x2=\"36\" y2=\"0\" stroke=\"" + std::string(path_color) +
               "\" stroke-width=\"" + num(stroke) + "\" stroke-linecap=\"round\"/>";
    };
    const std::vector<legend_entry> entries = {
        {line_sample(1.3), "centroid for " + range_label(o.range)},
        {line_sample(4), "valid: " + range_label(o.valid)},
        {"<circle cx=\"18\" cy=\"0\" r=\"5\" fill=\"" + std::string(moment_color) +
             "\" stroke=\"white\" stroke-width=\"1.5\"/>",
         "exhibit"},
    };
    constexpr double row = 24;
    return legend_rows(out, entries, 24, width, top + row, 24) - top + row;
}

}  // namespace

std::string trace_picture(std::string_view title, const trace_options& o,
                          const std::vector<std::array<double, 2>>& control, const std::vector<traced_tension>& tensions) {
    box region = plotted_region(o, tensions);
    if (!region.empty()) {  // a path that stays put (a symmetric curve) still gets a scale
        const double least = 1e-3 * std::max({1.0, std::abs(region.x0), std::abs(region.y0)});
        const double grow_x = std::max(0.0, least - region.width()) / 2, grow_y = std::max(0.0, least - region.height()) / 2;
        region.x0 -= grow_x;
        region.x1 += grow_x;
        region.y0 -= grow_y;
        region.y1 += grow_y;
    }
    const bool any_exhibit = std::any_of(tensions.begin(), tensions.end(), [](const traced_tension& t) {
        return t.exhibit && t.no_scheme.empty() && finite(t);
    });
    const grid g = grid_for(region, any_exhibit);
    std::string out;  // the grid's cells; moved below the title and cut to the cells used

    // The plot: a frame with round values of the centroid's coordinates.
    const box frame = g.frame();
    box inner = frame;
    inner.x0 += 10;
    inner.x1 -= 10;
    inner.y0 += 10;
    inner.y1 -= 10;
    const view v = region.empty() ? view{} : view(region, inner);
    out += "<g class=\"axes\" font-size=\"10\" fill=\"#777\">\n";
    out += "<rect x=\"" + num(frame.x0) + "\" y=\"" + num(frame.y0) + "\" width=\"" + num(frame.width()) +
           "\" height=\"" + num(frame.height()) + "\" fill=\"none\" stroke=\"#cfcfcf\"/>\n";
    for (double x : ticks(v.world_x(frame.x0), v.world_x(frame.x1), 4)) {
        const double sx = v.at(x, 0).x;
        out += "<line x1=\"" + num(sx) + "\" y1=\"" + num(frame.y0) + "\" x2=\"" + num(sx) + "\" y2=\"" +
               num(frame.y1) + "\" stroke=\"" + grid_color + "\"/>\n";
        out += "<text x=\"" + num(sx) + "\" y=\"" + num(frame.y1 + 12) + "\" text-anchor=\"middle\">" + approx(x) +
               "</text>\n";
    }
    for (double y : ticks(v.world_y(frame.y1), v.world_y(frame.y0), 4)) {
        const double sy = v.at(0, y).y;
        out += "<line x1=\"" + num(frame.x0) + "\" y1=\"" + num(sy) + "\" x2=\"" + num(frame.x1) + "\" y2=\"" +
               num(sy) + "\" stroke=\"" + grid_color + "\"/>\n";
        out += "<text x=\"" + num(frame.x0 - 3) + "\" y=\"" + num(sy + 3.5) + "\" text-anchor=\"end\">" + approx(y) +
               "</text>\n";
    }
    out += "</g>\n";

    // The exhibits' cells, one per exhibit with a centroid on the plot, as many as there are cells.
    std::vector<const traced_tension*> shown;
    std::vector<point> marks;
    for (const auto& t : tensions) {
        if (!t.exhibit || !t.no_scheme.empty() || !finite(t)) continue;
        const point p = v.at(t.centroid[0].value, t.centroid[1].value);
        if (p.x < frame.x0 || p.x > frame.x1 || p.y < frame.y0 || p.y > frame.y1) continue;
        shown.push_back(&t);
        marks.push_back(p);
    }
    const std::vector<box> cells = g.ring();
    if (shown.size() > cells.size()) {
        shown.resize(cells.size());
        marks.resize(cells.size());
    }
    const std::vector<std::size_t> slot = assign_cells(marks, cells);
    for (std::size_t i = 0; i < shown.size(); ++i) {
        const box& c = cells[slot[i]];
        out += "<line class=\"leader\" x1=\"" + num((c.x0 + c.x1) / 2) + "\" y1=\"" + num((c.y0 + c.y1) / 2) +
               "\" x2=\"" + num(marks[i].x) + "\" y2=\"" + num(marks[i].y) + "\" stroke=\"" + leader_color +
               "\" stroke-width=\"1\" stroke-dasharray=\"3 3\"/>\n";
    }

    // The path, cut at the frame and wherever a tension has no scheme or no centroid: thin
    // runs first, the valid ones over them.
    out += "<clipPath id=\"plot\"><rect x=\"" + num(frame.x0) + "\" y=\"" + num(frame.y0) + "\" width=\"" +
           num(frame.width()) + "\" height=\"" + num(frame.height()) + "\"/></clipPath>\n";
    out += "<g clip-path=\"url(#plot)\" fill=\"none\" stroke=\"" + std::string(path_color) +
           "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    std::vector<std::vector<const traced_tension*>> chains(1);  // runs with a centroid each
    for (const auto& t : tensions) {
        if (!o.range.contains(t.tension)) continue;
        if (t.no_scheme.empty() && finite(t)) chains.back().push_back(&t);
        else if (!chains.back().empty()) chains.emplace_back();
    }
    const auto polyline = [&](const std::vector<const traced_tension*>& run, bool thick) {
        if (run.size() < 2) return;
        std::vector<point> points;
        for (const auto* t : run) points.push_back(v.at(t->centroid[0].value, t->centroid[1].value));
        out += std::string("<polyline class=\"trace-path") + (thick ? " valid" : "") + "\" points=\"" +
               point_list(points) + "\" stroke-width=\"" + (thick ? "4" : "1.3") + "\"/>\n";
    };
    for (const auto& chain : chains) polyline(chain, false);
    for (const auto& chain : chains) {
        std::vector<const traced_tension*> run;
        for (const auto* t : chain) {
            if (t->valid) {
                run.push_back(t);
                continue;
            }
            polyline(run, true);
            run.clear();
        }
        polyline(run, true);
    }
    out += "</g>\n";

    // The ends of the range, named where the path starts and stops.
    const traced_tension* first = nullptr;
    const traced_tension* last = nullptr;
    for (const auto& t : tensions)
        if (o.range.contains(t.tension) && t.no_scheme.empty() && finite(t)) {
            if (!first) first = &t;
            last = &t;
        }
    std::optional<point> labelled;
    for (const auto* end : {first, last}) {
        if (!end || (end == last && first == last)) continue;
        point p = v.at(end->centroid[0].value, end->centroid[1].value);
        if (p.x < frame.x0 || p.x > frame.x1 || p.y < frame.y0 || p.y > frame.y1) continue;
        if (labelled && std::hypot(p.x - labelled->x, p.y - labelled->y) < 16) p.y += 16;  // below the other
        labelled = p;
        const std::string text = "\u03c9 \u2192 " + tension_label(end == first ? o.range.low : o.range.high);
        const bool room_right = p.x + 90 < frame.x1;  // else the label ends at the point
        out += "<text class=\"range-end\" x=\"" + num(room_right ? p.x + 6 : p.x - 6) + "\" y=\"" + num(p.y - 6) +
               "\" font-size=\"11\" fill=\"#555\"" + (room_right ? "" : " text-anchor=\"end\"") + ">" +
               escaped(text) + "</text>\n";
    }

    for (std::size_t i = 0; i < shown.size(); ++i)
        out += "<circle class=\"exhibit-mark\" data-tension=\"" + shown[i]->tension.get_str() + "\" cx=\"" +
               num(marks[i].x) + "\" cy=\"" + num(marks[i].y) + "\" r=\"5\" fill=\"" + moment_color +
               "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";

    // The exhibits' curves, all at one scale: room for the control polygon and the valid
    // curves; the others may be cut.
    box shape;
    for (const auto& p : control) shape.add(p[0], p[1]);
    for (const auto* t : shown)
        if (t->valid)
            for (const auto& p : t->curve)
                if (std::isfinite(p[0]) && std::isfinite(p[1])) shape.add(p[0], p[1]);
    const double margin = 0.08 * std::max(shape.width(), shape.height());
    shape.x0 -= margin;
    shape.x1 += margin;
    shape.y0 -= margin;
    shape.y1 += margin;
    for (std::size_t i = 0; i < shown.size(); ++i) {
        const box& c = cells[slot[i]];
        box room;
        room.add(c.x0 + 12, c.y0 + 12);
        room.add(c.x1 - 12, c.y1 - 12 - caption_height);
        draw_exhibit(out, *shown[i], c, view(shape, room), static_cast<int>(i));
    }

    // The cells in use: the plot's, and those of the exhibits; at least three columns wide,
    // for the title and the legend.
    box used = frame;
    used.add(frame.x0 - 48, frame.y0);  // the labels of the y axis
    for (std::size_t i = 0; i < shown.size(); ++i) {
        used.add(cells[slot[i]].x0, cells[slot[i]].y0);
        used.add(cells[slot[i]].x1, cells[slot[i]].y1);
    }
    const int ring = g.exhibits ? 1 : 0;
    used.add(g.cell(ring, ring).x0, g.cell(ring, ring).y0);
    used.add(g.cell(g.columns - 1 - ring, g.rows - 1 - ring).x1, g.cell(g.columns - 1 - ring, g.rows - 1 - ring).y1);
    const double narrowest = 3 * cell_width;
    if (used.width() < narrowest) {
        const double grow = (narrowest - used.width()) / 2;
        used.x0 -= grow;
        used.x1 += grow;
    }
    std::string legend;
    const double legend_height = draw_legend(legend, o, title_height + used.height(), used.width());
    const double width = used.width(), height = title_height + used.height() + legend_height + 8;
    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" + num(height) +
           "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
           "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += "<text class=\"title\" x=\"16\" y=\"28\" font-size=\"17\">" +
           escaped(std::string(title) + ": the centroid as the tension \u03c9 varies") + "</text>\n";
    svg += "<g transform=\"translate(" + num(-used.x0) + " " + num(title_height - used.y0) + ")\">\n" + out + "</g>\n";
    return svg + legend + "</svg>\n";
}

}  // namespace submoments_cli
