// SPDX-License-Identifier: MIT
#pragma once
// The table kernel for tables known only at run time (custom.hpp's schemes): the same global
// form, the same grouping of terms by all factors but the last y (table_kernel.hpp), the same
// chunked frame and lanes, but with the groups read from vectors instead of template arguments.
// Leaves are loaded from the frame (in L1) instead of being held in registers, and groups are
// taken in another order (sorted by their number of leaves, not by first leaf), so results
// agree with a generated tag of the same mask to a few ulps of the terms' magnitudes, not
// bit for bit; the error bounds are the same.

#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <utility>
#include <vector>

#include "chunk_frame.hpp"
#include "contract.hpp"
#include "gauss_kernel.hpp"
#include "../numeric/math.hpp"
#include "../numeric/moment_index.hpp"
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

/// sum over j < c of coefficient[j] * y[j] (and of |coefficient[j]| |y[j]|), unrolled.
template <int c, bool with_magnitude, class V, int... j>
SUBMOMENTS_KERNEL_INLINE void sum_run_of(const double* coefficient, const double* y, V& sum, V& magnitude_sum,
                                        std::integer_sequence<int, j...>) {
    V leaf[c];
    (load(leaf[j], y + j), ...);
    ((sum += coefficient[j] * leaf[j]), ...);
    if constexpr (with_magnitude) {
        V leaf_magnitude[c];
        (absolute(leaf_magnitude[j], leaf[j]), ...);
        ((magnitude_sum += math::fabs(coefficient[j]) * leaf_magnitude[j]), ...);
    }
}

/// A double global form regrouped for the kernel.
struct runtime_table {
    static constexpr int support = runtime_max_support;  // the frame's, not the scheme's
    static constexpr int y_start = chunk_frame<runtime_max_support>::y_start;
    static constexpr bool quadrature = false;
    int scheme_support = 0;
    int max_degree = -1;
    /// m when the facets are uniform B-spline pieces: degrees >= 1 by quadrature, as for tags.
    int bspline_order = 0;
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
                // Groups with the same number of leaves together: the kernel's switch on that
                // number then takes the same branch many times in a row.
                std::stable_sort(t.groups.begin() + t.moment_groups.back(), t.groups.end(),
                                 [](const runtime_group& a, const runtime_group& b) { return a.leaves < b.leaves; });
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
                const double* coefficient = coefficients.data() + g.first;
                const double* y = frame + y_start + g.leaf;
                V sum{};
                V magnitude_sum{};
                switch (g.leaves) {  // unrolled for each count: a loop of varying length mispredicts its exit
#define SUBMOMENTS_DETAIL_LEAVES(c) \
    case c: sum_run_of<c, d == 0>(coefficient, y, sum, magnitude_sum, std::make_integer_sequence<int, c>{}); break;
                    SUBMOMENTS_DETAIL_LEAVES(1) SUBMOMENTS_DETAIL_LEAVES(2) SUBMOMENTS_DETAIL_LEAVES(3)
                    SUBMOMENTS_DETAIL_LEAVES(4) SUBMOMENTS_DETAIL_LEAVES(5) SUBMOMENTS_DETAIL_LEAVES(6)
                    SUBMOMENTS_DETAIL_LEAVES(7) SUBMOMENTS_DETAIL_LEAVES(8) SUBMOMENTS_DETAIL_LEAVES(9)
                    SUBMOMENTS_DETAIL_LEAVES(10) SUBMOMENTS_DETAIL_LEAVES(11) SUBMOMENTS_DETAIL_LEAVES(12)
                    SUBMOMENTS_DETAIL_LEAVES(13) SUBMOMENTS_DETAIL_LEAVES(14) SUBMOMENTS_DETAIL_LEAVES(15)
                    SUBMOMENTS_DETAIL_LEAVES(16)
#undef SUBMOMENTS_DETAIL_LEAVES
                    default: break;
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

/// The B-spline orders whose quadrature kernels run-time schemes use (compiled per order).
inline constexpr int runtime_quadrature_orders = 6;

/// The job of a run-time chunk kernel that is not a table degree (contract.hpp's table_degree):
/// the moments of degrees 1 .. D by quadrature of B-spline pieces of order m.
template <int m, int D>
struct bspline_quadrature {};

/// Degrees 1 .. D by Gauss-Legendre quadrature (without their factor 1/(p+1), as for tags);
/// M_{0,0} is the table's, a job of its own.
template <class V, int m, int D>
SUBMOMENTS_KERNEL_INLINE void run_quadrature(const chunk_frame<runtime_table::support>& frame, int count,
                                             chunk_result& r, bspline_quadrature<m, D>) {
    const auto& rule = gauss_rule<m, gauss_nodes(m, D)>::get();
    sum_blocks<V, moment_count(D), 1>(
        frame.data, count,
        [&rule](const double* block, block_sums<V, moment_count(D)>& sums) SUBMOMENTS_INLINE_LAMBDA {
            gauss_block<m, D, runtime_table::y_start>(block, rule, sums.moment);
        },
        r);
}

template <class Job, class V>
SUBMOMENTS_KERNEL_INLINE void run_runtime_job(const runtime_table& t, const chunk_frame<runtime_table::support>& frame,
                                              int count, chunk_result& r) {
    if constexpr (is_table_degree<Job>) {
        constexpr int d = Job::degree;
        sum_blocks<V, moment_count(d), table_program::first_moment(d)>(
            frame.data, count,
            [&t](const double* block, block_sums<V, moment_count(d)>& sums) SUBMOMENTS_INLINE_LAMBDA {
                t.add_degree<d>(block, sums);
            },
            r);
    } else {
        run_quadrature<V>(frame, count, r, Job{});
    }
}

// Each job compiled once per instruction set, whatever the points' type and the degree asked
// for (moments<3> and moments<2> share the jobs of degrees 0 .. 2), as contract.hpp does for tags.
template <class Job>
[[gnu::noinline]] void runtime_job_baseline(const runtime_table& t, const chunk_frame<runtime_table::support>& frame,
                                            int count, chunk_result& r) {
    run_runtime_job<Job, baseline_vector>(t, frame, count, r);
}

#if SUBMOMENTS_X86_DISPATCH
template <class Job>
[[gnu::target("avx2,fma"), gnu::noinline]] void runtime_job_avx2(const runtime_table& t,
                                                                 const chunk_frame<runtime_table::support>& frame,
                                                                 int count, chunk_result& r) {
    run_runtime_job<Job, vec4d>(t, frame, count, r);
}

template <class Job>
[[gnu::target("avx512f,avx512dq,avx2,fma"), gnu::noinline]] void runtime_job_avx512(
    const runtime_table& t, const chunk_frame<runtime_table::support>& frame, int count, chunk_result& r) {
    run_runtime_job<Job, vec8d>(t, frame, count, r);
}
#endif

template <class Job, isa Level>
SUBMOMENTS_KERNEL_INLINE void call_runtime_job(const runtime_table& t, const chunk_frame<runtime_table::support>& frame,
                                               int count, chunk_result& r) {
#if SUBMOMENTS_X86_DISPATCH
    if constexpr (Level == isa::avx512) return runtime_job_avx512<Job>(t, frame, count, r);
    if constexpr (Level == isa::avx2) return runtime_job_avx2<Job>(t, frame, count, r);
#endif
    runtime_job_baseline<Job>(t, frame, count, r);
}

/// The chunk kernels of a run-time table through degree D (D <= its max_degree).
template <int D>
struct runtime_kernels {
    static constexpr int support = runtime_table::support;
    const runtime_table& table;
    /// Degrees >= 1 by quadrature (then their factor 1/(p+1) comes last, as for tags).
    bool quadrature = D > 0 && table.bspline_order >= 2 && table.bspline_order <= runtime_quadrature_orders;

    template <isa Level, class V>
    SUBMOMENTS_KERNEL_INLINE void chunk(const chunk_frame<support>& frame, int count, chunk_result& r) const {
        call_runtime_job<table_degree<0>, Level>(table, frame, count, r);
        if constexpr (D >= 1) {
            if (quadrature) {
                switch (table.bspline_order) {
                    case 2: return call_runtime_job<bspline_quadrature<2, D>, Level>(table, frame, count, r);
                    case 3: return call_runtime_job<bspline_quadrature<3, D>, Level>(table, frame, count, r);
                    case 4: return call_runtime_job<bspline_quadrature<4, D>, Level>(table, frame, count, r);
                    case 5: return call_runtime_job<bspline_quadrature<5, D>, Level>(table, frame, count, r);
                    default: return call_runtime_job<bspline_quadrature<6, D>, Level>(table, frame, count, r);
                }
            }
            call_runtime_job<table_degree<1>, Level>(table, frame, count, r);
        }
        if constexpr (D >= 2) call_runtime_job<table_degree<2>, Level>(table, frame, count, r);
        if constexpr (D >= 3) call_runtime_job<table_degree<3>, Level>(table, frame, count, r);
    }
};

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
