// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// submoments: exact area, centroid and second moments of the region enclosed by a closed
/// subdivision curve, computed from its control points. Float and double need only the
/// standard library; include <submoments/rational.hpp> for mpq_class, <submoments/custom.hpp>
/// for schemes solved at run time and <submoments/eigen.hpp> for Eigen matrices.
///
///     std::vector<std::array<double, 2>> points = ...;   // closed, counter-clockwise
///     auto m = submoments::mass_properties(submoments::cubic_bspline, points);
///     if (m) use(m->mass, m->center, m->rotational_inertia);
///     else   report(m.message());
///
/// Every function takes the scheme first, then the points, and returns a result<V> (status.hpp).

#include "area.hpp"
#include "batch.hpp"
#include "central_moments.hpp"
#include "centroid.hpp"
#include "design.hpp"
#include "extrusion.hpp"
#include "gradient.hpp"
#include "mass_properties.hpp"
#include "moments.hpp"
#include "points.hpp"
#include "preserve.hpp"
#include "schemes.hpp"
#include "shape_moments.hpp"
#include "solid.hpp"
#include "status.hpp"
#include "subdivide.hpp"
#include "version.hpp"
