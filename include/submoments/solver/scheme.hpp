// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A whole scheme solved: the forms of every degree 0 .. D of one mask, and their global forms
/// laid out the way the evaluators read them (the layout of the generated tables). Used by the
/// table generator and by custom.hpp. Needs GMP; nothing throws except std::bad_alloc.

#include <gmpxx.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "forms.hpp"
#include "../masks.hpp"

namespace submoments::solver {

/// The global forms of degrees 0 .. max_degree, in the evaluators' layout: with
/// mu = (p+q)(p+q+1)/2 + q, the terms of M_{p,q} are [term_begin[mu], term_begin[mu + 1]); term
/// t has the offsets term_offsets[t * width .. t * width + p + q + 1] (x offsets, then y
/// offsets, each non-decreasing, the smallest 0, width = max_degree + 2, unused slots 0) and
/// the exact coefficient numerator[t] / denominator[p + q].
struct global_table {
    int support = 0;
    int max_degree = 0;
    std::vector<std::uint32_t> term_begin{0};
    std::vector<std::uint8_t> term_offsets;
    std::vector<mpz_class> numerator;
    std::vector<mpz_class> denominator;  // per degree

    int width() const { return max_degree + 2; }
    std::size_t term_count() const { return numerator.size(); }
    /// The degree p + q of the moment that term t belongs to.
    int degree_of_term(std::size_t t) const {
        int d = 0;
        while (term_begin[static_cast<std::size_t>((d + 1) * (d + 2) / 2)] <= t) ++d;
        return d;
    }
    mpq_class coefficient(std::size_t t) const {
        mpq_class c(numerator[t], denominator[static_cast<std::size_t>(degree_of_term(t))]);
        c.canonicalize();
        return c;
    }
};

/// The global table of verified forms of degrees 0, 1, .. (in that order).
inline global_table lay_out(const std::vector<degree_forms>& forms, int support) {
    global_table t;
    t.support = support;
    t.max_degree = forms.empty() ? -1 : forms.back().degree;
    const std::size_t width = static_cast<std::size_t>(t.width());
    for (const degree_forms& f : forms) {
        t.denominator.push_back(f.moment_denominator);
        for (int q = 0; q <= f.degree; ++q) {
            for (const auto& [offsets, numerator] : f.moments[static_cast<std::size_t>(f.degree - q)]) {
                for (std::size_t s = 0; s < width; ++s) t.term_offsets.push_back(s < offsets.size() ? offsets[s] : 0);
                t.numerator.push_back(numerator);
            }
            t.term_begin.push_back(static_cast<std::uint32_t>(t.numerator.size()));
        }
    }
    return t;
}

/// A scheme solved through some degree.
struct solved_scheme {
    std::vector<mpq_class> mask;       ///< the trimmed mask a_0 .. a_m that was solved
    std::vector<degree_forms> forms;   ///< degrees 0 .. max_degree
    int support() const { return facet_support(mask); }
    int arity() const { return mask_arity(mask); }
};

/// Solves the scheme of `mask` (zero end weights trimmed by trimmed_mask) for degrees
/// 0 .. max_degree. Nothing, and `error` holds one sentence ("degree 2: the nullspace of ...")
/// when the mask is malformed for the solver or a degree has no verified forms.
inline std::optional<solved_scheme> solve_scheme_forms(const std::vector<mpq_class>& mask, int max_degree,
                                                       std::string& error) {
    error = submoments::detail::mask_problem(mask);
    if (!error.empty()) return std::nullopt;
    if (max_degree < 0 || max_degree > 4) {
        error = "the degree must be 0 to 4, not " + std::to_string(max_degree);
        return std::nullopt;
    }
    solved_scheme s;
    s.mask = trimmed_mask(mask);
    for (int d = 0; d <= max_degree; ++d) {
        auto forms = solve_degree(s.mask, d, error);
        if (!forms) {
            error = "degree " + std::to_string(d) + ": " + error;
            return std::nullopt;
        }
        s.forms.push_back(std::move(*forms));
    }
    return s;
}

}  // namespace submoments::solver
