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
///     if (f) print(f.area.to_string());   // (3 + 7 w + 11 w^2 + 16 w^3) / (3 - 9 w + ...)

#include <gmpxx.h>

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "custom.hpp"
#include "detail/exact/rational_interpolation.hpp"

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
    std::string to_string(std::string_view variable = "w") const;
};

/// The area and the first moments as functions of the tension, or why not.
struct tension_moments {
    /// True when the functions were found and confirmed.
    explicit operator bool() const { return error.empty(); }
    std::string error;      ///< one sentence when not found, else ""
    rational_function area; ///< M00
    rational_function m10;  ///< M10; only when the degree asked for is 1
    rational_function m01;  ///< M01; likewise
    int tensions = 0;       ///< at which the moments were evaluated (the checks included)
    int unsolved = 0;       ///< tensions skipped because the algebra gave no scheme there
};

namespace detail {

inline std::string polynomial_text(const std::vector<mpq_class>& p, std::string_view variable) {
    std::string text;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p[i] == 0) continue;
        const bool negative = sgn(p[i]) < 0;
        const mpq_class magnitude = abs(p[i]);
        if (text.empty()) text = negative ? "-" : "";
        else text += negative ? " - " : " + ";
        const std::string power =
            i == 0 ? "" : std::string(variable) + (i == 1 ? "" : "^" + std::to_string(i));
        if (i == 0 || magnitude != 1) text += magnitude.get_str() + (i == 0 ? "" : " ");
        text += power;
    }
    return text.empty() ? "0" : text;
}

/// P / Q scaled to integer coefficients with gcd 1, Q's lowest nonzero coefficient positive.
inline rational_function normalised(polynomial_fraction f) {
    mpz_class lcm = 1, gcd = 0;
    for (const auto* p : {&f.numerator, &f.denominator})
        for (const mpq_class& c : *p) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), c.get_den_mpz_t());
    for (const auto* p : {&f.numerator, &f.denominator})
        for (const mpq_class& c : *p) {
            const mpz_class n = c.get_num() * (lcm / c.get_den());
            mpz_gcd(gcd.get_mpz_t(), gcd.get_mpz_t(), n.get_mpz_t());
        }
    std::size_t lowest = 0;
    while (f.denominator[lowest] == 0) ++lowest;
    mpq_class scale(lcm, gcd);
    scale.canonicalize();
    if (sgn(f.denominator[lowest]) < 0) scale = -scale;
    rational_function r;
    r.numerator.clear();
    r.denominator.clear();
    for (const mpq_class& c : f.numerator) r.numerator.push_back(c * scale);
    for (const mpq_class& c : f.denominator) r.denominator.push_back(c * scale);
    return r;
}

/// The k-th tension tried: 1, -1, 2, -2, ... (0 is left out: there the end weights vanish).
inline mpq_class tension_to_try(int k) { return k % 2 == 0 ? mpq_class(k / 2 + 1) : mpq_class(-(k / 2 + 1)); }

}  // namespace detail

inline std::string rational_function::to_string(std::string_view variable) const {
    const std::string top = detail::polynomial_text(numerator, variable);
    if (denominator.size() == 1 && denominator[0] == 1) return top;
    return "(" + top + ") / (" + detail::polynomial_text(denominator, variable) + ")";
}

/// The area (degree 0) or the area, M10 and M01 (degree 1) of the curve with control points
/// `points` (mpq_class coordinates, as the evaluators take them) under the family `family`, as
/// rational functions of its tension. They are taken as confirmed when `checks` further
/// tensions agree; beyond numerator and denominator degrees adding up to `max_total_degree`
/// it gives up, and `error` says so. Each tension costs one solve of the scheme to the degree:
/// milliseconds for m <= 7, about 0.1 s for the six-point scheme at degree 1.
template <class Points, class = detail::enable_if_range<Points>>
tension_moments moments_in_tension(std::string_view family, const Points& points, int degree = 1,
                                   int max_total_degree = 240, int checks = 3) {
    static_assert(std::is_same_v<detail::coordinate_t<Points>, mpq_class>,
                  "submoments: moments_in_tension takes points with mpq_class coordinates");
    tension_moments result;
    const std::size_t count = degree >= 1 ? 3 : 1;  // area, m10, m01
    const char* names[] = {"the area", "M10", "M01"};
    if (!find_family(family)) {
        result.error = "unknown family \"" + std::string(family) + "\"";
        return result;
    }
    if (degree < 0 || degree > 1) {
        result.error = "the degree must be 0 or 1, not " + std::to_string(degree);
        return result;
    }

    std::vector<mpq_class> x;
    std::vector<std::vector<mpq_class>> y(count);
    int next = 0;
    // Records the moments at tension w; false with the error set when they cannot be evaluated.
    const auto record = [&](const mpq_class& w, const auto& m) {
        if (!m) {
            result.error = "the moments at w = " + w.get_str() + ": " + describe(m.status());
            return false;
        }
        x.push_back(w);
        y[0].push_back((*m)(0, 0));
        if (count == 3) {
            y[1].push_back((*m)(1, 0));
            y[2].push_back((*m)(0, 1));
        }
        ++result.tensions;
        return true;
    };
    // A few tensions without a scheme in a row are normal (the dual C2 four-point scheme at 1
    // and 2); this many means that the family has no forms for this degree.
    constexpr int most_unsolved_in_a_row = 64;
    // Adds the next tension that has a scheme; false with the error set when none comes.
    const auto add_tension = [&]() {
        for (int in_a_row = 0; in_a_row < most_unsolved_in_a_row; ++in_a_row) {
            const mpq_class w = detail::tension_to_try(next++);
            const custom_scheme s = solve_scheme(family_mask(family, w), degree, std::string(family));
            if (!s) {
                ++result.unsolved;
                continue;
            }
            return degree >= 1 ? record(w, moments<1>(s, points)) : record(w, moments<0>(s, points));
        }
        result.error = "the algebra gave no scheme of " + std::string(family) + " at " +
                       std::to_string(most_unsolved_in_a_row) + " tensions in a row, the last w = " +
                       detail::tension_to_try(next - 1).get_str();
        return false;
    };

    // With n values, rational_through finds any function whose degrees add up to n - 2 or less.
    const std::size_t most_fitted = static_cast<std::size_t>(max_total_degree > 0 ? max_total_degree : 0) + 2;
    std::vector<std::optional<detail::polynomial_fraction>> found(count);
    std::size_t wanted = 8;
    while (true) {
        while (x.size() < wanted)
            if (!add_tension()) return result;
        std::vector<std::optional<detail::polynomial_fraction>> candidate(count);
        for (std::size_t c = 0; c < count; ++c)
            if (!found[c]) candidate[c] = detail::rational_through(x, y[c]);
        // Confirmed by tensions it was not fitted to.
        const std::size_t fitted = x.size();
        for (int k = 0; k < checks; ++k)
            if (!add_tension()) return result;
        bool all = true;
        for (std::size_t c = 0; c < count; ++c) {
            if (found[c]) continue;
            bool agrees = candidate[c].has_value();
            for (std::size_t i = fitted; agrees && i < x.size(); ++i) {
                const mpq_class q = detail::evaluate(candidate[c]->denominator, x[i]);
                agrees = q != 0 && detail::evaluate(candidate[c]->numerator, x[i]) / q == y[c][i];
            }
            if (agrees) found[c] = std::move(candidate[c]);
            all = all && agrees;
        }
        if (all) break;
        if (fitted >= most_fitted) {
            std::string missing;
            for (std::size_t c = 0; c < count; ++c)
                if (!found[c]) missing += (missing.empty() ? "" : " and ") + std::string(names[c]);
            result.error = "no rational function of w whose degrees add up to at most " +
                           std::to_string(max_total_degree) + " fits " + missing + " under " + std::string(family) +
                           " at " + std::to_string(x.size()) + " tensions";
            return result;
        }
        wanted = std::min(std::max(x.size() + 4, x.size() * 5 / 4), most_fitted);
    }
    result.area = detail::normalised(std::move(*found[0]));
    if (count == 3) {
        result.m10 = detail::normalised(std::move(*found[1]));
        result.m01 = detail::normalised(std::move(*found[2]));
    }
    return result;
}

}  // namespace submoments
