// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Eigen support: a 2xN Eigen matrix, map or block (row 0 = x, row 1 = y, one column per
/// control point) is accepted as a point range by every submoments function. Also works with
/// std::vector<Eigen::Vector2d> (through x() and y()) without this header. Link Eigen3::Eigen,
/// or the CMake target submoments::eigen.
///
///     Eigen::Matrix2Xd points(2, n);  // ...
///     auto m = submoments::moments<2>(submoments::chaikin, points);
///     if (m) use((*m)(2, 0));

#include <Eigen/Core>

#include "detail/points/eigen_access.hpp"
#include "submoments.hpp"
