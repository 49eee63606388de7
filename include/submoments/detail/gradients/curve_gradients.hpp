// SPDX-License-Identifier: MIT
#pragma once
// The gradients of the moments of one curve, or of a range of curves, in every control point,
// for moment_gradient (gradient.hpp): the generated tags' vector kernels in float and double
// (table_gradient.hpp, quadrature_gradient.hpp, polygon_gradient.hpp, chunk by chunk through
// gradient_points.hpp), term by term otherwise (form_gradient.hpp; exact for mpq_class). The
// output type (point_gradient<T, D>, its arrays dx and dy) comes in as a template argument.

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "../../status.hpp"
#include "../evaluation/evaluate.hpp"
#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
#include "../numeric/moment_shift.hpp"
#include "../points/point_access.hpp"
#include "form_gradient.hpp"
#include "gradient_points.hpp"
#include "polygon_gradient.hpp"
#include "table_gradient.hpp"

#if defined(SUBMOMENTS_COMPILED)
#include "../compiled/gradient_kernels.hpp"  // the kernels are in the library submoments::compiled
#endif

namespace submoments::detail {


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
template <class T, int D, class Terms, class Access, class Point>
status curve_gradients(const Terms& terms, const Access& access, Point* out,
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
template <class T, int D, class Terms, class Points, class Point>
status gradients_into(const Terms& terms, const Points& points, Point* out,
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

/// The global form of the scheme passed to moment_gradient, term by term and with its vector
/// kernels: a generated tag's here; custom.hpp specialises it for schemes solved at run time.
template <class Scheme, class = void>
struct scheme_gradients {
    static constexpr bool is_scheme = false;
};

template <class Scheme>
struct scheme_gradients<Scheme, std::void_t<decltype(Scheme::generated_for_version)>> {
    static constexpr bool is_scheme = true;
    /// ok, or why the scheme has no table for degree D (a tag's degrees are checked at compile time).
    template <int D, class T>
    static status check(const Scheme&) {
        check_degree<Scheme, D, T>();
        return status::ok;
    }
    static tag_terms<Scheme> terms(const Scheme&) { return {}; }
};

}  // namespace submoments::detail
