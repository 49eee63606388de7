// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The point ranges every function takes, and the view for interleaved arrays.
///
/// A curve's control points are a contiguous range (std::vector, std::array, a span, a C array)
/// of std::array<T, 2>, of a struct with data members x and y (b2Vec2, cpVect, glm::dvec2), or
/// of a struct with accessors x() and y() (Eigen::Vector2d, QPointF); with eigen.hpp also a 2xN
/// Eigen matrix, map or block. T is float, double, long double, or mpq_class with rational.hpp.
/// Several curves that bound one region together (an outer curve counter-clockwise, holes
/// clockwise) are a contiguous range of such ranges. Points stored as x0, y0, x1, y1, ... are
/// read through interleaved(xy, n), accepted wherever a point range is.

#include <cstddef>

#include "detail/points/point_access.hpp"

namespace submoments {

/// A view of n points stored interleaved as x0, y0, x1, y1, ... (2n values of T): what
/// interleaved() returns. It refers to the caller's array and copies nothing.
template <class T>
using interleaved_view = detail::interleaved_points<T>;

/// The n points at xy[0 .. 2n), x0, y0, x1, y1, ..., as a point range:
/// `submoments::area(submoments::linear, submoments::interleaved(xy, n))`.
template <class T>
interleaved_view<T> interleaved(const T* xy, std::size_t n) {
    return interleaved_view<T>(xy, n);
}

}  // namespace submoments
