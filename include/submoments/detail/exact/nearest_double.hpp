// SPDX-License-Identifier: MIT
#pragma once
// The double nearest to a rational (ties to even), the one rounding used wherever an exact
// value becomes a double: the generated tables' coefficients, run-time schemes, the command's
// input and output. Needs GMP. (mpq_class::get_d truncates, which is not the nearest.)

#include <gmpxx.h>

#include <cmath>
#include <limits>

namespace submoments::detail {

/// The double nearest to q, ties to even; subnormals where q is that small, 0 below half the
/// smallest one, and +-infinity when |q| rounds beyond the largest double.
inline double nearest_double(const mpq_class& q) {
    const int sign = sgn(q);
    if (sign == 0) return 0.0;
    const mpz_class num = abs(q.get_num());
    const mpz_class& den = q.get_den();

    // lead = floor(log2 |q|)
    long lead = static_cast<long>(mpz_sizeinbase(num.get_mpz_t(), 2)) -
                static_cast<long>(mpz_sizeinbase(den.get_mpz_t(), 2));
    {
        const mpz_class scaled_num = lead >= 0 ? num : mpz_class(num << static_cast<mp_bitcnt_t>(-lead));
        const mpz_class scaled_den = lead >= 0 ? mpz_class(den << static_cast<mp_bitcnt_t>(lead)) : den;
        if (scaled_num < scaled_den) --lead;
    }
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (lead > 1023) return sign * inf;
    if (lead < -1076) return sign * 0.0;  // below half the smallest subnormal

    // Exponent of the last kept bit: 52 below the leading one, but never below 2^-1074.
    const long ulp = lead - 52 > -1074 ? lead - 52 : -1074;
    mpz_class a = num, b = den;
    if (ulp < 0) a <<= static_cast<mp_bitcnt_t>(-ulp);
    else b <<= static_cast<mp_bitcnt_t>(ulp);
    mpz_class quotient, remainder;
    mpz_tdiv_qr(quotient.get_mpz_t(), remainder.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
    const int half = cmp(mpz_class(remainder << 1), b);
    if (half > 0 || (half == 0 && mpz_odd_p(quotient.get_mpz_t()))) ++quotient;

    // quotient <= 2^53, exact as a double; rounding up may reach 2^1024.
    if (ulp + static_cast<long>(mpz_sizeinbase(quotient.get_mpz_t(), 2)) > 1024) return sign * inf;
    return sign * std::ldexp(quotient.get_d(), static_cast<int>(ulp));
}

}  // namespace submoments::detail
