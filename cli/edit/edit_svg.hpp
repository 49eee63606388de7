// SPDX-License-Identifier: MIT
#pragma once
// The picture of a moment-preserving edit: the curve before (faint, dashed) and after (solid)
// the drag, the dragged points with an arrow from where they were, the centroids and the
// principal axes of both (which coincide when they are kept), and a caption with the area and
// the centroid before and after.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

/// What the picture and the JSON say about one curve, in double.
struct edit_quantities {
    double area = 0;                  ///< signed
    std::array<double, 2> centroid{};
    double mu20 = 0, mu11 = 0, mu02 = 0;  ///< central second moments, signed like the area
    /// From mass_properties, which treats a clockwise curve as its reversal: the larger
    /// principal moment first, the angle of its axis in (-pi/2, pi/2]; `axes` is false when the
    /// larger moment is not positive.
    bool axes = false;
    double principal_angle = 0;
    std::array<double, 2> principal_moments{};
    double mass = 0;                  ///< |area|
};

/// One curve as drawn: its control polygon and points near its limit curve.
struct edit_curve {
    std::vector<std::array<double, 2>> control;
    std::vector<std::array<double, 2>> limit;
    edit_quantities moments;
};

struct edit_picture {
    std::string title;                 ///< the first line, at the top
    std::string kept;                  ///< "area, centroid and second moments kept"
    edit_curve before, after;          ///< the same number of control points
    /// The curve moved but not restored, when it has moments: what the caption compares with.
    bool has_dragged_only = false;
    edit_quantities dragged_only;
    std::vector<std::size_t> dragged;  ///< indices into the control points
};

/// A complete SVG document.
std::string edit_svg(const edit_picture& p);

}  // namespace submoments_cli
