// SPDX-License-Identifier: MIT
#pragma once
// The picture of a trace, as in the paper's figures: the path of the centroid as the tension
// runs through the range, thick where the tension is valid, the exhibits marked on it and each
// drawn as a small picture of its limit curve around the path, with a line to its mark.

#include "trace/trace.hpp"
#include "trace/trace_options.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

/// A complete SVG document. `control` is the control polygon; the exhibits in `tensions`
/// carry their limit curves.
std::string trace_picture(std::string_view title, const trace_options& o,
                          const std::vector<std::array<double, 2>>& control, const std::vector<traced_tension>& tensions);

}  // namespace submoments_cli
