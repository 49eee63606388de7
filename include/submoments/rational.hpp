#pragma once
/// @file
/// Exact moments for mpq_class coordinates (GMP's C++ interface, link gmpxx and gmp, or the
/// CMake target submoments::rational). Include it besides, or instead of, submoments.hpp;
/// then moments, area, centroid, mass_properties and subdivide accept points with mpq_class
/// coordinates and return exact values.
///
/// The one exception to exactness: mass_data::principal_moments and principal_angle need
/// square roots and arc tangents; they are computed in double from the exact central
/// moments (scaled by a power of two into the range of double, and back exactly) and stored
/// as the mpq_class of that result: about 16 significant digits, at any magnitude.

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "detail/evaluate.hpp"
#include "detail/exact_contract.hpp"
#include "submoments.hpp"
#include "tables/builtin_exact.hpp"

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
            const long exponent = static_cast<long>(mpz_sizeinbase(v->get_num_mpz_t(), 2)) -
                                  static_cast<long>(mpz_sizeinbase(v->get_den_mpz_t(), 2));
            e = any ? std::max(e, exponent) : exponent;
            any = true;
        }
        const auto scaled = [e](const mpq_class& v) {
            mpq_class s;
            if (e >= 0) {
                mpq_div_2exp(s.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
            } else {
                mpq_mul_2exp(s.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
            }
            return s.get_d();  // |s| < 2 for the largest entry; tiny ones may round to 0
        };
        double l = 0;
        double s = 0;
        double t = 0;
        evaluator<double>::principal_axes(scaled(a), scaled(b), scaled(c), l, s, t);
        larger = l;
        smaller = s;
        angle = t;
        if (e >= 0) {
            mpq_mul_2exp(larger.get_mpq_t(), larger.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
            mpq_mul_2exp(smaller.get_mpq_t(), smaller.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
        } else {
            mpq_div_2exp(larger.get_mpq_t(), larger.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
            mpq_div_2exp(smaller.get_mpq_t(), smaller.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
        }
    }
};

}  // namespace submoments::detail
