#pragma once
// The exact contraction for mpq_class coordinates, from a scheme's exact table.
//
// The coordinates are brought to common denominators (x = X / Lx, y = Y / Ly with integers X, Y),
// so every term of one monomial pattern is an integer product; those are summed over all facets
// first and multiplied by the big table coefficient once per pattern.

#include <gmpxx.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "moment_index.hpp"

namespace submoments::detail {

template <class Scheme>
struct exact_table;

/// The exact coefficients of a table as GMP integers, decoded once.
template <class Table>
class exact_coefficients {
public:
    static const exact_coefficients& get() {
        static const exact_coefficients decoded;
        return decoded;
    }
    /// Numerator of term t.
    const mpz_class& numerator(std::size_t t) const { return numbers_[Table::term_numerator[t]]; }
    /// Common denominator of the terms of degree d.
    const mpz_class& denominator(int d) const { return numbers_[Table::degree_denominator[d]]; }

private:
    exact_coefficients() {
        const std::size_t count = sizeof(Table::number_negative) / sizeof(Table::number_negative[0]);
        numbers_.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t begin = Table::number_begin[i];
            const std::size_t size = Table::number_begin[i + 1] - begin;
            // Least significant limb first, native byte order within a limb.
            if (size > 0) mpz_import(numbers_[i].get_mpz_t(), size, -1, sizeof(std::uint64_t), 0, 0, &Table::limbs[begin]);
            if (Table::number_negative[i]) numbers_[i] = -numbers_[i];
        }
    }
    std::vector<mpz_class> numbers_;
};

/// Raw moments M_{p,q}, p + q <= D, in the order of moment_index, of n >= 1 points (indices wrap).
template <class Table, int D, class Access>
void contract_exact(const Access& points, std::size_t n, mpq_class (&out)[moment_count(D)]) {
    const auto& coefficients = exact_coefficients<Table>::get();

    // Common denominators.
    mpz_class lx = 1;
    mpz_class ly = 1;
    for (std::size_t i = 0; i < n; ++i) {
        mpz_lcm(lx.get_mpz_t(), lx.get_mpz_t(), points.x(i).get_den_mpz_t());
        mpz_lcm(ly.get_mpz_t(), ly.get_mpz_t(), points.y(i).get_den_mpz_t());
    }
    std::vector<mpz_class> xs(n);
    std::vector<mpz_class> ys(n);
    for (std::size_t i = 0; i < n; ++i) {
        mpz_divexact(xs[i].get_mpz_t(), lx.get_mpz_t(), points.x(i).get_den_mpz_t());
        xs[i] *= points.x(i).get_num();
        mpz_divexact(ys[i].get_mpz_t(), ly.get_mpz_t(), points.y(i).get_den_mpz_t());
        ys[i] *= points.y(i).get_num();
    }

    // Point index (k + o) mod n for every facet k and offset o < m, computed once.
    constexpr int m = Table::support;
    std::vector<std::size_t> index(n * m);
    for (std::size_t k = 0; k < n; ++k) {
        for (int o = 0; o < m; ++o) index[k * m + o] = (k + static_cast<std::size_t>(o)) % n;
    }

    mpz_class product;
    mpz_class pattern_sum;
    mpz_class numerator;
    mpz_class denominator;
    int mu = 0;
    for (int d = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q, ++mu) {
            const int p = d - q;
            numerator = 0;
            for (auto t = Table::term_begin[mu]; t < Table::term_begin[mu + 1]; ++t) {
                const auto& o = Table::term_offsets[t];
                pattern_sum = 0;
                for (std::size_t k = 0; k < n; ++k) {
                    const std::size_t* at = &index[k * m];
                    product = xs[at[o[0]]];
                    for (int i = 1; i <= p; ++i) mpz_mul(product.get_mpz_t(), product.get_mpz_t(), xs[at[o[i]]].get_mpz_t());
                    for (int i = 0; i <= q; ++i) {
                        mpz_mul(product.get_mpz_t(), product.get_mpz_t(), ys[at[o[p + 1 + i]]].get_mpz_t());
                    }
                    pattern_sum += product;
                }
                mpz_addmul(numerator.get_mpz_t(), coefficients.numerator(t).get_mpz_t(), pattern_sum.get_mpz_t());
            }
            // M = numerator / (table denominator * lx^(p+1) * ly^(q+1))
            mpz_pow_ui(denominator.get_mpz_t(), lx.get_mpz_t(), static_cast<unsigned long>(p + 1));
            mpz_pow_ui(product.get_mpz_t(), ly.get_mpz_t(), static_cast<unsigned long>(q + 1));
            denominator *= product;
            denominator *= coefficients.denominator(d);
            mpq_class& r = out[mu];
            r.get_num() = numerator;
            r.get_den() = denominator;
            r.canonicalize();
        }
    }
}

}  // namespace submoments::detail
