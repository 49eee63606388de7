// SPDX-License-Identifier: MIT
#pragma once
// The gradients of a generated tag's moments, on the table kernel's program (kernels/table_kernel.hpp):
// the same frame, blocks of W facets and groups, run backwards. A group adds
//   P * S,  P = f_0 * .. * f_d (its prefix factors),  S = sum_j c_j * y[e0 + j] (its leaves)
// to each facet, so its derivatives are c_j * P in the leaf y[e0 + j] and S times the product
// of the other prefix factors in f_i. Per block they are summed into one vector per factor
// position (x or y, offset 0 .. m-1: lane f holds facet f's part); the leaves' sums have
// constant positions and stay in registers as the leaves do, and so do the first three prefix
// factors' over each stretch of groups that shares them. The sums of a few blocks are
// stored, then added to the rows of the control points they belong to (facet + offset), one
// position at a time: adding each block's vectors to the rows directly would make every block
// read what it has just stored at an address a few doubles away, which processors do not
// forward. As in the forward kernel, nothing is reassociated across lanes.

#include <cstddef>
#include <cstdint>
#include <utility>

#include "../kernels/chunk_frame.hpp"
#include "../kernels/contract.hpp"
#include "../kernels/dispatch.hpp"
#include "../numeric/moment_index.hpp"
#include "../kernels/simd.hpp"
#include "../kernels/table_kernel.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// Where a block's derivatives are summed: position s < m is x at offset s, m + s is y at
/// offset s, each one vector (lane f: facet f's part) at at + s * stride.
struct block_positions {
    double* at;
    int stride;

    template <class V>
    SUBMOMENTS_KERNEL_INLINE void add(int s, const V& v) const {
        double* p = at + s * stride;
        V sum;
        load(sum, p);
        sum += v;
        store(sum, p);
    }
};

/// leaf[e0 + j] += c[j] * product, the derivatives in a group's leaves.
template <int e0, class V, int... j>
SUBMOMENTS_KERNEL_INLINE void add_leaf_derivatives(const double* c, const V& product, V* leaf,
                                                   std::integer_sequence<int, j...>) {
    ((leaf[e0 + j] += c[j] * product), ...);
}

/// Degrees whose programs have at most this many groups run each group as its own code, its
/// factors' indices and the stretches of shared factors constants (no index loaded, no
/// comparison per group); larger programs keep the loop over groups, which compiles in far
/// less time.
inline constexpr std::size_t gradient_unrolled_groups = 160;

/// The derivatives of the groups of run key(mu, e0, leaves) of one block.
template <class Table, int D, int mu, int e0, int leaves, class V>
SUBMOMENTS_KERNEL_INLINE void gradient_run(const double* frame, const V* y, V* leaf, const block_positions& g) {
    using program_type = table_program::program<Table, D>;
    const auto& program = table_program::program_data<Table, D>;
    constexpr int m = Table::support;
    constexpr int y_start = program_type::y_start;
    constexpr int d = moment_degree(mu);
    constexpr int key = program_type::key(mu, e0, leaves);
    constexpr std::size_t begin = program.begin[key];
    constexpr std::size_t end = program.begin[key + 1];
    if constexpr (end > begin) {
        const double* const coefficients = program.coefficient + program.coefficient_begin[key];
        // Named vectors, not arrays indexed in loops: the compilers would keep such arrays in
        // memory (see kernels/table_kernel.hpp).
        static_assert(d <= 3, "the prefix of a degree-3 moment has four factors");
        const auto position = [](int at) SUBMOMENTS_INLINE_LAMBDA { return at < y_start ? at : at - y_start + m; };
        // The table is sorted by offsets, so a run's groups come in stretches with the same
        // first factor, and shorter ones with the same second and third: their derivatives are
        // summed in registers and added to their positions once per stretch.
        V first_sum{};
        V second_sum{};
        V third_sum{};
        const auto group = [&](const std::uint16_t* at, const double* coefficient) SUBMOMENTS_INLINE_LAMBDA {
            V f0;
            V f1{};
            V f2{};
            V f3{};
            load(f0, frame + at[0]);
            if constexpr (d >= 1) load(f1, frame + at[1]);
            if constexpr (d >= 2) load(f2, frame + at[2]);
            if constexpr (d >= 3) load(f3, frame + at[3]);
            const V b1 = f0 * f1;  // the products of the first factors
            const V b2 = b1 * f2;
            V product = f0;
            if constexpr (d == 1) product = b1;
            if constexpr (d == 2) product = b2;
            if constexpr (d == 3) product = b2 * f3;
            V sum{};
            V unused{};
            sum_leaves<e0, false>(coefficient, y, y, sum, unused, std::make_integer_sequence<int, leaves>{});
            add_leaf_derivatives<e0>(coefficient, product, leaf, std::make_integer_sequence<int, leaves>{});
            // The prefix factors, last first: `after` is the sum times the factors after them.
            if constexpr (d == 0) {
                first_sum += sum;
            } else if constexpr (d == 1) {
                second_sum += sum * f0;
                first_sum += sum * f1;
            } else if constexpr (d == 2) {
                third_sum += sum * b1;
                const V after = sum * f2;
                second_sum += after * f0;
                first_sum += after * f1;
            } else {
                g.add(position(at[3]), V(sum * b2));
                V after = sum * f3;
                third_sum += after * b1;
                after *= f2;
                second_sum += after * f0;
                first_sum += after * f1;
            }
        };
        // Adds the sum of factor i (an integral_constant) to its position `at` and clears it.
        const auto flush = [&](auto i, int at) SUBMOMENTS_INLINE_LAMBDA {
            constexpr int factor = decltype(i)::value;
            if constexpr (factor == 0) {
                g.add(position(at), first_sum);
                first_sum = V{};
            } else if constexpr (factor == 1) {
                g.add(position(at), second_sum);
                second_sum = V{};
            } else {
                g.add(position(at), third_sum);
                third_sum = V{};
            }
        };
        constexpr int held = d < 2 ? d + 1 : 3;  // the factors summed in registers
        if constexpr (program_type::groups <= gradient_unrolled_groups) {
            unrolled<static_cast<int>(end - begin)>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
                constexpr std::size_t at = begin + decltype(k)::value;
                if constexpr (at > begin) {
                    unrolled<held>([&](auto i) SUBMOMENTS_INLINE_LAMBDA {
                        constexpr int factor = decltype(i)::value;
                        constexpr int before = program.prefix_of[at - 1].factor[factor];
                        if constexpr (program.prefix_of[at].factor[factor] != before) flush(i, before);
                    });
                }
                group(program.prefix_of[at].factor, coefficients + (at - begin) * leaves);
            });
        } else {
            int first_at = program.prefix_of[begin].factor[0];
            int second_at = program.prefix_of[begin].factor[held > 1 ? 1 : 0];
            int third_at = program.prefix_of[begin].factor[held > 2 ? 2 : 0];
            const double* coefficient = coefficients;
            for (std::size_t at = begin; at < end; ++at, coefficient += leaves) {
                const std::uint16_t* factor = program.prefix_of[at].factor;
                if (factor[0] != first_at) {
                    g.add(position(first_at), first_sum);
                    first_sum = V{};
                    first_at = factor[0];
                }
                if constexpr (held > 1) {
                    if (factor[1] != second_at) {
                        g.add(position(second_at), second_sum);
                        second_sum = V{};
                        second_at = factor[1];
                    }
                }
                if constexpr (held > 2) {
                    if (factor[2] != third_at) {
                        g.add(position(third_at), third_sum);
                        third_sum = V{};
                        third_at = factor[2];
                    }
                }
                group(factor, coefficient);
            }
        }
        unrolled<held>([&](auto i) SUBMOMENTS_INLINE_LAMBDA { flush(i, program.prefix_of[end - 1].factor[i]); });
    }
}

template <class Table, int D, int mu, int e0, class V, int... c>
SUBMOMENTS_KERNEL_INLINE void gradient_runs(const double* frame, const V* y, V* leaf, const block_positions& g,
                                            std::integer_sequence<int, c...>) {
    (gradient_run<Table, D, mu, e0, c + 1>(frame, y, leaf, g), ...);
}

template <class Table, int D, int mu, class V, int... e0>
SUBMOMENTS_KERNEL_INLINE void gradient_all_runs(const double* frame, const V* y, V* leaf, const block_positions& g,
                                                std::integer_sequence<int, e0...>) {
    constexpr int m = Table::support;
    (gradient_runs<Table, D, mu, e0>(frame, y, leaf, g, std::make_integer_sequence<int, m - e0>{}), ...);
}

/// The derivatives of moment mu (of degree D) for the block at `frame`, into `g`.
template <class Table, int D, int mu, class V>
SUBMOMENTS_KERNEL_INLINE void gradient_block(const double* frame, const block_positions& g) {
    constexpr int m = Table::support;
    V y[m];
    V leaf[m];
    load_leaves<V, table_program::program<Table, D>::y_start>(frame, y, std::make_integer_sequence<int, m>{});
    const V zero{};
    for (int e = 0; e < m; ++e) leaf[e] = zero;
    for (int s = 0; s < m; ++s) store(zero, g.at + s * g.stride);
    for (int e = 0; e < m; ++e) store(leaf[e], g.at + (m + e) * g.stride);
    gradient_all_runs<Table, D, mu>(frame, y, leaf, g, std::make_integer_sequence<int, m>{});
    for (int e = 0; e < m; ++e) g.add(m + e, leaf[e]);
}

/// Where a chunk's derivatives go: rows of n doubles, dM_mu/dx of point k at
/// grad[mu * n + k] and dM_mu/dy at grad[(moments + mu) * n + k]; the chunk's facets start at
/// point `start`.
struct gradient_target {
    double* grad;
    std::size_t n;
    std::size_t start;
    int moments;
};

inline constexpr int gradient_blocks_stored = 64;  // facets whose block sums are stored at once

/// row[(first + j) mod n] += sums[j], j < count: vectors of V unless it wraps.
template <class V>
SUBMOMENTS_KERNEL_INLINE void add_to_row(double* row, std::size_t n, std::size_t first, const double* sums,
                                         int count) {
    constexpr int W = lanes_of<V>;
    if (first + static_cast<std::size_t>(count) <= n) {
        double* into = row + first;
        int j = 0;
        for (; j + W <= count; j += W) {
            V a;
            V b;
            load(a, into + j);
            load(b, sums + j);
            a += b;
            store(a, into + j);
        }
        for (; j < count; ++j) into[j] += sums[j];
    } else {
        std::size_t k = first % n;
        for (int j = 0; j < count; ++j) {
            row[k] += sums[j];
            if (++k == n) k = 0;
        }
    }
}

/// Adds the derivatives of moment mu (of degree D) over the chunk's `count` facets.
template <class Table, int D, int mu, class V>
SUBMOMENTS_KERNEL_INLINE void gradient_moment(const double* frame, int count, const gradient_target& target) {
    constexpr int m = Table::support;
    constexpr int W = lanes_of<V>;
    constexpr int stored = gradient_blocks_stored;
    static_assert(stored % W == 0 && frame_chunk % stored == 0, "whole blocks in each stored part");
    alignas(64) double sums[2 * m][stored];
    double* const row_x = target.grad + static_cast<std::size_t>(mu) * target.n;
    double* const row_y = target.grad + static_cast<std::size_t>(target.moments + mu) * target.n;
    for (int first = 0; first < count; first += stored) {
        const int facets = count - first < stored ? count - first : stored;
        // The last block may run past the chunk's facets: its extra lanes are never read.
        for (int f = 0; f < facets; f += W)
            gradient_block<Table, D, mu, V>(frame + first + f, block_positions{&sums[0][f], stored});
        for (int s = 0; s < 2 * m; ++s)
            add_to_row<V>(s < m ? row_x : row_y, target.n,
                       target.start + static_cast<std::size_t>(first + (s < m ? s : s - m)), sums[s], facets);
    }
}

template <class Table, int d, class V, int... q>
SUBMOMENTS_KERNEL_INLINE void gradient_degree(const double* frame, int count, const gradient_target& target,
                                              std::integer_sequence<int, q...>) {
    (gradient_moment<Table, d, table_program::first_moment(d) + q, V>(frame, count, target), ...);
}

// One kernel per scheme, degree and instruction set, as for the moments (kernels/contract.hpp).
template <class Scheme, int d>
[[gnu::noinline]] void gradient_job_baseline(const chunk_frame<Scheme::support>& frame, int count,
                                             const gradient_target& target) {
    gradient_degree<Scheme, d, baseline_vector>(frame.data, count, target, std::make_integer_sequence<int, d + 1>{});
}

#if SUBMOMENTS_X86_DISPATCH
template <class Scheme, int d>
[[gnu::target("avx2,fma"), gnu::noinline]] void gradient_job_avx2(const chunk_frame<Scheme::support>& frame,
                                                                  int count, const gradient_target& target) {
    gradient_degree<Scheme, d, vec4d>(frame.data, count, target, std::make_integer_sequence<int, d + 1>{});
}

template <class Scheme, int d>
[[gnu::target("avx512f,avx512dq,avx2,fma"), gnu::noinline]] void gradient_job_avx512(
    const chunk_frame<Scheme::support>& frame, int count, const gradient_target& target) {
    gradient_degree<Scheme, d, vec8d>(frame.data, count, target, std::make_integer_sequence<int, d + 1>{});
}
#endif

template <class Scheme, int d>
void gradient_job(const chunk_frame<Scheme::support>& frame, int count, const gradient_target& target,
                  isa level) {
#if SUBMOMENTS_X86_DISPATCH
    if (level == isa::avx512) return gradient_job_avx512<Scheme, d>(frame, count, target);
    if (level == isa::avx2) return gradient_job_avx2<Scheme, d>(frame, count, target);
#else
    (void)level;
#endif
    gradient_job_baseline<Scheme, d>(frame, count, target);
}

template <class Scheme, int... d>
void gradient_jobs(const chunk_frame<Scheme::support>& frame, int count, const gradient_target& target, isa level,
                   std::integer_sequence<int, d...>) {
    (gradient_job<Scheme, d>(frame, count, target, level), ...);
}

/// The derivatives of the raw moments mu of degree <= D of the n >= 1 points local(i) (indices
/// wrap) in their coordinates, in double, into the rows of gradient_target (2 moment_count(D)
/// rows of n doubles, any contents before): dM_mu/dx_k at grad[mu * n + k], dM_mu/dy_k at
/// grad[(moment_count(D) + mu) * n + k]. False, and the gradients incomplete, when a coordinate
/// is not finite. Each part of the rows is cleared just before its first chunk adds to it, while
/// the chunk's part is in the cache, not in a pass of its own.
template <class Scheme, int D, class Local>
bool gradient_scheme(const Local& local, std::size_t n, double* grad, isa level = detected_isa()) {
    constexpr int m = Scheme::support;
    if (level > detected_isa()) level = isa::baseline;
    chunk_frame<m> frame;
    std::size_t cleared = 0;  // rows[.. cleared) are cleared
    for (std::size_t start = 0; start < n; start += frame_chunk) {
        const int count = chunk_length(n, start);
        fill_frame(frame, local, n, start, count);
        if (!frame_finite<baseline_vector>(frame, count + m - 1)) return false;
        // The chunk adds to the points start .. start + count + m - 2 (mod n).
        const std::size_t reach = start + static_cast<std::size_t>(count + m - 1);
        const std::size_t clear_to = reach < n ? reach : n;
        for (int row = 0; row < 2 * moment_count(D); ++row)
            for (std::size_t k = cleared; k < clear_to; ++k) grad[static_cast<std::size_t>(row) * n + k] = 0;
        cleared = clear_to;
        const gradient_target target{grad, n, start, moment_count(D)};
        gradient_jobs<Scheme>(frame, count, target, level, std::make_integer_sequence<int, D + 1>{});
    }
    return true;
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
