// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <vector>

using points = std::vector<std::array<double, 2>>;

/// mass, centroid x, centroid y, rotational inertia of `p` under the i-th built-in scheme,
/// computed in a unit without the compiled mode.
std::array<double, 4> header_only_mass(int scheme, const points& p);
/// Whether that unit really was compiled without it.
bool header_only_unit_is_header_only();
