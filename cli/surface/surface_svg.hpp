// SPDX-License-Identifier: MIT
#pragma once
// The picture of `submoments surface --svg`: an orthographic view of the limit surface (the
// control mesh subdivided a few times, faces shaded by their normal and drawn back to front),
// its centroid and its principal axes (drawn as long as the semi-axes of the ellipsoid of
// equal inertia, a little longer).

#include <array>
#include <string>
#include <vector>

namespace submoments_cli {

struct surface_picture_input {
    std::string title;
    std::vector<std::array<double, 3>> vertices;  ///< the subdivided mesh
    std::vector<std::vector<int>> faces;
    std::array<double, 3> centroid{};
    double mass = 0;                                   ///< for the ellipsoid of equal inertia
    std::array<double, 3> principal_moments{};
    std::array<std::array<double, 3>, 3> principal_axes{};  ///< column k: the axis of moment k
};

/// The SVG document.
std::string surface_picture(const surface_picture_input& in);

}  // namespace submoments_cli
