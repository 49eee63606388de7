#pragma once
// The table-driven kernel, for every scheme: the global-form table regrouped at compile time
// (constexpr arrays, no heap, no run-time initialisation) and evaluated by a run-time loop.
//
// The table is sorted by offsets, so the terms of a moment that share all offsets but the last
// (always a y) are consecutive: a group. A term is c * prefix * leaf, and a group is evaluated
//   out[mu][f] += prefix(f) * (sum over its terms of c * leaf(f)):
// one multiply-add per term plus d multiplies and one multiply-add per group. The loop over the
// chunk's facets f is innermost, with a group's offsets and coefficients loop-invariant: the
// loop vectoriser's easy case (no reduction), and every facet's sum is an independent chain
// (this replaces rotating partial accumulators, which a lane loop of 4-16 facets needed and
// which GCC then failed to vectorise). The facets are summed in L lanes once per chunk.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "chunk_frame.hpp"
#include "moment_index.hpp"

namespace submoments::detail {

namespace grouping {

constexpr int degree_of(int mu) {
    int d = 0;
    while (moment_count(d) <= mu) ++d;
    return d;
}

template <class Table>
constexpr int moment_of(std::size_t t) {
    int mu = 0;
    while (Table::term_begin[mu + 1] <= t) ++mu;
    return mu;
}

/// Terms a and b (of the same moment) differ only in their last offset.
template <class Table>
constexpr bool same_prefix(std::size_t a, std::size_t b, int width) {
    for (int i = 0; i + 1 < width; ++i)
        if (Table::term_offsets[a][i] != Table::term_offsets[b][i]) return false;
    return true;
}

template <class Table, int D>
constexpr std::size_t count_groups() {
    std::size_t groups = 0;
    for (int mu = 0; mu < moment_count(D); ++mu) {
        const int width = degree_of(mu) + 2;
        for (std::size_t t = Table::term_begin[mu]; t < Table::term_begin[mu + 1]; ++t)
            if (t == Table::term_begin[mu] || !same_prefix<Table>(t - 1, t, width)) ++groups;
    }
    return groups;
}

/// One group of moment mu: d + 1 prefix factors and the terms [leaf_begin, leaf_end), factors
/// as frame indices (x at i, y at y_start + i, relative to the facet).
template <int D>
struct group {
    std::uint16_t mu = 0;
    std::uint16_t factor[D + 1] = {};
    std::uint32_t leaf_begin = 0;
    std::uint32_t leaf_end = 0;
};

template <class Table, int D>
struct program {
    static constexpr int m = Table::support;
    static constexpr int y_start = chunk_frame<double, m>::y_start;
    static constexpr std::size_t terms = Table::term_begin[moment_count(D)];
    static constexpr std::size_t group_count = count_groups<Table, D>();

    struct arrays {
        std::array<group<D>, group_count> groups{};
        std::array<std::uint16_t, terms> leaf{};   // frame index of each term's last factor
        std::array<std::size_t, D + 2> degree_begin{};  // first group of each degree
    };

    static constexpr arrays make() {
        arrays a{};
        std::size_t g = 0;
        for (int mu = 0; mu < moment_count(D); ++mu) {
            const int d = degree_of(mu);
            const int width = d + 2;
            const int xs = d - (mu - (d == 0 ? 0 : moment_count(d - 1))) + 1;  // p + 1
            if (mu == (d == 0 ? 0 : moment_count(d - 1))) a.degree_begin[d] = g;
            for (std::size_t t = Table::term_begin[mu]; t < Table::term_begin[mu + 1]; ++t) {
                const auto& o = Table::term_offsets[t];
                a.leaf[t] = static_cast<std::uint16_t>(y_start + o[width - 1]);
                if (t != Table::term_begin[mu] && same_prefix<Table>(t - 1, t, width)) {
                    a.groups[g - 1].leaf_end = static_cast<std::uint32_t>(t + 1);
                    continue;
                }
                group<D>& gr = a.groups[g++];
                gr.mu = static_cast<std::uint16_t>(mu);
                for (int i = 0; i + 1 < width; ++i)
                    gr.factor[i] = static_cast<std::uint16_t>((i < xs ? 0 : y_start) + o[i]);
                gr.leaf_begin = static_cast<std::uint32_t>(t);
                gr.leaf_end = static_cast<std::uint32_t>(t + 1);
            }
        }
        a.degree_begin[D + 1] = g;
        return a;
    }
};

/// The program of (Table, D), built once at compile time.
template <class Table, int D>
inline constexpr auto program_data = program<Table, D>::make();

}  // namespace grouping

/// Facet f of the chunk adds (prod of the d + 1 prefix factors) * sum to out[f]; with
/// Magnitude also |prefix| * abs_sum to mag[f] (d = 0 only).
template <int d, bool Magnitude, class C>
inline void group_apply(const C* frame, int count, const std::uint16_t* factor, const C* sum,
                        const C* abs_sum, C* out, C* mag) {
    const C* v[d + 1];
    for (int i = 0; i <= d; ++i) v[i] = frame + factor[i];
    for (int f = 0; f < count; ++f) {
        C prefix = v[0][f];
        static_for<d>([&](auto i) { prefix *= v[decltype(i)::value + 1][f]; });
        out[f] += prefix * sum[f];
        if constexpr (Magnitude) mag[f] += std::fabs(prefix) * abs_sum[f];
    }
}

/// sum[f] (+)= sum over k <= 4 leaves of c * leaf, abs_sum likewise with |c * leaf|.
template <int k, bool First, bool Magnitude, class C>
inline void leaf_pass(const C* frame, int count, const double* coefficient, const std::uint16_t* leaf,
                      C* sum, C* abs_sum) {
    C c[k];
    const C* v[k];
    for (int t = 0; t < k; ++t) c[t] = C(coefficient[t]), v[t] = frame + leaf[t];
    for (int f = 0; f < count; ++f) {
        C s = First ? C(0) : sum[f];
        C a = First || !Magnitude ? C(0) : abs_sum[f];
        static_for<k>([&](auto i) {
            constexpr int t = decltype(i)::value;
            const C product = c[t] * v[t][f];
            s += product;
            if constexpr (Magnitude) a += std::fabs(product);  // fabs: no branch
        });
        sum[f] = s;
        if constexpr (Magnitude) abs_sum[f] = a;
    }
}

/// The fast path for k <= 4 leaves: one loop over the facets.
template <int d, int k, bool Magnitude, class C>
inline void group_fused(const C* frame, int count, const std::uint16_t* factor, const double* coefficient,
                        const std::uint16_t* leaf, C* out, C* mag) {
    const C* p[d + 1];
    for (int i = 0; i <= d; ++i) p[i] = frame + factor[i];
    C c[k];
    const C* v[k];
    for (int t = 0; t < k; ++t) c[t] = C(coefficient[t]), v[t] = frame + leaf[t];
    for (int f = 0; f < count; ++f) {
        C prefix = p[0][f];
        static_for<d>([&](auto i) { prefix *= p[decltype(i)::value + 1][f]; });
        C s = c[0] * v[0][f];
        C a = Magnitude ? std::fabs(s) : C(0);
        static_for<k - 1>([&](auto i) {
            constexpr int t = decltype(i)::value + 1;
            const C product = c[t] * v[t][f];
            s += product;
            if constexpr (Magnitude) a += std::fabs(product);
        });
        out[f] += prefix * s;
        if constexpr (Magnitude) mag[f] += std::fabs(prefix) * a;
        (void)a;
    }
}

/// The groups of degree d over the whole chunk: facets are the innermost loop (the loop
/// vectoriser's case: no reduction, each facet writes its own out[mu][f]); the leaves of a
/// group are taken four at a time, the count dispatched to a fixed-width loop.
template <class Table, int D, int d, bool Magnitude, class C>
inline void grouped_degree(const C* frame, int count, C (*out)[frame_chunk], C* mag) {
    const auto& data = grouping::program_data<Table, D>;
    const double* coefficient = Table::term_coefficients;
    alignas(64) C sum[frame_chunk];
    alignas(64) C abs_sum[Magnitude ? frame_chunk : 1];
    for (std::size_t g = data.degree_begin[d]; g < data.degree_begin[d + 1]; ++g) {
        const grouping::group<D>& gr = data.groups[g];
        const int mu = gr.mu;
        const std::uint32_t b = gr.leaf_begin;
        const std::uint32_t k = gr.leaf_end - b;
        if (k <= 4) {
            const auto fused = [&](auto width) {
                group_fused<d, decltype(width)::value, Magnitude>(frame, count, gr.factor, coefficient + b,
                                                                  data.leaf.data() + b, out[mu], mag);
            };
            switch (k) {
                case 1: fused(std::integral_constant<int, 1>{}); break;
                case 2: fused(std::integral_constant<int, 2>{}); break;
                case 3: fused(std::integral_constant<int, 3>{}); break;
                default: fused(std::integral_constant<int, 4>{}); break;
            }
            continue;
        }
        for (std::uint32_t t = b; t < b + k; t += 4) {
            const std::uint32_t w = b + k - t < 4 ? b + k - t : 4;
            const auto pass = [&](auto width, auto first) {
                leaf_pass<decltype(width)::value, decltype(first)::value, Magnitude>(
                    frame, count, coefficient + t, data.leaf.data() + t, sum, abs_sum);
            };
            const auto by_width = [&](auto first) {
                switch (w) {
                    case 1: pass(std::integral_constant<int, 1>{}, first); break;
                    case 2: pass(std::integral_constant<int, 2>{}, first); break;
                    case 3: pass(std::integral_constant<int, 3>{}, first); break;
                    default: pass(std::integral_constant<int, 4>{}, first); break;
                }
            };
            if (t == b) by_width(std::true_type{});
            else by_width(std::false_type{});
        }
        group_apply<d, Magnitude>(frame, count, gr.factor, sum, abs_sum, out[mu], mag);
    }
}

template <class Table, int D, bool Magnitude, class C, int... d>
inline void grouped_degrees(const C* frame, int count, C (*out)[frame_chunk], C* mag,
                            std::integer_sequence<int, d...>) {
    grouped_degree<Table, D, 0, Magnitude>(frame, count, out, mag);
    (grouped_degree<Table, D, d + 1, false>(frame, count, out, mag), ...);
}

/// Sum of out[0 .. count) in L lanes, then the lanes pairwise: a fixed order.
template <int L, class C>
inline C sum_facets(C* out, int count) {
    for (int f = count; f % L != 0; ++f) out[f] = 0;
    C v[L] = {};
    for (int f = 0; f < count; f += L)
        for (int j = 0; j < L; ++j) v[j] += out[f + j];
    return sum_lanes<L>(v);
}

/// The chunk's moments into sums[mu] and, with Magnitude, its M_{0,0} magnitude.
template <class Table, int D, int L, bool Magnitude, class C>
void grouped_chunk(const C* frame, int count, C (&sums)[moment_count(D)], C& magnitude) {
    static_assert(frame_chunk % L == 0, "whole lane groups per chunk");
    alignas(64) C out[moment_count(D)][frame_chunk];
    alignas(64) C mag[Magnitude ? frame_chunk : 1];
    for (int mu = 0; mu < moment_count(D); ++mu)
        for (int f = 0; f < count; ++f) out[mu][f] = 0;
    if constexpr (Magnitude)
        for (int f = 0; f < count; ++f) mag[f] = 0;
    grouped_degrees<Table, D, Magnitude>(frame, count, out, mag, std::make_integer_sequence<int, D>{});
    for (int mu = 0; mu < moment_count(D); ++mu) sums[mu] = sum_facets<L>(out[mu], count);
    if constexpr (Magnitude) magnitude = sum_facets<L>(mag, count);
}

}  // namespace submoments::detail
