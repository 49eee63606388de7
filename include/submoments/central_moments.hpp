// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The central moments mu_{p,q} = ∫ (x - cx)^p (y - cy)^q dx dy of the region enclosed by a
/// subdivision curve, about its centroid (cx, cy).

#include <array>
#include <cassert>

#include "detail/evaluation/moment_results.hpp"
#include "detail/numeric/moment_index.hpp"
#include "detail/numeric/moment_values.hpp"
#include "detail/schemes/scheme_moments.hpp"
#include "points.hpp"
#include "schemes.hpp"
#include "status.hpp"

namespace submoments {

/// All central moments mu_{p,q} with p + q <= D of a region, read as `c(p, q)`, with its area
/// and centroid. Signed like the raw moments (weighted by the winding number; a clockwise curve
/// negates every mu_{p,q} and the area, the centroid stays). mu_{0,0} is the area and mu_{1,0} =
/// mu_{0,1} = 0 exactly.
template <class T, int D>
class central_moment_set {
public:
    static constexpr int degree = D;

    T area{};                   ///< M_{0,0} = mu_{0,0}, signed
    std::array<T, 2> center{};  ///< the centroid (M_{1,0} / M_{0,0}, M_{0,1} / M_{0,0})

    /// mu_{p,q}; requires 0 <= p, 0 <= q, p + q <= D (checked by assert; otherwise 0).
    T operator()(int p, int q) const {
        assert(p >= 0 && q >= 0 && p + q <= D);
        if (p < 0 || q < 0 || p + q > D) return T(0);
        return values_[detail::moment_index(p, q)];
    }

private:
    friend struct detail::moment_values;
    T values_[detail::moment_count(D)] = {};
};

/// The central moments mu_{p,q}, p + q <= D (1 <= D <= the scheme's max_degree), of the region
/// enclosed by the limit curve of `scheme` on the closed control polygon `points` (as for
/// moments()), with the area and the centroid:
///
///     auto c = submoments::central_moments<2>(submoments::six_point, points);
///     if (c) use((*c)(2, 0), c->center);
///
/// Floating point: computed in the frame of a reference point near the curve and shifted by the
/// centroid in that frame, so far-translated curves keep their precision. Status as for
/// centroid(): no_points, non_finite_input, zero_area, no_table.
template <int D, class Scheme, class Points>
auto central_moments(const Scheme& scheme, const Points& points) {
    using T = detail::coordinate_t<Points>;
    return detail::central_result<central_moment_set<T, D>, T>(detail::local_moments_of<D>(scheme, points));
}

}  // namespace submoments
