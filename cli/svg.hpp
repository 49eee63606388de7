#pragma once
// The picture: per scheme, the control polygon, the limit curve, the centroid,
// the principal axes and the ellipse of equal inertia, with a caption.

#include "analysis.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

struct panel {
    const scheme_report* report = nullptr;
    std::vector<std::array<double, 2>> control;  ///< the control polygon
    std::vector<std::array<double, 2>> curve;    ///< points close to the limit curve
};

/// The principal axes of a region: the eigen-decomposition of [[mu20, mu11], [mu11, mu02]]
/// divided by the sign of the area, so that both orientations of a curve agree.
struct principal_axes {
    bool valid = false;         ///< false without a centroid or when the larger eigenvalue is <= 0
    double angle = 0;           ///< radians, direction of the major axis
    double major = 0, minor = 0;  ///< semi-axes of the ellipse of equal inertia
};

/// A uniform ellipse with semi-axes a, b has second moments A a^2 / 4 and A b^2 / 4 about
/// its axes (A = pi a b), so the ellipse with the region's moments has a = 2 sqrt(lambda1 / A).
principal_axes principal_axes_of(const scheme_report& r);

/// A complete SVG document; `title` goes at the top. Panels are laid out in a grid of at
/// most four columns, followed by a legend.
std::string svg_picture(std::string_view title, const std::vector<panel>& panels);

}  // namespace submoments_cli
