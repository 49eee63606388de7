#pragma once
/// @file
/// Editing a curve while its moments stay put (the paper's second application): after a user
/// drags control points, move the others as little as possible so that the area, the centroid
/// and, if asked, the central second moments are again those of the reference curve.
///
///     submoments::preserve_options o;
///     o.pinned = {dragged};   // the point under the mouse stays where the user put it
///     auto r = submoments::preserve_moments<submoments::cubic_bspline>(
///         before, after, submoments::keep::area | submoments::keep::centroid, o);
///     if (r) after = *r;
///
/// Each step is the smallest (weighted least-squares) move of the free control points that
/// satisfies the kept moments to first order, from the exact gradients (gradient.hpp): a
/// Gauss-Newton projection onto the curves with the reference's moments, starting from the
/// edited curve. The result is that nearest curve to first order in the size of the correction.

#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "area.hpp"
#include "central_moments.hpp"
#include "detail/numeric/math.hpp"
#include "detail/points/point_access.hpp"
#include "gradient.hpp"
#include "moments.hpp"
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

namespace detail {

/// Writes (x, y) into a point element of any of the accepted kinds.
template <class E, class T>
void set_point(E& e, const T& x, const T& y) {
    if constexpr (is_std_array2<E>::value) {
        e[0] = x;
        e[1] = y;
    } else if constexpr (has_xy<E>::value) {
        e.x = x;
        e.y = y;
    } else {
        e.x() = x;
        e.y() = y;
    }
}

/// The kept quantities of moments m (through degree 2) as constraints, and their gradients in
/// the moments: c_i = f_i(m), dc_i/dm[mu]. Centroids enter as M10 - cx M00 (cx the target),
/// central moments as M20 - M10^2 / M00, ...; each is divided by a scale of the reference so
/// that all are of order 1.
struct moment_constraints {
    int count = 0;
    double value[6] = {};
    double by_moment[6][6] = {};  // [constraint][moment_index]
};

inline moment_constraints constraints_of(const double (&m)[6], const double (&target)[6], keep what,
                                         const double (&scale)[3]) {
    moment_constraints c;
    const auto add = [&c](double v, std::array<double, 6> d, double s) {
        c.value[c.count] = v / s;
        for (int mu = 0; mu < 6; ++mu) c.by_moment[c.count][mu] = d[mu] / s;
        ++c.count;
    };
    // target: area, cx, cy, mu20, mu11, mu02 of the reference.
    if (keeps(what, keep::area)) add(m[0] - target[0], {1, 0, 0, 0, 0, 0}, scale[0]);
    if (keeps(what, keep::centroid)) {
        add(m[1] - target[1] * m[0], {-target[1], 1, 0, 0, 0, 0}, scale[1]);
        add(m[2] - target[2] * m[0], {-target[2], 0, 1, 0, 0, 0}, scale[1]);
    }
    if (keeps(what, keep::second_moments)) {
        const double a = m[0];
        const double cx = m[1] / a;
        const double cy = m[2] / a;
        add(m[3] - m[1] * cx - target[3], {cx * cx, -2 * cx, 0, 1, 0, 0}, scale[2]);
        add(m[4] - m[1] * cy - target[4], {cx * cy, -cy, -cx, 0, 1, 0}, scale[2]);
        add(m[5] - m[2] * cy - target[5], {cy * cy, 0, -2 * cy, 0, 0, 1}, scale[2]);
    }
    return c;
}

/// Solves the k x k system a x = b (k <= 6) by Gaussian elimination with partial pivoting;
/// false when it is singular to working precision.
inline bool solve_small(int k, double (&a)[6][6], double (&b)[6]) {
    double largest = 0;
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) largest = detail::math::fmax(largest, detail::math::fabs(a[i][j]));
    for (int col = 0; col < k; ++col) {
        int pivot = col;
        for (int r = col + 1; r < k; ++r)
            if (detail::math::fabs(a[r][col]) > detail::math::fabs(a[pivot][col])) pivot = r;
        if (!(detail::math::fabs(a[pivot][col]) > 1e-14 * largest)) return false;
        for (int j = 0; j < k; ++j) std::swap(a[col][j], a[pivot][j]);
        std::swap(b[col], b[pivot]);
        for (int r = col + 1; r < k; ++r) {
            const double f = a[r][col] / a[col][col];
            for (int j = col; j < k; ++j) a[r][j] -= f * a[col][j];
            b[r] -= f * b[col];
        }
    }
    for (int col = k - 1; col >= 0; --col) {
        for (int j = col + 1; j < k; ++j) b[col] -= a[col][j] * b[j];
        b[col] /= a[col][col];
    }
    return true;
}

}  // namespace detail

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
auto preserve_moments(const Points& reference, const Edited& edited, keep what, const preserve_options& options = {}) {
    using element = typename detail::range_element<Edited>::type;
    using T = detail::coordinate_t<Edited>;
    static_assert(std::is_floating_point_v<T> && detail::is_point_range<Edited> && !std::is_void_v<element>,
                  "submoments: preserve_moments takes one curve of float or double points, in a contiguous range");
    static_assert(Scheme::max_degree >= 2, "submoments: preserve_moments needs the moments of degree 2");
    using R = result<std::vector<element>>;
    constexpr int D = 2;

    // The targets, from the reference in double.
    const bool needs_centroid = keeps(what, keep::centroid) || keeps(what, keep::second_moments);
    double target[6] = {};
    if (needs_centroid) {  // one evaluation of the reference for all targets
        const auto central = central_moments<Scheme, D>(reference);
        if (!central) return R(central.status());
        target[0] = static_cast<double>(central->area);
        target[1] = static_cast<double>(central->centroid[0]);
        target[2] = static_cast<double>(central->centroid[1]);
        target[3] = static_cast<double>((*central)(2, 0));
        target[4] = static_cast<double>((*central)(1, 1));
        target[5] = static_cast<double>((*central)(0, 2));
    } else {
        const auto area_of_reference = area<Scheme>(reference);
        if (!area_of_reference) return R(area_of_reference.status());
        target[0] = static_cast<double>(*area_of_reference);
    }
    const double area_scale = detail::math::fabs(target[0]);
    if (!(area_scale > 0)) return R(status::zero_area);  // nothing to scale the constraints by
    const double scale[3] = {area_scale, area_scale * detail::math::sqrt(area_scale), area_scale * area_scale};

    const detail::point_access<Edited> in(edited);
    const std::size_t n = in.size();
    if (n == 0) return R(status::no_points);
    // The iteration works about an origin o at the target centroid (or the first point): the
    // kept quantities are translation-covariant, and about o the raw moments are small, so that
    // the central ones lose nothing to cancellation far from the origin.
    const std::array<double, 2> o = needs_centroid ? std::array<double, 2>{target[1], target[2]}
                                                   : std::array<double, 2>{static_cast<double>(in.x(0)),
                                                                           static_cast<double>(in.y(0))};
    target[1] -= o[0];
    target[2] -= o[1];
    std::vector<std::array<double, 2>> p(n);
    for (std::size_t k = 0; k < n; ++k) {
        p[k] = {static_cast<double>(in.x(k)) - o[0], static_cast<double>(in.y(k)) - o[1]};
        if (!detail::math::isfinite(p[k][0]) || !detail::math::isfinite(p[k][1])) return R(status::non_finite_input);
    }
    // 1 / weight per point; 0 for a pinned one.
    std::vector<double> mobility(n, 1.0);
    if (!options.weights.empty()) {
        if (options.weights.size() != n) return R(status::unreachable);
        for (std::size_t k = 0; k < n; ++k) {
            if (!(options.weights[k] > 0) || !detail::math::isfinite(options.weights[k])) return R(status::unreachable);
            mobility[k] = 1 / options.weights[k];
        }
    }
    for (std::size_t k : options.pinned) {
        if (k >= n) return R(status::unreachable);
        mobility[k] = 0;
    }

    const double tolerance = std::is_same_v<T, float> ? 1e-7 : 2e-13;  // per constraint, scaled
    std::vector<point_gradient<double, D>> g(n);
    std::vector<double> scratch;
    const auto evaluate = [&](detail::moment_constraints& c) {
        const auto m = moments<Scheme, D>(p);
        if (!m) return false;
        double v[6];  // in the order of moment_index
        for (int d = 0, mu = 0; d <= D; ++d)
            for (int q = 0; q <= d; ++q) v[mu++] = (*m)(d - q, q);
        c = detail::constraints_of(v, target, what, scale);
        return true;
    };
    const auto size_of = [](const detail::moment_constraints& c) {
        double worst = 0;
        for (int i = 0; i < c.count; ++i) worst = detail::math::fmax(worst, detail::math::fabs(c.value[i]));
        return worst;
    };

    detail::moment_constraints c;
    if (!evaluate(c)) return R(status::non_finite_input);
    for (int iteration = 0; iteration < options.max_iterations && size_of(c) > tolerance; ++iteration) {
        if (moment_gradient<Scheme, D>(p, g.data(), scratch) != status::ok) return R(status::non_finite_input);
        // J (constraints x 2n) = dc/dm * dm/dP; the step is -W^-1 J^T (J W^-1 J^T)^-1 c.
        std::vector<std::array<double, 12>> jacobian(n);  // per point: x then y derivative of each constraint
        for (std::size_t k = 0; k < n; ++k) {
            for (int i = 0; i < c.count; ++i) {
                double dx = 0;
                double dy = 0;
                for (int mu = 0; mu < 6; ++mu) {
                    dx += c.by_moment[i][mu] * g[k].dx[mu];
                    dy += c.by_moment[i][mu] * g[k].dy[mu];
                }
                jacobian[k][2 * i] = dx;
                jacobian[k][2 * i + 1] = dy;
            }
        }
        double normal[6][6] = {};
        for (std::size_t k = 0; k < n; ++k)
            for (int i = 0; i < c.count; ++i)
                for (int j = 0; j < c.count; ++j)
                    normal[i][j] += mobility[k] * (jacobian[k][2 * i] * jacobian[k][2 * j] +
                                                   jacobian[k][2 * i + 1] * jacobian[k][2 * j + 1]);
        double lambda[6];
        for (int i = 0; i < c.count; ++i) lambda[i] = c.value[i];
        if (!detail::solve_small(c.count, normal, lambda)) return R(status::unreachable);
        // Full step, halved while it makes the constraints worse.
        const std::vector<std::array<double, 2>> before = p;
        const double size_before = size_of(c);
        double fraction = 1;
        for (int halving = 0;; ++halving) {
            for (std::size_t k = 0; k < n; ++k) {
                double sx = 0;
                double sy = 0;
                for (int i = 0; i < c.count; ++i) {
                    sx += jacobian[k][2 * i] * lambda[i];
                    sy += jacobian[k][2 * i + 1] * lambda[i];
                }
                p[k][0] = before[k][0] - fraction * mobility[k] * sx;
                p[k][1] = before[k][1] - fraction * mobility[k] * sy;
            }
            if (!evaluate(c)) return R(status::non_finite_input);
            if (size_of(c) < size_before || halving == 20) break;
            fraction /= 2;
        }
    }

    std::vector<element> out(std::data(edited), std::data(edited) + n);
    for (std::size_t k = 0; k < n; ++k) {
        if (mobility[k] == 0) continue;  // pinned points keep their exact input
        detail::set_point(out[k], static_cast<T>(p[k][0] + o[0]), static_cast<T>(p[k][1] + o[1]));
    }
    if (size_of(c) > tolerance) return R(status::not_converged);
    return R(std::move(out));
}

}  // namespace submoments
