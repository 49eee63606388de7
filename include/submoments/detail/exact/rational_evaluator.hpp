// SPDX-License-Identifier: MIT
#pragma once
// Exact rational arithmetic for the evaluators (rational.hpp): the evaluator of mpq_class
// points, with the exact contraction of exact_contract.hpp; the values that need a square root
// or an angle go through double (see rational.hpp).

#include <gmpxx.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "../evaluation/evaluate.hpp"
#include "../numeric/math.hpp"
#include "exact_contract.hpp"

namespace submoments::detail {

/// Exact rational arithmetic: no reference point is needed, nothing can overflow.
template <>
struct evaluator<mpq_class, void> {
    static constexpr bool supported = true;
    using compute = mpq_class;

    template <int D, class Source, class Access>
    static local_moments<mpq_class, D> local(const Source& source, const Access& points) {
        local_moments<mpq_class, D> r;
        if (points.size() == 0) {
            r.state = status::no_points;
            return r;
        }
        contract_exact<D>(source.exact_form(), points, points.size(), r.m);
        return r;
    }

    /// The exact derivatives of the moments in the control points (gradient.hpp), 2
    /// moment_count(D) per point into `grad`.
    template <int D, class Form, class Access>
    static void gradients(const Form& form, const Access& points, std::vector<mpq_class>& grad) {
        exact_gradients<D>(form, points, grad);
    }

    /// root = sqrt(v) when v >= 0 is the square of a rational (design.hpp); else false.
    static bool exact_square_root(const mpq_class& v, mpq_class& root) {
        if (sgn(v) < 0 || !mpz_perfect_square_p(v.get_num_mpz_t()) || !mpz_perfect_square_p(v.get_den_mpz_t()))
            return false;
        mpz_sqrt(root.get_num_mpz_t(), v.get_num_mpz_t());
        mpz_sqrt(root.get_den_mpz_t(), v.get_den_mpz_t());
        return true;
    }

    static bool finite(const mpq_class&) { return true; }
    static bool narrow(const mpq_class& v, mpq_class& out) {
        out = v;
        return true;
    }

    // Through double: see the file comment. The tensor is first scaled by a power of two,
    // 2^-e with e the binary exponent of its largest entry, so that the double computation
    // neither overflows nor underflows for any size of rational; the eigenvalues are scaled back
    // exactly and the angle does not change.
    static void principal_axes(const mpq_class& a, const mpq_class& b, const mpq_class& c, mpq_class& larger,
                               mpq_class& smaller, mpq_class& angle) {
        long e = 0;
        bool any = false;
        for (const mpq_class* v : {&a, &b, &c}) {
            if (sgn(*v) == 0) continue;
            e = any ? std::max(e, binary_exponent(*v)) : binary_exponent(*v);
            any = true;
        }
        // |scaled| < 2 for the largest entry; tiny ones may round to 0
        const auto scaled = [e](const mpq_class& v) { return times_power_of_two(v, -e).get_d(); };
        double l = 0;
        double s = 0;
        double t = 0;
        evaluator<double>::principal_axes(scaled(a), scaled(b), scaled(c), l, s, t);
        larger = times_power_of_two(mpq_class(l), e);
        smaller = times_power_of_two(mpq_class(s), e);
        angle = t;
    }

    // Exact when v is the square of a rational (both of its reduced terms are squares);
    // otherwise through double like principal_axes: v scaled by an even power of two, 4^-k,
    // into [1/2, 4), the root scaled back by 2^k exactly, so about 16 significant digits at any
    // magnitude. v >= 0.
    static mpq_class square_root(const mpq_class& v) {
        if (sgn(v) <= 0) return 0;
        if (mpz_perfect_square_p(v.get_num_mpz_t()) && mpz_perfect_square_p(v.get_den_mpz_t())) {
            mpq_class r;
            mpz_sqrt(r.get_num_mpz_t(), v.get_num_mpz_t());
            mpz_sqrt(r.get_den_mpz_t(), v.get_den_mpz_t());
            return r;  // already in lowest terms: the roots of coprime integers are coprime
        }
        const long e = binary_exponent(v);
        const long k = (e >= 0 ? e : e - 1) / 2;  // floor(e / 2)
        return times_power_of_two(mpq_class(math::sqrt(times_power_of_two(v, -2 * k).get_d())), k);
    }

    // Through double: the angles come from principal_axes, which is double already.
    static void direction(const mpq_class& angle, mpq_class& c, mpq_class& s) {
        c = math::cos(angle.get_d());
        s = math::sin(angle.get_d());
    }

private:
    // The binary exponent of v != 0, to within one: |v| lies in [2^(e-1), 2^(e+1)).
    static long binary_exponent(const mpq_class& v) {
        return static_cast<long>(mpz_sizeinbase(v.get_num_mpz_t(), 2)) -
               static_cast<long>(mpz_sizeinbase(v.get_den_mpz_t(), 2));
    }

    // v * 2^e, exactly.
    static mpq_class times_power_of_two(const mpq_class& v, long e) {
        mpq_class r;
        if (e >= 0) {
            mpq_mul_2exp(r.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
        } else {
            mpq_div_2exp(r.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
        }
        return r;
    }
};

}  // namespace submoments::detail
