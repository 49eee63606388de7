// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Shape descriptors in OpenCV's conventions: the spatial, central and normalised central
/// moments of cv::Moments and Hu's seven invariants of cv::HuMoments, for the region enclosed by
/// a subdivision curve.

#include <array>

#include "detail/evaluation/shape_results.hpp"
#include "detail/schemes/scheme_moments.hpp"
#include "points.hpp"
#include "schemes.hpp"
#include "status.hpp"

namespace submoments {

/// The moments of cv::Moments, with its field names and conventions, and Hu's invariants.
///
/// As for OpenCV's contour moments the area is positive for either orientation: when the signed
/// area is negative (a clockwise simple curve) every moment is negated, so a clockwise curve
/// gives the same values as its counter-clockwise reversal. (moments() and central_moments()
/// keep the sign.) Hu's invariants do not change under rotation, translation and scaling;
/// a mirror image negates hu[6] only.
template <class T>
struct shape_moment_set {
    /// Spatial moments m_pq = ∫ x^p y^q, about the origin.
    T m00{}, m10{}, m01{}, m20{}, m11{}, m02{}, m30{}, m21{}, m12{}, m03{};
    /// Central moments mu_pq = ∫ (x - cx)^p (y - cy)^q about the centroid (cx, cy) =
    /// (m10 / m00, m01 / m00); mu00 = m00, mu10 = mu01 = 0 are left out, as in cv::Moments.
    T mu20{}, mu11{}, mu02{}, mu30{}, mu21{}, mu12{}, mu03{};
    /// Normalised central moments nu_pq = mu_pq / m00^((p + q) / 2 + 1), invariant under
    /// translation and scaling.
    T nu20{}, nu11{}, nu02{}, nu30{}, nu21{}, nu12{}, nu03{};
    /// Hu's seven invariants of the nu_pq, as cv::HuMoments numbers them (hu[0] = nu20 + nu02,
    /// ..., hu[6] the skew invariant).
    std::array<T, 7> hu{};
};

/// OpenCV's moments and Hu's invariants of the region enclosed by the limit curve of `scheme`
/// on the closed control polygon `points` (as for moments()): what cv::moments and
/// cv::HuMoments give for a contour, for the limit curve itself instead of a polygon that
/// approximates it.
///
///     auto s = submoments::shape_moments(submoments::cubic_bspline, contour);
///     if (s) use(s->nu20, s->hu[0]);
///
/// Needs the scheme's tables of degree 3: every built-in scheme, except six_point for
/// mpq_class points (its exact table stops at degree 2), which is a compile error (a
/// static_assert says so); a custom_scheme solved below degree 3 gives no_table.
/// @return a result<shape_moment_set<T>>, positive area for either orientation (see
///   shape_moment_set). Status as for central_moments(): no_points when empty; non_finite_input
///   when a coordinate is NaN or infinite or a value overflows T; zero_area when there is no area
///   to divide by (see status::zero_area), where OpenCV would give zeros.
///
/// Floating point: the central moments are computed in a frame near the curve (accurate far
/// from the origin), everything in double for float. mpq_class: exact, Hu's invariants
/// included, except nu30, nu21, nu12 and nu03, which need sqrt(m00): that root is exact when
/// m00 is the square of a rational and is otherwise computed in double (about 16 significant
/// digits), so those four have double's relative accuracy.
template <class Scheme, class Points>
auto shape_moments(const Scheme& scheme, const Points& points) {
    using T = detail::coordinate_t<Points>;
    constexpr bool has_degree = detail::scheme_moments<Scheme>::template has_degree<3, T>;
    static_assert(has_degree || !detail::scheme_moments<Scheme>::is_scheme,
                  "submoments: shape_moments needs the moments of degree 3, beyond this scheme's "
                  "tables for these coordinates (its max_degree, or for mpq_class its "
                  "exact_max_degree, is below 3; six_point's exact table stops at degree 2)");
    if constexpr (has_degree) {
        return detail::shape_result<shape_moment_set<T>, T>(detail::local_moments_of<3>(scheme, points));
    } else {  // only the static_assert's message, no errors from the evaluation after it
        detail::check_scheme_argument<Scheme>();
        return result<shape_moment_set<T>>(status::no_table);
    }
}

}  // namespace submoments
