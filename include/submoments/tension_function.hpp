// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Moments as exact functions of a family's tension ω. For a polygon with rational points, the
/// area M00 and the first moments M10, M01 under a family (dual-three-point, four-point,
/// dual-c2-four-point, six-point) are rational functions of ω, because the solver's forms are.
/// They are found without solving over a field of functions: the scheme is solved and the
/// moments evaluated exactly at tensions ω = 1, -1, 2, -2, ... (skipping those at which the
/// algebra gives no scheme), P/Q is interpolated through the values and confirmed at further
/// tensions; more tensions are taken until it is. Needs GMP; nothing throws except
/// std::bad_alloc.
///
///     auto f = submoments::moments_in_tension("four-point", square);
///     if (f) print(f->area.to_string());   // (3 + 7 w + 11 w^2 + 16 w^3) / (3 - 9 w + ...)
///     else   print(f.message());

#include <gmpxx.h>

#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "detail/exact/tension_interpolation.hpp"
#include "detail/points/point_access.hpp"
#include "detail/reason.hpp"
#include "status.hpp"

namespace submoments {

/// numerator(ω) / denominator(ω), coefficients from the constant term up, in lowest terms with
/// integer coefficients whose greatest common divisor (over both) is 1, and the denominator's
/// lowest nonzero coefficient positive: the form of the paper's notes. Zero is 0 / 1.
struct rational_function {
    std::vector<mpq_class> numerator;
    std::vector<mpq_class> denominator{1};

    /// The value at ω (the denominator must not vanish there).
    mpq_class operator()(const mpq_class& omega) const {
        return detail::evaluate(numerator, omega) / detail::evaluate(denominator, omega);
    }

    /// "(3 + 7 w + 11 w^2) / (3 - 9 w)"; without "/ (...)" when the denominator is 1.
    std::string to_string(std::string_view variable = "w") const {
        const std::string top = detail::polynomial_text(numerator, variable);
        if (denominator.size() == 1 && denominator[0] == 1) return top;
        return "(" + top + ") / (" + detail::polynomial_text(denominator, variable) + ")";
    }
};

/// The area and the first moments as functions of the tension.
struct tension_moments {
    rational_function area; ///< M00
    rational_function m10;  ///< M10; only when the degree asked for is 1
    rational_function m01;  ///< M01; likewise
    int tensions = 0;       ///< at which the moments were evaluated (the checks included)
    int unsolved = 0;       ///< tensions skipped because the algebra gave no scheme there
};

namespace detail {
/// When the functions are not found, the result says why in a sentence.
template <>
struct carries_reason<tension_moments> : std::true_type {};
}  // namespace detail

/// The area (degree 0) or the area, M10 and M01 (degree 1) of the curve with control points
/// `points` (mpq_class coordinates, as the evaluators take them) under the family `family`, as
/// rational functions of its tension. They are taken as confirmed when `checks` further
/// tensions agree; beyond numerator and denominator degrees adding up to `max_total_degree`
/// it gives up: status not_converged. Status no_scheme for an unknown family (or none of
/// 64 tensions in a row with a scheme), no_table for a degree other than 0 or 1, and the
/// evaluation's own (no_points) otherwise; message() says which. Each tension costs one solve of the scheme to the degree:
/// milliseconds for m <= 7, about 0.1 s for the six-point scheme at degree 1.
template <class Points>
result<tension_moments> moments_in_tension(std::string_view family, const Points& points, int degree = 1,
                                           int max_total_degree = 240, int checks = 3) {
    static_assert(std::is_same_v<detail::coordinate_t<Points>, mpq_class>,
                  "submoments: moments_in_tension takes points with mpq_class coordinates");
    return detail::tension_functions<tension_moments>(family, points, degree, max_total_degree, checks);
}

}  // namespace submoments
