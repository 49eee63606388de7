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

/// The raw moments about the origin from those about the reference point r (both in the order
/// of moment_index, p + q <= D).
template <int D, class C>
void shift_moments(const C (&local)[moment_count(D)], const C& rx, const C& ry, C (&out)[moment_count(D)]) {
    C px[D + 1];  // powers r_x^i, r_y^i
    C py[D + 1];
    px[0] = 1;
    py[0] = 1;
    for (int i = 1; i <= D; ++i) {
        px[i] = px[i - 1] * rx;
        py[i] = py[i - 1] * ry;
    }
    for (int d = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q) {
            const int p = d - q;
            C sum = 0;
            // Highest powers of r last: the local moments are the small terms.
            for (int i = p; i >= 0; --i) {
                for (int j = q; j >= 0; --j) {
                    const C weight = C(binomial(p, i) * binomial(q, j)) * px[p - i] * py[q - j];
                    sum += weight * local[moment_index(i, j)];
                }
            }
            out[moment_index(p, q)] = sum;
        }
    }
}

}  // namespace submoments::detail
