#pragma once
// The floating-point contraction: raw moments of a closed curve from its (already shifted)
// control points and a scheme's double table. This is the one place that touches the table
// layout for float/double. The kernels live in their own headers: chunk_frame.hpp (the chunked
// structure-of-arrays copy and the lanes), grouped_kernel.hpp (the table, regrouped at compile
// time, for every scheme) and gauss_kernel.hpp (quadrature for the B-spline schemes).
//
// Rounding: each facet's value (a short sum of coefficient * coordinate products, in groups
// with a common factor) is formed in plain arithmetic, with an error of up to about (terms per
// facet + 2) roundings of the sum of the magnitudes of its products; only the sum across the n facets is compensated, so the
// number of facets adds about one rounding of the total. The error of a moment is therefore
// bounded by a small multiple of eps times the sum of |coefficient * product| over facets and
// terms, not by one rounding of the total: when the moment is much smaller than that sum (a
// nearly degenerate curve), its relative error is large. The chunks (256 facets, summed in L
// lanes in a fixed order) add a few roundings of the chunk's total, not of the curve's. The
// B-spline schemes' quadrature (degrees >= 1) rounds its nodes and weights once, which adds
// about (nodes + m) roundings of the same magnitudes.

#include <array>
#include <cstddef>

#include "chunk_frame.hpp"
#include "gauss_kernel.hpp"
#include "grouped_kernel.hpp"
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

/// Lanes of the per-chunk sums over facets: 8 doubles are four SSE2 (two AVX) vectors.
inline constexpr int contract_lanes = 8;

/// Adds the raw moments M_{p,q}, p + q <= D, in the order of moment_index, of the n >= 1 points
/// local(i) = (x, y) of type C (indices wrap) to `out`, and to `area_magnitude` the sum over
/// facets and terms of |coefficient * product| for M_{0,0} (the scale of its rounding error).
///   M_{p,q} = sum_k sum_t coefficient[t] prod_{i<=p} x[k + o_i] prod_{i<=q} y[k + o_{p+1+i}].
template <class Table, int D, class C, class Local>
void contract(const Local& local, std::size_t n, C (&out)[moment_count(D)], C& area_magnitude) {
    constexpr int count = moment_count(D);
    std::array<compensated_sum<C>, count> total{};
    compensated_sum<C> magnitude;
    for_each_chunk<Table::support, C>(local, n, [&](const C* frame, int facets) {
        C sums[count];
        C mag = 0;
        grouped_chunk<Table, D, contract_lanes, true>(frame, facets, sums, mag);
        for (int mu = 0; mu < count; ++mu) total[mu].add(sums[mu]);
        magnitude.add(mag);
    });
    for (int mu = 0; mu < count; ++mu) out[mu] += total[mu].value();
    area_magnitude += magnitude.value();
}

/// The same without the magnitude.
template <class Table, int D, class C, class Local>
void contract(const Local& local, std::size_t n, C (&out)[moment_count(D)]) {
    C magnitude = 0;
    contract<Table, D>(local, n, out, magnitude);
}

/// contract() for a scheme: the B-spline schemes take M_{0,0} and its magnitude from the table
/// (so zero-area detection is the table's) and the moments of degree >= 1 from quadrature.
template <class Scheme, int D, class C, class Local>
void contract_scheme(const Local& local, std::size_t n, C (&out)[moment_count(D)], C& area_magnitude) {
    using table = double_table<Scheme>;
    constexpr int m = bspline_order<Scheme>;
    if constexpr (m == 0 || D == 0) {
        contract<table, D>(local, n, out, area_magnitude);
    } else {
        static_assert(m == table::support, "a B-spline facet has m control points");
        constexpr int count = moment_count(D);
        std::array<compensated_sum<C>, count> total{};
        compensated_sum<C> magnitude;
        for_each_chunk<m, C>(local, n, [&](const C* frame, int facets) {
            C area[1];
            C mag = 0;
            grouped_chunk<table, 0, contract_lanes, true>(frame, facets, area, mag);
            C sums[count];
            gauss_chunk<m, D, contract_lanes, chunk_frame<C, m>::y_start>(frame, facets, sums);
            total[0].add(area[0]);
            for (int mu = 1; mu < count; ++mu) total[mu].add(sums[mu]);
            magnitude.add(mag);
        });
        for (int mu = 0; mu < count; ++mu) out[mu] += total[mu].value();
        area_magnitude += magnitude.value();
    }
}

}  // namespace submoments::detail
