// SPDX-License-Identifier: MIT
#pragma once
// The gradients of a B-spline scheme's moments by quadrature, as moments() computes the moments
// themselves (kernels/gauss_kernel.hpp): far fewer operations than the table run backwards
// (table_gradient.hpp).

#include <cstddef>

#include "../kernels/chunk_frame.hpp"
#include "../kernels/contract.hpp"
#include "../kernels/dispatch.hpp"
#include "../kernels/gauss_kernel.hpp"
#include "../numeric/moment_index.hpp"
#include "../kernels/simd.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// The derivatives of every moment of degree <= D for the block of a B-spline scheme at
/// `frame`, by its quadrature (kernels/gauss_kernel.hpp). Moving the boundary moves M_{p,q} by the
/// integral of x^p y^q along its normal, so with the facet P(t) = sum_i b_i(t) P_i
///   dM_{p,q}/dx_i = int X^p Y^q Y' b_i dt,  dM_{p,q}/dy_i = -int X^p Y^q X' b_i dt
/// (the form's derivative, integrated by parts: the ends cancel between neighbouring facets
/// around the closed curve), polynomials of the moments' degree in t, which the same nodes
/// integrate exactly. Into sums[(mu * 2m + s) * stored + f]: the derivative of facet f in x
/// (s < m) or y (s >= m) of its point s mod m.
template <int m, int D, int y_start, class V>
SUBMOMENTS_KERNEL_INLINE void quadrature_gradient_block(const double* frame,
                                                        const gauss_rule<m, gauss_nodes(m, D)>& rule,
                                                        double* sums, int stored) {
    constexpr int G = gauss_nodes(m, D);
    V x[m];
    V y[m];
    for (int i = 0; i < m; ++i) load(x[i], frame + i), load(y[i], frame + y_start + i);
    V X[G];
    V Y[G];
    V x_power[G];  // X^p, then X^p Y^q at the nodes
    V monomial[G];
    V basis_x[m][G];  // w Y' b_i, and -w X' b_i: what multiplies X^p Y^q in the derivatives
    V basis_y[m][G];
    for (int g = 0; g < G; ++g) {
        X[g] = rule.b[g][0] * x[0];
        Y[g] = rule.b[g][0] * y[0];
        V dX = rule.db[g][0] * x[0];
        V dY = rule.db[g][0] * y[0];
        for (int i = 1; i < m; ++i) {
            X[g] += rule.b[g][i] * x[i];
            Y[g] += rule.b[g][i] * y[i];
            dX += rule.db[g][i] * x[i];
            dY += rule.db[g][i] * y[i];
        }
        const V normal_x = rule.w[g] * dY;
        const V normal_y = -rule.w[g] * dX;
        for (int i = 0; i < m; ++i) {
            basis_x[i][g] = rule.b[g][i] * normal_x;
            basis_y[i][g] = rule.b[g][i] * normal_y;
        }
        x_power[g] = V{} + 1.0;
    }
    for (int p = 0; p <= D; ++p) {
        for (int g = 0; g < G; ++g) monomial[g] = x_power[g];
        for (int q = 0; p + q <= D; ++q) {
            double* const into = sums + static_cast<std::size_t>(moment_index(p, q)) * 2 * m * stored;
            for (int i = 0; i < m; ++i) {
                V dx = monomial[0] * basis_x[i][0];
                V dy = monomial[0] * basis_y[i][0];
                for (int g = 1; g < G; ++g) {
                    dx += monomial[g] * basis_x[i][g];
                    dy += monomial[g] * basis_y[i][g];
                }
                store(dx, into + i * stored);
                store(dy, into + (m + i) * stored);
            }
            for (int g = 0; g < G; ++g) monomial[g] *= Y[g];
        }
        for (int g = 0; g < G; ++g) x_power[g] *= X[g];
    }
}

inline constexpr int quadrature_part = 64;  // points per part: their facets' derivatives stay in L1
inline constexpr int quadrature_chunk = 3 * quadrature_part;  // points per frame, their facets within it

/// The facets of a part, in whole blocks of the widest vector.
template <int m>
inline constexpr int quadrature_sums_stride = (quadrature_part + m - 1 + frame_block_max - 1) / frame_block_max *
                                              frame_block_max;
/// The doubles quadrature_gradient_chunk stores for the facets of a part.
template <int m, int D>
inline constexpr std::size_t quadrature_sums_size = std::size_t(moment_count(D)) * 2 * m * quadrature_sums_stride<m>;

/// rows[(axis * moment_count(D) + mu) * quadrature_chunk + j], the derivatives of moment mu in
/// coordinate `axis` of the chunk's point j < points, from the frame of its facets (the m - 1
/// before its first point, then one per point). Part by part, each facet's derivatives in its
/// m points are stored (in `facet_sums`, quadrature_sums_size of them), then every point sums
/// the m of its facets: no sum is read back while it is being stored, and no rows need clearing.
template <int m, int D, class V>
SUBMOMENTS_KERNEL_INLINE void quadrature_gradient_chunk(const chunk_frame<m>& frame, int points, double* rows,
                                                        double* facet_sums) {
    constexpr int W = lanes_of<V>;
    constexpr int moments = moment_count(D);
    constexpr int stride = quadrature_sums_stride<m>;
    static_assert(quadrature_part % W == 0 && stride % W == 0 && quadrature_chunk + m - 1 <= frame_chunk,
                  "whole blocks, padded frame");
    const auto& rule = gauss_rule<m, gauss_nodes(m, D)>::get();
    const auto sums = reinterpret_cast<double (*)[2 * m][stride]>(facet_sums);
    for (int first = 0; first < points; first += quadrature_part) {
        const int part = points - first < quadrature_part ? points - first : quadrature_part;
        const int facets = part + m - 1;
        for (int f = 0; f < facets; f += W)  // the last block's extra lanes read the frame's zeros
            quadrature_gradient_block<m, D, chunk_frame<m>::y_start, V>(frame.data + first + f, rule, &sums[0][0][f],
                                                                       stride);
        for (int mu = 0; mu < moments; ++mu)
            for (int axis = 0; axis < 2; ++axis) {
                // Point j is offset i of facet j + m - 1 - i.
                const auto& at = sums[mu];
                double* const row = rows + (axis * moments + mu) * quadrature_chunk + first;
                int j = 0;
                for (; j + W <= part; j += W) {
                    V sum;
                    load(sum, &at[axis * m][j + m - 1]);
                    for (int i = 1; i < m; ++i) {
                        V v;
                        load(v, &at[axis * m + i][j + m - 1 - i]);
                        sum += v;
                    }
                    store(sum, row + j);
                }
                for (; j < part; ++j) {
                    double sum = at[axis * m][j + m - 1];
                    for (int i = 1; i < m; ++i) sum += at[axis * m + i][j + m - 1 - i];
                    row[j] = sum;
                }
            }
    }
}

template <int m, int D>
[[gnu::noinline]] void quadrature_gradient_baseline(const chunk_frame<m>& frame, int points, double* rows,
                                                    double* facet_sums) {
    quadrature_gradient_chunk<m, D, baseline_vector>(frame, points, rows, facet_sums);
}

#if SUBMOMENTS_X86_DISPATCH
template <int m, int D>
[[gnu::target("avx2,fma"), gnu::noinline]] void quadrature_gradient_avx2(const chunk_frame<m>& frame, int points,
                                                                         double* rows, double* facet_sums) {
    quadrature_gradient_chunk<m, D, vec4d>(frame, points, rows, facet_sums);
}
#endif

/// quadrature_gradient_chunk for the widest instruction set the CPU has, AVX2 also where there
/// is AVX-512 (the blocks' arrays of vectors would no longer fit in the registers).
template <int m, int D>
void quadrature_gradient_job(const chunk_frame<m>& frame, int points, double* rows, double* facet_sums, isa level) {
#if SUBMOMENTS_X86_DISPATCH
    if (level >= isa::avx2) return quadrature_gradient_avx2<m, D>(frame, points, rows, facet_sums);
#else
    (void)level;
#endif
    quadrature_gradient_baseline<m, D>(frame, points, rows, facet_sums);
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
