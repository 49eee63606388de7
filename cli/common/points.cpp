// SPDX-License-Identifier: MIT
#include "common/points.hpp"

#include "common/number.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <unistd.h>

namespace submoments_cli {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

// Splits a line into fields: runs of white space, or one comma with optional white space
// around it, separate them. Returns false for a stray comma (leading, trailing, doubled).
bool split_fields(std::string_view line, std::vector<std::string_view>& fields) {
    fields.clear();
    std::size_t i = 0;
    const std::size_t n = line.size();
    while (i < n) {
        std::size_t begin = i;
        while (i < n && !is_space(line[i]) && line[i] != ',') ++i;
        if (i == begin) return false;  // a comma where a number should be
        fields.push_back(line.substr(begin, i - begin));
        while (i < n && is_space(line[i])) ++i;
        if (i < n && line[i] == ',') {
            ++i;
            while (i < n && is_space(line[i])) ++i;
            if (i == n) return false;  // trailing comma
        }
    }
    return true;
}

const char* count_word(std::size_t n) {
    switch (n) {
    case 1: return "one";
    case 3: return "three";
    case 4: return "four";
    default: return nullptr;
    }
}

}  // namespace

std::string quoted(std::string_view text, std::size_t limit) {
    std::string r = "\"";
    for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        r += (c < 0x20 || c == 0x7f) ? '?' : static_cast<char>(c);
    }
    if (text.size() > limit) r += "...";
    r += '"';
    return r;
}

std::string number_problem(number_error e, std::string_view text) {
    switch (e) {
    case number_error::none: return "";
    case number_error::malformed: return quoted(text) + " is not a number";
    case number_error::zero_denominator: return quoted(text) + " divides by zero";
    case number_error::non_finite: return "non-finite value " + quoted(text);
    case number_error::huge_exponent:
        return quoted(text) + " has an exponent beyond +-" + std::to_string(max_exponent);
    }
    return "";
}

bool parse_points(std::string_view text, point_list& out, std::string& error) {
    out.points.clear();
    out.lines.clear();
    out.curve_sizes.clear();
    // Some editors start UTF-8 files with a byte-order mark; it is no part of the first line.
    constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";
    if (text.substr(0, byte_order_mark.size()) == byte_order_mark) text.remove_prefix(byte_order_mark.size());
    std::vector<std::string_view> fields;
    long line_number = 0;
    std::size_t pos = 0;
    std::size_t curve_start = 0;  // the index of the first point of the current curve
    long open_separator = 0;      // the line of a separator not yet followed by a point, or 0
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = trimmed(text.substr(pos, end - pos));
        pos = end + 1;
        ++line_number;
        if (line.empty() || line.front() == '#') continue;

        const std::string prefix = "line " + std::to_string(line_number) + ": ";
        if (line == curve_separator) {
            const std::string separator = quoted(curve_separator);
            if (out.points.empty()) {
                error = prefix + separator + " before the first point (a separator goes between two curves)";
                return false;
            }
            if (open_separator != 0) {
                error = prefix + separator + " with no point since the one on line " +
                        std::to_string(open_separator) + " (a curve needs at least one point)";
                return false;
            }
            out.curve_sizes.push_back(out.points.size() - curve_start);
            curve_start = out.points.size();
            open_separator = line_number;
            continue;
        }
        if (!split_fields(line, fields)) {
            error = prefix + "expected two numbers, got " + quoted(line);
            return false;
        }
        if (fields.size() != 2) {
            const char* word = count_word(fields.size());
            error = prefix + "expected two numbers, got " +
                    (word ? std::string(word) : std::to_string(fields.size()) + " fields") + ": " +
                    quoted(line);
            return false;
        }
        std::array<mpq_class, 2> point;
        for (std::size_t k = 0; k < 2; ++k) {
            parsed_number number = parse_number(fields[k]);
            switch (number.error) {
            case number_error::none: break;
            case number_error::malformed:
                error = prefix + "expected two numbers, got " + quoted(line) + " (" +
                        number_problem(number.error, fields[k]) + ")";
                return false;
            case number_error::zero_denominator:
            case number_error::non_finite:
            case number_error::huge_exponent:
                error = prefix + number_problem(number.error, fields[k]);
                return false;
            }
            point[k] = std::move(number.value);
        }
        out.points.push_back(std::move(point));
        out.lines.push_back(line_number);
        open_separator = 0;
    }
    if (out.points.empty()) {
        error = line_number == 0 ? "no points: the input is empty"
                                 : "no points: all " + std::to_string(line_number) +
                                       (line_number == 1 ? " line is" : " lines are") +
                                       " blank or comments";
        return false;
    }
    if (open_separator != 0) {
        error = "line " + std::to_string(open_separator) + ": " + quoted(curve_separator) +
                " after the last point (a separator goes between two curves)";
        return false;
    }
    out.curve_sizes.push_back(out.points.size() - curve_start);
    return true;
}

bool read_text(const std::string& path, std::string& text, std::string& error) {
    const bool from_stdin = path == "-";
    std::FILE* file = from_stdin ? stdin : std::fopen(path.c_str(), "rb");
    if (!file) {
        error = "cannot read " + quoted_path(path) + ": " + std::strerror(errno);
        return false;
    }
    text.clear();
    char buffer[1 << 16];
    std::size_t got;
    while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, got);
    const bool failed = std::ferror(file) != 0;
    const int saved_errno = errno;
    if (!from_stdin) std::fclose(file);
    if (failed) {
        error = "cannot read " + quoted_path(from_stdin ? "standard input" : path) + ": " +
                std::strerror(saved_errno);
        return false;
    }
    return true;
}

bool points_in_double(const point_list& input, std::vector<std::array<double, 2>>& out, std::string& error) {
    out.resize(input.points.size());
    bool fit = true;
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = {to_double(input.points[i][0]), to_double(input.points[i][1])};
        if (fit && !(std::isfinite(out[i][0]) && std::isfinite(out[i][1]))) {
            error = "line " + std::to_string(input.lines[i]) + ": a coordinate is too large for double precision";
            fit = false;
        }
    }
    return fit;
}

bool read_points(const std::string& path, point_list& out, std::string& error) {
    if (path == "-" && isatty(STDIN_FILENO))
        std::fputs("submoments: reading points from the terminal; end with Ctrl-D (see --help)\n", stderr);
    std::string text;
    if (!read_text(path, text, error)) return false;
    if (parse_points(text, out, error)) return true;
    if (path != "-") error = path + ", " + error;
    return false;
}

}  // namespace submoments_cli
