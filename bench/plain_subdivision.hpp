// SPDX-License-Identifier: MIT
#pragma once
// "What a user would do without the library": subdivide the control polygon k times with the
// scheme's mask, then take the polygon mass of the result.

#include <array>
#include <cstddef>
#include <vector>

namespace submoments_bench {

/// One binary subdivision step: out[2l] = sum_r a[2r] in[l-r], out[2l+1] = sum_r a[2r+1] in[l-r],
/// indices mod n. The mask is a compile-time constant of the scheme, as hand-written code has it.
template <class Table, class T>
void subdivide_once(const std::vector<std::array<T, 2>>& in, std::vector<std::array<T, 2>>& out) {
    constexpr int m = Table::support;
    constexpr int reach = m / 2;  // largest r with a tap
    const std::size_t n = in.size();
    out.resize(2 * n);
    auto weight = [](int j) { return static_cast<T>(static_cast<double>(Table::mask_numerators[j]) / static_cast<double>(Table::mask_denominator)); };
    auto step = [&](std::size_t l, auto index) {
        T ex = 0, ey = 0, ox = 0, oy = 0;
        for (int r = 0; 2 * r <= m; ++r) {
            const auto& p = in[index(l, r)];
            ex += weight(2 * r) * p[0];
            ey += weight(2 * r) * p[1];
            if (2 * r + 1 <= m) {
                ox += weight(2 * r + 1) * p[0];
                oy += weight(2 * r + 1) * p[1];
            }
        }
        out[2 * l] = {ex, ey};
        out[2 * l + 1] = {ox, oy};
    };
    auto wrapped = [n](std::size_t l, int r) { return (l + n * reach - static_cast<std::size_t>(r)) % n; };
    auto direct = [](std::size_t l, int r) { return l - static_cast<std::size_t>(r); };
    const std::size_t first_direct = n > static_cast<std::size_t>(reach) ? reach : n;
    for (std::size_t l = 0; l < first_direct; ++l) step(l, wrapped);
    for (std::size_t l = first_direct; l < n; ++l) step(l, direct);
}

/// Subdivides k times and returns the result: `points` itself for k = 0, else `a` or `b`, which
/// keep their capacity between calls.
template <class Table, class T>
const std::vector<std::array<T, 2>>& subdivide_times(const std::vector<std::array<T, 2>>& points, int k,
                                                     std::vector<std::array<T, 2>>& a,
                                                     std::vector<std::array<T, 2>>& b) {
    if (k == 0) return points;
    subdivide_once<Table>(points, a);
    for (int i = 1; i < k; ++i) {
        subdivide_once<Table>(a, b);
        a.swap(b);
    }
    return a;
}

}  // namespace submoments_bench
