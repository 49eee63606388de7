// SPDX-License-Identifier: MIT
#pragma once
// The evaluation pipeline shared by all public functions: check the input, pick a reference
// point, contract the table in the local frame. The arithmetic is chosen by `evaluator<T>`
// (float/double here; rational.hpp adds mpq_class).

#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "../../status.hpp"
#include "../../version.hpp"
#include "../kernels/contract.hpp"
#include "../kernels/small_area.hpp"
#include "../kernels/small_polygon.hpp"
#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
#include "../points/point_access.hpp"
#include "../numeric/moment_shift.hpp"

#if defined(SUBMOMENTS_COMPILED)
#include "../compiled/moment_kernels.hpp"  // the kernels are in the library submoments::compiled
#endif

namespace submoments::detail {

/// Raw moments about a reference point r near the curve, in the arithmetic type C.
template <class C, int D>
struct local_moments {
    submoments::status state = status::ok;
    C ref_x = 0;
    C ref_y = 0;
    C m[moment_count(D)] = {};
    /// |M_{0,0}| at or below this is indistinguishable from zero: 0 for exact arithmetic, the
    /// rounding bound of the evaluation for floating point.
    C area_tolerance = 0;

    const C& operator()(int p, int q) const { return m[moment_index(p, q)]; }
    /// True when there is no area to divide by (no centroid, no central moments).
    bool degenerate() const { return !(m[0] > area_tolerance || m[0] < -area_tolerance); }
};

struct exact_form_view;
/// The exact table of a generated tag, decoded (exact/exact_contract.hpp; mpq_class only).
template <class Scheme>
const exact_form_view& exact_view_of();

/// Where the coefficients come from: a generated tag, its tables compiled in. (custom.hpp adds
/// a source for tables solved at run time.) A source contracts in double, knows the number of
/// terms of M_{0,0}, and gives the exact form for mpq_class.
template <class Scheme>
struct tag_source {
    template <int D, class Local>
    bool contract(const Local& local, std::size_t n, double (&out)[moment_count(D)], double& magnitude) const {
        return contract_scheme<Scheme, D>(local, n, out, magnitude);
    }
    std::size_t area_terms() const { return Scheme::term_begin[1] - Scheme::term_begin[0]; }
    const exact_form_view& exact_form() const { return exact_view_of<Scheme>(); }
    /// M_{0,0} of n <= small_curve_max points, by the area form's lags (small_area.hpp).
    template <class X, class Y>
    double small_area(const X& x, const Y& y, std::size_t n) const {
        return detail::small_area<Scheme>(x, y, static_cast<int>(n));
    }
    /// Whether the moments through degree D of n <= small_curve_max points have a closed form:
    /// the polygons of the linear scheme (the B-spline of order 2), through degree 3.
    template <int D>
    static constexpr bool small_closed_form = Scheme::bspline_order == 2 && D >= 1 && D <= 3;
    /// contract() by that closed form (small_polygon.hpp); false when a coordinate is not finite.
    template <int D, class Local>
    bool small_moments(const Local& local, std::size_t n, double (&out)[moment_count(D)], double& magnitude) const {
        small_polygon_moments<D>(local, n, out, magnitude);
        return math::isfinite(out[0]) && math::isfinite(magnitude);
    }
};

/// Whether a source has the small curves' paths (the generated tags do; run-time tables take
/// the chunk kernels at every size).
template <class Source, class = void>
inline constexpr bool has_small_paths = false;
template <class Source>
inline constexpr bool has_small_paths<Source, std::void_t<decltype(Source::template small_closed_form<1>)>> = true;

/// The reference point of n >= 1 floating-point points: the mean of a power of two of control
/// points at equal strides (all n when n is one, at most 64), in the arithmetic `compute`.
/// Coordinates relative to it are small, so translation costs no precision, and it is near the
/// centroid, so the central moments lose little to cancellation. A sample, not all points: the
/// contraction's copy is then the only pass over the input, and it checks every shifted
/// coordinate for NaN and infinity. A power of two, so that the mean is a multiplication, not a
/// division on the way to the kernels. The first point when the mean is not finite (a
/// non-finite point, or ones near overflow).
template <class compute, class Access>
std::array<compute, 2> reference_point(const Access& points) {
    const std::size_t n = points.size();
    const compute x0 = points.x(0);
    const compute y0 = points.y(0);
    // samples = 2^stride_shift, the largest power of two <= min(n, 64); sample k is point
    // k n / samples, (k n) >> stride_shift.
    unsigned stride_shift = 6;
    if (n < 64) {
#if defined(__GNUC__) || defined(__clang__)
        stride_shift = 63u - static_cast<unsigned>(__builtin_clzll(static_cast<unsigned long long>(n)));
#else
        stride_shift = 0;
        while ((std::size_t{2} << stride_shift) <= n) ++stride_shift;
#endif
    }
    const std::size_t samples = std::size_t{1} << stride_shift;
    // Four partial sums in a fixed order (sample k into sum k % 4): no single chain of
    // additions. Written out by four, so that the sums are registers, not an array indexed at
    // run time (that was 30 instructions a point).
    compute sx0 = 0, sx1 = 0, sx2 = 0, sx3 = 0;
    compute sy0 = 0, sy1 = 0, sy2 = 0, sy3 = 0;
    // No overflow in k n: n < 2^57 points fit in memory.
    const auto add = [&](std::size_t k, compute& sx, compute& sy) {
        const std::size_t i = samples == n ? k : (k * n) >> stride_shift;
        sx += compute(points.x(i)) - x0;
        sy += compute(points.y(i)) - y0;
    };
    std::size_t k = 0;
    for (; k + 4 <= samples; k += 4) {
        add(k, sx0, sy0);
        add(k + 1, sx1, sy1);
        add(k + 2, sx2, sy2);
        add(k + 3, sx3, sy3);
    }
    if (k < samples) add(k++, sx0, sy0);  // samples is 1 or 2
    if (k < samples) add(k, sx1, sy1);
    const compute inverse = compute(1) / static_cast<compute>(samples);  // exact, and folded
    const compute rx = x0 + ((sx0 + sx1) + (sx2 + sx3)) * inverse;
    const compute ry = y0 + ((sy0 + sy1) + (sy2 + sy3)) * inverse;
    if (!math::isfinite(rx) || !math::isfinite(ry)) return {x0, y0};
    return {rx, ry};
}

/// How coordinates of type T are evaluated; the primary template rejects T.
template <class T, class = void>
struct evaluator {
    static constexpr bool supported = false;
};

/// float, double, long double. The contraction is in double: the tables' coefficients are
/// doubles, so float's error stays at the rounding of its results, and long double (whose
/// reference point and shift are in long double) is only double-accurate.
template <class T>
struct evaluator<T, std::enable_if_t<std::is_floating_point_v<T>>> {
    static constexpr bool supported = true;
    using compute = std::conditional_t<std::is_same_v<T, float>, double, T>;

    template <int D, class Source, class Access>
    static local_moments<compute, D> local(const Source& source, const Access& points) {
        local_moments<compute, D> r;
        const std::size_t n = points.size();
        if (n == 0) {
            r.state = status::no_points;
            return r;
        }
        // The area alone does not depend on the reference point, only its rounding does: any
        // point near the curve will do, and the midpoint of the first point and the one halfway
        // round costs no pass of its own (x only: the area's y enter as differences).
        constexpr bool small_area_path = D == 0 && has_small_paths<Source>;
        const bool small = n <= static_cast<std::size_t>(small_curve_max);
        const auto reference = [&] {
            if constexpr (small_area_path) {
                if (small) {
                    const compute x0 = points.x(0);
                    const compute middle = x0 + (compute(points.x(n / 2)) - x0) / 2;
                    return std::array<compute, 2>{math::isfinite(middle) ? middle : x0, compute(points.y(0))};
                }
            }
            return reference_point<compute>(points);
        }();
        const compute rx = reference[0];
        const compute ry = reference[1];
        r.ref_x = rx;
        r.ref_y = ry;
        const auto shifted = [&](std::size_t i) SUBMOMENTS_INLINE_LAMBDA {
            return std::array<double, 2>{static_cast<double>(compute(points.x(i)) - rx),
                                         static_cast<double>(compute(points.y(i)) - ry)};
        };
        if constexpr (small_area_path) {
            if (small) {
                // No magnitude: with D = 0 nothing asks whether the area is zero.
                const auto x = [&](int i) SUBMOMENTS_INLINE_LAMBDA {
                    return static_cast<double>(compute(points.x(static_cast<std::size_t>(i))) - rx);
                };
                const auto y = [&](int i) SUBMOMENTS_INLINE_LAMBDA {  // differences in compute
                    return compute(points.y(static_cast<std::size_t>(i)));
                };
                const double area = source.small_area(x, y, n);
                if (!math::isfinite(area)) r.state = status::non_finite_input;
                r.m[0] = area;
                return r;
            }
        }
        double raw[moment_count(D)] = {};
        double magnitude = 0;
        bool finite_input;
        if constexpr (has_small_paths<Source> && D > 0) {
            if constexpr (Source::template small_closed_form<D>) {
                finite_input = small ? source.template small_moments<D>(shifted, n, raw, magnitude)
                                     : source.template contract<D>(shifted, n, raw, magnitude);
            } else {
                finite_input = source.template contract<D>(shifted, n, raw, magnitude);
            }
        } else {
            finite_input = source.template contract<D>(shifted, n, raw, magnitude);
        }
        if (!finite_input) {
            r.state = status::non_finite_input;
            return r;
        }
        for (int mu = 0; mu < moment_count(D); ++mu) {
            r.m[mu] = raw[mu];
            if (!math::isfinite(raw[mu])) r.state = status::non_finite_input;  // overflow
        }
        r.area_tolerance = area_tolerance(source.area_terms(), magnitude);
        return r;
    }

    /// The rounding bound of a computed M_{0,0} whose products have magnitudes summing to
    /// `magnitude`: each facet sums t products of a coefficient and two coordinates in plain
    /// arithmetic (at most t + 1 roundings of the magnitudes), the shifted coordinates carry one
    /// rounding each (2), the coefficients one rounding of double (1), the compensated sum over
    /// facets about one of the total; so (t + 4) eps of compute, plus the double coefficients.
    /// Twice eps of T on top: coordinates of collinear points written as decimals are collinear
    /// only up to their own rounding to T, which moves the exact area by about that much.
    static compute area_tolerance(std::size_t area_terms, compute magnitude) {
        const auto terms = static_cast<compute>(area_terms);
        const compute eps = std::numeric_limits<double>::epsilon();  // the contraction's
        const compute bound = (terms + 4) * eps + eps +
                              2 * compute(std::numeric_limits<T>::epsilon());
        return bound * magnitude;
    }

    static bool finite(const compute& v) { return math::isfinite(v); }

    /// Eigenvalues (larger first) of [[a, b], [b, c]] and the angle in (-pi/2, pi/2] of the
    /// eigenvector of the larger one.
    static void principal_axes(compute a, compute b, compute c, compute& larger, compute& smaller,
                               compute& angle) {
        const compute mean = (a + c) / 2;
        const compute half_difference = (a - c) / 2;
        // sqrt of the sum of squares, within an ulp of hypot's and at a fraction of its cost
        // (hypot was a sixth of mass_properties at n = 8); hypot itself only where a square
        // would overflow or lose its precision to underflow.
        const compute squares = half_difference * half_difference + b * b;
        // Above min / eps, a square that underflowed is below the sum's last bit.
        const bool in_range = squares < std::numeric_limits<compute>::max() &&
                              squares >= std::numeric_limits<compute>::min() / std::numeric_limits<compute>::epsilon();
        const compute radius = in_range ? math::sqrt(squares) : math::hypot(half_difference, b);
        larger = mean + radius;
        smaller = mean - radius;
        if (b == 0) {
            angle = a >= c ? compute(0) : math::acos(compute(0));  // 0 or pi/2
        } else {
            angle = math::atan2(b, half_difference) / 2;
            // atan2 gives -pi for b just below 0 with a < c: the same axis as pi/2, the range's end.
            if (angle <= -math::acos(compute(0))) angle = math::acos(compute(0));
        }
    }

    /// The square root of v >= 0 (the third-order normalised moments need sqrt(m00)).
    static compute square_root(const compute& v) { return math::sqrt(v); }

    /// The unit vector (cos, sin) of an angle (the principal axes of extruded_mass_properties).
    static void direction(const compute& angle, compute& c, compute& s) {
        c = math::cos(angle);
        s = math::sin(angle);
    }

    /// Converts a finite result to T; false when it does not fit.
    static bool narrow(const compute& v, T& out) {
        if constexpr (!std::is_same_v<T, compute>) {
            if (!(math::fabs(v) <= static_cast<compute>(std::numeric_limits<T>::max()))) return false;
        }
        out = static_cast<T>(v);
        return true;
    }
};

template <class T>
constexpr void check_coordinate() {
    static_assert(evaluator<T>::supported,
                  "submoments: coordinates must be float, double or long double, or mpq_class "
                  "(include <submoments/rational.hpp>)");
}

/// The checks on a scheme tag: generated for this version of the library.
template <class Scheme>
constexpr void check_scheme() {
    static_assert(Scheme::generated_for_version == SUBMOMENTS_VERSION,
                  "submoments: this scheme's header was generated by submoments-generate for another "
                  "version of submoments; regenerate it with the generator of this version");
}

/// The largest degree of a scheme's tables for coordinates T: the double table's for floating
/// point, the exact table's (which may stop earlier) for exact arithmetic.
template <class Scheme, class T>
inline constexpr int max_degree_for = std::is_floating_point_v<T> ? Scheme::max_degree : Scheme::exact_max_degree;

template <class Scheme, int D, class T>
constexpr void check_degree() {
    check_scheme<Scheme>();
    static_assert(D >= 0, "submoments: the moment degree D must be at least 0");
    static_assert(D <= Scheme::max_degree,
                  "submoments: D exceeds the largest moment degree in this scheme's tables "
                  "(Scheme::max_degree)");
    static_assert(!evaluator<T>::supported || std::is_floating_point_v<T> || D <= Scheme::exact_max_degree,
                  "submoments: D exceeds the degree of this scheme's exact table "
                  "(Scheme::exact_max_degree): evaluate it with float, double or long double points "
                  "(six_point's exact table stops at degree 2: at degree 3 it would be 31 MB)");
}

/// Adds the local moments `one` to `total`, moved from one's reference point to total's (the
/// binomial shift by the difference of the two, small for curves near each other).
template <class C, int D>
void add_local(local_moments<C, D>& total, const local_moments<C, D>& one) {
    C moved[moment_count(D)];
    shift_moments<D>(one.m, C(one.ref_x - total.ref_x), C(one.ref_y - total.ref_y), moved);
    for (int mu = 0; mu < moment_count(D); ++mu) total.m[mu] += moved[mu];
    total.area_tolerance += one.area_tolerance;
}

/// The local moments of a point range, or the sum of those of a range of curves (about the
/// first nonempty curve's reference point), from any source of coefficients. Empty curves add
/// nothing; no nonempty curve at all is no_points, and the first curve that cannot be
/// evaluated decides the status.
template <int D, class Source, class Points>
auto evaluate_local_with(const Source& source, const Points& points) {
    check_point_range<Points>();
    if constexpr (is_curve_range<Points>) {
        using curve = typename range_element<Points>::type;
        using T = coordinate_t<Points>;
        check_coordinate<T>();
        local_moments<typename evaluator<T>::compute, D> total;
        total.state = status::no_points;
        const curve* curves = std::data(points);
        for (std::size_t i = 0; i < std::size(points); ++i) {
            const point_access<curve> access(curves[i]);
            if (access.size() == 0) continue;
            const auto one = evaluator<T>::template local<D>(source, access);
            if (one.state != status::ok) return one;
            if (total.state == status::no_points) {
                total = one;
            } else {
                add_local(total, one);
            }
        }
        return total;
    } else {
        using access = point_access<Points>;
        using T = typename access::value_type;
        check_coordinate<T>();
        return evaluator<T>::template local<D>(source, access(points));
    }
}

/// The local moments of a generated tag, after the compile-time checks.
template <class Scheme, int D, class Points>
auto evaluate_local(const Points& points) {
    check_degree<Scheme, D, coordinate_t<Points>>();
    return evaluate_local_with<D>(tag_source<Scheme>{}, points);
}

}  // namespace submoments::detail
