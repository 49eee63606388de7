#pragma once
// The floating-point contraction: raw moments of a closed curve from its (already shifted)
// control points and a scheme's double table. This is the one place that touches the table
// layout for float/double, so a faster contraction can replace this header alone.
//
// Rounding: each facet's value (a short sum of coefficient * coordinate products) is formed in
// plain arithmetic, with an error of up to about (terms per facet + 2) roundings of the sum of
// the magnitudes of its products; only the sum across the n facets is compensated, so the
// number of facets adds about one rounding of the total. The error of a moment is therefore
// bounded by a small multiple of eps times the sum of |coefficient * product| over facets and
// terms, not by one rounding of the total: when the moment is much smaller than that sum (a
// nearly degenerate curve), its relative error is large.

#include <array>
#include <cstddef>

#include "moment_index.hpp"

namespace submoments::detail {

/// Sum with a running compensation term (Knuth's two-sum, branch free): adding many facet
/// contributions costs about one rounding of the total instead of one per facet.
template <class C>
struct compensated_sum {
    C sum = 0;
    C compensation = 0;

    void add(C v) {
        const C s = sum + v;
        const C v_part = s - sum;
        compensation += (sum - (s - v_part)) + (v - v_part);
        sum = s;
    }
    C value() const { return sum + compensation; }
};

/// Adds the raw moments M_{p,q}, p + q <= D, in the order of moment_index, of the n >= 1 points
/// local(i) = (x, y) of type C (indices wrap) to `out`, and to `area_magnitude` the sum over
/// facets and terms of |coefficient * product| for M_{0,0} (the scale of its rounding error).
///   M_{p,q} = sum_k sum_t coefficient[t] prod_{i<=p} x[k + o_i] prod_{i<=q} y[k + o_{p+1+i}].
template <class Table, int D, class C, class Local>
void contract(const Local& local, std::size_t n, C (&out)[moment_count(D)], C& area_magnitude) {
    constexpr int m = Table::support;
    constexpr int count = moment_count(D);

    // The m points of the current facet; the window slides by one point per facet.
    std::array<C, m> wx{};
    std::array<C, m> wy{};
    for (int j = 0; j < m; ++j) {
        const auto p = local(static_cast<std::size_t>(j) % n);
        wx[j] = p[0];
        wy[j] = p[1];
    }
    std::size_t next = static_cast<std::size_t>(m) % n;

    std::array<compensated_sum<C>, count> total{};
    C magnitude = 0;
    for (std::size_t k = 0; k < n; ++k) {
        int mu = 0;
        for (int d = 0; d <= D; ++d) {
            for (int q = 0; q <= d; ++q, ++mu) {
                const int p = d - q;
                C facet = 0;
                for (auto t = Table::term_begin[mu]; t < Table::term_begin[mu + 1]; ++t) {
                    const auto& o = Table::term_offsets[t];
                    C product = Table::term_coefficients[t];
                    for (int i = 0; i <= p; ++i) product *= wx[o[i]];
                    for (int i = 0; i <= q; ++i) product *= wy[o[p + 1 + i]];
                    if (d == 0) magnitude += product < 0 ? -product : product;
                    facet += product;
                }
                total[mu].add(facet);
            }
        }
        for (int j = 0; j + 1 < m; ++j) {
            wx[j] = wx[j + 1];
            wy[j] = wy[j + 1];
        }
        const auto p = local(next);
        wx[m - 1] = p[0];
        wy[m - 1] = p[1];
        if (++next == n) next = 0;
    }
    for (int mu = 0; mu < count; ++mu) out[mu] += total[mu].value();
    area_magnitude += magnitude;
}

/// The same without the magnitude.
template <class Table, int D, class C, class Local>
void contract(const Local& local, std::size_t n, C (&out)[moment_count(D)]) {
    C magnitude = 0;
    contract<Table, D>(local, n, out, magnitude);
}

}  // namespace submoments::detail
