// SPDX-License-Identifier: MIT
#pragma once
// Writing the gradients of a block of W consecutive control points, held as one vector per
// moment and coordinate (lane j: point j), into point_gradient's arrays. For double, when the
// compiler has vector shuffles, the vectors are transposed in registers and each point's values
// are written as whole vectors: one store per W values instead of one per value.

#include <cstddef>
#include <cstring>
#include <type_traits>

#include "../numeric/moment_index.hpp"
#include "../kernels/simd.hpp"

#if defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)
#define SUBMOMENTS_VECTOR_SHUFFLE 1
#endif
#endif
#ifndef SUBMOMENTS_VECTOR_SHUFFLE
#define SUBMOMENTS_VECTOR_SHUFFLE 0
#endif

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// Whether W points' values can be written as one array of doubles: Point is dx[count] then
/// dy[count] of double, nothing between, nothing after (point_gradient<double, D>).
template <class Point, class T, int count>
inline constexpr bool flat_point_gradient = std::is_same_v<T, double> && std::is_standard_layout_v<Point> &&
                                            std::is_trivially_copyable_v<Point> &&
                                            sizeof(Point) == 2 * count * sizeof(double) &&
                                            offsetof(Point, dy) == count * sizeof(double);

#if SUBMOMENTS_VECTOR_SHUFFLE
/// Rows r0 .. r0 + W - 1 of the W points, transposed: point j's W values are stored at
/// out + j * R + r0.
template <int R, int r0, class V>
SUBMOMENTS_KERNEL_INLINE void store_transposed(const V* row, unsigned char* out) {
    constexpr int W = lanes_of<V>;
    const auto at = [&](int j) SUBMOMENTS_INLINE_LAMBDA {
        return out + (static_cast<std::size_t>(j) * R + static_cast<std::size_t>(r0)) * sizeof(double);
    };
    if constexpr (W == 4) {
        const V& a = row[r0];
        const V& b = row[r0 + 1];
        const V& c = row[r0 + 2];
        const V& d = row[r0 + 3];
        const V ab_even = __builtin_shufflevector(a, b, 0, 4, 2, 6);
        const V ab_odd = __builtin_shufflevector(a, b, 1, 5, 3, 7);
        const V cd_even = __builtin_shufflevector(c, d, 0, 4, 2, 6);
        const V cd_odd = __builtin_shufflevector(c, d, 1, 5, 3, 7);
        const V p0 = __builtin_shufflevector(ab_even, cd_even, 0, 1, 4, 5);
        const V p1 = __builtin_shufflevector(ab_odd, cd_odd, 0, 1, 4, 5);
        const V p2 = __builtin_shufflevector(ab_even, cd_even, 2, 3, 6, 7);
        const V p3 = __builtin_shufflevector(ab_odd, cd_odd, 2, 3, 6, 7);
        std::memcpy(at(0), &p0, sizeof(V));
        std::memcpy(at(1), &p1, sizeof(V));
        std::memcpy(at(2), &p2, sizeof(V));
        std::memcpy(at(3), &p3, sizeof(V));
    } else {
        const V p0 = __builtin_shufflevector(row[r0], row[r0 + 1], 0, 2);
        const V p1 = __builtin_shufflevector(row[r0], row[r0 + 1], 1, 3);
        std::memcpy(at(0), &p0, sizeof(V));
        std::memcpy(at(1), &p1, sizeof(V));
    }
}
#endif

/// out[j].dx[mu] = row[mu] in lane j and out[j].dy[mu] = row[count + mu] in lane j, for the
/// first `points` (<= W) lanes.
template <int D, class V, class T, class Point>
SUBMOMENTS_KERNEL_INLINE void store_points(const V* row, Point* out, int points) {
    constexpr int W = lanes_of<V>;
    constexpr int count = moment_count(D);
    constexpr int R = 2 * count;
#if SUBMOMENTS_VECTOR_SHUFFLE
    // Groups of W rows; the last one overlaps the one before when W does not divide R.
    if constexpr (flat_point_gradient<Point, T, count> && (W == 2 || W == 4) && R >= W) {
        if (points == W) {
            unsigned char* const bytes = reinterpret_cast<unsigned char*>(out);
            unrolled<(R + W - 1) / W>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
                constexpr int r0 = (decltype(k)::value + 1) * W <= R ? decltype(k)::value * W : R - W;
                store_transposed<R, r0>(row, bytes);
            });
            return;
        }
    }
#endif
    alignas(64) double lanes[R][W];
    for (int r = 0; r < R; ++r) store(row[r], lanes[r]);
    for (int j = 0; j < points; ++j)
        for (int mu = 0; mu < count; ++mu) {
            out[j].dx[mu] = static_cast<T>(lanes[mu][j]);
            out[j].dy[mu] = static_cast<T>(lanes[count + mu][j]);
        }
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
