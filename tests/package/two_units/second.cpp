// SPDX-License-Identifier: MIT
#include "units.hpp"

// cubic_bspline is instantiated here as well as in first.cpp.
std::vector<unit_result> evaluate_in_second() {
    return {evaluate_whale<submoments::cubic_bspline_scheme>(), evaluate_whale<submoments::dual_three_point_scheme>(),
            evaluate_whale<submoments::four_point_scheme>(), evaluate_whale<submoments::dual_c2_four_point_scheme>(),
            evaluate_whale<submoments::six_point_scheme>()};
}
