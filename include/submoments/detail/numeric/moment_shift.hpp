// SPDX-License-Identifier: MIT
#pragma once
// Moving raw moments between frames: with x = x' + r_x, y = y' + r_y,
//   M_{p,q} = sum_{i<=p} sum_{j<=q} C(p,i) C(q,j) r_x^(p-i) r_y^(q-j) M'_{i,j}.

#include "moment_index.hpp"

namespace submoments::detail {

constexpr int binomial(int n, int k) {
    int b = 1;
    for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
    return b;
}

/// The shift by r as a matrix, built once for many sets of moments:
/// out[mu] = sum over nu of weight[mu][nu] * local[nu].
template <int D, class C>
struct moment_shift {
    C weight[moment_count(D)][moment_count(D)] = {};

    moment_shift(const C& rx, const C& ry) {
        C px[D + 1];
        C py[D + 1];
        px[0] = 1;
        py[0] = 1;
        for (int i = 1; i <= D; ++i) {
            px[i] = px[i - 1] * rx;
            py[i] = py[i - 1] * ry;
        }
        for (int d = 0; d <= D; ++d)
            for (int q = 0; q <= d; ++q)
                for (int i = 0; i <= d - q; ++i)
                    for (int j = 0; j <= q; ++j)
                        weight[moment_index(d - q, q)][moment_index(i, j)] =
                            C(binomial(d - q, i) * binomial(q, j)) * px[d - q - i] * py[q - j];
    }

    /// out = the shifted `local`: the highest powers of r last, since the local moments are
    /// the small terms.
    void apply(const C (&local)[moment_count(D)], C (&out)[moment_count(D)]) const {
        for (int d = 0; d <= D; ++d) {
            for (int q = 0; q <= d; ++q) {
                const int p = d - q;
                const int mu = moment_index(p, q);
                C sum = 0;
                for (int i = p; i >= 0; --i)
                    for (int j = q; j >= 0; --j) sum += weight[mu][moment_index(i, j)] * local[moment_index(i, j)];
                out[mu] = sum;
            }
        }
    }
};

/// The raw moments about the origin from those about the reference point r (both in the order
/// of moment_index, p + q <= D).
template <int D, class C>
void shift_moments(const C (&local)[moment_count(D)], const C& rx, const C& ry, C (&out)[moment_count(D)]) {
    moment_shift<D, C>(rx, ry).apply(local, out);
}

}  // namespace submoments::detail
