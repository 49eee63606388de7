// SPDX-License-Identifier: MIT
#pragma once
// 2xN Eigen matrices, maps and blocks as point ranges (eigen.hpp).

#include <Eigen/Core>

#include <cstddef>
#include <type_traits>

#include "point_access.hpp"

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
