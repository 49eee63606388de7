// SPDX-License-Identifier: MIT
#pragma once
// The moments through degree 3 of a small polygon (the linear scheme, n <= small_curve_max),
// in closed form edge by edge, as a physics engine's polygon mass computes them: one scalar
// pass over the points where they are, no frame, no chunk kernel. At n = 8 the chunk kernels'
// copy, calls and lane sums cost more than the edges' arithmetic itself.
//
// Green's theorem over the edge from (x0, y0) to (x1, y1), with c = x0 y1 - x1 y0, adds
//   M00: c / 2                 M10: c (x0 + x1) / 6             M01: c (y0 + y1) / 6
//   M20: c (x0^2 + x0 x1 + x1^2) / 12                           M02: the same in y
//   M11: c (2 x0 y0 + x0 y1 + x1 y0 + 2 x1 y1) / 24
//   M30: c (x0 + x1) (x0^2 + x1^2) / 20                         M03: the same in y
//   M21: c (x0^2 (3 y0 + y1) + 2 x0 x1 (y0 + y1) + x1^2 (y0 + 3 y1)) / 60, M12 the same in y,
// exactly the linear scheme's moments (the table's global form sums the same polynomials).

#include <cstddef>
#include <cstring>
#include <utility>

#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
#include "chunk_frame.hpp"
#include "dispatch.hpp"
#include "simd.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// A vector of the W values f(0) .. f(W - 1), made in registers (an initializer of all lanes),
/// not through memory: lanes stored one by one and loaded as a vector wait for the stores.
template <class V, class F, int... j>
SUBMOMENTS_KERNEL_INLINE void vector_of(V& out, const F& f, std::integer_sequence<int, j...>) {
    if constexpr (sizeof...(j) == 1) {
        out = f(0);
    } else {
        out = V{f(j)...};
    }
}

/// The closed form on W edges at a time, lane j the edge from point k + j to point k + j + 1
/// (the last one back to point 0), V a vector of W doubles (or a double), the vectors made from
/// the points where they are. Lanes past the last edge repeat the last point, and are masked
/// to zero before anything is added. The lanes are summed in a fixed order at the end.
template <int D, class V, class Local>
SUBMOMENTS_KERNEL_INLINE void polygon_edges(const Local& local, std::size_t n, double (&out)[moment_count(D)],
                                            double& area_magnitude) {
    static_assert(D >= 1 && D <= 3, "the closed form is written out through degree 3");
    constexpr int W = lanes_of<V>;
    const auto lanes = std::make_integer_sequence<int, W>{};  // 0 .. W - 1
    V m[moment_count(D)] = {};
    V magnitude{};
    for (std::size_t k = 0; k < n; k += W) {
        const auto start = [&](int j) SUBMOMENTS_INLINE_LAMBDA {
            const std::size_t i = k + static_cast<std::size_t>(j);
            return i < n ? i : n - 1;
        };
        const auto end = [&](int j) SUBMOMENTS_INLINE_LAMBDA {
            const std::size_t i = k + static_cast<std::size_t>(j) + 1;
            return i < n ? i : i == n ? 0 : n - 1;
        };
        V x0, y0, x1, y1;
        vector_of(x0, [&](int j) SUBMOMENTS_INLINE_LAMBDA { return local(start(j))[0]; }, lanes);
        vector_of(y0, [&](int j) SUBMOMENTS_INLINE_LAMBDA { return local(start(j))[1]; }, lanes);
        vector_of(x1, [&](int j) SUBMOMENTS_INLINE_LAMBDA { return local(end(j))[0]; }, lanes);
        vector_of(y1, [&](int j) SUBMOMENTS_INLINE_LAMBDA { return local(end(j))[1]; }, lanes);
        V a = x0 * y1;
        V b = x1 * y0;
        if constexpr (W > 1) {
            if (k + W > n) {  // the last, partial block
                using bits = decltype(V{} < V{});
                bits lane;
                vector_of(lane, [](int j) { return static_cast<long long>(j); }, lanes);
                const bits keep = lane < static_cast<long long>(n - k);
                bits ab;
                std::memcpy(&ab, &a, sizeof a);
                ab &= keep;
                std::memcpy(&a, &ab, sizeof a);
                std::memcpy(&ab, &b, sizeof b);
                ab &= keep;
                std::memcpy(&b, &ab, sizeof b);
            }
        }
        const V c = a - b;
        m[moment_index(0, 0)] += c;
        V abs_a, abs_b;
        absolute(abs_a, a);
        absolute(abs_b, b);
        magnitude += abs_a + abs_b;
        const V sx = x0 + x1;
        const V sy = y0 + y1;
        m[moment_index(1, 0)] += c * sx;
        m[moment_index(0, 1)] += c * sy;
        if constexpr (D >= 2) {
            m[moment_index(2, 0)] += c * (x0 * sx + x1 * x1);
            m[moment_index(0, 2)] += c * (y0 * sy + y1 * y1);
            m[moment_index(1, 1)] += c * (x0 * (y0 + sy) + x1 * (sy + y1));
        }
        if constexpr (D >= 3) {
            m[moment_index(3, 0)] += c * (sx * (x0 * x0 + x1 * x1));
            m[moment_index(0, 3)] += c * (sy * (y0 * y0 + y1 * y1));
            m[moment_index(2, 1)] += c * (x0 * x0 * (y0 + y0 + sy) + 2 * x0 * x1 * sy + x1 * x1 * (sy + y1 + y1));
            m[moment_index(1, 2)] += c * (y0 * y0 * (x0 + x0 + sx) + 2 * y0 * y1 * sx + y1 * y1 * (sx + x1 + x1));
        }
    }
    constexpr double divisor[] = {2, 6, 6, 12, 24, 12, 20, 60, 60, 20};  // in the order of moment_index
    const auto lanes_sum = [](const V& v) SUBMOMENTS_INLINE_LAMBDA {
        alignas(64) double values[W];
        store(v, values);
        return sum_lanes<W>(values);
    };
    unrolled<moment_count(D)>([&](auto mu) SUBMOMENTS_INLINE_LAMBDA { out[mu] += lanes_sum(m[mu]) / divisor[mu]; });
    area_magnitude += lanes_sum(magnitude) / 2;
}

#if SUBMOMENTS_X86_DISPATCH
template <int D, class Local>
[[gnu::target("avx2,fma")]] void polygon_edges_avx2(const Local& local, std::size_t n,
                                                     double (&out)[moment_count(D)], double& area_magnitude) {
    polygon_edges<D, vec4d>(local, n, out, area_magnitude);
}
#endif

/// Adds M_{p,q}, p + q <= D (1 <= D <= 3), of the closed polygon of the n >= 1 points local(i)
/// (relative to a point near the curve) to `out`, and to `area_magnitude` the sum of the
/// magnitudes of M_{0,0}'s products as the linear table has them, |x_k y_{k+1}| / 2 +
/// |x_{k+1} y_k| / 2. M_{0,0} is summed alike for every D, so that moments<linear, 1> and
/// moments<linear, 3> have the same area. A NaN or infinite coordinate makes M_{0,0} and the
/// magnitude NaN or infinite. AVX2 where the CPU has it (AVX-512's eight lanes would be mostly
/// padding at these sizes), else the baseline's vectors.
template <int D, class Local>
void small_polygon_moments(const Local& local, std::size_t n, double (&out)[moment_count(D)],
                           double& area_magnitude) {
#if SUBMOMENTS_X86_DISPATCH
    if (detected_isa() >= isa::avx2) return polygon_edges_avx2<D>(local, n, out, area_magnitude);
#endif
#if SUBMOMENTS_VECTOR_EXTENSION
    polygon_edges<D, vec2d>(local, n, out, area_magnitude);
#else
    polygon_edges<D, double>(local, n, out, area_magnitude);
#endif
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
