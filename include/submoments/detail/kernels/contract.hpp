// SPDX-License-Identifier: MIT
#pragma once
// The floating-point contraction: raw moments of a closed curve from its (already shifted)
// control points, in double. The kernels live in their own headers: chunk_frame.hpp (the
// chunked structure-of-arrays copy), table_kernel.hpp (the table, regrouped at compile time,
// for every scheme), gauss_kernel.hpp (quadrature for the B-spline schemes), simd.hpp and
// dispatch.hpp (vectors, and the instruction set chosen at run time).
//
// Rounding: each facet's value (a short sum of coefficient * coordinate products, in groups
// with a common factor) is formed in plain arithmetic, with an error of up to about (terms per
// facet + 2) roundings of the sum of the magnitudes of its products; the facets are summed in
// lanes within a chunk of 256, and the chunks with compensation, so the number of facets adds
// about one rounding of the total plus a few of a chunk's. The error of a moment is therefore
// bounded by a small multiple of eps times the sum of |coefficient * product| over facets and
// terms, not by one rounding of the total: when the moment is much smaller than that sum (a
// nearly degenerate curve), its relative error is large. The B-spline schemes' quadrature
// (degrees >= 1) rounds its nodes and weights once, which adds about (nodes + m) roundings of
// the same magnitudes. The kernels for different instruction sets use different lanes and
// fused multiply-adds, so their results may differ in the last bits.

#include <array>
#include <cstddef>
#include <cstring>
#include <utility>

#include "chunk_frame.hpp"
#include "dispatch.hpp"
#include "gauss_kernel.hpp"
#include "../numeric/moment_index.hpp"
#include "simd.hpp"
#include "table_kernel.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// Sum with a running compensation term (Knuth's two-sum, branch free): adding many chunk
/// totals costs about one rounding of the total instead of one per chunk.
struct compensated_sum {
    double sum = 0;
    double compensation = 0;

    void add(double v) {
        const double s = sum + v;
        const double v_part = s - sum;
        compensation += (sum - (s - v_part)) + (v - v_part);
        sum = s;
    }
    double value() const { return sum + compensation; }
};

/// Which kernel computes the moments of degree >= 1: the scheme's fastest (quadrature for the
/// B-spline schemes), or always the table (to test one against the other).
enum class kernel { fastest, table };

/// Whether the moments of degree >= 1 come from quadrature.
template <class Scheme, int D, kernel Kernel>
inline constexpr bool uses_quadrature = Kernel == kernel::fastest && Scheme::bspline_order != 0 && D > 0;

/// The quadrature rule of a B-spline scheme at degree D (a type only, for the others).
template <class Scheme, int D>
using rule_of = gauss_rule<Scheme::support, gauss_nodes(Scheme::support, D)>;

/// What a chunk kernel adds: the moments it computes, in the order of moment_index (the
/// quadrature's without its 1/(p+1)), and M_{0,0}'s magnitude.
/// Not zeroed when made: the jobs assign every value the caller reads, and zeroing it (rep stos)
/// cost more than a small curve's kernel.
struct chunk_result {
    double moment[moment_count(3)];
    double area_magnitude;
};

/// The blocks of one chunk of `count` facets, one vector of type V each (one hardware vector:
/// with more, the m leaf vectors no longer fit in the registers): add_block(frame, sums) adds a
/// block; the lanes are summed in a fixed order into `r`, moments first .. M - 1.
template <class V, int M, int first, class AddBlock>
SUBMOMENTS_KERNEL_INLINE void sum_blocks(const double* frame, int count, const AddBlock& add_block, chunk_result& r) {
    constexpr int B = lanes_of<V>;
    static_assert(B <= frame_block_max && frame_chunk % B == 0, "whole blocks per chunk, within the padding");
    block_sums<V, M> sums;
    int f = 0;
    for (; f + B <= count; f += B) add_block(frame + f, sums);
    if (f < count) {
        // The partial block's first count - f lanes: the others (facets that start in the
        // padding) masked to zero, which adds nothing, so the lanes' sums are those of the
        // facets alone, exactly.
        block_sums<V, M> part;
        add_block(frame + f, part);
        if constexpr (B > 1) {  // (a block of one facet is never partial)
            using bits = decltype(V{} < V{});
            bits lane{};
            for (int j = 0; j < B; ++j) lane[j] = j;
            const bits keep = lane < static_cast<long long>(count - f);  // all ones or zeros
            const auto add_kept = [&keep](V& into, const V& v) SUBMOMENTS_INLINE_LAMBDA {
                bits b;
                std::memcpy(&b, &v, sizeof v);
                b &= keep;
                V kept;
                std::memcpy(&kept, &b, sizeof kept);
                into += kept;
            };
            unrolled<M - first>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
                add_kept(sums.moment[first + decltype(k)::value], part.moment[first + decltype(k)::value]);
            });
            if constexpr (first == 0) add_kept(sums.area_magnitude, part.area_magnitude);
        }
    }
    // The lanes of the chunk in a fixed order; unrolled, so that the sums stay registers.
    unrolled<M - first>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
        constexpr int mu = first + decltype(k)::value;
        alignas(64) double lanes[B];
        store(sums.moment[mu], lanes);
        r.moment[mu] = sum_lanes<B>(lanes);
    });
    if constexpr (first == 0) {
        alignas(64) double lanes[B];
        store(sums.area_magnitude, lanes);
        r.area_magnitude = sum_lanes<B>(lanes);
    }
}

/// The jobs of a chunk kernel: the table's moments of one degree d (M_{0,0} with its
/// magnitude for d = 0), or for a B-spline scheme M_{0,0} from the table and the moments of
/// degree 1 .. D by quadrature. A kernel per degree, not per D: moments<S, 2> and
/// moments<S, 3> share the kernels of degrees 0, 1 and 2.
template <int d>
struct table_degree {
    static constexpr int degree = d;
};
template <int D>
struct quadrature_to {
    static constexpr int degree = D;
};
template <class Job>
inline constexpr bool is_table_degree = false;
template <int d>
inline constexpr bool is_table_degree<table_degree<d>> = true;

template <class Scheme, class Job, class V>
SUBMOMENTS_KERNEL_INLINE void run_job(const chunk_frame<Scheme::support>& frame, int count,
                                      chunk_result& r) {
    using table = Scheme;
    constexpr int m = table::support;
    if constexpr (is_table_degree<Job>) {
        constexpr int d = Job::degree;
        sum_blocks<V, moment_count(d), table_program::first_moment(d)>(
            frame.data, count,
            [](const double* block, block_sums<V, moment_count(d)>& sums) SUBMOMENTS_INLINE_LAMBDA {
                table_block<table, d>(block, sums);
            },
            r);
    } else {
        constexpr int D = Job::degree;
        static_assert(Scheme::bspline_order == m, "a B-spline facet has m control points");
        const auto& rule = rule_of<Scheme, D>::get();
        sum_blocks<V, moment_count(D), 0>(
            frame.data, count,
            [&](const double* block, block_sums<V, moment_count(D)>& sums) SUBMOMENTS_INLINE_LAMBDA {
                table_moment<table, 0, 0>(block, sums);
                gauss_block<m, D, chunk_frame<m>::y_start>(block, rule, sums.moment);
            },
            r);
    }
}

// The chunk kernel of each job for each instruction set: compiled once per scheme and job,
// whatever the points' type (never inlined into the loops below, which are compiled per type).
#if SUBMOMENTS_VECTOR_EXTENSION
using baseline_vector = vec2d;  // SSE2 on x86-64, NEON on AArch64
#else
using baseline_vector = double;
#endif

template <class Scheme, class Job>
[[gnu::noinline]] void job_baseline(const chunk_frame<Scheme::support>& frame, int count,
                                    chunk_result& r) {
    run_job<Scheme, Job, baseline_vector>(frame, count, r);
}

#if SUBMOMENTS_X86_DISPATCH
template <class Scheme, class Job>
[[gnu::target("avx2,fma"), gnu::noinline]] void job_avx2(const chunk_frame<Scheme::support>& frame,
                                                         int count, chunk_result& r) {
    run_job<Scheme, Job, vec4d>(frame, count, r);
}

template <class Scheme, class Job>
[[gnu::target("avx512f,avx512dq,avx2,fma"), gnu::noinline]] void job_avx512(
    const chunk_frame<Scheme::support>& frame, int count, chunk_result& r) {
    run_job<Scheme, Job, vec8d>(frame, count, r);
}
#endif

template <class Scheme, class Job, isa Level>
SUBMOMENTS_KERNEL_INLINE void call_job(const chunk_frame<Scheme::support>& frame, int count,
                                       chunk_result& r) {
#if SUBMOMENTS_X86_DISPATCH
    if constexpr (Level == isa::avx512) return job_avx512<Scheme, Job>(frame, count, r);
    if constexpr (Level == isa::avx2) return job_avx2<Scheme, Job>(frame, count, r);
#endif
    job_baseline<Scheme, Job>(frame, count, r);
}

template <class Scheme, int D, kernel Kernel, isa Level, int... d>
SUBMOMENTS_KERNEL_INLINE void chunk_jobs(const chunk_frame<Scheme::support>& frame, int count,
                                         chunk_result& r, std::integer_sequence<int, d...>) {
    if constexpr (uses_quadrature<Scheme, D, Kernel>) {
        call_job<Scheme, quadrature_to<D>, Level>(frame, count, r);
    } else {
        (call_job<Scheme, table_degree<d>, Level>(frame, count, r), ...);
    }
}

/// The chunk kernels of a generated tag: the jobs of chunk_jobs, for every instruction set.
template <class Scheme, int D, kernel Kernel>
struct tag_kernels {
    static constexpr int support = Scheme::support;
    /// Whether the chunk's moments of degree >= 1 still lack their factor 1/(p+1).
    static constexpr bool quadrature = uses_quadrature<Scheme, D, Kernel>;
    template <isa Level, class V>
    SUBMOMENTS_KERNEL_INLINE void chunk(const chunk_frame<support>& frame, int count, chunk_result& r) const {
        chunk_jobs<Scheme, D, Kernel, Level>(frame, count, r, std::make_integer_sequence<int, D + 1>{});
    }
};

/// Adds a chunk's (or the compensated chunks') moments to `out`, the quadrature's with their
/// factor 1/(p+1): unrolled, so that the divisors are constants.
template <int D, class Value>
SUBMOMENTS_KERNEL_INLINE void add_moments(bool quadrature, const Value& value, double (&out)[moment_count(D)]) {
    unrolled<D + 1>([&](auto p_constant) SUBMOMENTS_INLINE_LAMBDA {
        constexpr int p = decltype(p_constant)::value;
        unrolled<D + 1 - p>([&](auto q_constant) SUBMOMENTS_INLINE_LAMBDA {
            constexpr int mu = moment_index(p, decltype(q_constant)::value);
            out[mu] += quadrature && mu > 0 ? value(mu) / (p + 1) : value(mu);
        });
    });
}

/// A curve of at most one chunk: no compensation, no pass of its own over the frame.
template <int D, isa Level, class V, class Kernels, class Local>
SUBMOMENTS_KERNEL_INLINE bool contract_one_chunk(const Kernels& kernels, const Local& local, int n,
                                                 double (&out)[moment_count(D)], double& area_magnitude) {
    constexpr int m = Kernels::support;
    chunk_frame<m> frame;
    fill_small_frame(frame, local, n);
    chunk_result r;
    kernels.template chunk<Level, V>(frame, n, r);
    // Every coordinate enters M_{0,0} and its magnitude with a nonzero coefficient, so a NaN or
    // an infinity in the frame makes them NaN or infinite: checking these two instead of the
    // frame saves a pass that would wait for the frame's stores to reach the cache.
    if (!(r.area_magnitude - r.area_magnitude == 0 && r.moment[0] - r.moment[0] == 0)) return false;
    add_moments<D>(kernels.quadrature, [&r](int mu) { return r.moment[mu]; }, out);
    area_magnitude += r.area_magnitude;
    return true;
}

/// The loop over chunks: copy, check, run the chunk kernels of `kernels` (tag_kernels, or the
/// run-time table's), sum the chunks with compensation.
template <int D, isa Level, class V, class Kernels, class Local>
SUBMOMENTS_KERNEL_INLINE bool contract_chunks(const Kernels& kernels, const Local& local, std::size_t n,
                                              double (&out)[moment_count(D)], double& area_magnitude) {
    static_assert(D <= 3, "chunk_result holds the moments through degree 3");
    if (n <= static_cast<std::size_t>(frame_chunk))
        return contract_one_chunk<D, Level, V>(kernels, local, static_cast<int>(n), out, area_magnitude);
    constexpr int m = Kernels::support;
    constexpr int count_of_moments = moment_count(D);
    std::array<compensated_sum, count_of_moments + 1> total{};
    chunk_frame<m> frame;
    for (std::size_t start = 0; start < n; start += frame_chunk) {
        const int count = chunk_length(n, start);
        fill_frame(frame, local, n, start, count, frame_zeros::block);
        if (!frame_finite<V>(frame, count + m - 1)) return false;
        chunk_result r;
        kernels.template chunk<Level, V>(frame, count, r);
        for (int mu = 0; mu < count_of_moments; ++mu) total[mu].add(r.moment[mu]);
        total[count_of_moments].add(r.area_magnitude);
    }
    add_moments<D>(kernels.quadrature, [&total](int mu) { return total[mu].value(); }, out);
    area_magnitude += total[count_of_moments].value();
    return true;
}

#if SUBMOMENTS_X86_DISPATCH
// The same loop compiled for AVX2 and AVX-512 (the copy vectorises better).
template <int D, class Kernels, class Local>
[[gnu::target("avx2,fma")]] bool contract_avx2(const Kernels& kernels, const Local& local, std::size_t n,
                                               double (&out)[moment_count(D)], double& area_magnitude) {
    return contract_chunks<D, isa::avx2, vec4d>(kernels, local, n, out, area_magnitude);
}

template <int D, class Kernels, class Local>
[[gnu::target("avx512f,avx512dq,avx2,fma")]] bool contract_avx512(const Kernels& kernels, const Local& local,
                                                                  std::size_t n, double (&out)[moment_count(D)],
                                                                  double& area_magnitude) {
    return contract_chunks<D, isa::avx512, vec8d>(kernels, local, n, out, area_magnitude);
}
#endif

/// contract_scheme's loop with any chunk kernels, for the instruction set `level` (one the CPU
/// lacks falls back to the baseline).
template <int D, class Kernels, class Local>
bool contract_with(const Kernels& kernels, const Local& local, std::size_t n, double (&out)[moment_count(D)],
                   double& area_magnitude, isa level) {
#if SUBMOMENTS_X86_DISPATCH
    if (level > detected_isa()) level = isa::baseline;
    if (level == isa::avx512) return contract_avx512<D>(kernels, local, n, out, area_magnitude);
    if (level == isa::avx2) return contract_avx2<D>(kernels, local, n, out, area_magnitude);
#else
    (void)level;
#endif
    return contract_chunks<D, isa::baseline, baseline_vector>(kernels, local, n, out, area_magnitude);
}

/// Adds the raw moments M_{p,q}, p + q <= D, in the order of moment_index, of the n >= 1 points
/// local(i) = (x, y) (indices wrap) to `out`, and to `area_magnitude` the sum over facets and
/// terms of |coefficient * product| for M_{0,0} (the scale of its rounding error):
///   M_{p,q} = sum_k sum_t coefficient[t] prod_{i<=p} x[k + o_i] prod_{i<=q} y[k + o_{p+1+i}].
/// `level` picks the kernels' instruction set; one the CPU lacks falls back to the baseline.
/// False, and nothing added, when a coordinate local(i) is not finite.
template <class Scheme, int D, kernel Kernel = kernel::fastest, class Local>
bool contract_scheme(const Local& local, std::size_t n, double (&out)[moment_count(D)], double& area_magnitude,
                     isa level = detected_isa()) {
    return contract_with<D>(tag_kernels<Scheme, D, Kernel>{}, local, n, out, area_magnitude, level);
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
