// SPDX-License-Identifier: MIT
#include "trace/family_figures.hpp"

#include <array>

namespace submoments_cli {

const family_figure* figure_of(std::string_view family) {
    static const std::array<family_figure, 4> figures{{
        {"dual-three-point", {"-1/8", "1/7"}, {"-1/48", "1/32", true, true}, {"-1/24", "-1/96", "1/64", "3/64"}},
        // The paper traces up to 0.475. Its valid range ends at the cubic root
        // w* = 0.19272924926481202520..., here its continued fraction convergent 2e-13 below.
        {"four-point", {"-5/8", "19/40"}, {"0", "30139/156380", true, false}, {"-1/6", "1/32", "1/8", "1/3"}},
        {"dual-c2-four-point", {"-3/64", "1/8"}, {"0", "1/48", false, true}, {"-3/64", "1/256", "1/24", "1/12"}},
        // No figure in the paper. Valid: C2 by the contraction test on 4 a(z) / (1 + z)^3 (a
        // power with norm below 1, checked from w = 0.002 to 0.0428), rounded in to 1/24.
        {"six-point", {"-1/64", "1/16"}, {"0", "1/24", false, true}, {"0", "3/256", "1/96", "1/48"}},
    }};
    for (const auto& f : figures)
        if (f.family == family) return &f;
    return nullptr;
}

}  // namespace submoments_cli
