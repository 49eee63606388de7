// SPDX-License-Identifier: MIT
#pragma once
// The table-driven kernel, for every scheme: the global-form table regrouped at compile time
// (constexpr arrays, no heap, no run-time initialisation) and evaluated on blocks of facets.
//
// The table is sorted by offsets, so the terms of a moment that share all offsets but the last
// (always a y) are consecutive: a group, c * prefix * leaf summed as
//   prefix * (sum over the group's terms of c * leaf).
// A group's leaves are nearly always consecutive points, so they are stored as a run
// (first leaf, count) with zero coefficients for the few gaps: a term is then one coefficient
// and one load at a fixed distance from the previous one, no index to look up.
//
// A block is one vector of W consecutive facets; facet f's value of a factor at offset o is
// frame[f + o], so the block reads a factor as one vector load. The m leaf vectors y[0 .. m-1]
// of a block are loaded once and, since each run's first leaf and length are template
// arguments, stay in registers for all its groups. Every facet has its own lane, nothing is
// reassociated: the compiler needs no fast-math, and the lanes are summed in a fixed order once
// per chunk. Templates over index packs, not loops, make the indices constant: the compilers
// unroll loops only after they have decided which arrays live in registers.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>

#include "chunk_frame.hpp"
#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
#include "simd.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

namespace table_program {

/// Offset `slot` of term t.
template <class Table>
constexpr int offset(std::size_t t, int slot) {
    return Table::term_offsets[t * Table::term_width + static_cast<std::size_t>(slot)];
}

/// Terms a and b (of the same moment) differ only in their last offset.
template <class Table>
constexpr bool same_prefix(std::size_t a, std::size_t b, int width) {
    const std::uint8_t* const x = Table::term_offsets + a * Table::term_width;
    const std::uint8_t* const y = Table::term_offsets + b * Table::term_width;
    for (int i = 0; i + 1 < width; ++i)
        if (x[i] != y[i]) return false;
    return true;
}

/// The first moment of degree d in the order of moment_index.
constexpr int first_moment(int d) { return d == 0 ? 0 : moment_count(d - 1); }

/// Calls f(mu, first term, end) for each group of the moments of degree D, in table order, from
/// the terms themselves.
template <class Table, int D, class F>
constexpr void scan_groups(F&& f) {
    for (int mu = first_moment(D); mu < moment_count(D); ++mu) {
        const int width = moment_degree(mu) + 2;
        std::size_t begin = Table::term_begin[mu];
        for (std::size_t t = begin + 1; t <= Table::term_begin[mu + 1]; ++t) {
            if (t == Table::term_begin[mu + 1] || !same_prefix<Table>(t - 1, t, width)) {
                f(mu, begin, t);
                begin = t;
            }
        }
    }
}

template <class Table, int D>
constexpr std::size_t group_count() {
    std::size_t groups = 0;
    scan_groups<Table, D>([&](int, std::size_t, std::size_t) { ++groups; });
    return groups;
}

/// The groups of the moments of degree D, scanned once: each its own constant, because compilers
/// bound the work of one constant expression (Clang: a million steps by default), and the
/// six-point table's degree 3 has 14 660 terms.
template <class Table, int D>
struct group_list {
    static constexpr std::size_t count = group_count<Table, D>();
    int moment[count] = {};
    std::size_t end[count] = {};  // one past the group's last term; it begins where the one before ends
    constexpr group_list() {
        std::size_t g = 0;
        scan_groups<Table, D>([&](int mu, std::size_t, std::size_t e) {
            moment[g] = mu;
            end[g] = e;
            ++g;
        });
    }
};

template <class Table, int D>
inline constexpr group_list<Table, D> groups_of{};

/// Calls f(mu, first term, end) for each group of the moments of degree D, in table order.
template <class Table, int D, class F>
constexpr void for_each_group(F&& f) {
    const group_list<Table, D>& groups = groups_of<Table, D>;
    std::size_t begin = Table::term_begin[first_moment(D)];
    for (std::size_t g = 0; g < groups.count; ++g) {
        f(groups.moment[g], begin, groups.end[g]);
        begin = groups.end[g];
    }
}

/// Coefficients once the gaps in the groups' leaf runs are filled with zeros.
template <class Table, int D>
constexpr std::size_t run_length() {
    std::size_t length = 0;
    for_each_group<Table, D>([&](int mu, std::size_t begin, std::size_t end) {
        const int last = moment_degree(mu) + 1;
        length += static_cast<std::size_t>(offset<Table>(end - 1, last) - offset<Table>(begin, last) + 1);
    });
    return length;
}

/// The prefix of a group: its d + 1 factors as frame indices (x at i, y at y_start + i,
/// relative to the facet). Always four slots (those past d + 1 unused), so that the kernel
/// reads a group's indices with one load instead of one per factor: loads, not arithmetic,
/// are what the kernel has least of.
template <int D>
struct alignas(8) prefix {
    static_assert(D <= 3, "four factors fit in one 64-bit word");
    std::uint16_t factor[4] = {};
};

/// Where factor[i] is in the 64-bit word of a prefix's four slots.
constexpr int factor_shift(int i) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    return 16 * (3 - i);
#else
    return 16 * i;
#endif
}

/// The program of the moments of degree D: their groups sorted by first leaf e and number of
/// leaves c (and by moment), so
/// that the kernel runs each (e, c) as its own loop with both constant: the leaves are then
/// the same few vectors for every group, kept in registers, each group's coefficients follow
/// the previous group's, and no loop over leaves mispredicts its exit once per group (as one
/// with a trip count that changes from group to group would).
template <class Table, int D>
struct program {
    static constexpr int m = Table::support;
    static constexpr int y_start = chunk_frame<m>::y_start;
    static constexpr std::size_t groups = group_list<Table, D>::count;
    static constexpr std::size_t coefficients = run_length<Table, D>();
    static constexpr int keys = moment_count(D) * m * (m + 1);

    static constexpr int key(int mu, int e, int c) { return (mu * m + e) * (m + 1) + c; }

    struct arrays {
        prefix<D> prefix_of[groups]{};
        double coefficient[coefficients]{};
        /// The groups with key(mu, e, c) are [begin[key], begin[key + 1]) (1 <= c <= m - e), their
        /// coefficients c at a time from coefficient_begin[key].
        std::size_t begin[keys + 1]{};
        std::size_t coefficient_begin[keys + 1]{};
    };

    static constexpr arrays make() {
        arrays a{};
        // Counting sort by key: count, then place each group and its coefficients.
        for_each_group<Table, D>([&](int mu, std::size_t begin, std::size_t end) {
            const int d = moment_degree(mu);
            const int e = offset<Table>(begin, d + 1);
            a.begin[key(mu, e, offset<Table>(end - 1, d + 1) - e + 1) + 1] += 1;
        });
        for (int k = 0; k < keys; ++k) {
            const std::size_t c = static_cast<std::size_t>(k % (m + 1));
            a.coefficient_begin[k + 1] = a.coefficient_begin[k] + a.begin[k + 1] * c;
            a.begin[k + 1] += a.begin[k];
        }
        std::size_t placed[keys]{};
        for_each_group<Table, D>([&](int mu, std::size_t begin, std::size_t end) {
            const int d = moment_degree(mu);
            const int xs = d - (mu - first_moment(d)) + 1;  // p + 1
            const int e = offset<Table>(begin, d + 1);
            const int c = offset<Table>(end - 1, d + 1) - e + 1;
            const int k = key(mu, e, c);
            prefix<D>& pr = a.prefix_of[a.begin[k] + placed[k]];
            for (int i = 0; i <= d; ++i)
                pr.factor[i] = static_cast<std::uint16_t>((i < xs ? 0 : y_start) + offset<Table>(begin, i));
            double* coefficient = a.coefficient + a.coefficient_begin[k] + placed[k] * static_cast<std::size_t>(c);
            for (std::size_t t = begin; t < end; ++t)
                coefficient[offset<Table>(t, d + 1) - e] = Table::term_coefficients[t];
            ++placed[k];
        });
        return a;
    }
};

/// The program of (Table, D), built once at compile time.
template <class Table, int D>
inline constexpr auto program_data = program<Table, D>::make();

}  // namespace table_program

/// Accumulators of a block: one vector per moment, and the magnitude of M_{0,0}.
template <class V, int moments>
struct block_sums {
    V moment[moments] = {};
    V area_magnitude = {};
};

/// The y vectors at the facet offsets 0 .. m-1 of a block: the leaves of every group.
template <class V, int y_start, int... e>
SUBMOMENTS_KERNEL_INLINE void load_leaves(const double* frame, V* y, std::integer_sequence<int, e...>) {
    (load(y[e], frame + y_start + e), ...);
}

/// sum over j of c[j] * y[e0 + j] (and of |c[j]| |y[e0 + j]|): a group's leaves, with the
/// first leaf and their number fixed, so that the y[...] are registers. From four leaves on in
/// two chains (even and odd j), so that a group waits for half as many multiply-adds in a row.
template <int e0, bool with_magnitude, class V, int... j>
SUBMOMENTS_KERNEL_INLINE void sum_leaves(const double* c, const V* y, const V* y_magnitude, V& sum,
                                              V& magnitude_sum, std::integer_sequence<int, j...>) {
    constexpr int leaves = sizeof...(j);
    if constexpr (leaves >= 4) {
        V odd{};
        ((j % 2 == 0 ? (sum += c[j] * y[e0 + j]) : (odd += c[j] * y[e0 + j])), ...);
        sum += odd;
    } else {
        ((sum += c[j] * y[e0 + j]), ...);
    }
    if constexpr (with_magnitude) ((magnitude_sum += math::fabs(c[j]) * y_magnitude[e0 + j]), ...);
}

/// Adds the groups of the run key(mu, e0, leaves) to the accumulators, alternating between two
/// of them: each group's multiply-add then waits for the one two groups back, not for the
/// previous one.
template <class Table, int D, int mu, int e0, int leaves, class V>
SUBMOMENTS_KERNEL_INLINE void add_run(const double* frame, const V* y, const V* y_magnitude, V (&acc)[2],
                                           V (&acc_magnitude)[2]) {
    using program_type = table_program::program<Table, D>;
    const auto& program = table_program::program_data<Table, D>;
    constexpr int d = moment_degree(mu);
    constexpr bool with_magnitude = mu == 0;
    constexpr int key = program_type::key(mu, e0, leaves);
    constexpr std::size_t begin = program.begin[key];
    constexpr std::size_t end = program.begin[key + 1];
    if constexpr (end > begin) {  // most runs have no group
        const auto add_group = [&](std::size_t g, const double* coefficient, V& into, V& into_magnitude)
                                   SUBMOMENTS_INLINE_LAMBDA {
            std::uint64_t word;
            std::memcpy(&word, program.prefix_of[g].factor, sizeof word);
            V product_of_prefix;
            load(product_of_prefix, frame + ((word >> table_program::factor_shift(0)) & 0xffff));
            for (int i = 1; i <= d; ++i) {
                V factor;
                load(factor, frame + ((word >> table_program::factor_shift(i)) & 0xffff));
                product_of_prefix *= factor;
            }
            V sum{};
            V magnitude_sum{};
            sum_leaves<e0, with_magnitude>(coefficient, y, y_magnitude, sum, magnitude_sum,
                                           std::make_integer_sequence<int, leaves>{});
            into += product_of_prefix * sum;
            if constexpr (with_magnitude) {
                V prefix_magnitude;
                absolute(prefix_magnitude, product_of_prefix);
                into_magnitude += prefix_magnitude * magnitude_sum;
            }
        };
        const double* coefficient = program.coefficient + program.coefficient_begin[key];
        std::size_t g = begin;
        for (; g + 2 <= end; g += 2, coefficient += 2 * leaves) {
            add_group(g, coefficient, acc[0], acc_magnitude[0]);
            add_group(g + 1, coefficient + leaves, acc[1], acc_magnitude[1]);
        }
        if (g < end) add_group(g, coefficient, acc[0], acc_magnitude[0]);
    }
}

/// Every run of moment mu with first leaf e0.
template <class Table, int D, int mu, int e0, class V, int... c>
SUBMOMENTS_KERNEL_INLINE void add_runs(const double* frame, const V* y, const V* y_magnitude, V (&acc)[2],
                                            V (&acc_magnitude)[2], std::integer_sequence<int, c...>) {
    (add_run<Table, D, mu, e0, c + 1>(frame, y, y_magnitude, acc, acc_magnitude), ...);
}

template <class Table, int D, int mu, class V, int... e0>
SUBMOMENTS_KERNEL_INLINE void add_all_runs(const double* frame, const V* y, const V* y_magnitude, V (&acc)[2],
                                                V (&acc_magnitude)[2], std::integer_sequence<int, e0...>) {
    constexpr int m = Table::support;
    (add_runs<Table, D, mu, e0>(frame, y, y_magnitude, acc, acc_magnitude,
                                std::make_integer_sequence<int, m - e0>{}),
     ...);
}

/// Adds the groups of moment mu (of degree D) to the block at `frame` (already advanced to its
/// first facet).
template <class Table, int D, int mu, class V, int M>
SUBMOMENTS_KERNEL_INLINE void table_moment(const double* frame, block_sums<V, M>& sums) {
    static_assert(M >= moment_count(D), "room for every moment");
    constexpr int m = Table::support;
    constexpr bool with_magnitude = mu == 0;
    V y[m];
    V y_magnitude[m];  // |y|, for M_{0,0}'s magnitude
    load_leaves<V, table_program::program<Table, D>::y_start>(frame, y, std::make_integer_sequence<int, m>{});
    if constexpr (with_magnitude)  // unrolled: a loop kept y[] in memory at -O2
        unrolled<m>([&](auto e) SUBMOMENTS_INLINE_LAMBDA { absolute(y_magnitude[e], y[e]); });
    V acc[2] = {};
    V acc_magnitude[2] = {};
    add_all_runs<Table, D, mu>(frame, y, y_magnitude, acc, acc_magnitude, std::make_integer_sequence<int, m>{});
    sums.moment[mu] += acc[0] + acc[1];
    if constexpr (with_magnitude) sums.area_magnitude += acc_magnitude[0] + acc_magnitude[1];
}

template <class Table, int D, class V, int M, int... q>
SUBMOMENTS_KERNEL_INLINE void table_moments(const double* frame, block_sums<V, M>& sums,
                                            std::integer_sequence<int, q...>) {
    (table_moment<Table, D, table_program::first_moment(D) + q>(frame, sums), ...);
}

/// Adds the moments of degree D to the block at `frame` (the sums of the others untouched).
template <class Table, int D, class V, int M>
SUBMOMENTS_KERNEL_INLINE void table_block(const double* frame, block_sums<V, M>& sums) {
    table_moments<Table, D>(frame, sums, std::make_integer_sequence<int, D + 1>{});
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
