// SPDX-License-Identifier: MIT
#pragma once
// A solid's mass properties (solid.hpp's solid_mass_data) from its moments about a reference
// point near it: the centre and the central second moments are formed in that frame, so a body
// far from the origin loses nothing to cancellation. The principal moments and axes are the
// eigenvalues and eigenvectors of the inertia tensor, by cyclic Jacobi rotations in double;
// for an exact type they are computed in double from the exact tensor (divided exactly by its
// largest entry first, so any size fits double) and stored back, except for a tensor that is
// diagonal already, whose eigenvalues and axes are exact.

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "../../solid.hpp"
#include "../../status.hpp"
#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

/// Eigenvalues (largest first) and a right-handed frame of eigenvectors (columns) of the
/// symmetric a, by cyclic Jacobi rotations.
inline void symmetric_eigen(const double (&a_in)[3][3], double (&value)[3], double (&vector)[3][3]) {
    double a[3][3];
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = a_in[i][j];
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = math::fabs(a[0][1]) + math::fabs(a[0][2]) + math::fabs(a[1][2]);
        const double diagonal = math::fabs(a[0][0]) + math::fabs(a[1][1]) + math::fabs(a[2][2]);
        if (off == 0 || off <= 1e-300 || off < std::numeric_limits<double>::epsilon() * 1e-3 * diagonal) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0) continue;
                const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
                const double t = (theta >= 0 ? 1.0 : -1.0) / (math::fabs(theta) + math::sqrt(theta * theta + 1));
                const double c = 1 / math::sqrt(t * t + 1);
                const double s = t * c;
                for (int k = 0; k < 3; ++k) {  // a <- a J
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {  // a <- J^T a
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
    int order[3] = {0, 1, 2};
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (a[order[j]][order[j]] > a[order[i]][order[i]]) std::swap(order[i], order[j]);
    for (int k = 0; k < 3; ++k) {
        value[k] = a[order[k]][order[k]];
        for (int i = 0; i < 3; ++i) vector[i][k] = v[i][order[k]];
    }
    const double det = vector[0][0] * (vector[1][1] * vector[2][2] - vector[1][2] * vector[2][1]) -
                       vector[0][1] * (vector[1][0] * vector[2][2] - vector[1][2] * vector[2][0]) +
                       vector[0][2] * (vector[1][0] * vector[2][1] - vector[1][1] * vector[2][0]);
    if (det < 0)
        for (int i = 0; i < 3; ++i) vector[i][2] = -vector[i][2];
}

/// Principal moments (largest first) and axes of the symmetric tensor t in the arithmetic C.
template <class C>
void principal_frame(const C (&t)[3][3], C (&value)[3], C (&axis)[3][3]) {
    const bool diagonal = t[0][1] == 0 && t[0][2] == 0 && t[1][2] == 0;
    if (diagonal) {  // exact: a permutation of the axes
        int order[3] = {0, 1, 2};
        for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j)
                if (t[order[j]][order[j]] > t[order[i]][order[i]]) std::swap(order[i], order[j]);
        for (int k = 0; k < 3; ++k) {
            value[k] = t[order[k]][order[k]];
            for (int i = 0; i < 3; ++i) axis[i][k] = i == order[k] ? C(1) : C(0);
        }
        // An odd permutation is a reflection: the last axis turned round makes it a rotation.
        const bool odd = (order[0] > order[1]) + (order[0] > order[2]) + (order[1] > order[2]) == 1 ||
                         (order[0] > order[1]) + (order[0] > order[2]) + (order[1] > order[2]) == 3;
        if (odd)
            for (int i = 0; i < 3; ++i) axis[i][2] = -axis[i][2];
        return;
    }
    C largest = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const C v = t[i][j] < 0 ? C(-t[i][j]) : t[i][j];
            if (v > largest) largest = v;
        }
    double a[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = surface_number<C>::to_double(C(t[i][j] / largest));
    double ev[3], vec[3][3];
    symmetric_eigen(a, ev, vec);
    for (int k = 0; k < 3; ++k) {
        value[k] = C(ev[k]) * largest;
        for (int i = 0; i < 3; ++i) axis[i][k] = C(vec[i][k]);
    }
}

/// The mass data of a body with density `density` from its moments M_{p,q,r} (p + q + r <= 2,
/// in the order of solid_moment_index) about the reference point r. A body whose volume is
/// negative (faces oriented inwards) is taken with every moment negated, so its mass is
/// positive. `tolerance` is the volume's rounding bound: a volume within it is zero_area.
template <class T, class C>
result<solid_mass_data<T>> solid_mass_from(const C (&moment)[solid_moment_count(2)], const std::array<C, 3>& r,
                                           const C& tolerance, const C& density) {
    using R = result<solid_mass_data<T>>;
    using number = surface_number<T>;
    for (const C& v : moment)
        if (!number::finite(v)) return R(status::non_finite_input);
    if (!number::finite(density)) return R(status::non_finite_input);
    C m[solid_moment_count(2)];
    const bool inward = moment[0] < 0;
    for (int k = 0; k < solid_moment_count(2); ++k) m[k] = inward ? C(-moment[k]) : moment[k];
    const C volume = m[0];
    if (!(volume > tolerance)) return R(status::zero_area);
    const C c[3] = {m[solid_moment_index(1, 0, 0)] / volume, m[solid_moment_index(0, 1, 0)] / volume,
                    m[solid_moment_index(0, 0, 1)] / volume};
    for (const C& v : c)
        if (!number::finite(v)) return R(status::zero_area);  // the centre overflows
    // Central second moments: mu_ij = M_ij - V c_i c_j, in the reference frame.
    const auto raw = [&](int i, int j) {
        int e[3] = {0, 0, 0};
        ++e[i];
        ++e[j];
        return m[solid_moment_index(e[0], e[1], e[2])];
    };
    C mu[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) mu[i][j] = raw(i, j) - volume * c[i] * c[j];
    C inertia[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            inertia[i][j] = i == j ? C(density * (mu[(i + 1) % 3][(i + 1) % 3] + mu[(i + 2) % 3][(i + 2) % 3]))
                                   : C(-(density * mu[i][j]));
    inertia[1][0] = inertia[0][1];  // exactly symmetric
    inertia[2][0] = inertia[0][2];
    inertia[2][1] = inertia[1][2];
    C value[3], axis[3][3];
    principal_frame(inertia, value, axis);
    solid_mass_data<T> out;
    bool fits = true;
    const auto put = [&](const C& v, T& to) { fits = fits && number::finite(v) && number::narrow(v, to); };
    put(density * volume, out.mass);
    for (std::size_t i = 0; i < 3; ++i) put(C(r[i] + c[i]), out.center[i]);
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) {
            put(inertia[i][j], out.inertia[i][j]);
            put(axis[i][j], out.principal_axes[i][j]);
        }
    for (std::size_t k = 0; k < 3; ++k) put(value[k], out.principal_moments[k]);
    return fits ? R(std::move(out)) : R(status::non_finite_input);
}

}  // namespace submoments::detail
