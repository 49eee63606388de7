#pragma once
/// @file
/// The central moments mu_{p,q} = ∫ (x - cx)^p (y - cy)^q dx dy of the region enclosed by a
/// subdivision curve, about its centroid (cx, cy).

#include <array>
#include <cassert>
#include <cstddef>

#include "detail/evaluation/local_centroid.hpp"
#include "moments.hpp"

namespace submoments {

/// All central moments mu_{p,q} with p + q <= D of one curve, with its area and centroid.
/// Signed like the raw moments (weighted by the winding number; a clockwise curve negates
/// every mu_{p,q} and the area, the centroid stays). mu_{0,0} is the area and
/// mu_{1,0} = mu_{0,1} = 0 exactly.
template <class T, int D>
struct central_moment_set {
    static constexpr int degree = D;

    T area{};                   ///< M_{0,0}, signed
    std::array<T, 2> centroid{};  ///< (M_{1,0} / M_{0,0}, M_{0,1} / M_{0,0})

    /// mu_{p,q}; requires 0 <= p, 0 <= q, p + q <= D (checked by assert; otherwise 0).
    T operator()(int p, int q) const {
        assert(p >= 0 && q >= 0 && p + q <= D);
        if (p < 0 || q < 0 || p + q > D) return T(0);
        return values[detail::moment_index(p, q)];
    }

    /// The moments in the order of degree p + q, then q: mu_{0,0}, mu_{1,0}, mu_{0,1}, mu_{2,0}, ...
    std::array<T, detail::moment_count(D)> values{};
};

namespace detail {

// mu_{p,q} from the moments about the reference point r: with the centroid c' = c - r in that
// frame, x - cx = (x - r_x) - c'_x, so the binomial shift by -c' gives them directly; no
// raw moment about the origin (and no cancellation against it) is ever formed.
template <class T, int D, class C>
result<central_moment_set<T, D>> central_from(const local_moments<C, D>& local) {
    static_assert(D >= 1, "submoments: central moments need D >= 1 (the centroid)");
    using R = result<central_moment_set<T, D>>;
    const auto c = local_centroid<T>(local);
    if (c.state != status::ok) return R(c.state);
    C mu[moment_count(D)];
    shift_moments<D>(local.m, C(-c.x), C(-c.y), mu);
    mu[moment_index(0, 0)] = local(0, 0);
    mu[moment_index(1, 0)] = 0;
    mu[moment_index(0, 1)] = 0;
    central_moment_set<T, D> r;
    r.centroid = c.center;
    for (int i = 0; i < moment_count(D); ++i) {
        if (!evaluator<T>::finite(mu[i]) || !evaluator<T>::narrow(mu[i], r.values[static_cast<std::size_t>(i)])) {
            return R(status::non_finite_input);
        }
    }
    r.area = r.values[0];
    return R(r);
}

}  // namespace detail

/// The central moments mu_{p,q}, p + q <= D (1 <= D <= Scheme::max_degree), of the region
/// enclosed by the limit curve of `Scheme` on the closed control polygon `points` (as for
/// moments()), together with the area and the centroid.
///
/// Floating point: computed in the frame of a reference point near the curve and shifted by the
/// centroid in that frame, so far-translated curves keep their precision.
/// Status as for centroid(): no_points when empty; non_finite_input when a coordinate is NaN
/// or infinite or a moment overflows T; zero_area when there is no area to divide by (see
/// status::zero_area).
template <class Scheme, int D, class Points, class = detail::enable_if_range<Points>>
auto central_moments(const Points& points) {
    const auto local = detail::evaluate_local<Scheme, D>(points);
    using T = detail::coordinate_t<Points>;
    return detail::central_from<T, D>(local);
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ...
template <class Scheme, int D, class T>
result<central_moment_set<T, D>> central_moments(const T* xy, std::size_t n) {
    return central_moments<Scheme, D>(detail::interleaved_points<T>(xy, n));
}

}  // namespace submoments
