#pragma once
/// @file
/// Shape descriptors in OpenCV's conventions: the spatial, central and normalised central
/// moments of cv::Moments and Hu's seven invariants of cv::HuMoments, for the region enclosed by
/// a subdivision curve.

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "detail/evaluation/local_centroid.hpp"
#include "detail/evaluation/orientation.hpp"
#include "moments.hpp"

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

namespace detail {

// Hu's invariants from the second-order nu and from x_pq = nu_pq / sqrt(f) of the third order:
// each invariant is a polynomial of even degree in the third-order moments, so every product of
// two of them carries one factor f. With f = 1 the x are the nu themselves; with f = 1 / m00 they
// are mu_pq / m00^2, rational, and so is every invariant.
template <class C>
std::array<C, 7> hu_invariants(const C& n20, const C& n11, const C& n02, const C& x30, const C& x21,
                               const C& x12, const C& x03, const C& f) {
    const C d = n20 - n02;
    const C t0 = x30 + x12;
    const C t1 = x21 + x03;
    const C s0 = t0 * t0;
    const C s1 = t1 * t1;
    const C r0 = x30 - 3 * x12;
    const C r1 = 3 * x21 - x03;
    const C u0 = t0 * (s0 - 3 * s1);
    const C u1 = t1 * (3 * s0 - s1);
    return {n20 + n02,
            d * d + 4 * n11 * n11,
            (r0 * r0 + r1 * r1) * f,
            (s0 + s1) * f,
            (r0 * u0 + r1 * u1) * f * f,
            (d * (s0 - s1) + 4 * n11 * t0 * t1) * f,
            (r1 * u0 - r0 * u1) * f * f};
}

template <class T, class C>
result<shape_moment_set<T>> shape_moments_from(const local_moments<C, 3>& local) {
    using R = result<shape_moment_set<T>>;
    const auto c = local_centroid<T>(local);
    if (c.state != status::ok) return R(c.state);
    C m[moment_count(3)];
    shift_moments<3>(local.m, local.ref_x, local.ref_y, m);
    // The central moments from the local frame, shifted by the centroid in that frame.
    C mu[moment_count(3)];
    shift_moments<3>(local.m, C(-c.x), C(-c.y), mu);
    mu[moment_index(1, 0)] = 0;
    mu[moment_index(0, 1)] = 0;
    const bool negate = negative_area(local);
    negate_all_if(negate, m);
    negate_all_if(negate, mu);
    const C& a = m[0];  // positive now
    const auto at = [](const C (&v)[moment_count(3)], int p, int q) -> const C& { return v[moment_index(p, q)]; };

    // Divided by m00 one factor at a time: m00^2 alone may overflow or underflow.
    const C n20 = at(mu, 2, 0) / a / a;
    const C n11 = at(mu, 1, 1) / a / a;
    const C n02 = at(mu, 0, 2) / a / a;
    // Third order: b_pq = mu_pq / m00^2 is rational, nu_pq = b_pq / sqrt(m00) is not.
    const C b[] = {at(mu, 3, 0) / a / a, at(mu, 2, 1) / a / a, at(mu, 1, 2) / a / a, at(mu, 0, 3) / a / a};
    const C root = evaluator<T>::square_root(a);
    const C n3[] = {b[0] / root, b[1] / root, b[2] / root, b[3] / root};
    // mpq_class: Hu's invariants from the b, so that no root enters them. Floating point: from
    // the nu, which are dimensionless, so that no intermediate grows with the size of the curve.
    std::array<C, 7> hu{};
    if constexpr (std::is_floating_point_v<C>) {
        hu = hu_invariants(n20, n11, n02, n3[0], n3[1], n3[2], n3[3], C(1));
    } else {
        hu = hu_invariants(n20, n11, n02, b[0], b[1], b[2], b[3], C(1 / a));
    }

    shape_moment_set<T> r;
    bool fits = true;
    const auto put = [&](const C& v, T& out) {
        fits = fits && evaluator<T>::finite(v) && evaluator<T>::narrow(v, out);
    };
    T* const spatial[] = {&r.m00, &r.m10, &r.m01, &r.m20, &r.m11, &r.m02, &r.m30, &r.m21, &r.m12, &r.m03};
    for (int i = 0; i < moment_count(3); ++i) put(m[i], *spatial[i]);
    T* const central[] = {&r.mu20, &r.mu11, &r.mu02, &r.mu30, &r.mu21, &r.mu12, &r.mu03};
    for (int i = 0; i < 7; ++i) put(mu[moment_index(2, 0) + i], *central[i]);
    const C normalised[] = {n20, n11, n02, n3[0], n3[1], n3[2], n3[3]};
    T* const nu[] = {&r.nu20, &r.nu11, &r.nu02, &r.nu30, &r.nu21, &r.nu12, &r.nu03};
    for (int i = 0; i < 7; ++i) put(normalised[i], *nu[i]);
    for (std::size_t i = 0; i < 7; ++i) put(hu[i], r.hu[i]);
    return fits ? R(std::move(r)) : R(status::non_finite_input);
}

template <class Scheme, class T>
constexpr void check_shape_degree() {
    static_assert(max_degree_for<Scheme, T> >= 3,
                  "submoments: shape_moments needs the moments of degree 3, beyond this scheme's "
                  "tables for these coordinates (Scheme::max_degree, or for mpq_class "
                  "Scheme::exact_max_degree, is below 3; six_point's exact table stops at degree 2)");
}

}  // namespace detail

/// OpenCV's moments and Hu's invariants of the region enclosed by the limit curve of `Scheme`
/// on the closed control polygon `points` (as for moments()): what cv::moments and
/// cv::HuMoments give for a contour, for the limit curve itself instead of a polygon that
/// approximates it.
///
/// @tparam Scheme a scheme tag with tables of degree 3: every built-in tag, except six_point for
///   mpq_class points (its exact table stops at degree 2), which is a compile error (a
///   static_assert says so).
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
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto shape_moments(const Points& points) {
    using T = detail::coordinate_t<Points>;
    detail::check_shape_degree<Scheme, T>();
    if constexpr (detail::max_degree_for<Scheme, T> >= 3) {
        return detail::shape_moments_from<T>(detail::evaluate_local<Scheme, 3>(points));
    } else {  // only the static_assert's message, no errors from the evaluation after it
        return result<shape_moment_set<T>>(status::no_table);
    }
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ...
template <class Scheme, class T>
result<shape_moment_set<T>> shape_moments(const T* xy, std::size_t n) {
    return shape_moments<Scheme>(detail::interleaved_points<T>(xy, n));
}

}  // namespace submoments
