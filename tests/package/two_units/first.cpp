// SPDX-License-Identifier: MIT
#include "units.hpp"

std::vector<unit_result> evaluate_in_first() {
    return {evaluate_whale<submoments::linear_scheme>(), evaluate_whale<submoments::chaikin_scheme>(),
            evaluate_whale<submoments::cubic_bspline_scheme>()};
}
