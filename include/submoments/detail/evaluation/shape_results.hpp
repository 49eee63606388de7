// SPDX-License-Identifier: MIT
#pragma once
// From local moments to OpenCV's descriptors (shape_moments.hpp): spatial, central and
// normalised central moments through degree 3, and Hu's seven invariants. The result type comes
// in as a template argument, as in moment_results.hpp.

#include <array>
#include <type_traits>
#include <utility>

#include "../../status.hpp"
#include "../numeric/moment_index.hpp"
#include "../numeric/moment_shift.hpp"
#include "evaluate.hpp"
#include "local_centroid.hpp"
#include "orientation.hpp"

namespace submoments::detail {


// Hu's invariants from the second-order nu and from x_pq = nu_pq / sqrt(f) of the third order:
// each invariant is a polynomial of even degree in the third-order moments, so every product of
// two of them carries one factor f. With f = 1 the x are the nu themselves; with f = 1 / m00 they
// are mu_pq / m00^2, rational, and so is every invariant.
template <class C>
std::array<C, 7> hu_invariants(const C& n20, const C& n11, const C& n02, const C& x30, const C& x21,
                               const C& x12, const C& x03, const C& f) {
    const C d = n20 - n02;
    const C t0 = x30 + x12;
    const C t1 = x21 + x03;
    const C s0 = t0 * t0;
    const C s1 = t1 * t1;
    const C r0 = x30 - 3 * x12;
    const C r1 = 3 * x21 - x03;
    const C u0 = t0 * (s0 - 3 * s1);
    const C u1 = t1 * (3 * s0 - s1);
    return {n20 + n02,
            d * d + 4 * n11 * n11,
            (r0 * r0 + r1 * r1) * f,
            (s0 + s1) * f,
            (r0 * u0 + r1 * u1) * f * f,
            (d * (s0 - s1) + 4 * n11 * t0 * t1) * f,
            (r1 * u0 - r0 * u1) * f * f};
}

/// shape_moment_set<T> (`Shape`) of `local`.
template <class Shape, class T, class C>
result<Shape> shape_result(const local_moments<C, 3>& local) {
    using R = result<Shape>;
    const auto c = local_centroid<T>(local);
    if (c.state != status::ok) return R(c.state);
    C m[moment_count(3)];
    shift_moments<3>(local.m, local.ref_x, local.ref_y, m);
    // The central moments from the local frame, shifted by the centroid in that frame.
    C mu[moment_count(3)];
    shift_moments<3>(local.m, C(-c.x), C(-c.y), mu);
    mu[moment_index(1, 0)] = 0;
    mu[moment_index(0, 1)] = 0;
    const bool negate = negative_area(local);
    negate_all_if(negate, m);
    negate_all_if(negate, mu);
    const C& a = m[0];  // positive now
    const auto at = [](const C (&v)[moment_count(3)], int p, int q) -> const C& { return v[moment_index(p, q)]; };

    // Divided by m00 one factor at a time: m00^2 alone may overflow or underflow.
    const C n20 = at(mu, 2, 0) / a / a;
    const C n11 = at(mu, 1, 1) / a / a;
    const C n02 = at(mu, 0, 2) / a / a;
    // Third order: b_pq = mu_pq / m00^2 is rational, nu_pq = b_pq / sqrt(m00) is not.
    const C b[] = {at(mu, 3, 0) / a / a, at(mu, 2, 1) / a / a, at(mu, 1, 2) / a / a, at(mu, 0, 3) / a / a};
    const C root = evaluator<T>::square_root(a);
    const C n3[] = {b[0] / root, b[1] / root, b[2] / root, b[3] / root};
    // mpq_class: Hu's invariants from the b, so that no root enters them. Floating point: from
    // the nu, which are dimensionless, so that no intermediate grows with the size of the curve.
    std::array<C, 7> hu{};
    if constexpr (std::is_floating_point_v<C>) {
        hu = hu_invariants(n20, n11, n02, n3[0], n3[1], n3[2], n3[3], C(1));
    } else {
        hu = hu_invariants(n20, n11, n02, b[0], b[1], b[2], b[3], C(1 / a));
    }

    Shape r;
    bool fits = true;
    const auto put = [&](const C& v, T& out) {
        fits = fits && evaluator<T>::finite(v) && evaluator<T>::narrow(v, out);
    };
    T* const spatial[] = {&r.m00, &r.m10, &r.m01, &r.m20, &r.m11, &r.m02, &r.m30, &r.m21, &r.m12, &r.m03};
    for (int i = 0; i < moment_count(3); ++i) put(m[i], *spatial[i]);
    T* const central[] = {&r.mu20, &r.mu11, &r.mu02, &r.mu30, &r.mu21, &r.mu12, &r.mu03};
    for (int i = 0; i < 7; ++i) put(mu[moment_index(2, 0) + i], *central[i]);
    const C normalised[] = {n20, n11, n02, n3[0], n3[1], n3[2], n3[3]};
    T* const nu[] = {&r.nu20, &r.nu11, &r.nu02, &r.nu30, &r.nu21, &r.nu12, &r.nu03};
    for (int i = 0; i < 7; ++i) put(normalised[i], *nu[i]);
    for (std::size_t i = 0; i < 7; ++i) put(hu[i], r.hu[i]);
    return fits ? R(std::move(r)) : R(status::non_finite_input);
}

}  // namespace submoments::detail
