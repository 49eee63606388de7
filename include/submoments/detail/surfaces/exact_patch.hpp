// SPDX-License-Identifier: MIT
#pragma once
// The moments of one regular patch in exact arithmetic: the patch's coordinates as polynomials
// in (u, v) with rational coefficients, the integrand of patch_kernels.hpp multiplied out and
// integrated monomial by monomial (over [0, 1]^2: 1 / ((a + 1)(b + 1)); over the triangle:
// a! b! / (a + b + 2)!). No quadrature, no rounding.

#include <array>
#include <cstddef>
#include <vector>

#include "../numeric/moment_index.hpp"
#include "patch_basis.hpp"

namespace submoments::detail {

/// A polynomial in u and v: coefficient of u^a v^b at a + (du + 1) * b.
template <class T>
struct bivariate {
    int du = 0, dv = 0;
    std::vector<T> c;

    bivariate() = default;
    bivariate(int du_, int dv_) : du(du_), dv(dv_), c(static_cast<std::size_t>((du_ + 1) * (dv_ + 1)), T(0)) {}
    T& at(int a, int b) { return c[static_cast<std::size_t>(a + (du + 1) * b)]; }
    const T& at(int a, int b) const { return c[static_cast<std::size_t>(a + (du + 1) * b)]; }
};

template <class T>
bivariate<T> product(const bivariate<T>& f, const bivariate<T>& g) {
    bivariate<T> h(f.du + g.du, f.dv + g.dv);
    for (int b = 0; b <= f.dv; ++b)
        for (int a = 0; a <= f.du; ++a) {
            const T& x = f.at(a, b);
            if (x == 0) continue;
            for (int d = 0; d <= g.dv; ++d)
                for (int e = 0; e <= g.du; ++e) {
                    const T& y = g.at(e, d);
                    if (y != 0) h.at(a + e, b + d) += x * y;
                }
        }
    return h;
}

template <class T>
bivariate<T> derivative(const bivariate<T>& f, bool along_u) {
    bivariate<T> g(along_u ? (f.du > 0 ? f.du - 1 : 0) : f.du, along_u ? f.dv : (f.dv > 0 ? f.dv - 1 : 0));
    for (int b = 0; b <= f.dv; ++b)
        for (int a = 0; a <= f.du; ++a) {
            if (along_u && a > 0) g.at(a - 1, b) = f.at(a, b) * T(a);
            if (!along_u && b > 0) g.at(a, b - 1) = f.at(a, b) * T(b);
        }
    return g;
}

template <class T>
bivariate<T> sum(const bivariate<T>& f, const bivariate<T>& g) {
    bivariate<T> h(f.du > g.du ? f.du : g.du, f.dv > g.dv ? f.dv : g.dv);
    for (int b = 0; b <= f.dv; ++b)
        for (int a = 0; a <= f.du; ++a) h.at(a, b) += f.at(a, b);
    for (int b = 0; b <= g.dv; ++b)
        for (int a = 0; a <= g.du; ++a) h.at(a, b) += g.at(a, b);
    return h;
}

template <class T>
bivariate<T> difference(const bivariate<T>& f, const bivariate<T>& g) {
    bivariate<T> h(f.du > g.du ? f.du : g.du, f.dv > g.dv ? f.dv : g.dv);
    for (int b = 0; b <= f.dv; ++b)
        for (int a = 0; a <= f.du; ++a) h.at(a, b) += f.at(a, b);
    for (int b = 0; b <= g.dv; ++b)
        for (int a = 0; a <= g.du; ++a) h.at(a, b) -= g.at(a, b);
    return h;
}

/// int u^a v^b over the patch's domain.
template <class T>
T monomial_integral(int a, int b, bool triangle) {
    if (!triangle) return T(1) / T((a + 1) * (b + 1));
    T r = 1;  // a! b! / (a + b + 2)!
    for (int k = 1; k <= b; ++k) r *= T(k);
    for (int k = a + 1; k <= a + b + 2; ++k) r /= T(k);
    return r;
}

/// int f g over the domain for several f against one g: w[a, b] = int u^a v^b g, then
/// int f g = sum f_ab w_ab.
template <class T>
struct pairing {
    bivariate<T> w;
    pairing(const bivariate<T>& g, int du, int dv, bool triangle) : w(du, dv) {
        for (int b = 0; b <= dv; ++b)
            for (int a = 0; a <= du; ++a) {
                T s = 0;
                for (int d = 0; d <= g.dv; ++d)
                    for (int e = 0; e <= g.du; ++e) {
                        const T& y = g.at(e, d);
                        if (y != 0) s += y * monomial_integral<T>(a + e, b + d, triangle);
                    }
                w.at(a, b) = s;
            }
    }
    T operator()(const bivariate<T>& f) const {
        T s = 0;
        for (int b = 0; b <= f.dv; ++b)
            for (int a = 0; a <= f.du; ++a)
                if (f.at(a, b) != 0) s += f.at(a, b) * w.at(a, b);
        return s;
    }
};

/// The coordinate `axis` of a tensor patch of B-spline `order` as a polynomial; net[k] the
/// control points (point (i, j) at i + order j).
template <int order, class T, class Net>
bivariate<T> tensor_coordinate(const Net& net, int axis) {
    using piece = bspline_piece<order>;
    bivariate<T> f(order - 1, order - 1);
    for (int j = 0; j < order; ++j)
        for (int i = 0; i < order; ++i) {
            const T& p = net[static_cast<std::size_t>(i + order * j)][static_cast<std::size_t>(axis)];
            if (p == 0) continue;
            for (int b = 0; b < order; ++b) {
                if (piece::coefficient[j][b] == 0) continue;
                const T pb = p * T(piece::coefficient[j][b]);
                for (int a = 0; a < order; ++a)
                    if (piece::coefficient[i][a] != 0) f.at(a, b) += pb * T(piece::coefficient[i][a]);
            }
        }
    const T scale = T(1) / T(piece::denominator * piece::denominator);
    for (auto& v : f.c) v *= scale;
    return f;
}

/// The coordinate `axis` of a Loop patch as a polynomial of total degree 4.
template <class T, class Net>
bivariate<T> loop_coordinate(const Net& net, int axis) {
    bivariate<T> f(4, 4);
    for (int k = 0; k < loop_basis::points; ++k) {
        const T& p = net[static_cast<std::size_t>(k)][static_cast<std::size_t>(axis)];
        if (p == 0) continue;
        for (int t = 0; t < loop_basis::monomials; ++t)
            if (loop_basis::numerator[k][t] != 0)
                f.at(loop_monomial_u(t), loop_monomial_v(t)) += p * T(static_cast<long>(loop_basis::numerator[k][t]));
    }
    const T scale = T(1) / T(static_cast<long>(loop_basis::denominator));
    for (auto& v : f.c) v *= scale;
    return f;
}

/// Adds the patch's M_{p,q,r}, p + q + r <= D, in the order of solid_moment_index, to `sums`,
/// from its coordinates as polynomials. The volume and the first moments with the cone fields
/// X / 3 and x_i X / 4, whose fluxes (1/3) det(X, X_u, X_v) and (x_i / 4) det(X, X_u, X_v) the
/// forms of exact_volume_forms.hpp also use, so that the pieces around extraordinary vertices
/// add to the regular ones; the second moments with the field (x^{p+1} y^q z^r / (p + 1), 0, 0)
/// (only meshes without such pieces have them exactly).
template <int D, class T>
void add_exact_patch(const bivariate<T>& x, const bivariate<T>& y, const bivariate<T>& z, bool triangle,
                     T (&sums)[solid_moment_count(2)]) {
    const bivariate<T> xu = derivative(x, true), xv = derivative(x, false);
    const bivariate<T> yu = derivative(y, true), yv = derivative(y, false);
    const bivariate<T> zu = derivative(z, true), zv = derivative(z, false);
    const bivariate<T> normal_x = difference(product(yu, zv), product(yv, zu));
    const bivariate<T> normal_y = difference(product(zu, xv), product(zv, xu));
    const bivariate<T> normal_z = difference(product(xu, yv), product(xv, yu));
    const bivariate<T> g = product(x, normal_x);  // x n_x: the integrand of the x field
    const pairing<T> with_g(g, D * x.du, D * x.dv, triangle);
    bivariate<T> one(0, 0);
    one.at(0, 0) = 1;
    const bivariate<T> cone = sum(sum(g, product(y, normal_y)), product(z, normal_z));  // det(X, X_u, X_v)
    const pairing<T> with_cone(cone, x.du, x.dv, triangle);
    sums[0] += with_cone(one) / T(3);
    if constexpr (D >= 1) {  // the cone field x_i X / 4, as the first-moment forms
        sums[1] += with_cone(x) / T(4);
        sums[2] += with_cone(y) / T(4);
        sums[3] += with_cone(z) / T(4);
        if constexpr (D >= 2) {
            sums[4] += with_g(product(x, x)) / T(3);
            sums[5] += with_g(product(x, y)) / T(2);
            sums[6] += with_g(product(x, z)) / T(2);
            sums[7] += with_g(product(y, y));
            sums[8] += with_g(product(y, z));
            sums[9] += with_g(product(z, z));
        }
    }
}

}  // namespace submoments::detail
