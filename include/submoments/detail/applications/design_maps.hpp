// SPDX-License-Identifier: MIT
#pragma once
// The arithmetic of design.hpp: the moments of an affine image from the moments alone, the
// square root that scales an area, and the symmetric map that gives prescribed central second
// moments while distorting the curve least.

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "../../status.hpp"
#include "../evaluation/evaluate.hpp"
#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
#include "../numeric/moment_values.hpp"
#include "../points/point_access.hpp"

namespace submoments::detail {

/// The moments through degree D of the image under x -> a x + b of the region whose moments are
/// m (read as m(p, q)), written into `image` (a moment set of the same type):
///   M'_{p,q} = det(a) ∫ (a00 x + a01 y + b0)^p (a10 x + a11 y + b1)^q dx dy.
template <int D, class T, class Set>
void affine_image_moments(const Set& m, const std::array<std::array<T, 2>, 2>& a, const std::array<T, 2>& b,
                          Set& image) {
    constexpr int count = moment_count(D);
    // Polynomials in x and y of degree <= D, coefficients at moment_index(i, j).
    using polynomial = std::array<T, count>;
    const auto times = [](const polynomial& u, const polynomial& v) {
        polynomial w{};
        for (int du = 0; du <= D; ++du)
            for (int ju = 0; ju <= du; ++ju)
                for (int dv = 0; du + dv <= D; ++dv)
                    for (int jv = 0; jv <= dv; ++jv)
                        w[moment_index(du - ju + dv - jv, ju + jv)] +=
                            u[moment_index(du - ju, ju)] * v[moment_index(dv - jv, jv)];
        return w;
    };
    polynomial one{};
    one[0] = T(1);
    polynomial u{};  // a00 x + a01 y + b0
    polynomial v{};
    if constexpr (D >= 1) {
        u = {b[0], a[0][0], a[0][1]};
        v = {b[1], a[1][0], a[1][1]};
    }
    std::array<polynomial, D + 1> u_power{};
    std::array<polynomial, D + 1> v_power{};
    u_power[0] = one;
    v_power[0] = one;
    for (int k = 1; k <= D; ++k) {
        u_power[k] = times(u_power[k - 1], u);
        v_power[k] = times(v_power[k - 1], v);
    }
    const T det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    T values[count];
    for (int d = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q) {
            const polynomial w = times(u_power[d - q], v_power[q]);
            T sum(0);
            for (int e = 0; e <= d; ++e)
                for (int j = 0; j <= e; ++j) sum += w[moment_index(e - j, j)] * m(e - j, j);
            values[moment_index(d - q, q)] = det * sum;
        }
    }
    auto& out = moment_values::of(image);
    for (int mu = 0; mu < count; ++mu) out[mu] = values[mu];
}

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

/// sqrt(v) for v > 0: the square root in floating point; for a rational, exactly when v is the square
/// of a rational, else false.
template <class T>
bool square_root_of(const T& v, T& root) {
    if constexpr (std::is_floating_point_v<T>) {
        root = math::sqrt(v);
        return math::isfinite(root);
    } else {
        return evaluator<T>::exact_square_root(v, root);  // rational.hpp
    }
}

/// The points x' = c + M (x - c), M = [[map0, map1], [map1, map2]] (not as a x + b: far from the
/// origin b would cancel, or overflow), computed in C.
template <class T, class C, class Points>
std::vector<std::array<T, 2>> mapped_about(const Points& points, const C& cx, const C& cy, const std::array<C, 3>& map) {
    const point_access<Points> p(points);
    std::vector<std::array<T, 2>> out;
    out.reserve(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
        const C dx = C(p.x(k)) - cx;
        const C dy = C(p.y(k)) - cy;
        out.push_back({T(cx + map[0] * dx + map[1] * dy), T(cy + map[1] * dx + map[2] * dy)});
    }
    return out;
}

/// The symmetric positive definite `map` M with M mu M = goal / det(M) (the matrix geometric
/// mean of design.hpp's shaped_to_second_moments); false when mu or goal is not positive
/// definite. 2 x 2 symmetric matrices as (a, b, c) = [[a, b], [b, c]].
inline bool shaping_map(std::array<double, 3> mu, std::array<double, 3> goal, std::array<double, 3>& map) {
    using C = double;
    using sym = std::array<C, 3>;
    // 2 x 2 symmetric matrices as (a, b, c) = [[a, b], [b, c]].
    const auto det = [](const sym& x) { return x[0] * x[2] - x[1] * x[1]; };
    const auto positive = [&](const sym& x) { return x[0] > 0 && x[2] > 0 && det(x) > 0; };
    // sqrt of an SPD 2 x 2 matrix: (P + sqrt(det P) I) / sqrt(trace P + 2 sqrt(det P)).
    const auto root = [&](const sym& x) {
        const C d = math::sqrt(det(x));
        const C t = math::sqrt(x[0] + x[2] + 2 * d);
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
    // Both divided by their traces first, so that no determinant or product overflows or
    // underflows whatever their size: with mu = a mu1 and goal = g goal1,
    // s = sqrt(g / a) (det goal1 / det mu1)^(1/4) and M = sqrt(g / (a s)) M1, M1 mu1 M1 = goal1.
    const C a = mu[0] + mu[2];
    const C g = goal[0] + goal[2];
    if (!(a > 0) || !(g > 0)) return false;
    for (C& v : mu) v /= a;
    for (C& v : goal) v /= g;
    if (!positive(mu) || !positive(goal)) return false;
    const C s = math::sqrt(g / a) * math::sqrt(math::sqrt(det(goal) / det(mu)));
    const C scale = math::sqrt(g / a) / math::sqrt(s);
    // M1 = mu1^(-1/2) (mu1^(1/2) goal1 mu1^(1/2))^(1/2) mu1^(-1/2).
    const sym h = root(mu);
    const sym h_inverse = inverse(h);
    map = product(h_inverse, root(product(h, goal, h)), h_inverse);
    for (C& v : map) v *= scale;
    return true;
}

}  // namespace submoments::detail
