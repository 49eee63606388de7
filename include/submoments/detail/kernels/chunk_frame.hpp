// SPDX-License-Identifier: MIT
#pragma once
// The frame shared by the floating-point kernels: the closed curve is copied chunk by chunk
// into one stack buffer (x then y, structure of arrays, the wrap-around unrolled), so a facet
// reads its m points as plain array elements, and a block of consecutive facets reads each of
// them as one vector load. Past the chunk's points the buffer holds zeros, so that the last,
// partial block reads finite values (its extra lanes are discarded).

#include <cstddef>

#include "simd.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

inline constexpr int frame_chunk = 256;  // facets per chunk: the buffer stays in L1

/// The length of the chunk of at most `chunk` items that starts at `start` of n.
inline int chunk_length(std::size_t n, std::size_t start, int chunk = frame_chunk) {
    const std::size_t rest = n - start;
    return rest < static_cast<std::size_t>(chunk) ? static_cast<int>(rest) : chunk;
}
inline constexpr int frame_block_max = 8;  // the widest block of facets a kernel reads at once

/// Coordinates of one chunk: x[i] = data[i], y[i] = data[y_start + i], i < count + m - 1.
template <int m>
struct chunk_frame {
    static constexpr int y_start = frame_chunk + m - 1 + frame_block_max;
    alignas(64) double data[2 * y_start];
};

/// How much of a last, partial chunk's frame is zeroed after its points: all of it, or only
/// what the moment kernels' partial block reads (frame_block_max - 1 past the last point). At
/// n = 8 the whole buffer, 2 x 264 doubles, took 85 ns of a 290 ns mass_properties.
enum class frame_zeros { whole, block };

/// Copies the points start .. start + count + m - 2 (indices wrap modulo n) of `local(i)`
/// (relative to the reference point) into the frame, zeros after them.
template <int m, class Local>
SUBMOMENTS_KERNEL_INLINE void fill_frame(chunk_frame<m>& frame, const Local& local, std::size_t n,
                                              std::size_t start, int count, frame_zeros zeros = frame_zeros::whole) {
    constexpr int ys = chunk_frame<m>::y_start;
    const int size = count + m - 1;
    if (start + static_cast<std::size_t>(size) <= n) {  // no wrap-around: a plain loop
        for (int j = 0; j < size; ++j) {
            const auto p = local(start + static_cast<std::size_t>(j));
            frame.data[j] = p[0];
            frame.data[ys + j] = p[1];
        }
    } else {
        std::size_t i = start;
        for (int j = 0; j < size; ++j) {
            const auto p = local(i);
            frame.data[j] = p[0];
            frame.data[ys + j] = p[1];
            if (++i == n) i = 0;
        }
    }
    if (count < frame_chunk) {  // the last chunk: its partial block reads the padding
        const int end = zeros == frame_zeros::whole ? ys : size + frame_block_max;
        for (int j = size; j < end; ++j) frame.data[j] = frame.data[ys + j] = 0;
    }
}

/// fill_frame of a whole curve of n <= frame_chunk points: the points in order, then the m - 1
/// that wrap around (more than once when n < m - 1), then what a partial block reads.
template <int m, class Local>
SUBMOMENTS_KERNEL_INLINE void fill_small_frame(chunk_frame<m>& frame, const Local& local, int n) {
    constexpr int ys = chunk_frame<m>::y_start;
    for (int j = 0; j < n; ++j) {
        const auto p = local(static_cast<std::size_t>(j));
        frame.data[j] = p[0];
        frame.data[ys + j] = p[1];
    }
    for (int j = n; j < n + m - 1; ++j) {  // copies of the first points: no index wraps twice
        frame.data[j] = frame.data[j - n];
        frame.data[ys + j] = frame.data[ys + j - n];
    }
    for (int j = n + m - 1; j < n + m - 1 + frame_block_max; ++j) frame.data[j] = frame.data[ys + j] = 0;
}

/// Whether the first `size` x and y of the frame are finite: v - v is 0 for finite v and NaN
/// otherwise, summed in W lanes (a single running sum would be a chain of dependent adds).
template <class V, int m>
SUBMOMENTS_KERNEL_INLINE bool frame_finite(const chunk_frame<m>& frame, int size) {
    constexpr int W = lanes_of<V>;
    constexpr int ys = chunk_frame<m>::y_start;
    V probe{};
    int j = 0;
    for (; j + W <= size; j += W) {
        V x;
        V y;
        load(x, frame.data + j);
        load(y, frame.data + ys + j);
        probe += (x - x) + (y - y);
    }
    double tail = 0;
    for (; j < size; ++j) tail += (frame.data[j] - frame.data[j]) + (frame.data[ys + j] - frame.data[ys + j]);
    double lanes[W];
    store(probe, lanes);
    for (int k = 0; k < W; ++k) tail += lanes[k];
    return tail == 0;
}

/// Sum of L values in a fixed pairwise order (L a power of two).
template <int L>
SUBMOMENTS_KERNEL_INLINE double sum_lanes(const double (&a)[L]) {
    double v[L];
    for (int j = 0; j < L; ++j) v[j] = a[j];
    for (int width = L / 2; width >= 1; width /= 2)
        for (int j = 0; j < width; ++j) v[j] += v[j + width];
    return v[0];
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
