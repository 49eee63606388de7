// SPDX-License-Identifier: MIT
#pragma once
// ∫ z^r dz over [z0, z1], for the prism's moments (extrusion.hpp).

namespace submoments::detail {

/// ∫_{z0}^{z1} z^r dz = sum over even j of C(r, j) c^(r - j) 2 a^(j + 1) / (j + 1), with c the
/// midpoint and a the half length: no difference of large powers, so no cancellation when the
/// extent is far from z = 0; exact for rationals.
template <class T>
T extent_moment(const T& z0, const T& z1, int r) {
    const T c = z0 / 2 + z1 / 2;
    const T a = z1 / 2 - z0 / 2;
    T sum(0);
    T binomial(1);  // C(r, j)
    for (int j = 0; j <= r; ++j) {
        if (j % 2 == 0) {
            T term = binomial * 2 / (j + 1);
            for (int i = 0; i < r - j; ++i) term *= c;
            for (int i = 0; i <= j; ++i) term *= a;
            sum += term;
        }
        binomial = binomial * (r - j) / (j + 1);
    }
    return sum;
}

}  // namespace submoments::detail
