// SPDX-License-Identifier: MIT
#pragma once
// The tables of the surface functions (surface.hpp), derived exactly from the subdivision
// rules themselves: `submoments-generate --surfaces DIR`.

#include <string>
#include <vector>

namespace generator {

struct surface_table {
    std::string file;  ///< a file name in include/submoments/tables/surfaces/
    std::string text;
};

/// Every surface table; throws std::runtime_error when an exact check fails.
std::vector<surface_table> surface_tables();

}  // namespace generator
