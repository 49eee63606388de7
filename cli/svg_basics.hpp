#pragma once
// What the pictures share: the colours, and numbers and text as SVG writes them.

#include <cstdio>
#include <string>
#include <string_view>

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

}  // namespace submoments_cli::svg_basics
