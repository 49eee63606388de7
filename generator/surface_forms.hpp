// SPDX-License-Identifier: MIT
#pragma once
// The exact volume of the irregular piece around an extraordinary vertex or face, as a
// trilinear form of its configuration's control points (generator/surface_forms.cpp).

#include <string>
#include <vector>

namespace generator {

/// The header of the volume forms of one scheme ("catmull-clark", "loop", "doo-sabin") at the
/// given valences; throws std::runtime_error when an exact check fails.
std::string volume_forms_header(const std::string& scheme, const std::vector<int>& valences);

/// The header of the first-moment forms (generator/surface_moment_forms.cpp), likewise.
std::string moment_forms_header(const std::string& scheme, const std::vector<int>& valences);

}  // namespace generator
