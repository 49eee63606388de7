// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Schemes of your own at run time: any binary (or k-ary) mask, or a family at any tension,
/// solved exactly when the program runs, with the same solver and the same exact checks as the
/// table generator, then passed to every evaluator like a built-in scheme. Needs GMP (the CMake
/// target submoments::rational).
///
///     auto s = submoments::solve_scheme(submoments::family_mask("four-point", mpq_class(1, 10)), 2);
///     if (!s) report(s.message());                       // "degree 1: the nullspace of E - I ..."
///     auto m = submoments::mass_properties(*s, points);  // float, double, long double, mpq_class
///
/// Solving allocates and takes milliseconds to seconds (the support m decides); evaluating in
/// float or double allocates nothing and runs the same chunked kernels as the generated tables,
/// with the coefficients read from the scheme instead of compiled in. Nothing throws except
/// std::bad_alloc.

#include <gmpxx.h>

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "detail/reason.hpp"
#include "detail/schemes/runtime_scheme.hpp"
#include "masks.hpp"
#include "rational.hpp"
#include "status.hpp"

namespace submoments {

/// A scheme solved at run time: passed as the first argument of moments, area, centroid,
/// central_moments, mass_properties, shape_moments, extruded_mass_properties, extruded_moments,
/// moment_gradient, preserve_moments, the design functions and subdivide, with the same values,
/// statuses and accuracy as a generated scheme, plus no_table when asked for a degree above
/// max_degree(). Cheap to move; copying copies its tables. A default-constructed one (what a
/// failed solve_scheme result holds) has no tables: every evaluator gives no_table.
class custom_scheme {
public:
    /// Tells the evaluators that this scheme's tables are in memory (runtime_scheme.hpp).
    static constexpr bool solved_at_run_time = true;

    custom_scheme() = default;

    const std::string& name() const { return name_; }
    /// m, the number of control points per facet (after dropping zero end weights).
    int support() const { return tables_.support(); }
    /// 2 for a binary scheme, 3 for a ternary one, ...
    int arity() const { return mask_arity(tables_.mask); }
    /// The largest degree p + q of its tables; -1 when it holds none.
    int max_degree() const { return tables_.max_degree; }
    /// The mask a_0 .. a_m that was solved (zero end weights dropped).
    const std::vector<mpq_class>& mask() const { return tables_.mask; }
    /// m when the facets are uniform B-spline pieces of order m, else 0.
    int bspline_order() const { return tables_.bspline_order; }

    /// The tables, for the evaluators.
    const detail::runtime_tables& tables() const { return tables_; }

private:
    friend result<custom_scheme> solve_scheme(const std::vector<mpq_class>& mask, int max_degree, std::string name);

    std::string name_;
    detail::runtime_tables tables_;
};

namespace detail {
/// A failed solve says why in a sentence.
template <>
struct carries_reason<custom_scheme> : std::true_type {};
}  // namespace detail

/// Solves the scheme with mask a_0 .. a_m (`mask`, e.g. from parse_mask) for the moments of
/// degrees 0 .. max_degree (0 to 3) exactly, and verifies the result as the table generator does
/// (invariance under subdivision, the unit-square calibration, the gauge). Zero weights at both
/// ends are dropped (ω = 0 in the families). Status no_scheme on failure, message() naming the
/// cause: a degree outside 0 .. 3, a malformed mask (checked_mask's reasons, or a support above
/// 16), a nullspace of E - I of another dimension than 2 (the algebra has no moment forms for
/// it), or a failed check.
inline result<custom_scheme> solve_scheme(const std::vector<mpq_class>& mask, int max_degree = 2,
                                          std::string name = "custom") {
    custom_scheme s;
    std::string problem = detail::solve_runtime_tables(mask, max_degree, s.tables_);
    if (!problem.empty()) return {status::no_scheme, std::move(problem)};
    s.name_ = std::move(name);
    return result<custom_scheme>(std::move(s));
}

/// The same for a mask that is itself a result (family_mask, parse_mask): its failure is passed
/// on, with its status and message.
inline result<custom_scheme> solve_scheme(const result<std::vector<mpq_class>>& mask, int max_degree = 2,
                                          std::string name = "custom") {
    if (!mask) return {mask.status(), std::string(mask.message())};
    return solve_scheme(*mask, max_degree, std::move(name));
}

}  // namespace submoments
