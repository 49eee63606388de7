#pragma once
/// @file
/// Schemes of your own at run time: any binary mask (or a family at any tension) solved exactly
/// when the program runs, with the same solver and the same exact checks as the table generator,
/// then evaluated like a built-in tag. Needs GMP (the CMake target submoments::rational).
///
///     submoments::custom_scheme s = submoments::solve_scheme(
///         submoments::family_mask("four-point", mpq_class(1, 10)), 2);
///     if (!s) report(s.error());
///     auto m = submoments::mass_properties(s, points);   // float, double, long double, mpq_class
///
/// Solving allocates and takes milliseconds to seconds (the support m decides); evaluating in
/// float or double allocates nothing and runs the same chunked kernels as the generated tables,
/// with the coefficients read from the scheme instead of compiled in. Nothing throws except
/// std::bad_alloc.

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "detail/exact/nearest_double.hpp"
#include "detail/kernels/runtime_kernel.hpp"

#if defined(SUBMOMENTS_COMPILED)
#include "detail/compiled/runtime_kernels.hpp"  // the kernels are in the library submoments::compiled
#endif
#include "extrusion.hpp"
#include "gradient.hpp"
#include "rational.hpp"
#include "shape_moments.hpp"
#include "masks.hpp"
#include "solver/scheme.hpp"

namespace submoments {

/// A scheme solved at run time, or the reason it could not be. Cheap to move; copying copies
/// its tables.
class custom_scheme {
public:
    /// Holds no scheme.
    custom_scheme() = default;

    /// True when the scheme holds verified tables.
    explicit operator bool() const { return max_degree_ >= 0; }
    /// Why there is no scheme, in one sentence ("" when there is one).
    const std::string& error() const { return error_; }

    const std::string& name() const { return name_; }
    /// m, the number of control points per facet (after dropping zero end weights).
    int support() const { return facet_support(mask_); }
    /// 2 for a binary scheme, 3 for a ternary one, ...
    int arity() const { return mask_arity(mask_); }
    /// The largest degree p + q of its tables; -1 when it holds none.
    int max_degree() const { return max_degree_; }
    /// The mask a_0 .. a_m that was solved (zero end weights dropped).
    const std::vector<mpq_class>& mask() const { return mask_; }
    /// m when the facets are uniform B-spline pieces of order m, else 0.
    int bspline_order() const { return bspline_order_; }

    /// The double table, for the evaluators.
    const detail::runtime_table& double_table() const { return table_; }
    /// The exact table, for the evaluators (valid while the scheme lives).
    detail::exact_form_view exact_form() const {
        return {support(), max_degree_ + 2, term_begin_.data(), term_offsets_.data(), numbers_.data(),
                term_numerator_.data(), degree_denominator_.data()};
    }
    /// The coefficient of each term of the global form, the double nearest to the exact one, in
    /// the order of exact_form() (for moment_gradient).
    const std::vector<double>& term_coefficients() const { return term_coefficients_; }
    /// The mask as integers over a common denominator, for subdivide.
    const std::vector<std::int64_t>& mask_numerators() const { return mask_numerators_; }
    std::int64_t mask_denominator() const { return mask_denominator_; }

private:
    friend custom_scheme solve_scheme(const std::vector<mpq_class>& mask, int max_degree, std::string name);

    std::string name_;
    std::string error_ = "no scheme was solved";
    std::vector<mpq_class> mask_;
    int max_degree_ = -1;
    int bspline_order_ = 0;
    detail::runtime_table table_;
    std::vector<std::uint32_t> term_begin_;
    std::vector<std::uint8_t> term_offsets_;
    std::vector<mpz_class> numbers_;  // the terms' numerators, then the degrees' denominators
    std::vector<std::uint32_t> term_numerator_;
    std::vector<std::uint32_t> degree_denominator_;
    std::vector<double> term_coefficients_;
    std::vector<std::int64_t> mask_numerators_;
    std::int64_t mask_denominator_ = 1;
};

/// Solves the binary scheme with mask a_0 .. a_m (`mask`, e.g. from family_mask or parse_mask)
/// for the moments of degrees 0 .. max_degree (0 to 3) exactly, and verifies the result as the
/// table generator does (invariance under subdivision, the unit-square calibration, the gauge).
/// Zero weights at both ends are dropped (ω = 0 in the families). On failure the result tests
/// false and error() names the cause: a malformed mask (empty, not symmetric, weights not
/// summing to 1 on even and odd indices, support above 16), a nullspace of E - I of another
/// dimension than 2 (the algebra has no moment forms for it), or a failed check.
inline custom_scheme solve_scheme(const std::vector<mpq_class>& mask, int max_degree = 2,
                                  std::string name = "custom") {
    custom_scheme s;
    s.name_ = std::move(name);
    if (max_degree < 0 || max_degree > detail::runtime_max_degree) {
        s.error_ = "the degree must be 0 to " + std::to_string(detail::runtime_max_degree) + ", not " +
                   std::to_string(max_degree);
        return s;
    }
    std::string problem = mask_problem(mask);
    if (problem.empty() && static_cast<int>(trimmed_mask(mask).size()) - 1 > detail::runtime_max_support)
        problem = "the support m = " + std::to_string(trimmed_mask(mask).size() - 1) + " exceeds " +
                  std::to_string(detail::runtime_max_support) + ", the largest that run-time schemes take";
    if (!problem.empty()) {
        s.error_ = "not a binary scheme the solver handles: " + problem;
        return s;
    }
    const auto solved = solver::solve_scheme_forms(mask, max_degree, problem);
    if (!solved) {
        s.error_ = problem;
        return s;
    }
    const solver::global_table t = solver::lay_out(solved->forms, solved->support());
    s.mask_ = solved->mask;
    s.bspline_order_ = bspline_order(s.mask_);
    s.term_begin_ = t.term_begin;
    s.term_offsets_ = t.term_offsets;
    s.numbers_ = t.numerator;
    for (std::uint32_t i = 0; i < t.numerator.size(); ++i) s.term_numerator_.push_back(i);
    for (const mpz_class& d : t.denominator) {
        s.degree_denominator_.push_back(static_cast<std::uint32_t>(s.numbers_.size()));
        s.numbers_.push_back(d);
    }
    for (std::size_t k = 0; k < t.term_count(); ++k) s.term_coefficients_.push_back(detail::nearest_double(t.coefficient(k)));
    s.table_ = detail::runtime_table::from_layout(t.support, t.max_degree, t.term_begin.data(), t.term_offsets.data(),
                                                 t.width(), s.term_coefficients_.data());
    s.table_.bspline_order = s.bspline_order_;
    mpz_class common = 1;
    for (const auto& a : s.mask_) mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), a.get_den().get_mpz_t());
    s.mask_denominator_ = common.get_si();  // at most 2^20: the solver refuses larger ones
    for (const auto& a : s.mask_) s.mask_numerators_.push_back(mpz_class(a * common).get_si());
    s.max_degree_ = t.max_degree;
    s.error_.clear();
    return s;
}

namespace detail {

/// The coefficients of a custom_scheme, for the evaluation pipeline (evaluate.hpp).
struct custom_source {
    const custom_scheme& scheme;

    template <int D, class Local>
    bool contract(const Local& local, std::size_t n, double (&out)[moment_count(D)], double& magnitude) const {
        return contract_with<D>(runtime_kernels<D>{scheme.double_table()}, local, n, out, magnitude, detected_isa());
    }
    std::size_t area_terms() const { return scheme.double_table().area_terms; }
    exact_form_view exact_form() const { return scheme.exact_form(); }
};

/// The global form of a custom_scheme term by term, for moment_gradient.
struct custom_terms {
    exact_form_view form;
    const double* coefficients;

    std::size_t begin(int mu) const { return form.term_begin[mu]; }
    const std::uint8_t* offsets(std::size_t t) const { return form.offsets(t); }
    double coefficient(std::size_t t) const { return coefficients[t]; }
    const exact_form_view& exact_form() const { return form; }
};

/// The local moments of `points` under `s` through degree D; status no_table when `s` holds
/// no scheme or its tables stop below D.
template <int D, class Points>
auto custom_local(const custom_scheme& s, const Points& points) {
    static_assert(D >= 0 && D <= runtime_max_degree, "submoments: run-time schemes have degrees 0 to 3");
    using T = coordinate_t<Points>;
    if (!s || D > s.max_degree()) {
        local_moments<typename evaluator<T>::compute, D> none;
        none.state = status::no_table;
        return none;
    }
    return evaluate_local_with<D>(custom_source{s}, points);
}

}  // namespace detail

/// moments<Scheme, D>(points) for a scheme solved at run time: the same values, statuses and
/// types, and no_table when `s` holds no scheme or D > s.max_degree().
template <int D, class Points, class = detail::enable_if_range<Points>>
auto moments(const custom_scheme& s, const Points& points) {
    using T = detail::coordinate_t<Points>;
    return detail::make_moment_set<T, D>(detail::custom_local<D>(s, points));
}

/// area<Scheme>(points) for a scheme solved at run time (no_table as for moments).
template <class Points, class = detail::enable_if_range<Points>>
auto area(const custom_scheme& s, const Points& points) {
    const auto m = moments<0>(s, points);
    using T = detail::coordinate_t<Points>;
    return m ? result<T>((*m)(0, 0)) : result<T>(m.status());
}

/// centroid<Scheme>(points) for a scheme solved at run time (no_table as for moments).
template <class Points, class = detail::enable_if_range<Points>>
auto centroid(const custom_scheme& s, const Points& points) {
    using T = detail::coordinate_t<Points>;
    return detail::centroid_from<T>(detail::custom_local<1>(s, points));
}

/// central_moments<Scheme, D>(points) for a scheme solved at run time (no_table as for moments).
template <int D, class Points, class = detail::enable_if_range<Points>>
auto central_moments(const custom_scheme& s, const Points& points) {
    using T = detail::coordinate_t<Points>;
    return detail::central_from<T, D>(detail::custom_local<D>(s, points));
}

/// mass_properties<Scheme>(points, density) for a scheme solved at run time (no_table as for
/// moments).
template <class Points, class = detail::enable_if_range<Points>>
auto mass_properties(const custom_scheme& s, const Points& points, const detail::coordinate_t<Points>& density = 1) {
    using T = detail::coordinate_t<Points>;
    using C = typename detail::evaluator<T>::compute;
    return detail::mass_data_from<T>(detail::custom_local<2>(s, points), C(density));
}

/// moment_gradient<Scheme, D>(points) for a scheme solved at run time (no_table as for moments).
template <int D, class Points, class = detail::enable_if_range<Points>>
auto moment_gradient(const custom_scheme& s, const Points& points) {
    static_assert(D >= 0 && D <= detail::runtime_max_degree, "submoments: run-time schemes have degrees 0 to 3");
    using T = detail::coordinate_t<Points>;
    if (!s || D > s.max_degree()) return moment_gradients<T, D>(status::no_table);
    return detail::gradients_with<T, D>(detail::custom_terms{s.exact_form(), s.term_coefficients().data()}, points);
}

/// subdivide<Scheme>(points) for a scheme solved at run time; empty when `s` holds no scheme.
template <class Points, class = detail::enable_if_range<Points>>
auto subdivide(const custom_scheme& s, const Points& points) {
    if (!s) return decltype(detail::subdivide_with(s.mask_numerators().data(), 1, 3, 2, points)){};
    return detail::subdivide_with(s.mask_numerators().data(), s.mask_denominator(),
                                  static_cast<int>(s.mask().size()), s.arity(), points);
}

// Applications: shape descriptors and extrusion, for a scheme solved at run time.

/// shape_moments<Scheme>(points) for a scheme solved at run time: no_table when `s` holds no
/// scheme or was solved to a degree below 3 (the compile-time check of the tags becomes a status).
template <class Points, class = detail::enable_if_range<Points>>
auto shape_moments(const custom_scheme& s, const Points& points) {
    using T = detail::coordinate_t<Points>;
    return detail::shape_moments_from<T>(detail::custom_local<3>(s, points));
}

/// extruded_mass_properties<Scheme>(points, z0, z1, density) for a scheme solved at run time
/// (no_table as for moments).
template <class Points, class = detail::enable_if_range<Points>>
auto extruded_mass_properties(const custom_scheme& s, const Points& points, const detail::coordinate_t<Points>& z0,
                              const detail::coordinate_t<Points>& z1, const detail::coordinate_t<Points>& density = 1) {
    using T = detail::coordinate_t<Points>;
    using C = typename detail::evaluator<T>::compute;
    return detail::extruded_from<T>(detail::custom_local<2>(s, points), C(z0), C(z1), C(density));
}

}  // namespace submoments
