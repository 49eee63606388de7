// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Rational interpolation: from the exact values of a rational function P/Q at distinct
/// rational points, P and Q themselves. Over the rationals the values and the remainders have
/// thousands of digits, so the work is done modulo word-size primes: Cauchy interpolation by the
/// extended Euclidean algorithm on the node polynomial and the interpolating polynomial, taking
/// the step whose quotient has the largest degree (the right one as soon as there are two
/// points more than P and Q have free coefficients, whatever their degrees), then the
/// coefficients for several primes combined by the Chinese remainder theorem and recovered by
/// rational reconstruction, and the result checked exactly at every point. For
/// tension_function.hpp. Needs GMP; nothing throws except std::bad_alloc.

#include <gmpxx.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "../../solver/dixon.hpp"

namespace submoments::detail {

/// Coefficients from the constant term up.
using polynomial = std::vector<mpq_class>;

inline mpq_class evaluate(const polynomial& p, const mpq_class& x) {
    mpq_class value = 0;
    for (std::size_t i = p.size(); i-- > 0;) value = value * x + p[i];
    return value;
}

/// numerator / denominator: coprime, the denominator monic.
struct polynomial_fraction {
    polynomial numerator, denominator;
};

namespace interpolation {

/// Arithmetic modulo a prime p < 2^31, so that products of residues fit in 64 bits.
struct prime_field {
    std::uint64_t p;
    std::uint64_t add(std::uint64_t a, std::uint64_t b) const { return (a + b) % p; }
    std::uint64_t sub(std::uint64_t a, std::uint64_t b) const { return (a + p - b) % p; }
    std::uint64_t mul(std::uint64_t a, std::uint64_t b) const { return a * b % p; }
    std::uint64_t inverse(std::uint64_t a) const {  // a^(p-2), a not 0
        std::uint64_t r = 1;
        for (std::uint64_t e = p - 2; e != 0; e >>= 1, a = mul(a, a))
            if (e & 1) r = mul(r, a);
        return r;
    }
    /// v mod p; false when p divides v's denominator.
    bool residue(const mpq_class& v, std::uint64_t& out) const {
        const unsigned long den = mpz_fdiv_ui(v.get_den_mpz_t(), p);
        if (den == 0) return false;
        out = mul(mpz_fdiv_ui(v.get_num_mpz_t(), p), inverse(den));
        return true;
    }
};

/// A polynomial modulo p, constant term first, without zero leading coefficients.
using residues = std::vector<std::uint64_t>;

inline void drop_leading_zeros(residues& a) {
    while (!a.empty() && a.back() == 0) a.pop_back();
}

inline int degree_of(const residues& a) { return static_cast<int>(a.size()) - 1; }

inline std::uint64_t evaluate(const prime_field& f, const residues& a, std::uint64_t x) {
    std::uint64_t v = 0;
    for (std::size_t i = a.size(); i-- > 0;) v = f.add(f.mul(v, x), a[i]);
    return v;
}

/// a - q b.
inline residues minus_product(const prime_field& f, residues a, const residues& q, const residues& b) {
    if (!q.empty() && !b.empty() && a.size() < q.size() + b.size() - 1) a.resize(q.size() + b.size() - 1, 0);
    for (std::size_t i = 0; i < q.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j) a[i + j] = f.sub(a[i + j], f.mul(q[i], b[j]));
    drop_leading_zeros(a);
    return a;
}

/// Quotient and remainder of a by b (b not zero).
inline std::pair<residues, residues> divided(const prime_field& f, residues a, const residues& b) {
    residues q;
    if (a.size() >= b.size()) q.assign(a.size() - b.size() + 1, 0);
    const std::uint64_t lead = f.inverse(b.back());
    while (a.size() >= b.size()) {
        const std::size_t shift = a.size() - b.size();
        const std::uint64_t c = f.mul(a.back(), lead);
        q[shift] = c;
        for (std::size_t i = 0; i < b.size(); ++i) a[shift + i] = f.sub(a[shift + i], f.mul(c, b[i]));
        a.pop_back();  // zero now
        drop_leading_zeros(a);
    }
    drop_leading_zeros(q);
    return {std::move(q), std::move(a)};
}

inline residues monic(const prime_field& f, residues a) {
    const std::uint64_t lead = f.inverse(a.back());
    for (auto& c : a) c = f.mul(c, lead);
    return a;
}

inline residues common_divisor(const prime_field& f, residues a, residues b) {
    while (!b.empty()) {
        residues r = divided(f, a, b).second;
        a = std::move(b);
        b = std::move(r);
    }
    return monic(f, std::move(a));
}

/// The polynomial of degree below n through the n points (x[i], y[i]), x distinct: Newton's
/// divided differences, then the Newton form multiplied out.
inline residues interpolating_polynomial(const prime_field& f, const residues& x, residues c) {
    const std::size_t n = x.size();
    for (std::size_t j = 1; j < n; ++j)
        for (std::size_t i = n - 1; i >= j; --i) c[i] = f.mul(f.sub(c[i], c[i - 1]), f.inverse(f.sub(x[i], x[i - j])));
    residues p;
    for (std::size_t k = n; k-- > 0;) {
        p.insert(p.begin(), 0);  // p * X, then minus x[k] p
        for (std::size_t i = 0; i + 1 < p.size(); ++i) p[i] = f.sub(p[i], f.mul(x[k], p[i + 1]));
        p[0] = f.add(p[0], c[k]);
    }
    drop_leading_zeros(p);
    return p;
}

/// The fewest-coefficient r / t through the points modulo p, t monic and coprime to r; nothing
/// when the points do not tell (every quotient of degree below 2) or t vanishes at a point.
inline std::optional<std::pair<residues, residues>> fraction_through(const prime_field& f, const residues& x,
                                                                     const residues& y) {
    residues r1 = interpolating_polynomial(f, x, y);
    if (r1.empty()) return std::pair<residues, residues>{{}, {1}};
    residues r0{1};  // the node polynomial M, (X - x[0]) .. (X - x[n-1])
    for (std::uint64_t xi : x) {
        residues next(r0.size() + 1, 0);
        for (std::size_t i = 0; i < r0.size(); ++i) {
            next[i + 1] = f.add(next[i + 1], r0[i]);
            next[i] = f.sub(next[i], f.mul(xi, r0[i]));
        }
        r0 = std::move(next);
    }
    // r_i = s_i M + t_i U: each step gives r_i / t_i, which agrees with y where t_i is not zero;
    // a quotient of degree k leaves k - 1 of the points as checks on it.
    residues t0, t1{1};
    int best_degree = -1;
    std::pair<residues, residues> best;
    while (!r1.empty()) {
        auto [q, r2] = divided(f, r0, r1);
        if (degree_of(q) > best_degree) {
            best_degree = degree_of(q);
            best = {r1, t1};
        }
        residues t2 = minus_product(f, std::move(t0), q, t1);
        r0 = std::move(r1);
        r1 = std::move(r2);
        t0 = std::move(t1);
        t1 = std::move(t2);
    }
    if (best_degree < 2) return std::nullopt;
    for (std::uint64_t xi : x)
        if (evaluate(f, best.second, xi) == 0) return std::nullopt;
    const residues g = common_divisor(f, best.first, best.second);
    best.first = divided(f, best.first, g).first;
    best.second = divided(f, best.second, g).first;
    const std::uint64_t lead = f.inverse(best.second.back());
    for (auto& c : best.first) c = f.mul(c, lead);
    for (auto& c : best.second) c = f.mul(c, lead);
    return best;
}

/// The largest prime below n.
inline std::uint64_t prime_before(std::uint64_t n) {
    mpz_class candidate(static_cast<unsigned long>(n));
    do candidate -= 1;
    while (mpz_probab_prime_p(candidate.get_mpz_t(), 30) == 0);
    return candidate.get_ui();
}

}  // namespace interpolation

/// The rational function P/Q with the fewest coefficients through the points (x[i], y[i]) (x
/// distinct), when the points tell: nothing unless there are at least two points more than
/// deg P + deg Q + 1. P and Q are coprime, Q is monic and has no zero among the x, and
/// P(x[i]) / Q(x[i]) == y[i] holds exactly. Every y zero gives 0 / 1.
inline std::optional<polynomial_fraction> rational_through(const std::vector<mpq_class>& x,
                                                           const std::vector<mpq_class>& y) {
    using namespace interpolation;
    const auto bits = [](const mpq_class& v) {
        return mpz_sizeinbase(v.get_num_mpz_t(), 2) + mpz_sizeinbase(v.get_den_mpz_t(), 2);
    };
    bool all_zero = true;
    // Cramer's rule on the equations P(x) = y Q(x) bounds the coefficients' digits by these.
    std::size_t data_bits = 64;
    for (std::size_t i = 0; i < x.size(); ++i) {
        all_zero = all_zero && y[i] == 0;
        data_bits += bits(y[i]) + x.size() * bits(x[i]);
    }
    if (all_zero) return polynomial_fraction{{}, {1}};

    // The first prime fixes the degrees; a prime giving others (one dividing a coefficient
    // that matters) is passed over, and after a few of them the points are taken as unclear.
    constexpr int most_skipped = 4;
    int skipped = 0;
    std::optional<std::pair<std::size_t, std::size_t>> sizes;
    std::vector<mpz_class> combined;  // numerator coefficients, then the denominator's
    mpz_class modulus = 1;
    std::optional<std::vector<mpq_class>> previous;
    std::uint64_t p = std::uint64_t{1} << 31;
    while (true) {
        p = prime_before(p);
        const prime_field f{p};
        residues xr(x.size()), yr(y.size());
        bool defined = true;
        for (std::size_t i = 0; defined && i < x.size(); ++i) defined = f.residue(x[i], xr[i]) && f.residue(y[i], yr[i]);
        for (std::size_t i = 0; defined && i < x.size(); ++i)
            for (std::size_t j = 0; defined && j < i; ++j) defined = xr[i] != xr[j];
        const auto fit = defined ? fraction_through(f, xr, yr) : std::nullopt;
        const auto fit_sizes = fit ? std::make_pair(fit->first.size(), fit->second.size())
                                   : std::pair<std::size_t, std::size_t>{};
        if (!fit || (sizes && fit_sizes != *sizes)) {
            if (++skipped > most_skipped) return std::nullopt;
            continue;
        }
        std::vector<std::uint64_t> now(fit->first);
        now.insert(now.end(), fit->second.begin(), fit->second.end());
        if (!sizes) {
            sizes = fit_sizes;
            combined.assign(now.size(), 0);
        }
        // combined = combined + modulus ((now - combined) / modulus mod p)
        const std::uint64_t inverse = f.inverse(mpz_fdiv_ui(modulus.get_mpz_t(), p));
        for (std::size_t i = 0; i < now.size(); ++i) {
            const std::uint64_t c = mpz_fdiv_ui(combined[i].get_mpz_t(), p);
            combined[i] += modulus * static_cast<unsigned long>(f.mul(f.sub(now[i], c), inverse));
        }
        modulus *= static_cast<unsigned long>(p);

        // Two primes in a row giving the same rationals, then the exact check.
        auto recovered = solver::detail::reconstruct_vector(combined, modulus);
        if (recovered && previous && *recovered == *previous) {
            polynomial_fraction r;
            r.numerator.assign(recovered->begin(), recovered->begin() + static_cast<std::ptrdiff_t>(sizes->first));
            r.denominator.assign(recovered->begin() + static_cast<std::ptrdiff_t>(sizes->first), recovered->end());
            bool fits = true;
            for (std::size_t i = 0; fits && i < x.size(); ++i)
                fits = evaluate(r.numerator, x[i]) == y[i] * evaluate(r.denominator, x[i]) &&
                       evaluate(r.denominator, x[i]) != 0;
            if (fits) return r;
        }
        previous = std::move(recovered);
        // Past twice the bound on the coefficients, no function with these degrees fits.
        if (mpz_sizeinbase(modulus.get_mpz_t(), 2) > 2 * data_bits) return std::nullopt;
    }
}

}  // namespace submoments::detail
