// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Editing a curve while its moments stay put (the paper's second application): after a user
/// drags control points, move the others as little as possible so that the area, the centroid
/// and, if asked, the central second moments are again those of the reference curve.
///
///     submoments::preserve_options o;
///     o.pinned = {dragged};   // the point under the mouse stays where the user put it
///     auto r = submoments::preserve_moments(submoments::cubic_bspline, before, after,
///                                           submoments::keep::area | submoments::keep::centroid, o);
///     if (r) after = *r;
///
/// Each step is the smallest (weighted least-squares) move of the free control points that
/// satisfies the kept moments to first order, from the exact gradients (gradient.hpp): a
/// Gauss-Newton projection onto the curves with the reference's moments, starting from the
/// edited curve. The result is that nearest curve to first order in the size of the correction.

#include <cstddef>
#include <type_traits>
#include <vector>

#include "detail/applications/preserve_iteration.hpp"
#include "points.hpp"
#include "schemes.hpp"
#include "status.hpp"

namespace submoments {

/// Which moments preserve_moments keeps; combine with |.
enum class keep : unsigned {
    area = 1,            ///< M_{0,0}
    centroid = 2,        ///< M_{1,0} / M_{0,0}, M_{0,1} / M_{0,0}
    second_moments = 4,  ///< mu_{2,0}, mu_{1,1}, mu_{0,2} about the centroid (needs max_degree >= 2)
};
constexpr keep operator|(keep a, keep b) { return static_cast<keep>(static_cast<unsigned>(a) | static_cast<unsigned>(b)); }
constexpr bool keeps(keep set, keep k) { return (static_cast<unsigned>(set) & static_cast<unsigned>(k)) != 0; }

/// How preserve_moments moves the points.
struct preserve_options {
    /// Indices of control points that do not move (the one being dragged, say).
    std::vector<std::size_t> pinned;
    /// One weight > 0 per control point of the edited curve, or empty for all 1: a point of
    /// weight w moves as if its displacement cost w times as much (larger moves less).
    std::vector<double> weights;
    int max_iterations = 30;
};

/// Control points near `edited` (the same point type, same number of points) whose kept
/// moments (`what`) equal those of `reference` (any number of points): the area within 1e-12
/// of the reference's (relative), the centroid within 1e-12 of the curve's size (sqrt|area|),
/// the central second moments within 1e-12 of their scale (area^2), up to the rounding of the
/// returned coordinates (far from the origin, a coordinate's own ulp can exceed that); float
/// within 1e-5, after its rounding. `options` pins points and weights them. One curve each (contiguous ranges of
/// points of float or double).
///
/// Status: the reference's own (no_points, non_finite_input, and zero_area when it has no area:
/// the kept quantities are measured relative to it); no_points or non_finite_input for `edited`;
/// unreachable when the free points cannot change the kept moments independently (every point
/// pinned, a pinned or weight index out of range, a weight that is not positive, or a degenerate
/// configuration); not_converged when the iterations did not reach the tolerance (the curve
/// cannot get there by small moves: the value is the last iterate).
template <class Scheme, class Points, class Edited>
auto preserve_moments(const Scheme& scheme, const Points& reference, const Edited& edited, keep what,
                      const preserve_options& options = {}) {
    using element = typename detail::range_element<Edited>::type;
    using T = detail::coordinate_t<Edited>;
    static_assert(std::is_floating_point_v<T> && detail::is_point_range<Edited> && !std::is_void_v<element>,
                  "submoments: preserve_moments takes one curve of float or double points, in a contiguous range");
    detail::check_scheme_argument<Scheme>();
    static_assert(!detail::scheme_moments<Scheme>::is_scheme || detail::scheme_moments<Scheme>::template has_degree<2, T>,
                  "submoments: preserve_moments needs the moments of degree 2");
    const detail::kept_moments kept{keeps(what, keep::area), keeps(what, keep::centroid),
                                    keeps(what, keep::second_moments)};
    return detail::preserve_with(scheme, reference, edited, kept, options.pinned, options.weights,
                                 options.max_iterations);
}

}  // namespace submoments
