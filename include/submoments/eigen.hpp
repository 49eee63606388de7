#pragma once
/// @file
/// Eigen support: a 2xN Eigen matrix, map or block (row 0 = x, row 1 = y, one column per
/// control point) is accepted as a point range by every submoments function. Also works with
/// std::vector<Eigen::Vector2d> (through x() and y()) without this header. Link Eigen3::Eigen,
/// or the CMake target submoments::eigen.
///
///     Eigen::Matrix2Xd points(2, n);  // ...
///     auto m = submoments::moments<submoments::chaikin, 2>(points);
///     if (m) use((*m)(2, 0));

#include <Eigen/Core>

#include <cstddef>
#include <type_traits>

#include "detail/points/point_access.hpp"
#include "submoments.hpp"

namespace submoments::detail {

template <class R>
struct point_access<R, std::enable_if_t<std::is_base_of_v<Eigen::DenseBase<R>, R>>> {
    static_assert(R::RowsAtCompileTime == 2,
                  "submoments: an Eigen point matrix must have exactly 2 rows at compile time "
                  "(x and y; e.g. Eigen::Matrix2Xd or a Map of one)");
    static constexpr bool supported = true;
    using value_type = typename R::Scalar;

    explicit point_access(const R& r) : r_(r) {}
    std::size_t size() const { return static_cast<std::size_t>(r_.cols()); }
    value_type x(std::size_t i) const { return r_.coeff(0, static_cast<Eigen::Index>(i)); }
    value_type y(std::size_t i) const { return r_.coeff(1, static_cast<Eigen::Index>(i)); }

private:
    const R& r_;
};

}  // namespace submoments::detail
