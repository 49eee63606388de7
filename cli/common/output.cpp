// SPDX-License-Identifier: MIT
#include "common/output.hpp"

#include <charconv>
#include <cstdio>

namespace submoments_cli {
namespace {

std::string json_value(const quantity& v, bool exact) {
    return exact ? "\"" + v.exact + "\"" : seventeen_digits(v.value);
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
    std::string r;
    for (const auto& item : items) r += (r.empty() ? "" : separator) + item;
    return r;
}

// Exact values beyond this length are shortened in the table (JSON keeps them whole):
// a six-point moment can have thousands of digits.
constexpr std::size_t longest_exact = 100;
constexpr std::size_t digits_shown = 16;

std::string shortened(const std::string& exact, bool& was_shortened) {
    if (exact.size() <= longest_exact) return exact;
    was_shortened = true;
    const auto slash = exact.find('/');
    auto part = [](const std::string& digits) {
        const std::size_t sign = digits.size() && digits[0] == '-' ? 1 : 0;
        return digits.substr(0, sign + digits_shown) + "...";
    };
    auto count = [](const std::string& digits) {
        return std::to_string(digits.size() - (digits.size() && digits[0] == '-' ? 1 : 0));
    };
    if (slash == std::string::npos) return part(exact) + " (" + count(exact) + " digits)";
    const std::string num = exact.substr(0, slash), den = exact.substr(slash + 1);
    return part(num) + "/" + part(den) + " (" + count(num) + "/" + count(den) + " digits)";
}

std::string padded(std::string s, std::size_t width) {
    if (s.size() < width) s.append(width - s.size(), ' ');
    return s;
}

}  // namespace

std::string json_string(const std::string& text) {
    std::string r = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') {
            r += '\\';
            r += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
            r += buffer;
        } else {
            r += c;
        }
    }
    return r + '"';
}

std::string shortest(double v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

std::string seventeen_digits(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

std::string text_output(const std::vector<scheme_report>& reports) {
    std::string out;
    for (const scheme_report& r : reports) {
        if (!out.empty()) out += '\n';
        out += r.scheme;
        if (!r.tension.empty()) out += " (tension " + r.tension + ")";
        if (!r.mask.empty()) out += " (mask " + joined(r.mask, ", ") + ")";
        out += ": " + std::to_string(r.n) + (r.n == 1 ? " control point" : " control points") +
               (r.curves > 1 ? " in " + std::to_string(r.curves) + " curves" : std::string()) +
               (r.exact ? ", exact rational arithmetic\n" : ", double precision\n");

        // Rows of name, value and (exact mode) the nearest double; the double comes first
        // so that its column stays aligned however long the fractions are.
        std::vector<std::array<std::string, 3>> rows;
        bool any_shortened = false;
        auto add = [&](std::string name, const quantity& v) {
            if (r.exact) rows.push_back({std::move(name), shortest(v.value), shortened(v.exact, any_shortened)});
            else rows.push_back({std::move(name), shortest(v.value), ""});
        };
        add("area", r.area);
        if (r.has_centroid) {
            const auto& c = r.centroid;
            rows.push_back({"centroid", shortest(c[0].value) + ", " + shortest(c[1].value),
                            r.exact ? shortened(c[0].exact, any_shortened) + ", " +
                                          shortened(c[1].exact, any_shortened)
                                    : ""});
        } else {
            rows.push_back({"centroid", "none", r.exact ? "none" : ""});
        }
        // A row of several values, such as a point.
        auto add_list = [&](std::string name, const std::vector<const quantity*>& v) {
            std::string doubles;
            std::string exacts;
            for (std::size_t i = 0; i < v.size(); ++i) {
                doubles += (i ? ", " : "") + shortest(v[i]->value);
                if (r.exact) exacts += (i ? ", " : "") + shortened(v[i]->exact, any_shortened);
            }
            rows.push_back({std::move(name), doubles, exacts});
        };
        for (const auto& m : r.raw) add(m.name, m.value);
        if (r.has_centroid)
            for (const auto& m : r.central) add(m.name, m.value);
        if (r.has_shape) {
            for (const auto& m : r.shape.normalized) add(m.name, m.value);
            for (std::size_t i = 0; i < r.shape.hu.size(); ++i) add("hu" + std::to_string(i + 1), r.shape.hu[i]);
        }
        if (r.has_extrusion) {
            const extrusion_report& e = r.extrusion;
            add("3d mass", e.mass);
            add_list("3d center", {&e.center[0], &e.center[1], &e.center[2]});
            for (std::size_t i = 0; i < 3; ++i)
                add_list(i == 0 ? "inertia" : "", {&e.inertia[i][0], &e.inertia[i][1], &e.inertia[i][2]});
            add_list("principal", {&e.principal_moments[0], &e.principal_moments[1], &e.principal_moments[2]});
        }

        const std::string double_heading = "nearest double";
        std::size_t width = r.exact ? double_heading.size() : 0;
        for (const auto& row : rows) width = std::max(width, row[1].size());
        if (r.exact) {
            out += "  " + padded("", 10) + padded(double_heading, width + 3) + "exact\n";
            for (const auto& row : rows)
                out += "  " + padded(row[0], 10) + padded(row[1], width + 3) + row[2] + '\n';
            if (any_shortened) out += "  (long fractions are shortened here; --json prints them in full)\n";
        } else {
            for (const auto& row : rows) out += "  " + padded(row[0], 10) + row[1] + '\n';
        }
        if (!r.has_centroid)
            out += std::string("  (") + submoments::describe(submoments::status::zero_area) +
                   ", nor central moments" + (r.extruded ? ", nor a prism" : "") + ")\n";
    }
    return out;
}

std::string json_output(const std::vector<scheme_report>& reports) {
    std::string out;
    for (const scheme_report& r : reports) {
        std::vector<std::string> weights;
        for (const auto& a : r.mask) weights.push_back("\"" + a + "\"");
        out += "{\"scheme\": " + json_string(r.scheme);
        if (!r.tension.empty()) out += ", \"tension\": \"" + r.tension + "\"";
        if (!r.mask.empty()) out += ", \"mask\": [" + joined(weights, ", ") + "]";
        out += ", \"n\": " + std::to_string(r.n) + ", \"curves\": " + std::to_string(r.curves) +
               ", \"exact\": " + (r.exact ? "true" : "false") + ", \"degree\": " + std::to_string(r.degree) +
               ", \"area\": " + json_value(r.area, r.exact);
        if (r.has_centroid)
            out += ", \"centroid\": [" + json_value(r.centroid[0], r.exact) + ", " +
                   json_value(r.centroid[1], r.exact) + "]";
        else
            out += ", \"centroid\": null";
        for (const auto& m : r.raw) out += ", \"" + m.name + "\": " + json_value(m.value, r.exact);
        for (const auto& m : r.central)
            out += ", \"" + m.name + "\": " + (r.has_centroid ? json_value(m.value, r.exact) : "null");
        if (r.degree >= 3) {
            for (const char* name : {"nu20", "nu11", "nu02", "nu30", "nu21", "nu12", "nu03"}) {
                std::string value = "null";
                for (const auto& m : r.shape.normalized)
                    if (m.name == name) value = json_value(m.value, r.exact);
                out += std::string(", \"") + name + "\": " + value;
            }
            std::vector<std::string> hu;
            for (const auto& h : r.shape.hu) hu.push_back(json_value(h, r.exact));
            out += ", \"hu\": " + (r.has_shape ? "[" + joined(hu, ", ") + "]" : std::string("null"));
        }
        if (r.extruded) {
            const extrusion_report& e = r.extrusion;
            const auto list = [&](const std::array<quantity, 3>& v) {
                return "[" + json_value(v[0], r.exact) + ", " + json_value(v[1], r.exact) + ", " +
                       json_value(v[2], r.exact) + "]";
            };
            out += ", \"extruded\": ";
            out += r.has_extrusion ? "{\"mass\": " + json_value(e.mass, r.exact) + ", \"center\": " + list(e.center) +
                                         ", \"inertia\": [" + list(e.inertia[0]) + ", " + list(e.inertia[1]) + ", " +
                                         list(e.inertia[2]) + "], \"principal_moments\": " +
                                         list(e.principal_moments) + "}"
                                   : std::string("null");
        }
        if (!r.has_centroid)
            out += std::string(", \"reason\": \"") + submoments::describe(submoments::status::zero_area) +
                   "; the central moments are undefined\"";
        out += "}\n";
    }
    return out;
}

}  // namespace submoments_cli
