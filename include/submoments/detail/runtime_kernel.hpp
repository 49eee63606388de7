#pragma once
// The table kernel for tables known only at run time (custom.hpp's schemes): the same global
// form, the same grouping of terms by all factors but the last y (table_kernel.hpp), the same
// chunked frame and lanes, but with the groups read from vectors instead of template arguments.
// Leaves are loaded from the frame (in L1) instead of being held in registers, and the loops
// have run-time trip counts; everything else, including the rounding, is as for generated tags.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "chunk_frame.hpp"
#include "contract.hpp"
#include "moment_index.hpp"
#include "simd.hpp"

namespace submoments::detail {

SUBMOMENTS_VECTOR_CODE_BEGIN

/// The largest support a run-time scheme may have: the frame is laid out for it.
inline constexpr int runtime_max_support = 16;
/// Degrees a run-time table can hold in double (the chunk results hold them through 3).
inline constexpr int runtime_max_degree = 3;

/// One group: sum over j < leaves of coefficient[first + j] * y[leaf + j], times the product
/// of the factors (frame indices: x at i, y at y_start + i, relative to the facet).
struct runtime_group {
    std::uint16_t factor[runtime_max_degree + 1] = {};
    std::uint8_t leaf = 0;
    std::uint8_t leaves = 0;
    std::uint32_t first = 0;
};

/// A double global form regrouped for the kernel.
struct runtime_table {
    static constexpr int support = runtime_max_support;  // the frame's, not the scheme's
    static constexpr int y_start = chunk_frame<runtime_max_support>::y_start;
    static constexpr bool quadrature = false;
    int scheme_support = 0;
    int max_degree = -1;
    std::size_t area_terms = 0;                 // terms of M_{0,0}, for its rounding bound
    std::vector<runtime_group> groups;
    std::vector<std::uint32_t> moment_groups;   // groups of moment mu: [moment_groups[mu], [mu + 1])
    std::vector<double> coefficients;

    /// Regroups the layout of the generated tables (term_begin over moment_count(max_degree)
    /// moments, term_offsets rows of `width`, coefficient per term).
    static runtime_table from_layout(int support, int max_degree, const std::uint32_t* term_begin,
                                     const std::uint8_t* term_offsets, int width, const double* coefficient) {
        runtime_table t;
        t.scheme_support = support;
        t.max_degree = max_degree;
        t.area_terms = term_begin[1] - term_begin[0];
        t.moment_groups.push_back(0);
        int mu = 0;
        for (int d = 0; d <= max_degree; ++d) {
            for (int q = 0; q <= d; ++q, ++mu) {
                const int xs = d - q + 1;
                const auto row = [&](std::size_t k) { return term_offsets + k * static_cast<std::size_t>(width); };
                std::size_t begin = term_begin[mu];
                for (std::size_t k = begin + 1; k <= term_begin[mu + 1]; ++k) {
                    bool same = k < term_begin[mu + 1];
                    for (int i = 0; same && i < d + 1; ++i) same = row(k)[i] == row(k - 1)[i];
                    if (same) continue;
                    runtime_group g;
                    const std::uint8_t* o = row(begin);
                    for (int i = 0; i <= d; ++i) g.factor[i] = static_cast<std::uint16_t>((i < xs ? 0 : y_start) + o[i]);
                    g.leaf = o[d + 1];
                    g.leaves = static_cast<std::uint8_t>(row(k - 1)[d + 1] - o[d + 1] + 1);
                    g.first = static_cast<std::uint32_t>(t.coefficients.size());
                    t.coefficients.resize(t.coefficients.size() + g.leaves, 0.0);
                    for (std::size_t u = begin; u < k; ++u) t.coefficients[g.first + (row(u)[d + 1] - g.leaf)] = coefficient[u];
                    t.groups.push_back(g);
                    begin = k;
                }
                t.moment_groups.push_back(static_cast<std::uint32_t>(t.groups.size()));
            }
        }
        return t;
    }

    /// Adds the block's moments of degree d (and M_{0,0}'s magnitude for d = 0).
    template <int d, class V, int M>
    SUBMOMENTS_KERNEL_INLINE void add_degree(const double* frame, block_sums<V, M>& sums) const {
        constexpr int first_mu = d * (d + 1) / 2;
        for (int mu = first_mu; mu < first_mu + d + 1; ++mu) {
            V acc[2] = {};
            V acc_magnitude[2] = {};
            const auto add_group = [&](const runtime_group& g, V& into, V& into_magnitude) SUBMOMENTS_INLINE_LAMBDA {
                V prefix;
                load(prefix, frame + g.factor[0]);
                for (int i = 1; i <= d; ++i) {
                    V f;
                    load(f, frame + g.factor[i]);
                    prefix *= f;
                }
                const double* c = coefficients.data() + g.first;
                const double* y = frame + y_start + g.leaf;
                V sum{};
                V magnitude_sum{};
                for (int j = 0; j < g.leaves; ++j) {
                    V leaf;
                    load(leaf, y + j);
                    sum += c[j] * leaf;
                    if constexpr (d == 0) {
                        V leaf_magnitude;
                        absolute(leaf_magnitude, leaf);
                        magnitude_sum += std::fabs(c[j]) * leaf_magnitude;
                    }
                }
                into += prefix * sum;
                if constexpr (d == 0) {
                    V prefix_magnitude;
                    absolute(prefix_magnitude, prefix);
                    into_magnitude += prefix_magnitude * magnitude_sum;
                }
            };
            // Two accumulators: each group's multiply-add waits for the one two groups back.
            std::uint32_t g = moment_groups[mu];
            const std::uint32_t end = moment_groups[mu + 1];
            for (; g + 2 <= end; g += 2) {
                add_group(groups[g], acc[0], acc_magnitude[0]);
                add_group(groups[g + 1], acc[1], acc_magnitude[1]);
            }
            if (g < end) add_group(groups[g], acc[0], acc_magnitude[0]);
            sums.moment[mu] += acc[0] + acc[1];
            if constexpr (d == 0) sums.area_magnitude += acc_magnitude[0] + acc_magnitude[1];
        }
    }
};

/// The chunk kernels of a run-time table through degree D (D <= its max_degree).
template <int D>
struct runtime_kernels {
    static constexpr int support = runtime_table::support;
    static constexpr bool quadrature = false;
    const runtime_table& table;

    template <isa Level, class V>
    SUBMOMENTS_KERNEL_INLINE void chunk(const chunk_frame<support>& frame, int count, chunk_result& r) const {
        const runtime_table& t = table;
        sum_blocks<V, moment_count(D), 0>(
            frame.data, count,
            [&t](const double* block, block_sums<V, moment_count(D)>& sums) SUBMOMENTS_INLINE_LAMBDA {
                t.add_degree<0>(block, sums);
                if constexpr (D >= 1) t.add_degree<1>(block, sums);
                if constexpr (D >= 2) t.add_degree<2>(block, sums);
                if constexpr (D >= 3) t.add_degree<3>(block, sums);
            },
            r);
    }
};

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
