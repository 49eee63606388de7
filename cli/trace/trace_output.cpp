// SPDX-License-Identifier: MIT
#include "trace/trace_output.hpp"

#include "common/output.hpp"

#include <algorithm>

namespace submoments_cli {
namespace {

std::string json_value(const quantity& v) { return v.exact.empty() ? seventeen_digits(v.value) : "\"" + v.exact + "\""; }

std::string padded(std::string s, std::size_t width) {
    if (s.size() < width) s.append(width - s.size(), ' ');
    return s;
}

std::string tensions_text(const std::vector<mpq_class>& tensions) {
    std::string text;
    for (const auto& w : tensions) text += (text.empty() ? "" : ", ") + w.get_str();
    return text.empty() ? "none" : text;
}

std::string coefficients_json(const std::vector<mpq_class>& coefficients) {
    std::string text;
    for (const auto& c : coefficients) text += (text.empty() ? "\"" : ", \"") + c.get_str() + "\"";
    return "[" + text + "]";
}

const char* points_word(std::size_t n) { return n == 1 ? " control point" : " control points"; }

}  // namespace

std::string trace_text(const trace_options& o, std::size_t point_count, const std::vector<traced_tension>& tensions) {
    std::string out = o.family + ": " + std::to_string(point_count) + points_word(point_count) + ", " +
                      std::to_string(o.samples) + " samples in " + o.range.text() + ", exhibits " +
                      tensions_text(o.exhibits) + "; valid " + o.valid.text() + "\n";
    std::vector<std::array<std::string, 3>> rows;
    for (const auto& t : tensions) {
        if (!t.no_scheme.empty()) continue;
        rows.push_back({t.tension.get_str() + (t.exhibit ? " (exhibit)" : ""), shortest(t.area.value),
                        t.has_centroid ? shortest(t.centroid[0].value) + ", " + shortest(t.centroid[1].value)
                                       : "none (zero area)"});
    }
    std::size_t tension_width = 7, area_width = 4;
    for (const auto& row : rows) {
        tension_width = std::max(tension_width, row[0].size());
        area_width = std::max(area_width, row[1].size());
    }
    out += "  " + padded("tension", tension_width + 3) + padded("area", area_width + 3) + "centroid\n";
    for (const auto& row : rows) out += "  " + padded(row[0], tension_width + 3) + padded(row[1], area_width + 3) + row[2] + "\n";
    if (o.exact) {
        out += "exhibits, exact:\n";
        for (const auto& t : tensions) {
            if (!t.exhibit || !t.no_scheme.empty()) continue;
            out += "  w = " + t.tension.get_str() + ": area " + t.area.exact + ", centroid " +
                   (t.has_centroid ? t.centroid[0].exact + ", " + t.centroid[1].exact : std::string("none")) + "\n";
        }
    }
    return out;
}

std::string trace_json(const trace_options& o, const std::vector<traced_tension>& tensions) {
    std::string out;
    for (const auto& t : tensions) {
        if (!t.no_scheme.empty()) continue;
        out += "{\"scheme\": \"" + o.family + "\", \"tension\": \"" + t.tension.get_str() +
               "\", \"exhibit\": " + (t.exhibit ? "true" : "false") + ", \"valid\": " + (t.valid ? "true" : "false") +
               ", \"area\": " + json_value(t.area) + ", \"centroid\": " +
               (t.has_centroid ? "[" + json_value(t.centroid[0]) + ", " + json_value(t.centroid[1]) + "]" : "null") +
               "}\n";
    }
    return out;
}

std::string symbolic_text(const trace_options& o, std::size_t point_count, const submoments::tension_moments& f) {
    return o.family + ": " + std::to_string(point_count) + points_word(point_count) +
           ", the moments as exact functions of the tension w\n" + "area(w) = " + f.area.to_string() + "\n" +
           "m10(w) = " + f.m10.to_string() + "\n" + "m01(w) = " + f.m01.to_string() + "\n";
}

std::string symbolic_json(const trace_options& o, std::size_t point_count, const submoments::tension_moments& f) {
    std::string out = "{\"scheme\": \"" + o.family + "\", \"n\": " + std::to_string(point_count);
    const std::pair<const char*, const submoments::rational_function*> parts[] = {
        {"area", &f.area}, {"m10", &f.m10}, {"m01", &f.m01}};
    for (const auto& [name, function] : parts)
        out += std::string(", \"") + name + "\": {\"numerator\": " + coefficients_json(function->numerator) +
               ", \"denominator\": " + coefficients_json(function->denominator) + ", \"text\": \"" +
               function->to_string() + "\"}";
    return out + "}\n";
}

}  // namespace submoments_cli
