// SPDX-License-Identifier: MIT
#pragma once
// The two output formats: a readable table per scheme, or one JSON object per line.

#include "moments/analysis.hpp"

#include <string>
#include <vector>

namespace submoments_cli {

/// Shortest text that reads back as the same double ("0.1", "1e-07", "-21").
std::string shortest(double v);

/// 17 significant digits, as in the JSON output.
std::string seventeen_digits(double v);

/// `text` as a JSON string, with quotes, backslashes and control characters escaped.
std::string json_string(const std::string& text);

/// One block per scheme: a header line (naming the number of curves when there are several),
/// then area, centroid and the moments, one per line;
/// in exact mode each value comes with its nearest double, and fractions longer than 100
/// characters are shortened to their leading digits (the JSON output has them in full).
std::string text_output(const std::vector<scheme_report>& reports);

/// One JSON object per scheme and line; exact values as strings, doubles as numbers. After
/// "scheme" come, when there are any, "tension" (exact, a string) and "mask" (exact strings),
/// then "n" (the control points) and "curves" (how many curves they form; always present).
std::string json_output(const std::vector<scheme_report>& reports);

}  // namespace submoments_cli
