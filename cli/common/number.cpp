// SPDX-License-Identifier: MIT
#include "common/number.hpp"

#include <submoments/detail/exact/nearest_double.hpp>

#include <cctype>
#include <cmath>
#include <limits>

namespace submoments_cli {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
    return true;
}

// Reads a run of digits starting at i; returns its end.
std::size_t digits_end(std::string_view s, std::size_t i) {
    while (i < s.size() && is_digit(s[i])) ++i;
    return i;
}

mpz_class integer_of(std::string_view digits) {
    if (digits.empty()) return 0;
    return mpz_class(std::string(digits), 10);
}

mpz_class power_of_ten(unsigned long e) {
    mpz_class r;
    mpz_ui_pow_ui(r.get_mpz_t(), 10, e);
    return r;
}

}  // namespace

parsed_number parse_number(std::string_view s) {
    parsed_number r;
    std::size_t i = 0;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    const std::string_view body = s.substr(i);
    if (equals_ignoring_case(body, "inf") || equals_ignoring_case(body, "infinity") ||
        equals_ignoring_case(body, "nan")) {
        r.error = number_error::non_finite;
        return r;
    }

    const std::size_t int_begin = i;
    i = digits_end(s, i);
    const std::string_view int_digits = s.substr(int_begin, i - int_begin);

    if (i < s.size() && s[i] == '/') {  // fraction a/b
        const std::size_t den_begin = i + 1;
        const std::size_t den_end = digits_end(s, den_begin);
        if (int_digits.empty() || den_end == den_begin || den_end != s.size()) {
            r.error = number_error::malformed;
            return r;
        }
        const mpz_class den = integer_of(s.substr(den_begin));
        if (den == 0) {
            r.error = number_error::zero_denominator;
            return r;
        }
        r.value = mpq_class(integer_of(int_digits), den);
        r.value.canonicalize();
        if (negative) r.value = -r.value;
        return r;
    }

    std::string_view frac_digits;
    if (i < s.size() && s[i] == '.') {
        const std::size_t frac_begin = i + 1;
        i = digits_end(s, frac_begin);
        frac_digits = s.substr(frac_begin, i - frac_begin);
    }
    if (int_digits.empty() && frac_digits.empty()) {
        r.error = number_error::malformed;
        return r;
    }
    long exponent = 0;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        bool exp_negative = false;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
        const std::size_t exp_begin = i;
        i = digits_end(s, i);
        if (i == exp_begin) {
            r.error = number_error::malformed;
            return r;
        }
        for (std::size_t k = exp_begin; k < i; ++k) {
            exponent = exponent * 10 + (s[k] - '0');
            if (exponent > max_exponent) {
                if (i == s.size()) r.error = number_error::huge_exponent;
                else r.error = number_error::malformed;
                return r;
            }
        }
        if (exp_negative) exponent = -exponent;
    }
    if (i != s.size()) {
        r.error = number_error::malformed;
        return r;
    }

    // digits d1..dk with f of them after the point, times 10^exponent
    std::string all_digits(int_digits);
    all_digits += frac_digits;
    const mpz_class mantissa = integer_of(all_digits);
    const long scale = exponent - static_cast<long>(frac_digits.size());
    if (scale >= 0) {
        r.value = mpq_class(mantissa * power_of_ten(static_cast<unsigned long>(scale)));
    } else {
        r.value = mpq_class(mantissa, power_of_ten(static_cast<unsigned long>(-scale)));
        r.value.canonicalize();
    }
    if (negative) r.value = -r.value;
    return r;
}

double to_double(const mpq_class& q) { return submoments::detail::nearest_double(q); }

}  // namespace submoments_cli
