// SPDX-License-Identifier: MIT
#pragma once
// How the evaluators reach a scheme solved at run time (custom.hpp's custom_scheme, recognised
// by its member `solved_at_run_time`): its tables laid out by the solver, the chunk kernels that
// read them (kernels/runtime_kernel.hpp), and the specialisations of scheme_moments,
// scheme_gradients and scheme_mask that custom_scheme needs to be passed like a generated tag.
// Everything takes the scheme type S as a template parameter, so nothing here needs custom.hpp.

#include <gmpxx.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "../../masks.hpp"
#include "../../solver/scheme.hpp"
#include "../../status.hpp"
#include "../exact/exact_contract.hpp"
#include "../exact/nearest_double.hpp"
#include "../gradients/curve_gradients.hpp"
#include "../kernels/runtime_kernel.hpp"
#include "../subdivision/curve_subdivision.hpp"
#include "scheme_moments.hpp"

#if defined(SUBMOMENTS_COMPILED)
#include "../compiled/runtime_kernels.hpp"  // the kernels are in the library submoments::compiled
#endif

namespace submoments::detail {

/// The tables of a scheme solved at run time: the double table for the kernels, the exact one
/// for mpq_class, the mask for subdivide. custom_scheme holds one.
struct runtime_tables {
    std::vector<mpq_class> mask;  // zero end weights dropped
    int max_degree = -1;          // -1: no scheme
    int bspline_order = 0;
    runtime_table table;
    std::vector<std::uint32_t> term_begin;
    std::vector<std::uint8_t> term_offsets;
    std::vector<mpz_class> numbers;  // the terms' numerators, then the degrees' denominators
    std::vector<std::uint32_t> term_numerator;
    std::vector<std::uint32_t> degree_denominator;
    std::vector<double> term_coefficients;
    std::vector<std::int64_t> mask_numerators;
    std::int64_t mask_denominator = 1;

    int support() const { return facet_support(mask); }
    /// The exact table, for the evaluators (valid while the tables live).
    exact_form_view exact_form() const {
        return {support(), max_degree + 2, term_begin.data(), term_offsets.data(), numbers.data(),
                term_numerator.data(), degree_denominator.data()};
    }
};

/// Solves `mask` to degree `max_degree` into `t`; "" on success, else why not (one sentence).
inline std::string solve_runtime_tables(const std::vector<mpq_class>& mask, int max_degree, runtime_tables& t) {
    if (max_degree < 0 || max_degree > runtime_max_degree)
        return "the degree must be 0 to " + std::to_string(runtime_max_degree) + ", not " + std::to_string(max_degree);
    const auto checked = checked_mask(mask);
    if (!checked) return "not a binary scheme the solver handles: " + std::string(checked.message());
    if (static_cast<int>(checked->size()) - 1 > runtime_max_support)
        return "not a binary scheme the solver handles: the support m = " + std::to_string(checked->size() - 1) +
               " exceeds " + std::to_string(runtime_max_support) + ", the largest that run-time schemes take";
    std::string problem;
    const auto solved = solver::solve_scheme_forms(mask, max_degree, problem);
    if (!solved) return problem;
    const solver::global_table g = solver::lay_out(solved->forms, solved->support());
    t.mask = solved->mask;
    t.bspline_order = bspline_order(t.mask);
    t.term_begin = g.term_begin;
    t.term_offsets = g.term_offsets;
    t.numbers = g.numerator;
    for (std::uint32_t i = 0; i < g.numerator.size(); ++i) t.term_numerator.push_back(i);
    for (const mpz_class& d : g.denominator) {
        t.degree_denominator.push_back(static_cast<std::uint32_t>(t.numbers.size()));
        t.numbers.push_back(d);
    }
    for (std::size_t k = 0; k < g.term_count(); ++k) t.term_coefficients.push_back(nearest_double(g.coefficient(k)));
    t.table = runtime_table::from_layout(g.support, g.max_degree, g.term_begin.data(), g.term_offsets.data(),
                                         g.width(), t.term_coefficients.data());
    t.table.bspline_order = t.bspline_order;
    mpz_class common = 1;
    for (const auto& a : t.mask) mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), a.get_den().get_mpz_t());
    t.mask_denominator = common.get_si();  // at most 2^20: the solver refuses larger ones
    for (const auto& a : t.mask) t.mask_numerators.push_back(mpz_class(a * common).get_si());
    t.max_degree = g.max_degree;
    return {};
}

/// The coefficients of a run-time scheme, for the evaluation pipeline (evaluate.hpp).
struct runtime_source {
    const runtime_tables& tables;

    template <int D, class Local>
    bool contract(const Local& local, std::size_t n, double (&out)[moment_count(D)], double& magnitude) const {
        return contract_with<D>(runtime_kernels<D>{tables.table}, local, n, out, magnitude, detected_isa());
    }
    std::size_t area_terms() const { return tables.table.area_terms; }
    exact_form_view exact_form() const { return tables.exact_form(); }
};

/// The global form of a run-time scheme term by term, for moment_gradient.
struct runtime_terms {
    exact_form_view form;
    const double* coefficients;

    std::size_t begin(int mu) const { return form.term_begin[mu]; }
    const std::uint8_t* offsets(std::size_t t) const { return form.offsets(t); }
    double coefficient(std::size_t t) const { return coefficients[t]; }
    const exact_form_view& exact_form() const { return form; }
};

template <class S>
using if_runtime_scheme = std::enable_if_t<S::solved_at_run_time>;

template <class S>
struct scheme_moments<S, if_runtime_scheme<S>> {
    static constexpr bool is_scheme = true;
    template <int D, class T>
    static constexpr bool has_degree = D >= 0 && D <= runtime_max_degree;  // the rest at run time: no_table

    template <int D, class Points>
    static auto local(const S& s, const Points& points) {
        static_assert(D >= 0 && D <= runtime_max_degree, "submoments: run-time schemes have degrees 0 to 3");
        const runtime_tables& t = s.tables();
        if (D > t.max_degree) {
            local_moments<typename evaluator<coordinate_t<Points>>::compute, D> none;
            none.state = status::no_table;
            return none;
        }
        return evaluate_local_with<D>(runtime_source{t}, points);
    }
};

template <class S>
struct scheme_gradients<S, if_runtime_scheme<S>> {
    static constexpr bool is_scheme = true;
    template <int D, class T>
    static status check(const S& s) {
        static_assert(D >= 0 && D <= runtime_max_degree, "submoments: run-time schemes have degrees 0 to 3");
        return D > s.tables().max_degree ? status::no_table : status::ok;
    }
    static runtime_terms terms(const S& s) { return {s.tables().exact_form(), s.tables().term_coefficients.data()}; }
};

template <class S>
struct scheme_mask<S, if_runtime_scheme<S>> {
    static constexpr bool is_scheme = true;
    static const std::int64_t* numerators(const S& s) { return s.tables().mask_numerators.data(); }
    static std::int64_t denominator(const S& s) { return s.tables().mask_denominator; }
    static int size(const S& s) { return static_cast<int>(s.tables().mask.size()); }
    static int arity(const S& s) { return mask_arity(s.tables().mask); }
};

}  // namespace submoments::detail
