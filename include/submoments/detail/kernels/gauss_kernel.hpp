// SPDX-License-Identifier: MIT
#pragma once
// Gauss-Legendre quadrature per facet for the schemes whose facets are uniform B-spline pieces
// (a tag's bspline_order is m: linear, Chaikin, cubic B-spline, a quartic B-spline of your own):
// a facet is the polynomial piece P(t) = sum_i b_i(t) P_{k+i}, t in [0, 1], of
// degree m - 1, and by Green's theorem
//   M_{p,q} = 1/(p+1) sum_facets int_0^1 X^{p+1} Y^q Y' dt,
// a polynomial of degree (d+1)(m-1) + m-2 in t, which G = that/2 + 1 nodes integrate exactly
// (in exact arithmetic). Far fewer operations per facet than the tables for these schemes.

#include <cstddef>

#include "chunk_frame.hpp"
#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
#include "simd.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

constexpr int gauss_nodes(int m, int D) { return ((D + 1) * (m - 1) + m - 2) / 2 + 1; }

/// Nodes on [0, 1], weights (summing to 1), and the basis b_i and b_i' at the nodes, computed
/// once in long double and rounded to double.
template <int m, int G>
struct gauss_rule {
    double b[G][m];
    double db[G][m];
    double w[G];

    static const gauss_rule& get() {
        static const gauss_rule rule = make();  // literal type, no heap
        return rule;
    }

private:
    // The uniform B-spline segments of order m: b_i(t) = N_m(t + m - 1 - i) for the facet's
    // control point i (offset 0 is the facet's first point, as in the tables' global form), with
    // the cardinal B-spline N_k(u) = (u N_{k-1}(u) + (k - u) N_{k-1}(u - 1)) / (k - 1) on [0, k],
    // and N_k'(u) = N_{k-1}(u) - N_{k-1}(u - 1).
    static long double cardinal(int k, long double u) {
        if (u < 0 || u > k) return 0;
        if (k == 1) return u < 1 ? 1 : 0;
        return (u * cardinal(k - 1, u) + (k - u) * cardinal(k - 1, u - 1)) / (k - 1);
    }
    static void basis(long double t, long double (&v)[m], long double (&dv)[m]) {
        for (int i = 0; i < m; ++i) {
            const long double u = t + (m - 1 - i);
            v[i] = cardinal(m, u);
            dv[i] = cardinal(m - 1, u) - cardinal(m - 1, u - 1);
        }
    }

    static gauss_rule make() {
        gauss_rule r{};
        const long double pi = 3.141592653589793238462643383279502884L;
        for (int g = 0; g < G; ++g) {
            // Newton on the Legendre polynomial P_G from the usual cosine guess.
            long double z = math::cos(pi * (g + 0.75L) / (G + 0.5L));
            long double derivative = 1;
            for (int it = 0; it < 100; ++it) {
                long double p0 = 1;
                long double p1 = z;
                for (int k = 2; k <= G; ++k) {
                    const long double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                derivative = G * (z * p1 - p0) / (z * z - 1);
                const long double step = p1 / derivative;
                z -= step;
                if (math::fabs(step) < 1e-19L) break;
            }
            const long double t = (1 - z) / 2;
            long double v[m];
            long double dv[m];
            basis(t, v, dv);
            r.w[g] = static_cast<double>(1 / ((1 - z * z) * derivative * derivative));  // on [0, 1]
            for (int i = 0; i < m; ++i) {
                r.b[g][i] = static_cast<double>(v[i]);
                r.db[g][i] = static_cast<double>(dv[i]);
            }
        }
        return r;
    }
};

/// Adds, for every node, w X^{p+1} Y^q Y' to the block's M_{p,q}, p + q >= 1 (without the
/// 1/(p+1), which the caller applies to the sum; M_{0,0} comes from the table). x is at
/// frame, y at frame + y_start, both advanced to the block's first facet.
template <int m, int D, int y_start, class V, int moments>
SUBMOMENTS_KERNEL_INLINE void gauss_block(const double* frame, const gauss_rule<m, gauss_nodes(m, D)>& rule,
                                               V (&sums)[moments]) {
    // The loops over points and moments are unrolled by hand (unrolled<>), so that the sums'
    // indices are constants and the sums registers: at -O2 the compilers left them loops over
    // an array in memory, with moment_index computed at run time.
    V x[m];
    V y[m];
    unrolled<m>([&](auto i) SUBMOMENTS_INLINE_LAMBDA {
        load(x[i], frame + i);
        load(y[i], frame + y_start + i);
    });
    for (int g = 0; g < gauss_nodes(m, D); ++g) {
        V X = rule.b[g][0] * x[0];
        V Y = rule.b[g][0] * y[0];
        V dY = rule.db[g][0] * y[0];
        unrolled<m - 1>([&](auto j) SUBMOMENTS_INLINE_LAMBDA {
            constexpr int i = decltype(j)::value + 1;
            X += rule.b[g][i] * x[i];
            Y += rule.b[g][i] * y[i];
            dY += rule.db[g][i] * y[i];
        });
        V xp = rule.w[g] * dY * X;  // w X^{p+1} Y'
        unrolled<D + 1>([&](auto p_constant) SUBMOMENTS_INLINE_LAMBDA {
            constexpr int p = decltype(p_constant)::value;
            V term = xp;
            unrolled<D + 1 - p>([&](auto q_constant) SUBMOMENTS_INLINE_LAMBDA {
                constexpr int q = decltype(q_constant)::value;
                if constexpr (p + q > 0) sums[moment_index(p, q)] += term;
                if constexpr (p + q < D) term *= Y;
            });
            if constexpr (p < D) xp *= X;
        });
    }
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
