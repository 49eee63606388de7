#pragma once
/// @file
/// Designing curves with prescribed moments (the paper's first application). Subdivision
/// commutes with affine maps, so the limit curve of the mapped control points is the mapped limit
/// curve, and the moments of the image follow from the moments alone:
///
///     auto m2 = submoments::affine_moments(*submoments::moments<S, 2>(p), f);  // exact with mpq_class
///     auto q = submoments::translated_to_centroid<S>(p, {3, 4});              // centroid exactly (3, 4)
///     auto r = submoments::scaled_to_area<S>(p, 10);                          // area 10, same centroid
///     auto t = submoments::shaped_to_second_moments<S>(p, {2, 0.5, 1});       // mu20, mu11, mu02
///
/// Reachable by an affine map: any centroid, any area of the same sign, and second moments with
/// the same det(mu) / area^4 (an affine map keeps it); preserve_moments (preserve.hpp) reaches
/// moments by moving points instead.

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "central_moments.hpp"
#include "centroid.hpp"
#include "detail/numeric/math.hpp"
#include "detail/numeric/moment_index.hpp"
#include "detail/points/point_access.hpp"
#include "moments.hpp"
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
    constexpr int count = detail::moment_count(D);
    // Polynomials in x and y of degree <= D, coefficients at moment_index(i, j).
    using polynomial = std::array<T, count>;
    const auto times = [](const polynomial& u, const polynomial& v) {
        polynomial w{};
        for (int du = 0; du <= D; ++du)
            for (int ju = 0; ju <= du; ++ju)
                for (int dv = 0; du + dv <= D; ++dv)
                    for (int jv = 0; jv <= dv; ++jv)
                        w[detail::moment_index(du - ju + dv - jv, ju + jv)] +=
                            u[detail::moment_index(du - ju, ju)] * v[detail::moment_index(dv - jv, jv)];
        return w;
    };
    polynomial one{};
    one[0] = T(1);
    polynomial u{};  // a00 x + a01 y + b0
    polynomial v{};
    if constexpr (D >= 1) {
        u = {f.b[0], f.a[0][0], f.a[0][1]};
        v = {f.b[1], f.a[1][0], f.a[1][1]};
    }
    std::array<polynomial, D + 1> u_power{};
    std::array<polynomial, D + 1> v_power{};
    u_power[0] = one;
    v_power[0] = one;
    for (int k = 1; k <= D; ++k) {
        u_power[k] = times(u_power[k - 1], u);
        v_power[k] = times(v_power[k - 1], v);
    }
    const T det = f.determinant();
    T values[count];
    for (int d = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q) {
            const polynomial w = times(u_power[d - q], v_power[q]);
            T sum(0);
            for (int e = 0; e <= d; ++e)
                for (int j = 0; j <= e; ++j) sum += w[detail::moment_index(e - j, j)] * m(e - j, j);
            values[detail::moment_index(d - q, q)] = det * sum;
        }
    }
    return detail::moment_set_of<T, D>(values);
}

/// The control points f(p_k) of one curve: the control polygon of the image curve.
template <class Points, class T = detail::coordinate_t<Points>, class = detail::enable_if_range<Points>>
std::vector<std::array<T, 2>> transformed(const Points& points, const affine_map<T>& f) {
    detail::check_point_range<Points>();
    const detail::point_access<Points> p(points);
    std::vector<std::array<T, 2>> out;
    out.reserve(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) out.push_back(f(p.x(k), p.y(k)));
    return out;
}

namespace detail {

/// The image's points as a result: non_finite_input when a floating-point one overflowed (a
/// result that does not fit the coordinate type, as status.hpp says).
template <class T>
result<std::vector<std::array<T, 2>>> finite_image(std::vector<std::array<T, 2>>&& image) {
    using R = result<std::vector<std::array<T, 2>>>;
    if constexpr (std::is_floating_point_v<T>) {
        for (const auto& v : image)
            if (!math::isfinite(v[0]) || !math::isfinite(v[1])) return R(status::non_finite_input);
    }
    return R(std::move(image));
}

}  // namespace detail

/// The curve moved so that its region's centroid is `target` (exactly, with mpq_class). Status
/// as centroid(): no_points, non_finite_input (also when a moved point overflows), zero_area.
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto translated_to_centroid(const Points& points, const std::array<detail::coordinate_t<Points>, 2>& target) {
    using T = detail::coordinate_t<Points>;
    using R = result<std::vector<std::array<T, 2>>>;
    const auto c = centroid<Scheme>(points);
    if (!c) return R(c.status());
    affine_map<T> f;
    f.b = {T(target[0] - (*c)[0]), T(target[1] - (*c)[1])};
    return detail::finite_image(transformed(points, f));
}

namespace detail {

/// sqrt(v) for v > 0: the square root in floating point; for a rational, exactly when v is the square
/// of a rational, else false.
template <class T>
bool square_root_of(const T& v, T& root) {
    if constexpr (std::is_floating_point_v<T>) {
        root = detail::math::sqrt(v);
        return detail::math::isfinite(root);
    } else {
        return evaluator<T>::exact_square_root(v, root);  // rational.hpp
    }
}

}  // namespace detail

/// The curve scaled about its centroid by s = sqrt(target_area / area), so that its signed area
/// is `target_area` and its centroid stays. Exact with mpq_class when target_area / area is the
/// square of a rational (a rational scale); otherwise unreachable, since no rational uniform
/// scale gives that area (scale one axis by target_area / area with transformed() instead).
/// Status: as centroid(), and unreachable when target_area has the other sign than the area
/// (an affine map of positive determinant keeps the orientation), or is zero; non_finite_input
/// also when a scaled point overflows.
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto scaled_to_area(const Points& points, const detail::coordinate_t<Points>& target_area) {
    using T = detail::coordinate_t<Points>;
    using R = result<std::vector<std::array<T, 2>>>;
    const auto m = central_moments<Scheme, 1>(points);  // area and centroid in one evaluation
    if (!m) return R(m.status());
    const auto& c = m->centroid;
    const T ratio = T(target_area / m->area);
    if (!(ratio > 0)) return R(status::unreachable);
    T s;
    if (!detail::square_root_of(ratio, s)) return R(status::unreachable);
    // x' = c + s (x - c), not a x + b: far from the origin b would cancel, or overflow.
    const detail::point_access<Points> p(points);
    std::vector<std::array<T, 2>> out;
    out.reserve(p.size());
    for (std::size_t k = 0; k < p.size(); ++k)
        out.push_back({T(c[0] + s * (p.x(k) - c[0])), T(c[1] + s * (p.y(k) - c[1]))});
    return detail::finite_image(std::move(out));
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
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto shaped_to_second_moments(const Points& points, const std::array<detail::coordinate_t<Points>, 3>& target) {
    using T = detail::coordinate_t<Points>;
    static_assert(std::is_floating_point_v<T>, "submoments: shaped_to_second_moments takes float or double points");
    using R = result<std::vector<std::array<T, 2>>>;
    const auto m = central_moments<Scheme, 2>(points);
    if (!m) return R(m.status());
    using C = double;
    // 2 x 2 symmetric matrices as (a, b, c) = [[a, b], [b, c]].
    using sym = std::array<C, 3>;
    const auto det = [](const sym& x) { return x[0] * x[2] - x[1] * x[1]; };
    const auto positive = [&](const sym& x) { return x[0] > 0 && x[2] > 0 && det(x) > 0; };
    // sqrt of an SPD 2 x 2 matrix: (P + sqrt(det P) I) / sqrt(trace P + 2 sqrt(det P)).
    const auto root = [&](const sym& x) {
        const C d = detail::math::sqrt(det(x));
        const C t = detail::math::sqrt(x[0] + x[2] + 2 * d);
        return sym{(x[0] + d) / t, x[1] / t, (x[2] + d) / t};
    };
    const auto inverse = [&](const sym& x) {
        const C d = det(x);
        return sym{x[2] / d, -x[1] / d, x[0] / d};
    };
    const auto product = [](const sym& x, const sym& y, const sym& z) {  // x y z, symmetric when x = z
        const C a = x[0] * y[0] + x[1] * y[1], b = x[0] * y[1] + x[1] * y[2];
        const C c = x[1] * y[0] + x[2] * y[1], d = x[1] * y[1] + x[2] * y[2];
        return sym{a * z[0] + b * z[1], a * z[1] + b * z[2], c * z[1] + d * z[2]};
    };
    sym mu = {C((*m)(2, 0)), C((*m)(1, 1)), C((*m)(0, 2))};
    sym goal = {C(target[0]), C(target[1]), C(target[2])};
    // Both divided by their traces first, so that no determinant or product overflows or
    // underflows whatever their size: with mu = a mu1 and goal = g goal1,
    // s = sqrt(g / a) (det goal1 / det mu1)^(1/4) and M = sqrt(g / (a s)) M1, M1 mu1 M1 = goal1.
    const C a = mu[0] + mu[2];
    const C g = goal[0] + goal[2];
    if (!(a > 0) || !(g > 0)) return R(status::unreachable);
    for (C& v : mu) v /= a;
    for (C& v : goal) v /= g;
    if (!positive(mu) || !positive(goal)) return R(status::unreachable);
    const C s = detail::math::sqrt(g / a) * detail::math::sqrt(detail::math::sqrt(det(goal) / det(mu)));
    const C scale = detail::math::sqrt(g / a) / detail::math::sqrt(s);
    // M1 = mu1^(-1/2) (mu1^(1/2) goal1 mu1^(1/2))^(1/2) mu1^(-1/2).
    const sym h = root(mu);
    const sym h_inverse = inverse(h);
    sym map = product(h_inverse, root(product(h, goal, h)), h_inverse);
    for (C& v : map) v *= scale;
    const C cx = C(m->centroid[0]);
    const C cy = C(m->centroid[1]);
    // Applied as x' = c + M (x - c), not as a x + b: far from the origin b would cancel.
    const detail::point_access<Points> p(points);
    std::vector<std::array<T, 2>> out;
    out.reserve(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
        const C dx = C(p.x(k)) - cx;
        const C dy = C(p.y(k)) - cy;
        out.push_back({T(cx + map[0] * dx + map[1] * dy), T(cy + map[1] * dx + map[2] * dy)});
    }
    return detail::finite_image(std::move(out));
}

}  // namespace submoments
