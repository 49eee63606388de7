#pragma once
// The frame shared by the floating-point kernels: the closed curve is copied chunk by chunk
// into one stack buffer (x then y, structure of arrays, the wrap-around unrolled), so a facet
// reads its m points as plain array elements and L consecutive facets side by side as "lanes".
// Lanes have their own accumulators, so the compiler vectorises across facets without
// reassociating any sum (no fast-math); they are summed in a fixed order once per chunk.

#include <cstddef>
#include <type_traits>
#include <utility>

namespace submoments::detail {

inline constexpr int frame_chunk = 256;  // facets per chunk: the buffer stays in L1

/// Coordinates of one chunk: x[i] = frame[i], y[i] = frame[y_start + i], i < count + m - 1.
template <class C, int m>
struct chunk_frame {
    static constexpr int y_start = frame_chunk + m - 1;
    alignas(64) C data[2 * y_start];
};

/// Calls body(frame, count) for consecutive chunks of `count` facets each; `local(i)` gives the
/// point i (relative to the reference point), and indices wrap modulo n.
template <int m, class C, class Local, class Body>
void for_each_chunk(const Local& local, std::size_t n, Body&& body) {
    chunk_frame<C, m> frame;
    constexpr int ys = chunk_frame<C, m>::y_start;
    for (std::size_t start = 0; start < n; start += frame_chunk) {
        const std::size_t rest = n - start;
        const int count = static_cast<int>(rest < std::size_t(frame_chunk) ? rest : std::size_t(frame_chunk));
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
        body(frame.data, count);
    }
}

/// Calls f(std::integral_constant<int, i>{}) for i = 0 .. N-1: a loop unrolled by the language,
/// so that the loop around it is a single basic block the loop vectoriser accepts.
template <int N, class F, int... i>
[[gnu::always_inline]] inline void static_for_impl(F&& f, std::integer_sequence<int, i...>) {
    (f(std::integral_constant<int, i>{}), ...);
}
template <int N, class F>
[[gnu::always_inline]] inline void static_for(F&& f) {
    static_for_impl<N>(f, std::make_integer_sequence<int, N>{});
}

/// Sum of L lanes in a fixed pairwise order (L a power of two).
template <int L, class C>
inline C sum_lanes(const C (&a)[L]) {
    C v[L];
    for (int j = 0; j < L; ++j) v[j] = a[j];
    for (int width = L / 2; width >= 1; width /= 2)
        for (int j = 0; j < width; ++j) v[j] += v[j + width];
    return v[0];
}

}  // namespace submoments::detail
