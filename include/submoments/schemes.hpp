#pragma once
/// @file
/// The seven subdivision schemes, as tag types, each at its default tension.
///
/// A tag names a scheme in the template arguments of the evaluators, e.g.
/// `submoments::moments<submoments::chaikin, 2>(points)`. Every tag has
///   - `name`: the command-line name, e.g. "cubic-bspline";
///   - `support`: m, the number of consecutive control points that determine one facet;
///   - `max_degree`: the largest moment degree p + q its tables hold;
///   - `tension`: the tension parameter as an exact fraction, e.g. "1/32" ("" when none).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tables/chaikin.hpp"
#include "tables/cubic_bspline.hpp"
#include "tables/dual_c2_four_point.hpp"
#include "tables/dual_three_point.hpp"
#include "tables/four_point.hpp"
#include "tables/linear.hpp"
#include "tables/six_point.hpp"

namespace submoments {

namespace detail {

/// The double table of a scheme: a view on the generated data in tables/<stem>.hpp.
template <class Scheme>
struct double_table;

}  // namespace detail

// One tag and its table binding per scheme; the macro keeps the seven identical in shape.
#define SUBMOMENTS_DETAIL_SCHEME(tag, command_name)                                           \
    struct tag {                                                                              \
        static constexpr std::string_view name = command_name;                                \
        static constexpr int support = tables::tag::support;                                  \
        static constexpr int max_degree = tables::tag::max_degree;                            \
        static constexpr std::string_view tension = tables::tag::tension;                     \
    };                                                                                        \
    namespace detail {                                                                        \
    template <>                                                                               \
    struct double_table<tag> {                                                                \
        static constexpr int support = tables::tag::support;                                  \
        static constexpr int max_degree = tables::tag::max_degree;                            \
        static constexpr int term_width = tables::tag::term_width;                            \
        static constexpr const auto& mask_numerators = tables::tag::mask_numerators;          \
        static constexpr std::int64_t mask_denominator = tables::tag::mask_denominator;       \
        static constexpr const auto& term_begin = tables::tag::term_begin;                    \
        static constexpr const auto& term_offsets = tables::tag::term_offsets;                \
        static constexpr const auto& term_coefficients = tables::tag::term_coefficients;      \
    };                                                                                        \
    }

/// Linear B-spline (the control polygon itself), m = 2.
SUBMOMENTS_DETAIL_SCHEME(linear, "linear")
/// Chaikin's scheme (quadratic B-spline), m = 3.
SUBMOMENTS_DETAIL_SCHEME(chaikin, "chaikin")
/// Cubic B-spline, m = 4.
SUBMOMENTS_DETAIL_SCHEME(cubic_bspline, "cubic-bspline")
/// Dual three-point scheme (Hormann/Sabin), m = 5, tension 1/32.
SUBMOMENTS_DETAIL_SCHEME(dual_three_point, "dual-three-point")
/// Interpolatory C1 four-point scheme, m = 6, tension 1/16.
SUBMOMENTS_DETAIL_SCHEME(four_point, "four-point")
/// Dual C2 four-point scheme (Dyn/Floater/Hormann), m = 7, tension 1/128.
SUBMOMENTS_DETAIL_SCHEME(dual_c2_four_point, "dual-c2-four-point")
/// Interpolatory C2 six-point scheme (Weissman), m = 10, tension 1/96.
SUBMOMENTS_DETAIL_SCHEME(six_point, "six-point")

#undef SUBMOMENTS_DETAIL_SCHEME

/// Calls `f(Tag{})` once for each of the seven schemes, in the order linear, chaikin,
/// cubic_bspline, dual_three_point, four_point, dual_c2_four_point, six_point.
/// Use it to reach the compile-time API from a run-time choice, e.g. with D = Tag::max_degree.
template <class F>
constexpr void for_each_scheme(F&& f) {
    f(linear{});
    f(chaikin{});
    f(cubic_bspline{});
    f(dual_three_point{});
    f(four_point{});
    f(dual_c2_four_point{});
    f(six_point{});
}

}  // namespace submoments
