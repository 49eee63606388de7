// SPDX-License-Identifier: MIT
#pragma once
// Reading control points: one point per line, two numbers separated by white
// space or a comma; blank lines and lines starting with '#' are skipped. A line holding only
// "---" separates one curve from the next.

#include "common/number.hpp"

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

struct point_list {
    std::vector<std::array<mpq_class, 2>> points;  ///< exact, as written, of all curves in order
    std::vector<long> lines;                       ///< 1-based line number of each point
    /// The number of points of each curve, in order: each at least 1, together points.size().
    std::vector<std::size_t> curve_sizes;
};

/// The line that separates two curves (after trimming white space).
inline constexpr std::string_view curve_separator = "---";

/// Parses the whole text; a UTF-8 byte-order mark at its very start is skipped. On failure
/// returns false and sets `error` to a one-line message starting with "line N: " (or
/// "no points ..." when there is none), without the source name. A separator before the first
/// point, after the last, or right after another (a curve without points) is an error.
bool parse_points(std::string_view text, point_list& out, std::string& error);

/// Reads a file ("-" is standard input) into `text`; on failure sets `error` to
/// `cannot read "name": reason`.
bool read_text(const std::string& path, std::string& text, std::string& error);

/// Reads and parses the point file `path` ("-" is standard input; reading a terminal, says on
/// standard error how to end). On failure returns false and sets `error` to a one-line message,
/// which starts with "PATH, " when the problem is in the points of a named file.
bool read_points(const std::string& path, point_list& out, std::string& error);

/// The points in double, every one of them; false when a coordinate is too large for double
/// precision, with `error` = "line N: a coordinate is too large for double precision" for the
/// first such point.
bool points_in_double(const point_list& input, std::vector<std::array<double, 2>>& out, std::string& error);

/// `text` quoted for a message: control characters shown as '?', texts longer than
/// `limit` cut with "...". File names pass no limit: a cut name would not say which file.
std::string quoted(std::string_view text, std::size_t limit = 60);

/// What is wrong with the number `text` read as `e`, for a message: `"x" is not a number`,
/// `"1/0" divides by zero`, ... ("" for number_error::none).
std::string number_problem(number_error e, std::string_view text);

/// A file name quoted for a message, never cut.
inline std::string quoted_path(std::string_view path) { return quoted(path, path.size()); }

}  // namespace submoments_cli
