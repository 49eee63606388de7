#pragma once
/// @file
/// The raw moments M_{p,q} = ∫ x^p y^q dx dy of the region enclosed by a subdivision curve.

#include <cassert>
#include <cstddef>
#include <utility>

#include "detail/evaluation/evaluate.hpp"
#include "detail/numeric/moment_index.hpp"
#include "detail/points/point_access.hpp"
#include "detail/numeric/moment_shift.hpp"
#include "schemes.hpp"
#include "status.hpp"

namespace submoments {

template <class T, int D>
class moment_set;

namespace detail {
template <class T, int D, class C>
result<moment_set<T, D>> make_moment_set(const local_moments<C, D>& local);
template <class T, int D>
moment_set<T, D> moment_set_of(const T* values);
}  // namespace detail

/// All raw moments M_{p,q} with p + q <= D of one curve, as returned (inside a result) by
/// moments(). The moments are signed and weighted by the winding number: a counter-clockwise
/// simple curve gives positive area, a clockwise one the negated moments, a figure eight the
/// difference of its lobes. (mass_properties, shape_moments and extruded_mass_properties
/// instead negate every moment when the signed area is negative, so that a simple curve gives
/// positive area either way, as OpenCV's contour moments do.) A default-constructed moment_set
/// reads 0 everywhere.
template <class T, int D>
class moment_set {
public:
    static constexpr int degree = D;

    /// M_{p,q}; requires 0 <= p, 0 <= q, p + q <= D (checked by assert; otherwise 0).
    T operator()(int p, int q) const {
        assert(p >= 0 && q >= 0 && p + q <= D);
        if (p < 0 || q < 0 || p + q > D) return T(0);
        return values_[detail::moment_index(p, q)];
    }

    /// M_{P,Q}, with the bounds checked at compile time.
    template <int P, int Q>
    const T& get() const {
        static_assert(P >= 0 && Q >= 0 && P + Q <= D, "submoments: moment_set::get<P, Q> needs P + Q <= D");
        return values_[detail::moment_index(P, Q)];
    }

private:
    template <class U, int E, class C>
    friend result<moment_set<U, E>> detail::make_moment_set(const detail::local_moments<C, E>& local);
    template <class U, int E>
    friend moment_set<U, E> detail::moment_set_of(const U* values);

    T values_[detail::moment_count(D)] = {};
};

namespace detail {

// Shifts the local moments back to the origin and rounds them to T.
template <class T, int D, class C>
result<moment_set<T, D>> make_moment_set(const local_moments<C, D>& local) {
    using R = result<moment_set<T, D>>;
    if (local.state != status::ok) return R(local.state);
    C raw[moment_count(D)];
    shift_moments<D>(local.m, local.ref_x, local.ref_y, raw);
    moment_set<T, D> r;
    for (int mu = 0; mu < moment_count(D); ++mu) {
        if (!evaluator<T>::finite(raw[mu]) || !evaluator<T>::narrow(raw[mu], r.values_[mu])) {
            return R(status::non_finite_input);
        }
    }
    return R(std::move(r));
}

/// A moment_set holding values[0 .. moment_count(D)) (in the order of moment_index), for design.hpp.
template <class T, int D>
moment_set<T, D> moment_set_of(const T* values) {
    moment_set<T, D> r;
    for (int mu = 0; mu < moment_count(D); ++mu) r.values_[mu] = values[mu];
    return r;
}

}  // namespace detail

/// The raw moments M_{p,q}, p + q <= D, of the region enclosed by the limit curve of `Scheme`
/// applied to the closed control polygon `points`.
///
/// @tparam Scheme one of the scheme tags (schemes.hpp).
/// @tparam D      the largest degree p + q, at most Scheme::max_degree, and for mpq_class points
///   at most Scheme::exact_max_degree (a static_assert says so).
/// @param[in] points the control points in order along the curve: a contiguous range
///   (std::vector, std::array, a span) of std::array<T, 2>, of a struct with data members x and
///   y (b2Vec2, glm::dvec2) or with accessors x() and y() (Eigen::Vector2d); or, with eigen.hpp,
///   a 2xN Eigen matrix or map. The curve is closed and indices wrap, so any number n >= 1 of
///   points is valid, repeated points too. T is float, double, long double or (with
///   rational.hpp) mpq_class; the moments have type T. long double is accepted (reference point
///   and shift in long double), but the contraction is in double, so its results are only as
///   accurate as double's (relative error about 1e-16, not 1e-19); use mpq_class for more.
///   Several curves at once: a contiguous range of such point ranges (e.g.
///   std::vector<std::vector<b2Vec2>>). Their moments are summed with their winding, so an outer
///   curve counter-clockwise and its holes clockwise give the region with holes (empty curves
///   add nothing; the first curve with a bad coordinate decides the status).
/// @return a result<moment_set<T, D>>: when it is ok, `(*m)(p, q)` is M_{p,q} (or
///   `m->get<P, Q>()`, bounds checked at compile time). Its status is no_points when the range
///   is empty, non_finite_input when a coordinate is NaN or infinite or a moment overflows T;
///   otherwise ok. No heap allocation for floating-point T.
///
/// Floating point: the moments are computed about the mean of at most 64 control points (at
/// equal strides) and shifted back with the binomial formula, so that a curve far from the
/// origin keeps its precision. The kernels use the widest vectors the CPU has (SSE2, AVX2 or
/// AVX-512 on x86-64, chosen at run time), so results may differ in the last bits between
/// machines; SUBMOMENTS_NO_DISPATCH makes them the same on every x86-64 CPU.
template <class Scheme, int D, class Points, class = detail::enable_if_range<Points>>
auto moments(const Points& points) {
    const auto local = detail::evaluate_local<Scheme, D>(points);
    using T = detail::coordinate_t<Points>;
    return detail::make_moment_set<T, D>(local);
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ... (2n values).
template <class Scheme, int D, class T>
result<moment_set<T, D>> moments(const T* xy, std::size_t n) {
    return moments<Scheme, D>(detail::interleaved_points<T>(xy, n));
}

}  // namespace submoments
