// SPDX-License-Identifier: MIT
#pragma once
// What `submoments trace` prints: per tension a row of a table or one JSON object per line;
// with --symbolic, the moments as functions of the tension.

#include "trace/trace.hpp"
#include "trace/trace_options.hpp"

#include <submoments/tension_function.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace submoments_cli {

/// A heading line naming the family, the number of points and the tensions, then one row per
/// tension that has a scheme: tension, area and centroid in double (exhibits marked), and in
/// exact mode the exhibits' exact values below.
std::string trace_text(const trace_options& o, std::size_t point_count, const std::vector<traced_tension>& tensions);

/// One JSON object per tension that has a scheme: "scheme", "tension" (exact, a string),
/// "exhibit", "valid", "area", "centroid" (null for a zero area). Exact values are strings
/// (the exhibits in exact mode), doubles numbers with 17 significant digits.
std::string trace_json(const trace_options& o, const std::vector<traced_tension>& tensions);

/// "area(w) = ...", "m10(w) = ...", "m01(w) = ...", after a heading line.
std::string symbolic_text(const trace_options& o, std::size_t point_count, const submoments::tension_moments& f);

/// One JSON object: "scheme", "n", then "area", "m10", "m01", each with "numerator" and
/// "denominator", the integer coefficients from the constant term up (strings), and "text".
std::string symbolic_json(const trace_options& o, std::size_t point_count, const submoments::tension_moments& f);

}  // namespace submoments_cli
