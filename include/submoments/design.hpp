// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Designing curves with prescribed moments (the paper's first application). Subdivision
/// commutes with affine maps, so the limit curve of the mapped control points is the mapped limit
/// curve, and the moments of the image follow from the moments alone:
///
///     auto m2 = submoments::affine_moments(*submoments::moments<2>(s, p), f);  // exact with mpq_class
///     auto q = submoments::translated_to_centroid(s, p, {3, 4});               // centroid exactly (3, 4)
///     auto r = submoments::scaled_to_area(s, p, 10);                           // area 10, same centroid
///     auto t = submoments::shaped_to_second_moments(s, p, {2, 0.5, 1});        // mu20, mu11, mu02
///
/// Reachable by an affine map: any centroid, any area of the same sign, and second moments with
/// the same det(mu) / area^4 (an affine map keeps it); preserve_moments (preserve.hpp) reaches
/// moments by moving points instead.

#include <array>
#include <type_traits>
#include <vector>

#include "central_moments.hpp"
#include "centroid.hpp"
#include "detail/applications/design_maps.hpp"
#include "moments.hpp"
#include "points.hpp"
#include "status.hpp"

namespace submoments {

/// The affine map p -> a p + b (a row-major: x' = a[0][0] x + a[0][1] y + b[0]).
template <class T>
struct affine_map {
    std::array<std::array<T, 2>, 2> a{{{T(1), T(0)}, {T(0), T(1)}}};
    std::array<T, 2> b{{T(0), T(0)}};

    std::array<T, 2> operator()(const T& x, const T& y) const {
        return {a[0][0] * x + a[0][1] * y + b[0], a[1][0] * x + a[1][1] * y + b[1]};
    }
    T determinant() const { return a[0][0] * a[1][1] - a[0][1] * a[1][0]; }
};

/// The moments through degree D of the image of the region under f, from its moments m:
///   M'_{p,q} = det(a) ∫ (a00 x + a01 y + b0)^p (a10 x + a11 y + b1)^q dx dy,
/// a combination of the M_{i,j}, i + j <= p + q. Signed as moments() are: a map with det(a) < 0
/// reverses the curve, and its moments change sign with it. Exact for mpq_class.
template <class T, int D>
moment_set<T, D> affine_moments(const moment_set<T, D>& m, const affine_map<T>& f) {
    moment_set<T, D> image;
    detail::affine_image_moments<D>(m, f.a, f.b, image);
    return image;
}

/// The control points f(p_k) of one curve: the control polygon of the image curve.
template <class Points, class T = detail::coordinate_t<Points>>
std::vector<std::array<T, 2>> transformed(const Points& points, const affine_map<T>& f) {
    detail::check_point_range<Points>();
    const detail::point_access<Points> p(points);
    std::vector<std::array<T, 2>> out;
    out.reserve(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) out.push_back(f(p.x(k), p.y(k)));
    return out;
}

/// The curve moved so that its region's centroid is `target` (exactly, with mpq_class). Status
/// as centroid(): no_points, non_finite_input (also when a moved point overflows), zero_area.
template <class Scheme, class Points>
auto translated_to_centroid(const Scheme& scheme, const Points& points,
                            const std::array<detail::coordinate_t<Points>, 2>& target) {
    using T = detail::coordinate_t<Points>;
    using R = result<std::vector<std::array<T, 2>>>;
    const auto c = centroid(scheme, points);
    if (!c) return R(c.status());
    affine_map<T> f;
    f.b = {T(target[0] - (*c)[0]), T(target[1] - (*c)[1])};
    return detail::finite_image(transformed(points, f));
}

/// The curve scaled about its centroid by s = sqrt(target_area / area), so that its signed area
/// is `target_area` and its centroid stays. Exact with mpq_class when target_area / area is the
/// square of a rational (a rational scale); otherwise unreachable, since no rational uniform
/// scale gives that area (scale one axis by target_area / area with transformed() instead).
/// Status: as centroid(), and unreachable when target_area has the other sign than the area
/// (an affine map of positive determinant keeps the orientation), or is zero; non_finite_input
/// also when a scaled point overflows.
template <class Scheme, class Points>
auto scaled_to_area(const Scheme& scheme, const Points& points, const detail::coordinate_t<Points>& target_area) {
    using T = detail::coordinate_t<Points>;
    using R = result<std::vector<std::array<T, 2>>>;
    const auto m = central_moments<1>(scheme, points);  // area and centroid in one evaluation
    if (!m) return R(m.status());
    const T ratio = T(target_area / m->area);
    T s;
    if (!(ratio > 0) || !detail::square_root_of(ratio, s)) return R(status::unreachable);
    return detail::finite_image(detail::mapped_about<T, T>(points, m->center[0], m->center[1], {s, T(0), s}));
}

/// The curve mapped about its centroid by the symmetric positive definite M whose image has the
/// central second moments (mu20, mu11, mu02) = `target` (so the principal axes and moments of
/// your choice: target = R(θ) diag(λ1, λ2) R(θ)^T), for float and double. An affine map keeps
/// det(mu) / area^4, so the area is not free: it becomes area * (det(target) / det(mu))^(1/4),
/// which is what you get; to prescribe the area as well, choose λ1 λ2 = det(mu) (area' / area)^4.
/// Under x' = c + M (x - c), mu' = det(M) M mu M^T; with s = det(M) = (det(target) / det(mu))^(1/4),
/// M is the one symmetric positive definite solution of M mu M = target / s (the matrix geometric
/// mean, which distorts the curve least). Status: as central_moments(), and unreachable when the
/// target is not positive definite or the curve's own second moments are not (a clockwise or
/// degenerate curve; reverse a clockwise one first); non_finite_input also when a mapped point
/// overflows.
template <class Scheme, class Points>
auto shaped_to_second_moments(const Scheme& scheme, const Points& points,
                              const std::array<detail::coordinate_t<Points>, 3>& target) {
    using T = detail::coordinate_t<Points>;
    static_assert(std::is_floating_point_v<T>, "submoments: shaped_to_second_moments takes float or double points");
    using R = result<std::vector<std::array<T, 2>>>;
    const auto m = central_moments<2>(scheme, points);
    if (!m) return R(m.status());
    std::array<double, 3> map;
    if (!detail::shaping_map({double((*m)(2, 0)), double((*m)(1, 1)), double((*m)(0, 2))},
                             {double(target[0]), double(target[1]), double(target[2])}, map))
        return R(status::unreachable);
    return detail::finite_image(detail::mapped_about<T, double>(points, double(m->center[0]), double(m->center[1]), map));
}

}  // namespace submoments
