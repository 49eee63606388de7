// SPDX-License-Identifier: MIT
#pragma once
// The paper's figures of the centroid as a family's tension varies, for `submoments trace`:
// the tensions traced, the part drawn thick (where the scheme is known to be smooth), and the
// tensions whose curves are shown beside the path.

#include <string_view>
#include <vector>

namespace submoments_cli {

/// An interval of tensions: its ends as exact rationals ("-1/8", "19/40"), each one in the
/// interval or not.
struct tension_interval {
    std::string_view low, high;
    bool low_included = false, high_included = false;
};

struct family_figure {
    std::string_view family;  ///< the library's family name, e.g. "four-point"
    tension_interval traced, valid;
    std::vector<std::string_view> exhibits;
};

/// The figure of the family called `family` (one of submoments::scheme_families()), or nullptr.
const family_figure* figure_of(std::string_view family);

}  // namespace submoments_cli
