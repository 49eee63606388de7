#pragma once
// The generated double tables of the seven schemes, each wrapped in a struct so that benchmark
// code can take a scheme as a template argument without the library's evaluators.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include <submoments/schemes.hpp>
#include <submoments/tables/chaikin.hpp>
#include <submoments/tables/cubic_bspline.hpp>
#include <submoments/tables/dual_c2_four_point.hpp>
#include <submoments/tables/dual_three_point.hpp>
#include <submoments/tables/four_point.hpp>
#include <submoments/tables/linear.hpp>
#include <submoments/tables/six_point.hpp>

namespace submoments_bench::table {

/// The table struct of a library scheme tag.
template <class Tag>
struct of_tag;

#define SUBMOMENTS_BENCH_TABLE(stem_, name_)                                                  \
    struct stem_ {                                                                            \
        static constexpr std::string_view name = name_;                                       \
        static constexpr int support = submoments::tables::stem_::support;                    \
        static constexpr int max_degree = submoments::tables::stem_::max_degree;              \
        static constexpr const auto& mask_numerators = submoments::tables::stem_::mask_numerators; \
        static constexpr std::int64_t mask_denominator = submoments::tables::stem_::mask_denominator; \
        static constexpr int moment_count = submoments::tables::stem_::moment_count;          \
        static constexpr int term_width = submoments::tables::stem_::term_width;              \
        static constexpr std::size_t term_count = submoments::tables::stem_::term_count;      \
        static constexpr const auto& term_begin = submoments::tables::stem_::term_begin;      \
        static constexpr const auto& term_offsets = submoments::tables::stem_::term_offsets;  \
        static constexpr const auto& term_coefficients = submoments::tables::stem_::term_coefficients; \
    };                                                                                        \
    template <>                                                                               \
    struct of_tag<submoments::stem_> {                                                        \
        using type = stem_;                                                                   \
    };

SUBMOMENTS_BENCH_TABLE(linear, "linear")
SUBMOMENTS_BENCH_TABLE(chaikin, "chaikin")
SUBMOMENTS_BENCH_TABLE(cubic_bspline, "cubic-bspline")
SUBMOMENTS_BENCH_TABLE(dual_three_point, "dual-three-point")
SUBMOMENTS_BENCH_TABLE(four_point, "four-point")
SUBMOMENTS_BENCH_TABLE(dual_c2_four_point, "dual-c2-four-point")
SUBMOMENTS_BENCH_TABLE(six_point, "six-point")
#undef SUBMOMENTS_BENCH_TABLE

/// Calls f(Table{}) for the seven schemes, in the library's order.
template <class F>
void for_each(F&& f) {
    submoments::for_each_scheme([&](auto tag) { f(typename of_tag<decltype(tag)>::type{}); });
}

/// Moment index mu(p, q) of the tables.
constexpr int moment_index(int p, int q) { return (p + q) * (p + q + 1) / 2 + q; }

}  // namespace submoments_bench::table
