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
#include <type_traits>

#include "chunk_frame.hpp"
#include "dispatch.hpp"
#include "gauss_kernel.hpp"
#include "moment_index.hpp"
#include "simd.hpp"
#include "table_kernel.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// The double table of a scheme (schemes.hpp binds one per tag).
template <class Scheme>
struct double_table;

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
inline constexpr bool uses_quadrature = Kernel == kernel::fastest && bspline_order<Scheme> != 0 && D > 0;

/// The quadrature rule of a B-spline scheme at degree D (a type only, for the others).
template <class Scheme, int D>
using rule_of = gauss_rule<double_table<Scheme>::support, gauss_nodes(double_table<Scheme>::support, D), double>;

/// Adds the block of facets at `frame` to `sums`: M_{0,0} and its magnitude from the table,
/// higher degrees from the table or by quadrature (without its 1/(p+1)).
template <class Scheme, int D, kernel Kernel, class V, class Rule>
SUBMOMENTS_KERNEL_INLINE void add_block(const double* frame, block_sums<V, moment_count(D)>& sums,
                                             const Rule* rule) {
    using table = double_table<Scheme>;
    constexpr int m = table::support;
    if constexpr (uses_quadrature<Scheme, D, Kernel>) {
        static_assert(bspline_order<Scheme> == m, "a B-spline facet has m control points");
        table_moment<table, 0, 0>(frame, sums);
        gauss_block<m, D, chunk_frame<m>::y_start>(frame, *rule, sums.moment);
    } else {
        (void)rule;
        table_block<table, D>(frame, sums);
    }
}

/// What a chunk adds: each moment (in the order of moment_index, the quadrature's without its
/// 1/(p+1)) and, last, M_{0,0}'s magnitude.
template <int D>
struct chunk_sums {
    double value[moment_count(D) + 1];
};

/// The moments of one chunk of `count` facets, on blocks of one vector of type V (one hardware
/// vector: with more, the m leaf vectors no longer fit in the registers); the lanes are summed
/// in a fixed order.
template <class Scheme, int D, kernel Kernel, class V>
SUBMOMENTS_KERNEL_INLINE chunk_sums<D> chunk_moments(const chunk_frame<double_table<Scheme>::support>& frame,
                                                          int count) {
    constexpr int count_of_moments = moment_count(D);
    constexpr int B = lanes_of<V>;
    static_assert(B <= frame_block_max && frame_chunk % B == 0, "whole blocks per chunk, within the padding");
    const rule_of<Scheme, D>* rule = nullptr;
    if constexpr (uses_quadrature<Scheme, D, Kernel>) rule = &rule_of<Scheme, D>::get();
    block_sums<V, count_of_moments> sums;
    int f = 0;
    for (; f + B <= count; f += B) add_block<Scheme, D, Kernel>(frame.data + f, sums, rule);
    // Lanes of the chunk: sums after whole blocks, then the partial block's first lanes.
    alignas(64) double lanes[count_of_moments + 1][B];
    for (int mu = 0; mu < count_of_moments; ++mu) store(sums.moment[mu], lanes[mu]);
    store(sums.area_magnitude, lanes[count_of_moments]);
    if (f < count) {
        block_sums<V, count_of_moments> part;
        add_block<Scheme, D, Kernel>(frame.data + f, part, rule);
        alignas(64) double values[B];
        for (int mu = 0; mu <= count_of_moments; ++mu) {
            store(mu < count_of_moments ? part.moment[mu] : part.area_magnitude, values);
            for (int j = 0; j < count - f; ++j) lanes[mu][j] += values[j];
        }
    }
    chunk_sums<D> r;
    for (int mu = 0; mu <= count_of_moments; ++mu) r.value[mu] = sum_lanes<B>(lanes[mu]);
    return r;
}

// The chunk kernel for each instruction set: compiled once per scheme, degree and kernel,
// whatever the points' type (never inlined into the loops below, which are compiled per type).
#if SUBMOMENTS_VECTOR_EXTENSION
using baseline_vector = vec2d;  // SSE2 on x86-64, NEON on AArch64
#else
using baseline_vector = double;
#endif

template <class Scheme, int D, kernel Kernel>
[[gnu::noinline]] chunk_sums<D> chunk_baseline(const chunk_frame<double_table<Scheme>::support>& frame, int count) {
    return chunk_moments<Scheme, D, Kernel, baseline_vector>(frame, count);
}

#if SUBMOMENTS_X86_DISPATCH
template <class Scheme, int D, kernel Kernel>
[[gnu::target("avx2,fma"), gnu::noinline]] chunk_sums<D> chunk_avx2(
    const chunk_frame<double_table<Scheme>::support>& frame, int count) {
    return chunk_moments<Scheme, D, Kernel, vec4d>(frame, count);
}

template <class Scheme, int D, kernel Kernel>
[[gnu::target("avx512f,avx512dq,avx2,fma"), gnu::noinline]] chunk_sums<D> chunk_avx512(
    const chunk_frame<double_table<Scheme>::support>& frame, int count) {
    return chunk_moments<Scheme, D, Kernel, vec8d>(frame, count);
}
#endif

template <int D, int m>
using chunk_kernel = chunk_sums<D> (*)(const chunk_frame<m>&, int);

/// The loop over chunks: copy, check, call the chunk kernel, sum the chunks with compensation.
template <class Scheme, int D, kernel Kernel, class V, class Local>
SUBMOMENTS_KERNEL_INLINE bool contract_chunks(const Local& local, std::size_t n, double (&out)[moment_count(D)],
                                                   double& area_magnitude,
                                                   chunk_kernel<D, double_table<Scheme>::support> chunk) {
    constexpr int m = double_table<Scheme>::support;
    constexpr int count_of_moments = moment_count(D);
    constexpr bool quadrature = uses_quadrature<Scheme, D, Kernel>;
    std::array<compensated_sum, count_of_moments + 1> total{};
    chunk_frame<m> frame;
    for (std::size_t start = 0; start < n; start += frame_chunk) {
        const std::size_t rest = n - start;
        const int count = rest < std::size_t(frame_chunk) ? static_cast<int>(rest) : frame_chunk;
        fill_frame(frame, local, n, start, count);
        if (!frame_finite<V>(frame, count + m - 1)) return false;
        const chunk_sums<D> sums = chunk(frame, count);
        for (int mu = 0; mu <= count_of_moments; ++mu) total[mu].add(sums.value[mu]);
    }
    for (int p = 0; p <= D; ++p)
        for (int q = 0; p + q <= D; ++q) {
            const int mu = moment_index(p, q);
            out[mu] += quadrature && mu > 0 ? total[mu].value() / (p + 1) : total[mu].value();
        }
    area_magnitude += total[count_of_moments].value();
    return true;
}

#if SUBMOMENTS_X86_DISPATCH
// The same loop compiled for AVX2 and AVX-512 (the copy vectorises better).
template <class Scheme, int D, kernel Kernel, class Local>
[[gnu::target("avx2,fma")]] bool contract_avx2(const Local& local, std::size_t n, double (&out)[moment_count(D)],
                                               double& area_magnitude) {
    return contract_chunks<Scheme, D, Kernel, vec4d>(local, n, out, area_magnitude, chunk_avx2<Scheme, D, Kernel>);
}

template <class Scheme, int D, kernel Kernel, class Local>
[[gnu::target("avx512f,avx512dq,avx2,fma")]] bool contract_avx512(const Local& local, std::size_t n,
                                                                  double (&out)[moment_count(D)],
                                                                  double& area_magnitude) {
    return contract_chunks<Scheme, D, Kernel, vec8d>(local, n, out, area_magnitude, chunk_avx512<Scheme, D, Kernel>);
}
#endif

/// Adds the raw moments M_{p,q}, p + q <= D, in the order of moment_index, of the n >= 1 points
/// local(i) = (x, y) (indices wrap) to `out`, and to `area_magnitude` the sum over facets and
/// terms of |coefficient * product| for M_{0,0} (the scale of its rounding error):
///   M_{p,q} = sum_k sum_t coefficient[t] prod_{i<=p} x[k + o_i] prod_{i<=q} y[k + o_{p+1+i}].
/// `level` picks the kernels' instruction set; one the CPU lacks falls back to the baseline.
/// False, and nothing added, when a coordinate local(i) is not finite.
template <class Scheme, int D, kernel Kernel = kernel::fastest, class Local>
bool contract_scheme(const Local& local, std::size_t n, double (&out)[moment_count(D)], double& area_magnitude,
                     isa level = detected_isa()) {
#if SUBMOMENTS_X86_DISPATCH
    if (level > detected_isa()) level = isa::baseline;
    if (level == isa::avx512) return contract_avx512<Scheme, D, Kernel>(local, n, out, area_magnitude);
    if (level == isa::avx2) return contract_avx2<Scheme, D, Kernel>(local, n, out, area_magnitude);
#else
    (void)level;
#endif
    return contract_chunks<Scheme, D, Kernel, baseline_vector>(local, n, out, area_magnitude,
                                                               chunk_baseline<Scheme, D, Kernel>);
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
