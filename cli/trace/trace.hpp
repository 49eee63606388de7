// SPDX-License-Identifier: MIT
#pragma once
// The computation of `submoments trace`: at each tension the family's scheme is solved (to
// degree 1, for the centroid) and the curve's area and centroid evaluated; in double, and
// exactly for the exhibits in exact mode. The tensions are independent, so they are shared
// among the machine's cores.

#include "moments/analysis.hpp"

#include <gmpxx.h>

#include <array>
#include <string>
#include <vector>

namespace submoments_cli {

/// One tension of a trace and what it gave.
struct traced_tension {
    mpq_class tension;
    bool exhibit = false;
    bool valid = false;             ///< inside the valid range
    std::string no_scheme;          ///< why the algebra gives no scheme here; "" when it does
    bool overflow = false;          ///< the double moments overflowed
    quantity area;                  ///< exact text only for exhibits in exact mode
    bool has_centroid = false;      ///< false for a zero area
    std::array<quantity, 2> centroid;
    std::vector<std::array<double, 2>> curve;  ///< exhibits, when asked: near the limit curve
};

/// What to compute at the tensions of `tensions` (tension, exhibit and valid set).
struct trace_request {
    std::string family;
    bool exact = false;         ///< the exhibits also exactly
    bool exhibit_curves = false;  ///< the exhibits' limit curves, for the picture
};

/// Fills in every entry of `tensions` for the curve with control points `exact_points` (and
/// their nearest doubles `double_points`).
void trace(const trace_request& request, const std::vector<std::array<mpq_class, 2>>& exact_points,
           const std::vector<std::array<double, 2>>& double_points, std::vector<traced_tension>& tensions);

}  // namespace submoments_cli
