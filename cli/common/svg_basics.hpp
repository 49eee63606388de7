// SPDX-License-Identifier: MIT
#pragma once
// What the pictures share: the colours, numbers and text as SVG writes them, the map from the
// plane to the screen, the start of a document, and the points drawn for a limit curve.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli::svg_basics {

constexpr const char* curve_color = "#1f4e8c";
constexpr const char* fill_color = "#dbe8f5";
constexpr const char* polygon_color = "#8a8a8a";
constexpr const char* moment_color = "#c0392b";

/// A coordinate with two decimals ("-0.00" written as "0.00").
inline std::string num(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", v);
    std::string s = buffer;
    if (s == "-0.00") s = "0.00";
    return s;
}

/// Text with XML's special characters escaped and control characters shown as '?'.
inline std::string escaped(std::string_view text) {
    std::string r;
    for (char c : text) {
        switch (c) {
        case '&': r += "&amp;"; break;
        case '<': r += "&lt;"; break;
        case '>': r += "&gt;"; break;
        case '"': r += "&quot;"; break;
        default:
            r += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
        }
    }
    return r;
}

/// Six significant digits, for captions.
inline std::string approx(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

constexpr double pi = 3.14159265358979323846;

/// How much longer than the ellipse of equal inertia the principal axes are drawn.
constexpr double axis_overshoot = 1.3;

/// The smallest box that holds every point added; empty (x0 > x1) until one is.
struct box {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    void add(double x, double y) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    }
    bool empty() const { return !(x0 <= x1); }
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
};

/// The plane to the screen: one scale on both axes, y up, the plane's (cx, cy) at the
/// screen's (sx, sy).
struct view {
    double scale = 1, cx = 0, cy = 0, sx = 0, sy = 0;
    double x(double wx) const { return sx + (wx - cx) * scale; }
    double y(double wy) const { return sy - (wy - cy) * scale; }
};

/// Whether every coordinate is finite: only then can the points be placed on the screen.
inline bool all_finite(const std::vector<std::array<double, 2>>& points) {
    return std::all_of(points.begin(), points.end(),
                       [](const auto& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); });
}

/// The points on the screen as a polygon's `points` attribute: "x,y x,y ...".
inline std::string point_list(const std::vector<std::array<double, 2>>& points, const view& v) {
    std::string s;
    for (const auto& p : points) s += (s.empty() ? "" : " ") + num(v.x(p[0])) + "," + num(v.y(p[1]));
    return s;
}

/// The XML declaration and the opening <svg> element of a `width` x `height` picture on white;
/// the caller adds the rest and "</svg>".
inline std::string document_start(double width, double height) {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" + num(height) +
           "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
           "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
           "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

/// One entry of a picture's legend: a sample drawn from (0, 0) to (36, 0), and its text.
struct legend_entry {
    std::string sample, text;
};

/// A legend: the entries in rows within [left, right] (a row's first entry is never moved on),
/// `gap` after each, the first row's middle at y = first_row. Returns the last row's middle.
inline double legend_rows(std::string& out, const std::vector<legend_entry>& entries, double left, double right,
                          double first_row, double gap) {
    constexpr double row_height = 24, character = 7.2;  // about DejaVu Sans at 12.5
    out += "<g class=\"legend\" font-size=\"12.5\">\n";
    double x = left, y = first_row;
    for (const legend_entry& e : entries) {
        const double entry_width = 44 + character * static_cast<double>(e.text.size()) + gap;
        if (x > left && x + entry_width > right) {
            x = left;
            y += row_height;
        }
        out += "<g transform=\"translate(" + num(x) + " " + num(y) + ")\">" + e.sample + "<text x=\"44\" y=\"4.5\">" +
               escaped(e.text) + "</text></g>\n";
        x += entry_width;
    }
    out += "</g>\n";
    return y;
}

/// Points close to the limit curve: the control polygon subdivided by `step` until it has a
/// few hundred points (at least three steps, fewer for very large inputs).
template <class Step>
std::vector<std::array<double, 2>> limit_curve(std::vector<std::array<double, 2>> points, Step step) {
    constexpr std::size_t wanted = 400, ceiling = 100000;
    for (int step_count = 0; step_count < 12; ++step_count) {
        if (step_count >= 3 && points.size() >= wanted) break;
        if (2 * points.size() > ceiling) break;
        points = step(points);
    }
    return points;
}

}  // namespace submoments_cli::svg_basics
