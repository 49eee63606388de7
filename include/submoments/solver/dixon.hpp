// SPDX-License-Identifier: MIT
#pragma once
// Exact solution of a nonsingular integer system B y = c by p-adic (Dixon) lifting:
// B is factored once modulo a prime p, the p-adic digits of y come from cheap
// solves against that factorisation, and y is recovered from y mod p^K by rational
// reconstruction. The result is verified against B exactly before it is returned.

#include "modular.hpp"

#include <gmpxx.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace submoments::solver {

/// Sparse integer matrix, row by row.
struct sparse_integer_matrix {
    struct entry {
        std::size_t column;
        std::int64_t value;
    };
    std::size_t columns = 0;
    std::vector<std::vector<entry>> rows;
};

namespace detail {

/// 128-bit integers (GCC and Clang) for the residual update of the lifting.
__extension__ typedef __int128 int128;

/// r / s with r = s a (mod modulus), |r|, s <= bound; nothing when there is none.
inline std::optional<mpq_class> reconstruct(const mpz_class& a, const mpz_class& modulus, const mpz_class& bound) {
    mpz_class r0 = modulus, r1 = a, s0 = 0, s1 = 1, q, t;
    while (r1 > bound) {
        mpz_fdiv_q(q.get_mpz_t(), r0.get_mpz_t(), r1.get_mpz_t());
        t = r0 - q * r1;
        r0 = r1;
        r1 = t;
        t = s0 - q * s1;
        s0 = s1;
        s1 = t;
    }
    if (s1 == 0 || abs(s1) > bound) return std::nullopt;
    mpq_class result(r1, s1);
    result.canonicalize();
    return result;
}

/// Rational vector from its residues modulo `modulus`, sharing denominators as they grow.
inline std::optional<std::vector<mpq_class>> reconstruct_vector(const std::vector<mpz_class>& residues,
                                                                const mpz_class& modulus) {
    mpz_class bound = sqrt(mpz_class(modulus / 2));
    mpz_class half = modulus / 2;
    mpz_class denominator = 1, scaled;
    std::vector<mpq_class> result;
    result.reserve(residues.size());
    for (const mpz_class& a : residues) {
        scaled = a * denominator % modulus;
        if (scaled > half) scaled -= modulus;
        if (abs(scaled) <= bound) {
            result.emplace_back(scaled, denominator);
            result.back().canonicalize();
            continue;
        }
        if (scaled < 0) scaled += modulus;
        std::optional<mpq_class> part = reconstruct(scaled, modulus, bound);
        if (!part) return std::nullopt;
        denominator *= part->get_den();
        if (denominator > bound) return std::nullopt;
        result.emplace_back(part->get_num(), denominator);
        result.back().canonicalize();
    }
    return result;
}

/// Whether B y == c holds exactly for the rational vector y.
inline bool solves(const sparse_integer_matrix& b, const std::vector<mpq_class>& y, const std::vector<std::int64_t>& c) {
    mpz_class common = 1;
    for (const mpq_class& v : y) mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), v.get_den().get_mpz_t());
    std::vector<mpz_class> scaled(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) scaled[i] = y[i].get_num() * (common / y[i].get_den());
    mpz_class sum;
    for (std::size_t r = 0; r < b.rows.size(); ++r) {
        sum = 0;
        for (const auto& e : b.rows[r]) {
            if (e.value >= 0)
                mpz_addmul_ui(sum.get_mpz_t(), scaled[e.column].get_mpz_t(), static_cast<unsigned long>(e.value));
            else
                mpz_submul_ui(sum.get_mpz_t(), scaled[e.column].get_mpz_t(), static_cast<unsigned long>(-e.value));
        }
        if (sum != common * c[r]) return false;
    }
    return true;
}

}  // namespace detail

/// Solves B y = c_i exactly for every right-hand side c_i; B must be square and
/// nonsingular modulo P (then it is nonsingular over the rationals too).
/// Returns nothing when B is singular modulo P or the lifting does not converge.
template <std::uint64_t P>
std::optional<std::vector<std::vector<mpq_class>>> dixon_solve(const sparse_integer_matrix& b,
                                                               const std::vector<std::vector<std::int64_t>>& rhs,
                                                               std::size_t max_steps = 100000) {
    using F = modular<P>;
    const std::size_t n = b.rows.size();
    residue_matrix dense;
    dense.size = n;
    dense.entries.assign(n * n, 0);
    for (std::size_t r = 0; r < n; ++r)
        for (const auto& e : b.rows[r]) dense.row(r)[e.column] = static_cast<std::uint32_t>(F::from_signed(e.value));
    lu_factors<P> lu;
    if (!lu.factor(std::move(dense))) return std::nullopt;

    std::vector<std::vector<mpq_class>> solutions;
    for (const std::vector<std::int64_t>& c : rhs) {
        std::vector<std::int64_t> residual = c;
        std::vector<std::vector<std::uint32_t>> digits;  // digits[step][i]
        std::vector<std::uint64_t> reduced(n);
        std::optional<std::vector<mpq_class>> found;
        std::size_t next_attempt = 8;
        mpz_class modulus = 1;
        std::vector<mpz_class> value(n);  // y mod p^(steps so far)
        std::size_t assembled = 0;        // digits already folded into `value`
        for (std::size_t step = 0; step < max_steps && !found; ++step) {
            for (std::size_t i = 0; i < n; ++i) reduced[i] = F::from_signed(residual[i]);
            std::vector<std::uint64_t> x = lu.solve(reduced);
            digits.emplace_back(x.begin(), x.end());
            // residual <- (residual - B x) / p, exact by construction.
            for (std::size_t r = 0; r < n; ++r) {
                detail::int128 s = residual[r];
                for (const auto& e : b.rows[r]) s -= static_cast<detail::int128>(e.value) * static_cast<detail::int128>(x[e.column]);
                residual[r] = static_cast<std::int64_t>(s / static_cast<detail::int128>(P));
            }
            if (step + 1 != next_attempt) continue;
            next_attempt += next_attempt / 4 + 4;
            // Fold the new digits in: value += digit * p^k, most significant first.
            const std::size_t total = digits.size();
            mpz_class shift;
            mpz_ui_pow_ui(shift.get_mpz_t(), P, total - assembled);
            for (std::size_t i = 0; i < n; ++i) {
                mpz_class high = 0;
                for (std::size_t k = total; k-- > assembled;) {
                    high *= static_cast<unsigned long>(P);
                    high += static_cast<unsigned long>(digits[k][i]);
                }
                value[i] += high * modulus;
            }
            modulus *= shift;
            assembled = total;
            std::optional<std::vector<mpq_class>> candidate = detail::reconstruct_vector(value, modulus);
            if (candidate && detail::solves(b, *candidate, c)) found = std::move(candidate);
        }
        if (!found) return std::nullopt;
        solutions.push_back(std::move(*found));
    }
    return solutions;
}

}  // namespace submoments::solver
