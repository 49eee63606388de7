// SPDX-License-Identifier: MIT
#pragma once
// The order of the moments in the tables and in moment_set: by degree d = p + q, then by q.

namespace submoments::detail {

/// Number of moments M_{p,q} with p + q <= D.
constexpr int moment_count(int D) { return (D + 1) * (D + 2) / 2; }

/// Position of M_{p,q} in that order: mu(p, q) = (p+q)(p+q+1)/2 + q.
constexpr int moment_index(int p, int q) { return (p + q) * (p + q + 1) / 2 + q; }

/// The degree p + q of the moment at position mu.
constexpr int moment_degree(int mu) {
    int d = 0;
    while (moment_count(d) <= mu) ++d;
    return d;
}

/// q of the moment at position mu.
constexpr int moment_q(int mu) { return mu - moment_count(moment_degree(mu) - 1); }

/// p of the moment at position mu.
constexpr int moment_p(int mu) { return moment_degree(mu) - moment_q(mu); }

}  // namespace submoments::detail

namespace submoments::detail {

/// Number of moments M_{p,q,r} of a solid with p + q + r <= D.
constexpr int solid_moment_count(int D) { return (D + 1) * (D + 2) * (D + 3) / 6; }

/// Position of M_{p,q,r} in the order of solid moment sets: by degree d = p + q + r, then by
/// p from d down, then by r (M000, M100, M010, M001, M200, M110, M101, M020, M011, M002, ...).
constexpr int solid_moment_index(int p, int q, int r) {
    return solid_moment_count(p + q + r - 1) + moment_count(q + r - 1) + r;
}

}  // namespace submoments::detail
