// SPDX-License-Identifier: MIT
#pragma once
// The picture: per scheme, the control polygons, the limit curves filling the region they
// bound together, the centroid, the principal axes and the ellipse of equal inertia, with a
// caption.

#include "moments/analysis.hpp"
#include "common/svg_basics.hpp"

#include <submoments/custom.hpp>
#include <submoments/submoments.hpp>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

struct panel {
    const scheme_report* report = nullptr;
    curve_list<double> control;  ///< the control polygons, one per curve
    curve_list<double> curve;    ///< per curve, points close to its limit curve
    /// The principal axes come from here; none when the library has none (zero area, overflow).
    std::optional<submoments::mass_data<double>> mass;
};

/// Points close to the limit curve of one control polygon (the trace's exhibits use it too).
using svg_basics::limit_curve;

/// Each curve of `control` subdivided by `step` as limit_curve does.
template <class Step>
curve_list<double> limit_curves(const curve_list<double>& control, Step step) {
    curve_list<double> curves;
    curves.reserve(control.size());
    for (const auto& c : control) curves.push_back(limit_curve(c, step));
    return curves;
}

/// The panel of `report`, which is about the region of the `Scheme` curves on `control`. The
/// axes are drawn in double also in exact mode: a picture needs no more.
template <class Scheme>
panel make_panel(const scheme_report& report, const curve_list<double>& control) {
    const auto step = [](const auto& points) { return submoments::subdivide(Scheme{}, points); };
    panel pn{&report, control, limit_curves(control, step), std::nullopt};
    if (const auto mass = submoments::mass_properties(Scheme{}, control)) pn.mass = *mass;
    return pn;
}

/// The same for a scheme solved at run time; it has axes when it was solved to degree 2.
inline panel make_panel(const submoments::custom_scheme& s, const scheme_report& report,
                        const curve_list<double>& control) {
    const auto step = [&s](const auto& points) { return submoments::subdivide(s, points); };
    panel pn{&report, control, limit_curves(control, step), std::nullopt};
    if (const auto mass = submoments::mass_properties(s, control)) pn.mass = *mass;
    return pn;
}

/// The principal axes of the region and the ellipse of equal inertia, of either orientation.
struct principal_axes {
    bool valid = false;           ///< false without mass properties or when the larger moment is <= 0
    double cx = 0, cy = 0;        ///< the center
    double angle = 0;             ///< radians, direction of the major axis
    double major = 0, minor = 0;  ///< semi-axes of the ellipse of equal inertia
};

/// A uniform ellipse with semi-axes a, b has second moments A a^2 / 4 and A b^2 / 4 about
/// its axes (A = pi a b), so the ellipse with the region's moments has a = 2 sqrt(lambda1 / A).
principal_axes principal_axes_of(const panel& pn);

/// A complete SVG document; `title` goes at the top. Panels are laid out in a grid of at
/// most four columns, followed by a legend. The region of a panel is one path with a subpath
/// per limit curve, filled by the nonzero rule: a clockwise curve inside a counter-clockwise
/// one shows as a hole.
std::string svg_picture(std::string_view title, const std::vector<panel>& panels);

}  // namespace submoments_cli
