#pragma once
/// @file
/// The gradients of the raw moments with respect to the control points: for every control
/// point k, dM_{p,q}/dx_k and dM_{p,q}/dy_k, p + q <= D. A moment of degree d is a (d+2)-linear
/// form in the control points, so its derivative in one coordinate is the form with that factor
/// taken out: no finite differences, exact with mpq_class.
///
///     auto g = submoments::moment_gradient<submoments::four_point, 1>(points);
///     if (g) { double d_area_d_x3 = g[3].x(0, 0); }
///
/// The tool for editing a curve while its moments stay put (preserve.hpp) and for optimising
/// shapes. For the generated tags in float and double the table kernel runs backwards
/// (detail/gradients/table_gradient.hpp: the derivatives of each group, on the same vectors of facets as
/// moments()), or for the B-spline schemes their quadrature (detail/gradients/quadrature_gradient.hpp),
/// chunk by chunk (detail/gradients/gradient_points.hpp), and for the linear scheme each point from its
/// two edges (detail/gradients/polygon_gradient.hpp); schemes solved at run time, long double and
/// mpq_class go term by term, at about (d + 2) times the terms of the form per control point.

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "detail/evaluation/evaluate.hpp"
#include "detail/gradients/form_gradient.hpp"
#include "detail/gradients/gradient_points.hpp"
#include "detail/numeric/math.hpp"
#include "detail/numeric/moment_index.hpp"
#include "detail/points/point_access.hpp"
#include "detail/gradients/polygon_gradient.hpp"
#include "detail/numeric/moment_shift.hpp"
#include "detail/gradients/table_gradient.hpp"

#if defined(SUBMOMENTS_COMPILED)
#include "detail/compiled/gradient_kernels.hpp"  // the kernels are in the library submoments::compiled
#endif
#include "schemes.hpp"
#include "status.hpp"

namespace submoments {

/// The derivatives of the moments M_{p,q}, p + q <= D, in the two coordinates of one control
/// point. (Moments are signed with the winding, as moments() gives them.)
template <class T, int D>
struct point_gradient {
    T dx[detail::moment_count(D)] = {};  ///< dM_{p,q}/dx_k at moment_index(p, q)
    T dy[detail::moment_count(D)] = {};  ///< dM_{p,q}/dy_k

    /// dM_{p,q}/dx_k; requires 0 <= p, 0 <= q, p + q <= D (assert; otherwise 0).
    T x(int p, int q) const { return in_range(p, q) ? dx[detail::moment_index(p, q)] : T(0); }
    /// dM_{p,q}/dy_k; the same requirements.
    T y(int p, int q) const { return in_range(p, q) ? dy[detail::moment_index(p, q)] : T(0); }

private:
    static bool in_range(int p, int q) {
        assert(p >= 0 && q >= 0 && p + q <= D);
        return p >= 0 && q >= 0 && p + q <= D;
    }
};

/// The gradients of every control point, as moment_gradient returns them: g[k] for the k-th
/// point (over all curves in order, for a range of curves), and the status of the evaluation.
template <class T, int D>
class moment_gradients {
public:
    explicit moment_gradients(submoments::status s) : status_(s) {}
    explicit moment_gradients(std::vector<point_gradient<T, D>> points) : points_(std::move(points)) {}

    /// True when the status is ok.
    explicit operator bool() const { return status_ == status::ok; }
    submoments::status status() const { return status_; }
    /// The number of control points (0 unless ok).
    std::size_t size() const { return points_.size(); }
    const point_gradient<T, D>& operator[](std::size_t k) const { return points_[k]; }
    const point_gradient<T, D>* begin() const { return points_.data(); }
    const point_gradient<T, D>* end() const { return points_.data() + points_.size(); }

private:
    std::vector<point_gradient<T, D>> points_;
    submoments::status status_ = status::ok;
};

namespace detail {

/// A generated tag's global form, term by term, and its vector kernel (table_gradient.hpp).
template <class Scheme>
struct tag_terms {
    static constexpr bool double_kernel = true;
    /// The gradients in double, shifted to the origin, into out[0 .. n); false for a value that
    /// is not finite. Chunk by chunk (gradient_points), or in rows of all n points when the
    /// facets wrap around the curve more than once.
    template <int D, class T, class Local, class Point>
    bool double_gradients(const Local& local, std::size_t n, const moment_shift<D, double>& shift, Point* out,
                          std::vector<double>& scratch) const {
        if constexpr (Scheme::bspline_order == 2) {  // the linear scheme: each point from its neighbours
            return polygon_gradient_points<D, T>(local, n, shift, out);
        } else if constexpr (Scheme::bspline_order != 0) {  // as moments() (contract.hpp)
            return quadrature_gradient_points<Scheme::support, D, T>(local, n, shift, out, scratch);
        } else {
            if (n >= static_cast<std::size_t>(Scheme::support - 1))
                return gradient_points<Scheme, D, T>(local, n, shift, out, scratch);
            const std::size_t size = n * 2 * moment_count(D);
            if (scratch.size() < size) scratch.resize(size);
            return gradient_scheme<Scheme, D>(local, n, scratch.data()) &&
                   gradient_rows_to_points<D, T>(scratch.data(), n, n, shift, out);
        }
    }
    std::size_t begin(int mu) const { return Scheme::term_begin[mu]; }
    const std::uint8_t* offsets(std::size_t t) const { return Scheme::term_offsets + t * Scheme::term_width; }
    double coefficient(std::size_t t) const { return Scheme::term_coefficients[t]; }
    const exact_form_view& exact_form() const { return exact_view_of<Scheme>(); }
};

/// Whether Terms has a vector kernel in double (tags do; schemes solved at run time go term by term).
template <class Terms, class = void>
inline constexpr bool has_double_kernel = false;
template <class Terms>
inline constexpr bool has_double_kernel<Terms, std::void_t<decltype(Terms::double_kernel)>> = Terms::double_kernel;

/// The arithmetic of the gradients: double for float, else T itself.
template <class T>
using gradient_compute = typename evaluator<T>::compute;

/// The gradients of one curve (`access`, n >= 1 points) into out[0 .. n): about a reference point
/// near the curve for floating point (then shifted back, exactly as the moments are), directly
/// for exact arithmetic. Scratch: 2 moment_count(D) n values of the compute type, a chunk's
/// rows for the vector kernels.
template <class T, int D, class Terms, class Access>
status curve_gradients(const Terms& terms, const Access& access, point_gradient<T, D>* out,
                       std::vector<gradient_compute<T>>& scratch) {
    using C = gradient_compute<T>;
    constexpr int count = moment_count(D);
    const std::size_t n = access.size();
    constexpr bool in_rows = has_double_kernel<Terms> && std::is_same_v<C, double>;
    if (!in_rows) scratch.assign(n * 2 * count, C(0));  // the vector kernel sizes its own
    C rx = 0;
    C ry = 0;
    if constexpr (std::is_floating_point_v<T>) {
        if constexpr (!in_rows)  // the vector kernels check every chunk as they copy it, as moments() does
            for (std::size_t i = 0; i < n; ++i)
                if (!detail::math::isfinite(access.x(i)) || !detail::math::isfinite(access.y(i))) return status::non_finite_input;
        const std::array<C, 2> r = reference_point<C>(access);
        rx = r[0];
        ry = r[1];
        if constexpr (in_rows) {
            const auto shifted = [&](std::size_t i) SUBMOMENTS_INLINE_LAMBDA {
                return std::array<double, 2>{C(access.x(i)) - rx, C(access.y(i)) - ry};
            };
            // The derivative of M_{p,q} = sum C(p,i) C(q,j) r_x^(p-i) r_y^(q-j) M'_{i,j}, r fixed.
            const moment_shift<D, C> shift(rx, ry);
            if (!terms.template double_gradients<D, T>(shifted, n, shift, out, scratch))
                return status::non_finite_input;
            if constexpr (!std::is_same_v<T, double>) {  // float: overflow in the conversion
                for (std::size_t k = 0; k < n; ++k)
                    for (int mu = 0; mu < count; ++mu)
                        if (!detail::math::isfinite(out[k].dx[mu]) || !detail::math::isfinite(out[k].dy[mu]))
                            return status::non_finite_input;
            }
            return status::ok;
        } else {
            add_gradients<D, C>(
                terms, [&](std::size_t t, int) { return C(terms.coefficient(t)); }, n,
                [&](std::size_t i) { return C(access.x(i)) - rx; },
                [&](std::size_t i) { return C(access.y(i)) - ry; }, scratch.data());
        }
    } else {
        evaluator<T>::template gradients<D>(terms.exact_form(), access, scratch);  // rational.hpp
    }
    if constexpr (std::is_floating_point_v<T>) {
        // The derivative of M_{p,q} = sum C(p,i) C(q,j) r_x^(p-i) r_y^(q-j) M'_{i,j}, r fixed.
        const moment_shift<D, C> shift(rx, ry);
        for (std::size_t k = 0; k < n; ++k) {
            for (int axis = 0; axis < 2; ++axis) {
                C about_reference[count];
                C moved[count];
                for (int mu = 0; mu < count; ++mu) about_reference[mu] = scratch[(k * 2 + axis) * count + mu];
                shift.apply(about_reference, moved);
                T* into = axis == 0 ? out[k].dx : out[k].dy;
                for (int mu = 0; mu < count; ++mu)
                    if (!detail::math::isfinite(moved[mu]) || !evaluator<T>::narrow(moved[mu], into[mu]))
                        return status::non_finite_input;
            }
        }
    } else {
        for (std::size_t k = 0; k < n; ++k)
            for (int mu = 0; mu < count; ++mu) {
                out[k].dx[mu] = scratch[k * 2 * count + mu];
                out[k].dy[mu] = scratch[(k * 2 + 1) * count + mu];
            }
    }
    return status::ok;
}

/// The gradients of a point range or of a range of curves (points numbered over all curves in
/// order) into out[0 .. total points).
template <class T, int D, class Terms, class Points>
status gradients_into(const Terms& terms, const Points& points, point_gradient<T, D>* out,
                      std::vector<gradient_compute<T>>& scratch) {
    check_point_range<Points>();
    check_coordinate<T>();
    if constexpr (is_curve_range<Points>) {
        using curve = typename range_element<Points>::type;
        const curve* curves = std::data(points);
        std::size_t first = 0;
        for (std::size_t c = 0; c < std::size(points); ++c) {
            const point_access<curve> access(curves[c]);
            if (access.size() == 0) continue;
            const status s = curve_gradients<T, D>(terms, access, out + first, scratch);
            if (s != status::ok) return s;
            first += access.size();
        }
        return first == 0 ? status::no_points : status::ok;
    } else {
        const point_access<Points> access(points);
        if (access.size() == 0) return status::no_points;
        return curve_gradients<T, D>(terms, access, out, scratch);
    }
}

/// The number of control points of a point range or of a range of curves.
template <class Points>
std::size_t total_points(const Points& points) {
    if constexpr (is_curve_range<Points>) {
        using curve = typename range_element<Points>::type;
        std::size_t total = 0;
        for (std::size_t c = 0; c < std::size(points); ++c) total += point_access<curve>(std::data(points)[c]).size();
        return total;
    } else {
        return point_access<Points>(points).size();
    }
}

template <class T, int D, class Terms, class Points>
moment_gradients<T, D> gradients_with(const Terms& terms, const Points& points) {
    std::vector<point_gradient<T, D>> g(total_points(points));
    std::vector<gradient_compute<T>> scratch;
    const status s = gradients_into<T, D>(terms, points, g.data(), scratch);
    if (s != status::ok) return moment_gradients<T, D>(s);
    return moment_gradients<T, D>(std::move(g));
}

}  // namespace detail

/// The gradients of the raw moments M_{p,q}, p + q <= D, of the `Scheme` curve with control
/// points `points` (the ranges moments() takes, one curve or a range of curves): g[k].x(p, q) =
/// dM_{p,q}/dx_k, g[k].y(p, q) = dM_{p,q}/dy_k. Status as moments(): no_points for no points,
/// non_finite_input for a coordinate that is NaN or infinite or a derivative that overflows T.
/// float, double, long double (computed in double, or long double, about a reference point
/// near the curve), and mpq_class (exact; include rational.hpp). Allocates the result.
template <class Scheme, int D, class Points, class = detail::enable_if_range<Points>>
auto moment_gradient(const Points& points) {
    using T = detail::coordinate_t<Points>;
    detail::check_degree<Scheme, D, T>();
    return detail::gradients_with<T, D>(detail::tag_terms<Scheme>{}, points);
}

/// The same into a caller's buffer `out` of one point_gradient per control point (over all
/// curves), for float, double and long double points without allocating: `scratch` (reused
/// from call to call) holds 2 moment_count(D) values per point of the largest curve (long
/// double), or of a chunk of a few hundred points (float and double), once it has grown.
/// Returns the status; `out` is meaningful only when it is ok.
template <class Scheme, int D, class Points, class T = detail::coordinate_t<Points>,
          class = detail::enable_if_range<Points>>
status moment_gradient(const Points& points, point_gradient<T, D>* out,
                       std::vector<detail::gradient_compute<T>>& scratch) {
    detail::check_degree<Scheme, D, T>();
    return detail::gradients_into<T, D>(detail::tag_terms<Scheme>{}, points, out, scratch);
}

}  // namespace submoments
