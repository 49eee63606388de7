// SPDX-License-Identifier: MIT
#pragma once
// The gradients of the linear scheme's moments (the curve is its control polygon), each control
// point from its two neighbours alone: the derivatives stay in registers from the frame to the
// output (shifted from the reference point to the origin on the way), with no facet sums
// stored and gathered and no rows passing through memory (quadrature_gradient.hpp and
// gradient_points.hpp, for the other B-spline schemes).
//
// As there, dM_{p,q}/dx_k = int X^p Y^q Y' b dt and dM_{p,q}/dy_k = -int X^p Y^q X' b dt over
// the two edges at P_k, b its basis function on each. Y' and X' are constant on an edge, so
//   dM/dx_k = (y_k - y_{k-1}) K_before + (y_{k+1} - y_k) K_after, dM/dy_k likewise with -X',
//   K_before = int X^p Y^q t dt on the edge before, K_after = int X^p Y^q (1 - t) dt after,
// each by the Gauss nodes of the moments (kernels/gauss_kernel.hpp), which integrate it exactly;
// K = 1/2 for M_{0,0}.

#include <cstddef>

#include "../kernels/chunk_frame.hpp"
#include "../kernels/contract.hpp"
#include "../kernels/dispatch.hpp"
#include "../kernels/gauss_kernel.hpp"
#include "gradient_store.hpp"
#include "../numeric/moment_index.hpp"
#include "../numeric/moment_shift.hpp"
#include "../kernels/simd.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// A chunk's points and one neighbour on either side: the point before the first, then
/// count + 1 more (the frame of m = 3).
using polygon_frame = chunk_frame<3>;

/// The Gauss nodes of the edges, as the blocks use them.
template <int D>
struct polygon_rule {
    static constexpr int G = gauss_nodes(2, D);
    double b0[G];  // 1 - t at the node
    double b1[G];  // t
    double before[G];  // w t: the weight of the point's basis function on the edge before it
    double after[G];  // w (1 - t), on the edge after it

    polygon_rule() {
        const auto& rule = gauss_rule<2, G>::get();
        for (int g = 0; g < G; ++g) {
            b0[g] = rule.b[g][0];
            b1[g] = rule.b[g][1];
            before[g] = rule.w[g] * rule.b[g][1];
            after[g] = rule.w[g] * rule.b[g][0];
        }
    }
};

/// out[mu] = x^p y^q at mu = moment_index(p, q), 1 <= mu < moment_count(D).
template <int D, class V>
SUBMOMENTS_KERNEL_INLINE void monomials(const V& x, const V& y, V* out) {
    unrolled<moment_count(D) - 1>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
        constexpr int mu = decltype(k)::value + 1;
        constexpr int p = moment_p(mu);
        constexpr int q = moment_q(mu);
        if constexpr (p + q == 1)
            out[mu] = p == 1 ? x : y;
        else if constexpr (p > 0)
            out[mu] = out[moment_index(p - 1, q)] * x;
        else
            out[mu] = out[moment_index(0, q - 1)] * y;
    });
}

/// row[mu] = dM_mu/dx, row[count + mu] = dM_mu/dy for the moments of degree <= D about the
/// origin (`shift` from the frame's reference point), of the W points of the frame at
/// frame + 1 (lane j: point j; its neighbours at frame + j and frame + j + 2).
template <int D, class V>
SUBMOMENTS_KERNEL_INLINE void polygon_block(const double* frame, const polygon_rule<D>& rule,
                                            const moment_shift<D, double>& shift, V* row) {
    constexpr int y_start = polygon_frame::y_start;
    constexpr int count = moment_count(D);
    V x0, x1, x2, y0, y1, y2;
    load(x0, frame), load(x1, frame + 1), load(x2, frame + 2);
    load(y0, frame + y_start), load(y1, frame + y_start + 1), load(y2, frame + y_start + 2);
    // Y' and -X' on the edges before and after the point.
    const V dy_before = y1 - y0;
    const V dy_after = y2 - y1;
    const V dx_before = x0 - x1;
    const V dx_after = x1 - x2;
    V local[2 * count];  // about the reference point
    local[0] = 0.5 * (y2 - y0);
    local[count] = 0.5 * (x0 - x2);
    if constexpr (D >= 1) {
        V before[count];  // K_before and K_after, mu >= 1
        V after[count];
        unrolled<polygon_rule<D>::G>([&](auto node) SUBMOMENTS_INLINE_LAMBDA {
            constexpr int g = decltype(node)::value;
            V on_before[count];
            V on_after[count];
            // The node is 1 - t of the way back to P_{k-1}, or t on to P_{k+1}.
            monomials<D>(V(x1 + rule.b0[g] * dx_before), V(y1 - rule.b0[g] * dy_before), on_before);
            monomials<D>(V(x1 - rule.b1[g] * dx_after), V(y1 + rule.b1[g] * dy_after), on_after);
            unrolled<count - 1>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
                constexpr int mu = decltype(k)::value + 1;
                if constexpr (g == 0) {
                    before[mu] = rule.before[g] * on_before[mu];
                    after[mu] = rule.after[g] * on_after[mu];
                } else {
                    before[mu] += rule.before[g] * on_before[mu];
                    after[mu] += rule.after[g] * on_after[mu];
                }
            });
        });
        unrolled<count - 1>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
            constexpr int mu = decltype(k)::value + 1;
            local[mu] = dy_before * before[mu] + dy_after * after[mu];
            local[count + mu] = dx_before * before[mu] + dx_after * after[mu];
        });
    } else {
        (void)rule;
    }
    // To the origin, in the order of moment_shift::apply (the highest powers of r last).
    unrolled<count>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
        constexpr int mu = decltype(k)::value;
        constexpr int p = moment_p(mu);
        constexpr int q = moment_q(mu);
        V sum_x = local[mu];
        V sum_y = local[count + mu];
        unrolled<(p + 1) * (q + 1) - 1>([&](auto t) SUBMOMENTS_INLINE_LAMBDA {
            constexpr int i = p - (decltype(t)::value + 1) / (q + 1);
            constexpr int j = q - (decltype(t)::value + 1) % (q + 1);
            constexpr int nu = moment_index(i, j);
            const double weight = shift.weight[mu][nu];
            sum_x += weight * local[nu];
            sum_y += weight * local[count + nu];
        });
        row[mu] = sum_x;
        row[count + mu] = sum_y;
    });
}

/// probe + (v * 0 for each of the n vectors of v): NaN if one of them is not finite, else 0.
template <int n, class V>
SUBMOMENTS_KERNEL_INLINE void add_probe(const V* v, V& probe) {
    // Four short chains of multiply-adds rather than one long one.
    const V zero{};
    V part[4] = {zero, zero, zero, zero};
    unrolled<n>([&](auto k) SUBMOMENTS_INLINE_LAMBDA {
        constexpr int r = decltype(k)::value;
        part[r % 4] += v[r] * zero;
    });
    probe += (part[0] + part[1]) + (part[2] + part[3]);
}

/// The gradients of the chunk's points (the frame's from its second on) into out[0 .. points).
/// False when one is not finite.
template <int D, class V, class T, class Point>
SUBMOMENTS_KERNEL_INLINE bool polygon_chunk(const polygon_frame& frame, int points,
                                            const moment_shift<D, double>& shift, Point* out) {
    constexpr int W = lanes_of<V>;
    constexpr int rows = 2 * moment_count(D);
    const polygon_rule<D> rule;
    V probe{};
    int f = 0;
    for (; f + W <= points; f += W) {
        V row[rows];
        polygon_block<D>(frame.data + f, rule, shift, row);
        add_probe<rows>(row, probe);
        store_points<D, V, T>(row, out + f, W);
    }
    double tail = 0;
    if (f < points) {  // the last block's extra lanes read the frame's zeros; they are dropped
        V row[rows];
        polygon_block<D>(frame.data + f, rule, shift, row);
        alignas(64) double lanes[rows][W];
        for (int r = 0; r < rows; ++r) {
            store(row[r], lanes[r]);
            for (int j = 0; j < points - f; ++j) tail += lanes[r][j] * 0.0;
        }
        store_points<D, V, T>(row, out + f, points - f);
    }
    double sums[W];
    store(probe, sums);
    for (int j = 0; j < W; ++j) tail += sums[j];
    return tail == 0;
}

template <int D, class T, class Point>
bool polygon_chunk_baseline(const polygon_frame& frame, int points, const moment_shift<D, double>& shift, Point* out) {
    return polygon_chunk<D, baseline_vector, T>(frame, points, shift, out);
}

#if SUBMOMENTS_X86_DISPATCH
template <int D, class T, class Point>
[[gnu::target("avx2,fma")]] bool polygon_chunk_avx2(const polygon_frame& frame, int points,
                                                    const moment_shift<D, double>& shift, Point* out) {
    return polygon_chunk<D, vec4d, T>(frame, points, shift, out);
}
#endif

/// The derivatives of the linear scheme's raw moments of degree <= D of the n >= 1 points
/// local(i) (indices wrap), shifted to the origin (`shift`), into out[0 .. n), a chunk of the
/// frame at a time (AVX2 also where there is AVX-512: the
/// blocks' arrays would no longer fit in the registers). False when a value is not finite.
template <int D, class T, class Local, class Point>
bool polygon_gradient_points(const Local& local, std::size_t n, const moment_shift<D, double>& shift, Point* out,
                             isa level = detected_isa()) {
    if (level > detected_isa()) level = isa::baseline;
    polygon_frame frame;
    for (std::size_t start = 0; start < n; start += frame_chunk) {
        const int points = chunk_length(n, start);
        fill_frame(frame, local, n, start == 0 ? n - 1 : start - 1, points);
        if (!frame_finite<baseline_vector>(frame, points + 2)) return false;
        bool finite;
#if SUBMOMENTS_X86_DISPATCH
        if (level >= isa::avx2)
            finite = polygon_chunk_avx2<D, T>(frame, points, shift, out + start);
        else
#endif
            finite = polygon_chunk_baseline<D, T>(frame, points, shift, out + start);
        if (!finite) return false;
    }
    return true;
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
