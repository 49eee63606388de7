// SPDX-License-Identifier: MIT
#pragma once
// The last steps of the vector gradients: the rows of the kernels (table_gradient.hpp,
// quadrature_gradient.hpp) shifted from the reference point to the origin and written as
// point_gradient's arrays, chunk by chunk.

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <utility>
#include <vector>

#include "../kernels/chunk_frame.hpp"
#include "../kernels/dispatch.hpp"
#include "../numeric/moment_index.hpp"
#include "quadrature_gradient.hpp"
#include "../numeric/moment_shift.hpp"
#include "../kernels/simd.hpp"
#include "table_gradient.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// The terms of moment_shift<D> that are not zero for every r but the moment's own, in the order
/// apply() sums them (for each moment mu, the lower moments nu it depends on, the highest power
/// of r last).
template <int D>
struct shift_terms {
    static constexpr int size() {
        int n = 0;
        for (int d = 0; d <= D; ++d)
            for (int q = 0; q <= d; ++q) n += (d - q + 1) * (q + 1) - 1;
        return n;
    }
    int mu[size() > 0 ? size() : 1] = {};
    int nu[size() > 0 ? size() : 1] = {};

    constexpr shift_terms() {
        int t = 0;
        for (int d = 0; d <= D; ++d)
            for (int q = 0; q <= d; ++q) {
                const int p = d - q;
                for (int i = p; i >= 0; --i)
                    for (int j = q; j >= 0; --j) {
                        if (i == p && j == q) continue;  // the moment itself, weight 1
                        mu[t] = moment_index(p, q);
                        nu[t] = moment_index(i, j);
                        ++t;
                    }
            }
    }
};

template <int D>
inline constexpr shift_terms<D> shift_terms_of{};

/// sum[mu] += weight(mu, nu) * row nu at k, for the shift's terms e...
template <int D, class V, int... e>
SUBMOMENTS_KERNEL_INLINE void add_shift_terms(const double* const* row, std::size_t k,
                                              const moment_shift<D, double>& shift, V* sum,
                                              std::integer_sequence<int, e...>) {
    constexpr const shift_terms<D>& terms = shift_terms_of<D>;
    const auto add = [&](int mu, int nu) SUBMOMENTS_INLINE_LAMBDA {
        V v;
        load(v, row[nu] + k);
        sum[mu] += shift.weight[mu][nu] * v;
    };
    (add(terms.mu[e], terms.nu[e]), ...);
}

/// sum[mu] = row mu at k, for every moment (a pack, so that sum[...] can be registers).
template <class V, int... mu>
SUBMOMENTS_KERNEL_INLINE void load_rows(const double* const* row, std::size_t k, V* sum,
                                        std::integer_sequence<int, mu...>) {
    (load(sum[mu], row[mu] + k), ...);
}

/// out[mu] = sum[mu], and probe += the sum of sum[mu] - sum[mu] (NaN for a value that is not
/// finite): one add to the probe per call, not one per moment in a chain through the loop.
template <int W, class V, int... mu>
SUBMOMENTS_KERNEL_INLINE void store_rows(const V* sum, double (*out)[W], V& probe, std::integer_sequence<int, mu...>) {
    probe += (... + (sum[mu] - sum[mu]));
    (store(sum[mu], out[mu]), ...);
}

/// out[k].dx[mu] and out[k].dy[mu] (arrays of T), k < n, from rows of `stride` doubles (row
/// axis * moment_count(D) + mu, as gradient_scheme writes them), shifted from the reference
/// point to the origin (`shift`), W points at a time. False when one is not finite in double.
template <int D, class V, class T, class Point>
SUBMOMENTS_KERNEL_INLINE bool finish_rows(const double* rows, std::size_t stride, std::size_t n,
                                          const moment_shift<D, double>& shift, Point* out) {
    constexpr int W = lanes_of<V>;
    constexpr int count = moment_count(D);
    V probe{};  // v - v is 0 for finite v, NaN otherwise
    alignas(64) double shifted[2][count][W];
    const double* row[2][count];
    for (int axis = 0; axis < 2; ++axis)
        for (int mu = 0; mu < count; ++mu) row[axis][mu] = rows + static_cast<std::size_t>(axis * count + mu) * stride;
    std::size_t k = 0;
    for (; k + W <= n; k += W) {
        for (int axis = 0; axis < 2; ++axis) {
            V sum[count];
            load_rows(row[axis], k, sum, std::make_integer_sequence<int, count>{});
            add_shift_terms<D>(row[axis], k, shift, sum, std::make_integer_sequence<int, shift_terms<D>::size()>{});
            store_rows<W>(sum, shifted[axis], probe, std::make_integer_sequence<int, count>{});
        }
        for (int j = 0; j < W; ++j)
            for (int mu = 0; mu < count; ++mu) {
                out[k + j].dx[mu] = static_cast<T>(shifted[0][mu][j]);
                out[k + j].dy[mu] = static_cast<T>(shifted[1][mu][j]);
            }
    }
    double tail = 0;
    for (; k < n; ++k) {
        for (int axis = 0; axis < 2; ++axis) {
            double local[count];
            double moved[count];
            for (int mu = 0; mu < count; ++mu) local[mu] = row[axis][mu][k];
            shift.apply(local, moved);
            for (int mu = 0; mu < count; ++mu) {
                tail += moved[mu] - moved[mu];
                (axis == 0 ? out[k].dx : out[k].dy)[mu] = static_cast<T>(moved[mu]);
            }
        }
    }
    double lanes[W];
    store(probe, lanes);
    for (int j = 0; j < W; ++j) tail += lanes[j];
    return tail == 0;
}

template <int D, class T, class Point>
bool finish_rows_baseline(const double* rows, std::size_t stride, std::size_t n, const moment_shift<D, double>& shift,
                          Point* out) {
    return finish_rows<D, baseline_vector, T>(rows, stride, n, shift, out);
}

#if SUBMOMENTS_X86_DISPATCH
template <int D, class T, class Point>
[[gnu::target("avx2,fma")]] bool finish_rows_avx2(const double* rows, std::size_t stride, std::size_t n,
                                                  const moment_shift<D, double>& shift, Point* out) {
    return finish_rows<D, vec4d, T>(rows, stride, n, shift, out);
}
#endif

/// finish_rows for the widest instruction set the CPU has (AVX2 also where there is AVX-512:
/// the pass is bound by memory).
template <int D, class T, class Point>
bool gradient_rows_to_points(const double* rows, std::size_t stride, std::size_t n,
                             const moment_shift<D, double>& shift, Point* out) {
#if SUBMOMENTS_X86_DISPATCH
    if (detected_isa() >= isa::avx2) return finish_rows_avx2<D, T>(rows, stride, n, shift, out);
#endif
    return finish_rows_baseline<D, T>(rows, stride, n, shift, out);
}

/// The rows of one chunk's points in gradient_points: count + m - 1 of them at most.
template <int m>
inline constexpr std::size_t chunk_row_stride = frame_chunk + m - 1;

/// The derivatives of the raw moments of degree <= D of the n >= m - 1 points local(i)
/// (indices wrap), shifted to the origin (`shift`), into out[0 .. n) (see finish_rows). Each
/// chunk adds to rows of its own points (`scratch` holds them), and the points it completes are
/// finished at once, while the rows are in the cache: rows of all n points, finished in a pass
/// of their own, went out to memory and back for large n. The last m - 1 rows of a chunk are
/// carried to the next one; the first chunk's first m - 1 wait for the last chunk, whose
/// facets reach them around the curve. False when a value is not finite.
template <class Scheme, int D, class T, class Local, class Point>
bool gradient_points(const Local& local, std::size_t n, const moment_shift<D, double>& shift, Point* out,
                     std::vector<double>& scratch, isa level = detected_isa()) {
    constexpr int m = Scheme::support;
    constexpr int rows = 2 * moment_count(D);
    constexpr std::size_t stride = chunk_row_stride<m>;
    constexpr int carried = m - 1;
    assert(n >= static_cast<std::size_t>(carried));
    if (level > detected_isa()) level = isa::baseline;
    if (scratch.size() < rows * (stride + carried)) scratch.resize(rows * (stride + carried));
    double* const row = scratch.data();
    double* const head = row + rows * stride;  // the first chunk's first m - 1 points, rows of m - 1
    std::fill(row, row + rows * stride, 0.0);
    chunk_frame<m> frame;
    for (std::size_t start = 0; start < n; start += frame_chunk) {
        const int count = chunk_length(n, start);
        fill_frame(frame, local, n, start, count);
        if (!frame_finite<baseline_vector>(frame, count + m - 1)) return false;
        // Rows of stride doubles from the chunk's first point: the kernels never wrap them.
        const gradient_target target{row, stride, 0, moment_count(D)};
        gradient_jobs<Scheme>(frame, count, target, level, std::make_integer_sequence<int, D + 1>{});
        const int finished_from = start == 0 ? carried : 0;
        if (start == 0)
            for (int r = 0; r < rows; ++r) std::copy(row + r * stride, row + r * stride + carried, head + r * carried);
        if (count > finished_from &&
            !gradient_rows_to_points<D, T>(row + finished_from, stride, static_cast<std::size_t>(count - finished_from),
                                           shift, out + start + static_cast<std::size_t>(finished_from)))
            return false;
        const bool last = start + static_cast<std::size_t>(count) == n;
        for (int r = 0; r < rows; ++r) {
            double* const chunk_row = row + r * stride;
            if (last) {
                for (int j = 0; j < carried; ++j) head[r * carried + j] += chunk_row[count + j];
            } else {
                std::copy(chunk_row + count, chunk_row + count + carried, chunk_row);
                std::fill(chunk_row + carried, chunk_row + count + carried, 0.0);
            }
        }
    }
    return gradient_rows_to_points<D, T>(head, carried, carried, shift, out);
}

/// gradient_points for a B-spline scheme, by quadrature (quadrature_gradient.hpp), any n >= 1:
/// each chunk of the points reads the facets that reach it, the m - 1 before it as well, so the
/// derivatives need no rows beyond the chunk's and no carrying around the curve. `scratch`
/// holds the chunk's rows and the facets' sums.
template <int m, int D, class T, class Local, class Point>
bool quadrature_gradient_points(const Local& local, std::size_t n, const moment_shift<D, double>& shift, Point* out,
                                std::vector<double>& scratch, isa level = detected_isa()) {
    if (level > detected_isa()) level = isa::baseline;
    constexpr std::size_t rows_size = 2 * moment_count(D) * quadrature_chunk;
    if (scratch.size() < rows_size + quadrature_sums_size<m, D>) scratch.resize(rows_size + quadrature_sums_size<m, D>);
    double* const rows = scratch.data();
    chunk_frame<m> frame;
    const std::size_t back = static_cast<std::size_t>(m - 1) % n;  // the facets before the first point
    for (std::size_t start = 0; start < n; start += quadrature_chunk) {
        const int points = chunk_length(n, start, quadrature_chunk);
        const int facets = points + m - 1;
        fill_frame(frame, local, n, start >= back ? start - back : start + n - back, facets);
        if (!frame_finite<baseline_vector>(frame, facets + m - 1)) return false;
        quadrature_gradient_job<m, D>(frame, points, rows, rows + rows_size, level);
        if (!gradient_rows_to_points<D, T>(rows, quadrature_chunk, static_cast<std::size_t>(points), shift, out + start))
            return false;
    }
    return true;
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
