// SPDX-License-Identifier: MIT
#pragma once
// The iteration of preserve_moments (preserve.hpp): Gauss-Newton steps, each the smallest
// weighted move of the free control points that satisfies the kept moments to first order, from
// the exact gradients, about the target centroid.

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "../../status.hpp"
#include "../evaluation/moment_results.hpp"
#include "../gradients/curve_gradients.hpp"
#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
#include "../points/point_access.hpp"
#include "../schemes/scheme_moments.hpp"

namespace submoments::detail {

/// Which moments to keep (preserve.hpp's keep, decoded).
struct kept_moments {
    bool area = false;
    bool centroid = false;
    bool second_moments = false;
};

/// The moment sets this file evaluates into (moments_result, central_result).
template <class T, int D>
struct raw_values {
    T values_[moment_count(D)] = {};
};
template <class T, int D>
struct central_values {
    T area{};
    std::array<T, 2> center{};
    T values_[moment_count(D)] = {};
};
/// What the gradient kernels write per control point (as point_gradient does).
template <class T, int D>
struct gradient_values {
    T dx[moment_count(D)] = {};
    T dy[moment_count(D)] = {};
};

/// The kept quantities of moments m (through degree 2) as constraints, and their gradients in
/// the moments: c_i = f_i(m), dc_i/dm[mu]. Centroids enter as M10 - cx M00 (cx the target),
/// central moments as M20 - M10^2 / M00, ...; each is divided by a scale of the reference so
/// that all are of order 1.
struct moment_constraints {
    int count = 0;
    double value[6] = {};
    double by_moment[6][6] = {};  // [constraint][moment_index]
};

inline moment_constraints constraints_of(const double (&m)[6], const double (&target)[6], const kept_moments& what,
                                         const double (&scale)[3]) {
    moment_constraints c;
    const auto add = [&c](double v, std::array<double, 6> d, double s) {
        c.value[c.count] = v / s;
        for (int mu = 0; mu < 6; ++mu) c.by_moment[c.count][mu] = d[mu] / s;
        ++c.count;
    };
    // target: area, cx, cy, mu20, mu11, mu02 of the reference.
    if (what.area) add(m[0] - target[0], {1, 0, 0, 0, 0, 0}, scale[0]);
    if (what.centroid) {
        add(m[1] - target[1] * m[0], {-target[1], 1, 0, 0, 0, 0}, scale[1]);
        add(m[2] - target[2] * m[0], {-target[2], 0, 1, 0, 0, 0}, scale[1]);
    }
    if (what.second_moments) {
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
        for (int j = 0; j < k; ++j) largest = math::fmax(largest, math::fabs(a[i][j]));
    for (int col = 0; col < k; ++col) {
        int pivot = col;
        for (int r = col + 1; r < k; ++r)
            if (math::fabs(a[r][col]) > math::fabs(a[pivot][col])) pivot = r;
        if (!(math::fabs(a[pivot][col]) > 1e-14 * largest)) return false;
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

/// preserve_moments' iteration: see preserve.hpp for what it returns.
template <class Scheme, class Points, class Edited>
auto preserve_with(const Scheme& scheme, const Points& reference, const Edited& edited, const kept_moments& what,
                   const std::vector<std::size_t>& pinned, const std::vector<double>& weights, int max_iterations) {
    using element = typename range_element<Edited>::type;
    using T = coordinate_t<Edited>;
    using R = result<std::vector<element>>;
    constexpr int D = 2;
    const status available = scheme_gradients<Scheme>::template check<D, double>(scheme);
    if (available != status::ok) return R(available);

    // The targets, from the reference in double.
    const bool needs_centroid = what.centroid || what.second_moments;
    double target[6] = {};
    if (needs_centroid) {  // one evaluation of the reference for all targets
        using U = coordinate_t<Points>;
        const auto central = central_result<central_values<U, D>, U>(local_moments_of<D>(scheme, reference));
        if (!central) return R(central.status());
        target[0] = static_cast<double>(central->area);
        target[1] = static_cast<double>(central->center[0]);
        target[2] = static_cast<double>(central->center[1]);
        target[3] = static_cast<double>(central->values_[moment_index(2, 0)]);
        target[4] = static_cast<double>(central->values_[moment_index(1, 1)]);
        target[5] = static_cast<double>(central->values_[moment_index(0, 2)]);
    } else {
        const auto area_of_reference = area_result<coordinate_t<Points>>(local_moments_of<0>(scheme, reference));
        if (!area_of_reference) return R(area_of_reference.status());
        target[0] = static_cast<double>(*area_of_reference);
    }
    const double area_scale = math::fabs(target[0]);
    if (!(area_scale > 0)) return R(status::zero_area);  // nothing to scale the constraints by
    const double scale[3] = {area_scale, area_scale * math::sqrt(area_scale), area_scale * area_scale};

    const point_access<Edited> in(edited);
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
        if (!math::isfinite(p[k][0]) || !math::isfinite(p[k][1])) return R(status::non_finite_input);
    }
    // 1 / weight per point; 0 for a pinned one.
    std::vector<double> mobility(n, 1.0);
    if (!weights.empty()) {
        if (weights.size() != n) return R(status::unreachable);
        for (std::size_t k = 0; k < n; ++k) {
            if (!(weights[k] > 0) || !math::isfinite(weights[k])) return R(status::unreachable);
            mobility[k] = 1 / weights[k];
        }
    }
    for (std::size_t k : pinned) {
        if (k >= n) return R(status::unreachable);
        mobility[k] = 0;
    }

    const double tolerance = std::is_same_v<T, float> ? 1e-7 : 2e-13;  // per constraint, scaled
    std::vector<gradient_values<double, D>> g(n);
    std::vector<double> scratch;
    const auto evaluate = [&](moment_constraints& c) {
        const auto m = moments_result<raw_values<double, D>, double>(local_moments_of<D>(scheme, p));
        if (!m) return false;
        c = constraints_of(m->values_, target, what, scale);
        return true;
    };
    const auto size_of = [](const moment_constraints& c) {
        double worst = 0;
        for (int i = 0; i < c.count; ++i) worst = math::fmax(worst, math::fabs(c.value[i]));
        return worst;
    };

    moment_constraints c;
    if (!evaluate(c)) return R(status::non_finite_input);
    for (int iteration = 0; iteration < max_iterations && size_of(c) > tolerance; ++iteration) {
        if (gradients_into<double, D>(scheme_gradients<Scheme>::terms(scheme), p, g.data(), scratch) != status::ok)
            return R(status::non_finite_input);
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
        if (!solve_small(c.count, normal, lambda)) return R(status::unreachable);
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
        set_point(out[k], static_cast<T>(p[k][0] + o[0]), static_cast<T>(p[k][1] + o[1]));
    }
    if (size_of(c) > tolerance) return R(status::not_converged);
    return R(std::move(out));
}

}  // namespace submoments::detail
