// SPDX-License-Identifier: MIT
#pragma once
// The algebra of masks (masks.hpp): the normal form the solver works on (zero end weights
// dropped), the arity and the support of a facet, the conditions a mask must meet, and whether
// it is a uniform B-spline's.

#include <gmpxx.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace submoments::detail {

/// The rational num / den in lowest terms.
inline mpq_class fraction(long num, long den) {
    mpq_class q(num, den);
    q.canonicalize();
    return q;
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

/// Why a mask cannot be handled, or "" when it can (the reason of masks.hpp's checked_mask).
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

}  // namespace submoments::detail
