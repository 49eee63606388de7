// SPDX-License-Identifier: MIT
#pragma once
// The derivatives of a global form in the control points, term by term, in any arithmetic:
// for gradient.hpp (floating point) and exact/exact_contract.hpp (integers and rationals).

#include <cstddef>
#include <cstdint>

#include "../numeric/moment_index.hpp"

namespace submoments::detail {

/// The exact coefficient of term t (of degree d) of an exact form: its numerator over the
/// degree's common denominator.
template <class C, class Form>
C exact_coefficient(const Form& form, std::size_t t, int d) {
    C c(form.numerator(t));
    c /= C(form.denominator(d));
    return c;
}

/// Adds to grad[k * 2 * count + (0 for x, count for y) + mu] the derivatives of the form's
/// moments of degree <= D in the coordinates (x(i), y(i)) of the n >= 1 points (indices wrap),
/// in the arithmetic C: per term and facet, the product of all factors but one. `terms` gives
/// begin(mu) and offsets(t), `coefficient(t, d)` the coefficient of term t of degree d.
template <int D, class C, class Terms, class Coefficient, class X, class Y>
void add_gradients(const Terms& terms, const Coefficient& coefficient, std::size_t n, const X& x, const Y& y,
                   C* grad) {
    constexpr int count = moment_count(D);
    C factor[D + 2];
    C before[D + 3];  // before[i] = product of the factors 0 .. i-1
    C after;
    int mu = 0;
    for (int d = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q, ++mu) {
            const int p = d - q;
            for (std::size_t t = terms.begin(mu); t < terms.begin(mu + 1); ++t) {
                const std::uint8_t* o = terms.offsets(t);
                const C c = coefficient(t, d);
                for (std::size_t k = 0; k < n; ++k) {
                    std::size_t at[D + 2];
                    for (int i = 0; i <= d + 1; ++i) {
                        at[i] = (k + o[i]) % n;
                        factor[i] = i <= p ? x(at[i]) : y(at[i]);
                    }
                    before[0] = c;
                    for (int i = 0; i <= d + 1; ++i) before[i + 1] = before[i] * factor[i];
                    after = 1;
                    for (int i = d + 1; i >= 0; --i) {
                        const std::size_t slot = at[i] * 2 * count + (i <= p ? 0 : count) + static_cast<std::size_t>(mu);
                        grad[slot] += before[i] * after;
                        after *= factor[i];
                    }
                }
            }
        }
    }
}

}  // namespace submoments::detail
