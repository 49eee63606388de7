// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Subdivision masks: the four families with a tension parameter, parsing, the checks that a
/// mask is a scheme the solver can handle, and the normal form the solver works on. Needs GMP
/// (gmpxx). Nothing here throws except std::bad_alloc.
///
///     auto mask = submoments::parse_mask("1/4,3/4,3/4,1/4");         // result<std::vector<mpq_class>>
///     auto w = submoments::family_mask("four-point", mpq_class(1, 10));
///     if (!w) report(w.message());                                     // "unknown family ..."

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "detail/masks/mask_algebra.hpp"
#include "detail/reason.hpp"
#include "status.hpp"

namespace submoments {
namespace detail {
/// A mask's result carries the sentence that says what is wrong with it.
template <>
struct carries_reason<std::vector<mpq_class>> : std::true_type {};
}  // namespace detail

/// A family of binary schemes with a tension parameter ω.
struct scheme_family {
    std::string_view name;     ///< as on the command line, e.g. "four-point"
    std::string_view tension;  ///< the usual default tension, e.g. "1/16"
    /// The tensions for which the scheme is known to converge, in words. Outside them the
    /// solver still finds forms when the algebra has them, and its exact checks say whether
    /// they are consistent; whether a limit curve exists is not something it can see.
    std::string_view known_range;
    std::vector<mpq_class> (*mask)(const mpq_class& omega);  ///< a_0 .. a_m at ω
};

/// The four families, in the order of the paper's notes: dual three-point, interpolatory
/// four-point, dual C2 four-point, interpolatory six-point.
inline const std::array<scheme_family, 4>& scheme_families() {
    using detail::fraction;
    static const std::array<scheme_family, 4> families{{
        {"dual-three-point", "1/32", "C1 for -1/48 <= w <= 1/32 (w = -1/48 is the quartic B-spline, 0 Chaikin)",
         [](const mpq_class& w) {
             const mpq_class a = -3 * w, b = fraction(1, 4) - 3 * w, c = fraction(3, 4) + 6 * w;
             return std::vector<mpq_class>{a, b, c, c, b, a};
         }},
        {"four-point", "1/16", "C1 for 0 < w < 0.19273 (Hechler, Moessner, Reif); w = 0 is linear",
         [](const mpq_class& w) {
             const mpq_class a = -w, b = fraction(1, 2) + w;
             return std::vector<mpq_class>{a, 0, b, 1, b, 0, a};
         }},
        {"dual-c2-four-point", "1/128", "C2 for 0 < w <= 1/48; w = 0 is Chaikin",
         [](const mpq_class& w) {
             const mpq_class a = -5 * w, b = -7 * w, c = fraction(1, 4) + 3 * w, d = fraction(3, 4) + 9 * w;
             return std::vector<mpq_class>{a, b, c, d, d, c, b, a};
         }},
        {"six-point", "1/96",
         "C2 near w = 1/96 (Weissman); 3/256 is Deslauriers-Dubuc, 0 the four-point scheme at 1/16",
         [](const mpq_class& w) {
             const mpq_class a = w, b = fraction(-1, 16) - 3 * w, c = fraction(9, 16) + 2 * w;
             return std::vector<mpq_class>{a, 0, b, 0, c, 1, c, 0, b, 0, a};
         }},
    }};
    return families;
}

/// The family called `name`, or nullptr.
inline const scheme_family* find_family(std::string_view name) {
    for (const auto& f : scheme_families())
        if (f.name == name) return &f;
    return nullptr;
}

/// The mask a_0 .. a_m of family `family` at tension `omega`. At some tensions the end weights
/// are zero (w = 0 for every family): the solver drops them. Status no_scheme for an unknown
/// family name (the message lists the families).
inline result<std::vector<mpq_class>> family_mask(std::string_view family, const mpq_class& omega) {
    const scheme_family* f = find_family(family);
    if (f) return result<std::vector<mpq_class>>(f->mask(omega));
    std::string names;
    for (const auto& known : scheme_families()) names += (names.empty() ? "" : ", ") + std::string(known.name);
    return {status::no_scheme, "unknown family \"" + std::string(family) + "\" (the families are " + names + ")"};
}

/// Parses one rational written as an integer or a fraction ("-3", "3/16"; blanks around it
/// are ignored). Status malformed_text on anything else or a zero denominator. (The command
/// reads decimals too, with its own number parser.)
inline result<mpq_class> parse_rational(std::string_view text) {
    using R = result<mpq_class>;
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) return R(status::malformed_text);
    const std::string item(text.substr(first, text.find_last_not_of(" \t") - first + 1));
    const auto slash = item.find('/');
    const auto digits_from = [&](std::size_t begin, std::size_t end, bool sign) {
        if (sign && begin < end && (item[begin] == '+' || item[begin] == '-')) ++begin;
        if (begin == end) return false;
        for (std::size_t i = begin; i < end; ++i)
            if (item[i] < '0' || item[i] > '9') return false;
        return true;
    };
    if (slash == std::string::npos ? !digits_from(0, item.size(), true)
                                   : !digits_from(0, slash, true) || !digits_from(slash + 1, item.size(), false))
        return R(status::malformed_text);
    mpq_class value;
    if (value.set_str(item[0] == '+' ? item.substr(1) : item, 10) != 0 || value.get_den() == 0)
        return R(status::malformed_text);
    value.canonicalize();
    return R(std::move(value));
}

/// Parses "1/4,3/4,3/4,1/4" (rationals as parse_rational reads them, separated by commas) into
/// a mask. Status malformed_text, the message naming the item, when one is not a rational. An
/// empty text is an empty mask (checked_mask and solve_scheme refuse it).
inline result<std::vector<mpq_class>> parse_mask(std::string_view text) {
    using R = result<std::vector<mpq_class>>;
    std::vector<mpq_class> mask;
    if (text.empty()) return R(std::move(mask));
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        const auto item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        auto value = parse_rational(item);
        if (!value)
            return R(status::malformed_text, "weight " + std::to_string(mask.size() + 1) + " (\"" + std::string(item) +
                                                 "\") is not an integer or a fraction like 3/16");
        mask.push_back(*value);
        if (comma == std::string_view::npos) return R(std::move(mask));
        start = comma + 1;
    }
}
/// The normal form, the arity k (the sum of the weights: 2 binary, 3 ternary, ...; 0 when it
/// is not a whole number from 2 to 16), the number M = m / (k - 1) of control points a facet
/// depends on (0 when not whole), and whether the mask is that of the uniform B-spline of order
/// M (M, else 0): see detail/masks/mask_algebra.hpp.
using detail::bspline_order;
using detail::facet_support;
using detail::mask_arity;
using detail::trimmed_mask;

/// The mask with its zero end weights dropped (trimmed_mask), when it is a scheme the solver
/// handles: a k-ary scheme's weights sum to k and those of each residue class mod k to 1 (it
/// reproduces constants); the solver also relies on the mask being symmetric (a_j = a_{m-j}) and
/// on the basis support m / (k - 1) being a whole number of at least 2. Otherwise status
/// no_scheme, the message saying which condition fails ("the odd weights sum to 3/4, not 1,
/// ..."). Whether the algebra then has moment forms is solve_scheme's to find out.
inline result<std::vector<mpq_class>> checked_mask(const std::vector<mpq_class>& mask) {
    std::string problem = detail::mask_problem(mask);
    if (!problem.empty()) return {status::no_scheme, std::move(problem)};
    return result<std::vector<mpq_class>>(trimmed_mask(mask));
}

}  // namespace submoments
