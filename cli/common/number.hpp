// SPDX-License-Identifier: MIT
#pragma once
// Numbers as they appear in a point file: integers, decimals and fractions,
// read exactly into rationals. The double path rounds the exact value once.

#include <gmpxx.h>

#include <string_view>

namespace submoments_cli {

/// What can be wrong with one number.
enum class number_error {
    none,
    malformed,         ///< not an integer, a decimal or a fraction a/b
    zero_denominator,  ///< a/0
    non_finite,        ///< inf, infinity or nan (any case, any sign)
    huge_exponent,     ///< |exponent| > max_exponent: refused rather than building a giant integer
};

/// Largest decimal exponent accepted (`1e10000`); far beyond double, harmless for rationals.
inline constexpr long max_exponent = 10000;

struct parsed_number {
    number_error error = number_error::none;
    mpq_class value;  ///< exact value when error == none
};

/// Parses one number: `[+-]digits`, `[+-]digits/digits` (denominator > 0), or a decimal
/// `[+-]digits[.digits][e[+-]digits]` with at least one digit before or after the point.
/// `0.1` is exactly 1/10. Nothing else is accepted (no hex, no spaces, no `_`).
parsed_number parse_number(std::string_view text);

/// The double nearest to q (ties to even), +-infinity when |q| is beyond the largest double.
/// Unlike mpq_class::get_d, which truncates. Raises no floating-point exception.
double to_double(const mpq_class& q);

}  // namespace submoments_cli
