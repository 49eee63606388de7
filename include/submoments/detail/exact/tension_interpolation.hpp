// SPDX-License-Identifier: MIT
#pragma once
// moments_in_tension (tension_function.hpp): the moments of a polygon as exact rational
// functions of a family's tension, by solving the scheme and evaluating the moments exactly at
// tensions 1, -1, 2, -2, ..., Cauchy interpolation through the values (rational_interpolation.hpp)
// and confirmation at further tensions. The result type comes in as a template argument.

#include <gmpxx.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "../../masks.hpp"
#include "../../status.hpp"
#include "../numeric/moment_index.hpp"
#include "../schemes/runtime_scheme.hpp"
#include "rational_evaluator.hpp"
#include "rational_interpolation.hpp"

namespace submoments::detail {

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
template <class Function>
Function normalised(polynomial_fraction f) {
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
    Function r;
    r.numerator.clear();
    r.denominator.clear();
    for (const mpq_class& c : f.numerator) r.numerator.push_back(c * scale);
    for (const mpq_class& c : f.denominator) r.denominator.push_back(c * scale);
    return r;
}

/// The k-th tension tried: 1, -1, 2, -2, ... (0 is left out: there the end weights vanish).
inline mpq_class tension_to_try(int k) { return k % 2 == 0 ? mpq_class(k / 2 + 1) : mpq_class(-(k / 2 + 1)); }


/// The functions into a `Moments` (tension_moments) inside a result; see moments_in_tension.
template <class Moments, class Points>
result<Moments> tension_functions(std::string_view family, const Points& points, int degree, int max_total_degree,
                                  int checks) {
    using R = result<Moments>;
    Moments out;
    const std::size_t count = degree >= 1 ? 3 : 1;  // area, m10, m01
    const char* names[] = {"the area", "M10", "M01"};
    if (!find_family(family)) return R(status::no_scheme, "unknown family \"" + std::string(family) + "\"");
    if (degree < 0 || degree > 1) return R(status::no_table, "the degree must be 0 or 1, not " + std::to_string(degree));
    status failure = status::ok;
    std::string error;

    std::vector<mpq_class> x;
    std::vector<std::vector<mpq_class>> y(count);
    int next = 0;
    // Records the moments at tension w; false with the error set when they cannot be evaluated.
    const auto record = [&](const mpq_class& w, const auto& m) {
        if (m.state != status::ok) {
            failure = m.state;
            error = "the moments at w = " + w.get_str() + ": " + describe(m.state);
            return false;
        }
        x.push_back(w);
        y[0].push_back(m.m[0]);
        if constexpr (std::extent_v<decltype(m.m)> >= 3) {  // degree 1: M10 and M01 too
            y[1].push_back(m.m[moment_index(1, 0)]);
            y[2].push_back(m.m[moment_index(0, 1)]);
        }
        ++out.tensions;
        return true;
    };
    // A few tensions without a scheme in a row are normal (the dual C2 four-point scheme at 1
    // and 2); this many means that the family has no forms for this degree.
    constexpr int most_unsolved_in_a_row = 64;
    // Adds the next tension that has a scheme; false with the error set when none comes.
    const auto add_tension = [&]() {
        for (int in_a_row = 0; in_a_row < most_unsolved_in_a_row; ++in_a_row) {
            const mpq_class w = tension_to_try(next++);
            runtime_tables t;
            if (!solve_runtime_tables(find_family(family)->mask(w), degree, t).empty()) {
                ++out.unsolved;
                continue;
            }
            return degree >= 1 ? record(w, evaluate_local_with<1>(runtime_source{t}, points))
                               : record(w, evaluate_local_with<0>(runtime_source{t}, points));
        }
        failure = status::no_scheme;
        error = "the algebra gave no scheme of " + std::string(family) + " at " +
                       std::to_string(most_unsolved_in_a_row) + " tensions in a row, the last w = " +
                       tension_to_try(next - 1).get_str();
        return false;
    };

    // With n values, rational_through finds any function whose degrees add up to n - 2 or less.
    const std::size_t most_fitted = static_cast<std::size_t>(max_total_degree > 0 ? max_total_degree : 0) + 2;
    std::vector<std::optional<polynomial_fraction>> found(count);
    std::size_t wanted = 8;
    while (true) {
        while (x.size() < wanted)
            if (!add_tension()) return R(failure, std::move(error));
        std::vector<std::optional<polynomial_fraction>> candidate(count);
        for (std::size_t c = 0; c < count; ++c)
            if (!found[c]) candidate[c] = rational_through(x, y[c]);
        // Confirmed by tensions it was not fitted to.
        const std::size_t fitted = x.size();
        for (int k = 0; k < checks; ++k)
            if (!add_tension()) return R(failure, std::move(error));
        bool all = true;
        for (std::size_t c = 0; c < count; ++c) {
            if (found[c]) continue;
            bool agrees = candidate[c].has_value();
            for (std::size_t i = fitted; agrees && i < x.size(); ++i) {
                const mpq_class q = evaluate(candidate[c]->denominator, x[i]);
                agrees = q != 0 && evaluate(candidate[c]->numerator, x[i]) / q == y[c][i];
            }
            if (agrees) found[c] = std::move(candidate[c]);
            all = all && agrees;
        }
        if (all) break;
        if (fitted >= most_fitted) {
            std::string missing;
            for (std::size_t c = 0; c < count; ++c)
                if (!found[c]) missing += (missing.empty() ? "" : " and ") + std::string(names[c]);
            return R(status::not_converged, "no rational function of w whose degrees add up to at most " +
                           std::to_string(max_total_degree) + " fits " + missing + " under " + std::string(family) +
                           " at " + std::to_string(x.size()) + " tensions");
        }
        wanted = std::min(std::max(x.size() + 4, x.size() * 5 / 4), most_fitted);
    }
    using F = decltype(out.area);
    out.area = normalised<F>(std::move(*found[0]));
    if (count == 3) {
        out.m10 = normalised<F>(std::move(*found[1]));
        out.m01 = normalised<F>(std::move(*found[2]));
    }
    return R(std::move(out));
}

}  // namespace submoments::detail
