// SPDX-License-Identifier: MIT
#pragma once
// Quadrature rules that integrate a regular patch's moment integrands exactly (up to the
// rounding of their nodes and weights). The integrand of the moments of degree d = p + q + r,
//   x^{p+1} y^q z^r (y_u z_v - y_v z_u),
// has degree 3(d + 1) + 5 in each of u and v on a bicubic patch, 2(d + 1) + 3 on a biquadratic
// one, and total degree 4(d + 1) + 6 on a Loop patch. Gauss-Legendre with G nodes is exact to
// degree 2G - 1; the triangle is the square collapsed, u = s, v = (1 - s) t, dv = (1 - s) dt,
// which adds one degree in s. Nodes and weights are computed once in long double.

#include "../numeric/math.hpp"
#include "patch_basis.hpp"

namespace submoments::detail {

/// Gauss-Legendre nodes per direction for a tensor patch of B-spline order m and degree D.
constexpr int tensor_nodes(int order, int D) { return ((order - 1) * (D + 1) + 2 * order - 3 + 2) / 2; }
/// For a Loop patch, per direction of the collapsed square (s carries the extra degree).
constexpr int triangle_nodes(int D) { return (4 * (D + 1) + 6 + 2 + 1) / 2; }

/// G Gauss-Legendre nodes on [0, 1] and their weights (summing to 1), in long double.
template <int G>
struct gauss_legendre {
    long double node[G];
    long double weight[G];

    static const gauss_legendre& get() {
        static const gauss_legendre rule = make();
        return rule;
    }

private:
    static gauss_legendre make() {
        gauss_legendre r{};
        const long double pi = 3.141592653589793238462643383279502884L;
        for (int g = 0; g < G; ++g) {
            long double z = math::cos(pi * (g + 0.75L) / (G + 0.5L));  // Newton on P_G from the usual guess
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
            r.node[g] = (1 - z) / 2;
            r.weight[g] = 1 / ((1 - z * z) * derivative * derivative);
        }
        return r;
    }
};

/// The B-spline piece of `order` and its derivative at G Gauss nodes, the weights, and the
/// derivative times the weight, in double.
template <int order, int G>
struct tensor_rule {
    double b[G][order];
    double db[G][order];
    double wdb[G][order];
    double w[G];

    static const tensor_rule& get() {
        static const tensor_rule rule = make();
        return rule;
    }

private:
    static tensor_rule make() {
        tensor_rule r{};
        const auto& gl = gauss_legendre<G>::get();
        using piece = bspline_piece<order>;
        for (int g = 0; g < G; ++g) {
            const long double t = gl.node[g];
            for (int i = 0; i < order; ++i) {
                long double v = 0, dv = 0, power = 1;
                for (int e = 0; e < order; ++e) {
                    v += piece::coefficient[i][e] * power;
                    if (e + 1 < order) dv += (e + 1) * piece::coefficient[i][e + 1] * power;
                    power *= t;
                }
                r.b[g][i] = static_cast<double>(v / piece::denominator);
                r.db[g][i] = static_cast<double>(dv / piece::denominator);
                r.wdb[g][i] = static_cast<double>(dv / piece::denominator * gl.weight[g]);
            }
            r.w[g] = static_cast<double>(gl.weight[g]);
        }
        return r;
    }
};

/// The Loop basis and its u and v derivatives at the G * G nodes of the collapsed square, and
/// the weights times the collapse's Jacobian (1 - s); the weights sum to 1/2, the area.
template <int G>
struct triangle_rule {
    static constexpr int nodes = G * G;
    double b[nodes][loop_basis::points];
    double bu[nodes][loop_basis::points];
    double bv[nodes][loop_basis::points];
    double w[nodes];

    static const triangle_rule& get() {
        static const triangle_rule rule = make();
        return rule;
    }

private:
    static triangle_rule make() {
        triangle_rule r{};
        const auto& gl = gauss_legendre<G>::get();
        for (int a = 0; a < G; ++a)
            for (int c = 0; c < G; ++c) {
                const int k = a * G + c;
                const long double u = gl.node[a];
                const long double v = (1 - u) * gl.node[c];
                long double pu[6] = {1, 0, 0, 0, 0, 0}, pv[6] = {1, 0, 0, 0, 0, 0};
                for (int e = 1; e < 6; ++e) {
                    pu[e] = pu[e - 1] * u;
                    pv[e] = pv[e - 1] * v;
                }
                for (int i = 0; i < loop_basis::points; ++i) {
                    long double value = 0, du = 0, dv = 0;
                    for (int t = 0; t < loop_basis::monomials; ++t) {
                        const int ea = loop_monomial_u(t), eb = loop_monomial_v(t);
                        const long double c_t = static_cast<long double>(loop_basis::numerator[i][t]);
                        value += c_t * pu[ea] * pv[eb];
                        if (ea > 0) du += c_t * ea * pu[ea - 1] * pv[eb];
                        if (eb > 0) dv += c_t * eb * pu[ea] * pv[eb - 1];
                    }
                    const long double den = static_cast<long double>(loop_basis::denominator);
                    r.b[k][i] = static_cast<double>(value / den);
                    r.bu[k][i] = static_cast<double>(du / den);
                    r.bv[k][i] = static_cast<double>(dv / den);
                }
                r.w[k] = static_cast<double>(gl.weight[a] * gl.weight[c] * (1 - u));
            }
        return r;
    }
};

}  // namespace submoments::detail
