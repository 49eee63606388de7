// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The gradients of the raw moments with respect to the control points: for every control
/// point k, dM_{p,q}/dx_k and dM_{p,q}/dy_k, p + q <= D. A moment of degree d is a (d+2)-linear
/// form in the control points, so its derivative in one coordinate is the form with that factor
/// taken out: no finite differences, exact with mpq_class.
///
///     auto g = submoments::moment_gradient<1>(submoments::four_point, points);
///     if (g) { double d_area_d_x3 = (*g)[3].x(0, 0); }
///
/// The tool for editing a curve while its moments stay put (preserve.hpp) and for optimising
/// shapes. How it is computed: detail/gradients/curve_gradients.hpp.

#include <cassert>
#include <cstddef>
#include <utility>
#include <vector>

#include "detail/gradients/curve_gradients.hpp"
#include "detail/numeric/moment_index.hpp"
#include "detail/schemes/scheme_moments.hpp"
#include "points.hpp"
#include "schemes.hpp"
#include "status.hpp"

namespace submoments {

/// The derivatives of the moments M_{p,q}, p + q <= D, in the two coordinates of one control
/// point. (Moments are signed with the winding, as moments() gives them.)
template <class T, int D>
struct point_gradient {
    /// dM_{p,q}/dx_k; requires 0 <= p, 0 <= q, p + q <= D (assert; otherwise 0).
    T x(int p, int q) const { return in_range(p, q) ? dx[detail::moment_index(p, q)] : T(0); }
    /// dM_{p,q}/dy_k; the same requirements.
    T y(int p, int q) const { return in_range(p, q) ? dy[detail::moment_index(p, q)] : T(0); }

    /// The storage the kernels write, in the order of detail::moment_index: read it with x(p, q)
    /// and y(p, q).
    T dx[detail::moment_count(D)] = {};
    T dy[detail::moment_count(D)] = {};

private:
    static bool in_range(int p, int q) {
        assert(p >= 0 && q >= 0 && p + q <= D);
        return p >= 0 && q >= 0 && p + q <= D;
    }
};

/// The gradients of every control point, as moment_gradient returns them (inside a result):
/// g[k] for the k-th point, over all curves in order for a range of curves.
template <class T, int D>
class moment_gradients {
public:
    moment_gradients() = default;
    explicit moment_gradients(std::vector<point_gradient<T, D>> points) : points_(std::move(points)) {}

    /// The number of control points.
    std::size_t size() const { return points_.size(); }
    const point_gradient<T, D>& operator[](std::size_t k) const { return points_[k]; }
    const point_gradient<T, D>* begin() const { return points_.data(); }
    const point_gradient<T, D>* end() const { return points_.data() + points_.size(); }

private:
    std::vector<point_gradient<T, D>> points_;
};

/// The gradients of the raw moments M_{p,q}, p + q <= D, of the curve of `scheme` with control
/// points `points` (the ranges moments() takes, one curve or a range of curves): (*g)[k].x(p, q)
/// = dM_{p,q}/dx_k, (*g)[k].y(p, q) = dM_{p,q}/dy_k. Status as moments(): no_points,
/// non_finite_input (a coordinate that is NaN or infinite, or a derivative that overflows T),
/// no_table. float, double, long double (computed in double, or long double, about a reference
/// point near the curve, then shifted back: accurate far from the origin), and mpq_class (exact;
/// include rational.hpp). Allocates the result.
template <int D, class Scheme, class Points>
auto moment_gradient(const Scheme& scheme, const Points& points) {
    using T = detail::coordinate_t<Points>;
    using R = result<moment_gradients<T, D>>;
    detail::check_scheme_argument<Scheme>();
    using source = detail::scheme_gradients<Scheme>;
    const status available = source::template check<D, T>(scheme);
    if (available != status::ok) return R(available);
    std::vector<point_gradient<T, D>> g(detail::total_points(points));
    std::vector<detail::gradient_compute<T>> scratch;
    const status s = detail::gradients_into<T, D>(source::terms(scheme), points, g.data(), scratch);
    if (s != status::ok) return R(s);
    return R(moment_gradients<T, D>(std::move(g)));
}

/// The same into a caller's buffer `out` of one point_gradient per control point (over all
/// curves), for float, double and long double points without allocating once `scratch` (reused
/// from call to call) has grown: it holds 2 moment_count(D) values per point of the largest
/// curve (long double), or of a chunk of a few hundred points (float and double). Returns the
/// number of gradients written; `out` is meaningful only when the result is ok.
template <int D, class Scheme, class Points, class T = detail::coordinate_t<Points>>
result<std::size_t> moment_gradient(const Scheme& scheme, const Points& points, point_gradient<T, D>* out,
                                    std::vector<detail::gradient_compute<T>>& scratch) {
    detail::check_scheme_argument<Scheme>();
    using source = detail::scheme_gradients<Scheme>;
    const status available = source::template check<D, T>(scheme);
    if (available != status::ok) return result<std::size_t>(available);
    const status s = detail::gradients_into<T, D>(source::terms(scheme), points, out, scratch);
    return s == status::ok ? result<std::size_t>(detail::total_points(points)) : result<std::size_t>(s);
}

}  // namespace submoments
