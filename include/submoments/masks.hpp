#pragma once
/// @file
/// Subdivision masks: the four families with a tension parameter, parsing, the checks that a
/// mask is a binary scheme the solver can handle, and the normal form the solver works on.
/// Needs GMP (gmpxx). Nothing here throws except std::bad_alloc.

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace submoments {

/// An interval of tensions: its ends as exact rationals ("-1/8", "19/40"), each one in the
/// interval or not.
struct tension_interval {
    std::string_view low, high;
    bool low_included = false, high_included = false;
};

/// A family of binary schemes with a tension parameter ω.
struct scheme_family {
    std::string_view name;     ///< as on the command line, e.g. "four-point"
    std::string_view tension;  ///< the usual default tension, e.g. "1/16"
    /// The tensions for which the scheme is known to converge, in words. Outside them the
    /// solver still finds forms when the algebra has them, and its exact checks say whether
    /// they are consistent; whether a limit curve exists is not something it can see.
    std::string_view known_range;
    std::vector<mpq_class> (*mask)(const mpq_class& omega);  ///< a_0 .. a_m at ω
    /// The paper's figure of the centroid as the tension varies: the tensions traced, the part
    /// drawn thick (where the scheme is known to be smooth), and the tensions whose curves are
    /// shown beside the path.
    tension_interval traced, valid;
    std::vector<std::string_view> exhibits;
};

namespace detail {
inline mpq_class fraction(long num, long den) {
    mpq_class q(num, den);
    q.canonicalize();
    return q;
}
}  // namespace detail

/// The four families, in the order of the paper's notes: dual three-point, interpolatory
/// four-point, dual C2 four-point, interpolatory six-point.
inline const std::array<scheme_family, 4>& scheme_families() {
    using detail::fraction;
    static const std::array<scheme_family, 4> families{{
        {"dual-three-point", "1/32", "C1 for -1/48 <= w <= 1/32 (w = -1/48 is the quartic B-spline, 0 Chaikin)",
         [](const mpq_class& w) {
             const mpq_class a = -3 * w, b = fraction(1, 4) - 3 * w, c = fraction(3, 4) + 6 * w;
             return std::vector<mpq_class>{a, b, c, c, b, a};
         },
         {"-1/8", "1/7"}, {"-1/48", "1/32", true, true}, {"-1/24", "-1/96", "1/64", "3/64"}},
        {"four-point", "1/16", "C1 for 0 < w < 0.19273 (Hechler, Moessner, Reif); w = 0 is linear",
         [](const mpq_class& w) {
             const mpq_class a = -w, b = fraction(1, 2) + w;
             return std::vector<mpq_class>{a, 0, b, 1, b, 0, a};
         },
         // The paper traces up to 0.475. Its valid range ends at the cubic root
         // w* = 0.19272924926481202520..., here its continued fraction convergent 2e-13 below.
         {"-5/8", "19/40"}, {"0", "30139/156380", true, false}, {"-1/6", "1/32", "1/8", "1/3"}},
        {"dual-c2-four-point", "1/128", "C2 for 0 < w <= 1/48; w = 0 is Chaikin",
         [](const mpq_class& w) {
             const mpq_class a = -5 * w, b = -7 * w, c = fraction(1, 4) + 3 * w, d = fraction(3, 4) + 9 * w;
             return std::vector<mpq_class>{a, b, c, d, d, c, b, a};
         },
         {"-3/64", "1/8"}, {"0", "1/48", false, true}, {"-3/64", "1/256", "1/24", "1/12"}},
        {"six-point", "1/96",
         "C2 near w = 1/96 (Weissman); 3/256 is Deslauriers-Dubuc, 0 the four-point scheme at 1/16",
         [](const mpq_class& w) {
             const mpq_class a = w, b = fraction(-1, 16) - 3 * w, c = fraction(9, 16) + 2 * w;
             return std::vector<mpq_class>{a, 0, b, 0, c, 1, c, 0, b, 0, a};
         },
         // No figure in the paper. Valid: C2 by the contraction test on 4 a(z) / (1 + z)^3 (a
         // power with norm below 1, checked from w = 0.002 to 0.0428), rounded in to 1/24.
         {"-1/64", "1/16"}, {"0", "1/24", false, true}, {"0", "3/256", "1/96", "1/48"}},
    }};
    return families;
}

/// The family called `name`, or nullptr.
inline const scheme_family* find_family(std::string_view name) {
    for (const auto& f : scheme_families())
        if (f.name == name) return &f;
    return nullptr;
}

/// The mask a_0 .. a_m of family `family` at tension `omega`; empty for an unknown family name.
/// At some tensions the end weights are zero (w = 0 for every family): the solver drops them.
inline std::vector<mpq_class> family_mask(std::string_view family, const mpq_class& omega) {
    const scheme_family* f = find_family(family);
    return f ? f->mask(omega) : std::vector<mpq_class>{};
}

/// Parses one rational written as an integer or a fraction ("-3", "3/16"; blanks around it
/// are ignored). Nothing on malformed text or a zero denominator. (The command reads decimals
/// too, with its own number parser.)
inline std::optional<mpq_class> parse_rational(std::string_view text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) return std::nullopt;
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
        return std::nullopt;
    mpq_class value;
    if (value.set_str(item[0] == '+' ? item.substr(1) : item, 10) != 0 || value.get_den() == 0) return std::nullopt;
    value.canonicalize();
    return value;
}

/// Parses "1/4,3/4,3/4,1/4" (rationals as parse_rational reads them, separated by commas) into
/// a mask; nothing on malformed text. An empty text is an empty mask (mask_problem says so).
inline std::optional<std::vector<mpq_class>> parse_mask(std::string_view text) {
    std::vector<mpq_class> mask;
    if (text.empty()) return mask;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        const auto item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        auto value = parse_rational(item);
        if (!value) return std::nullopt;
        mask.push_back(*value);
        if (comma == std::string_view::npos) return mask;
        start = comma + 1;
    }
}

/// The mask without the zero weights at its two ends. A symmetric mask has as many at either
/// end; dropping them shifts the basis function, not the limit curve of a closed polygon, so
/// every moment is unchanged (ω = 0 in the four families gives such masks).
inline std::vector<mpq_class> trimmed_mask(std::vector<mpq_class> mask) {
    while (mask.size() >= 2 && mask.front() == 0 && mask.back() == 0) {
        mask.pop_back();
        mask.erase(mask.begin());
    }
    return mask;
}

/// The arity k of a scheme (2 binary, 3 ternary, ...): the sum of its weights, when that is a
/// whole number of at least 2; else 0.
inline int mask_arity(const std::vector<mpq_class>& mask) {
    mpq_class sum = 0;
    for (const auto& a : mask) sum += a;
    if (sum.get_den() != 1 || sum < 2 || sum > 16) return 0;
    return static_cast<int>(sum.get_num().get_si());
}

/// M, the number of control points one facet depends on: the support m / (k - 1) of the basis
/// function of a k-ary mask a_0 .. a_m (m for a binary scheme); 0 when that is not a whole number.
inline int facet_support(const std::vector<mpq_class>& mask) {
    const int k = mask_arity(mask);
    const int m = static_cast<int>(mask.size()) - 1;
    if (k < 2 || m < 0 || m % (k - 1) != 0) return 0;
    return m / (k - 1);
}

/// Why a mask cannot be handled, or "" when it can. A k-ary scheme's weights sum to k and those
/// of each residue class mod k to 1 (it reproduces constants); the solver also relies on the
/// mask being symmetric (a_j = a_{m-j}), on the basis support m / (k - 1) being a whole number
/// of at least 2 (after trimming zero end weights).
inline std::string mask_problem(const std::vector<mpq_class>& untrimmed) {
    if (untrimmed.empty()) return "the mask is empty";
    const std::vector<mpq_class> mask = trimmed_mask(untrimmed);
    if (mask.size() < 3)
        return "the mask has fewer than 3 weights (zero end weights not counted), so a facet would depend on "
               "fewer than 2 points";
    mpq_class sum = 0;
    for (const auto& a : mask) sum += a;
    const int k = mask_arity(mask);
    if (k == 0)
        return "the weights sum to " + sum.get_str() +
               ", not 2 (binary) or another whole number k from 3 to 16 (a k-ary scheme)";
    for (int r = 0; r < k; ++r) {
        mpq_class part = 0;
        for (std::size_t j = static_cast<std::size_t>(r); j < mask.size(); j += static_cast<std::size_t>(k)) part += mask[j];
        if (part != 1) {
            if (k == 2) {
                mpq_class odd = sum - part;
                return r == 0 ? "the even weights sum to " + part.get_str() + " and the odd ones to " + odd.get_str() +
                                    ", not 1 each, so the scheme does not reproduce constants"
                              : "the odd weights sum to " + part.get_str() + ", not 1, so the scheme does not reproduce constants";
            }
            return "the weights a_j with j = " + std::to_string(r) + " mod " + std::to_string(k) + " sum to " +
                   part.get_str() + ", not 1, so the " + std::to_string(k) + "-ary scheme does not reproduce constants";
        }
    }
    const int m = static_cast<int>(mask.size()) - 1;
    if (m % (k - 1) != 0)
        return "the basis support m / (k - 1) = " + std::to_string(m) + "/" + std::to_string(k - 1) +
               " is not a whole number, which the solver needs (facets of whole control points)";
    if (m / (k - 1) < 2) return "a facet would depend on fewer than 2 points";
    for (std::size_t j = 0; j < mask.size(); ++j)
        if (mask[j] != mask[mask.size() - 1 - j])
            return "the mask is not symmetric (a_" + std::to_string(j) + " != a_" +
                   std::to_string(mask.size() - 1 - j) + "), and the solver relies on that symmetry";
    if (mask.front() == 0) return "the mask has a zero weight at one end only";
    return "";
}

/// M when the (trimmed) mask is that of the k-ary uniform B-spline of order M, the coefficients
/// of (1 + z + .. + z^(k-1))^M / k^(M-1) (for k = 2, C(M, j) / 2^(M-1)): its limit curve is the
/// B-spline curve of order M of the control points, whose facets are polynomial pieces that the
/// evaluators integrate by quadrature. Else 0.
inline int bspline_order(const std::vector<mpq_class>& untrimmed) {
    const std::vector<mpq_class> mask = trimmed_mask(untrimmed);
    const int k = mask_arity(mask);
    const int M = facet_support(mask);
    if (k < 2 || M < 2) return 0;
    std::vector<mpz_class> poly{1};  // (1 + z + .. + z^(k-1))^M
    for (int e = 0; e < M; ++e) {
        std::vector<mpz_class> next(poly.size() + static_cast<std::size_t>(k - 1), 0);
        for (std::size_t i = 0; i < poly.size(); ++i)
            for (int j = 0; j < k; ++j) next[i + static_cast<std::size_t>(j)] += poly[i];
        poly = std::move(next);
    }
    if (poly.size() != mask.size()) return 0;
    mpz_class scale;
    mpz_ui_pow_ui(scale.get_mpz_t(), static_cast<unsigned long>(k), static_cast<unsigned long>(M - 1));
    for (std::size_t j = 0; j < mask.size(); ++j) {
        mpq_class expected(poly[j], scale);
        expected.canonicalize();
        if (mask[j] != expected) return 0;
    }
    return M;
}

}  // namespace submoments
