// SPDX-License-Identifier: MIT
#pragma once
// The exact contraction for mpq_class coordinates, from a scheme's exact table.
//
// The coordinates are brought to common denominators (x = X / Lx, y = Y / Ly with integers X, Y),
// so every term of one monomial pattern is an integer product; those are summed over all facets
// first and multiplied by the big table coefficient once per pattern. When the common
// denominators would be huge, facets are evaluated one by one instead (see contract_exact).

#include <gmpxx.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "../gradients/form_gradient.hpp"
#include "../numeric/moment_index.hpp"

namespace submoments::detail {

/// Big integers stored as generated: number i has the magnitude limbs[begin[i] .. begin[i + 1])
/// (64-bit limbs, least significant first) and the sign negative[i]. The one decoder of that
/// format, for the evaluators and the tests.
inline std::vector<mpz_class> decode_numbers(const std::uint64_t* limbs, const std::uint32_t* begin,
                                             const bool* negative, std::size_t count) {
    std::vector<mpz_class> numbers(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t size = begin[i + 1] - begin[i];
        // Least significant limb first, native byte order within a limb.
        if (size > 0) mpz_import(numbers[i].get_mpz_t(), size, -1, sizeof(std::uint64_t), 0, 0, &limbs[begin[i]]);
        if (negative[i]) numbers[i] = -numbers[i];
    }
    return numbers;
}

/// An exact global form, however it is stored: the layout of the generated tables (term_begin,
/// term_offsets rows of `width`), numerator(t) = numbers[term_numerator[t]] and the common
/// denominator of degree d numbers[degree_denominator[d]].
struct exact_form_view {
    int support = 0;
    int width = 0;
    const std::uint32_t* term_begin = nullptr;
    const std::uint8_t* term_offsets = nullptr;
    const mpz_class* numbers = nullptr;
    const std::uint32_t* term_numerator = nullptr;
    const std::uint32_t* degree_denominator = nullptr;

    std::size_t begin(int mu) const { return term_begin[mu]; }
    const std::uint8_t* offsets(std::size_t t) const { return term_offsets + t * static_cast<std::size_t>(width); }
    const mpz_class& numerator(std::size_t t) const { return numbers[term_numerator[t]]; }
    const mpz_class& denominator(int d) const { return numbers[degree_denominator[d]]; }
};

template <class T, class = void>
inline constexpr bool is_complete = false;
template <class T>
inline constexpr bool is_complete<T, std::void_t<decltype(sizeof(T))>> = true;

/// The exact table of a generated tag (`Scheme::exact`, from its _exact.hpp), decoded once.
template <class Scheme>
const exact_form_view& exact_view_of() {
    static_assert(is_complete<typename Scheme::exact>,
                  "submoments: mpq_class points need the scheme's exact table: include its generated "
                  "<name>_exact.hpp (rational.hpp includes those of the built-in schemes)");
    using exact = typename Scheme::exact;
    static const std::vector<mpz_class> numbers =
        decode_numbers(exact::limbs, exact::number_begin, exact::number_negative, exact::number_count);
    static const exact_form_view view{Scheme::support, Scheme::term_width, Scheme::term_begin,
                                      Scheme::term_offsets, numbers.data(), exact::term_numerator,
                                      exact::degree_denominator};
    return view;
}

// Number of bits of |z| (0 for zero).
inline std::size_t bit_size(const mpz_class& z) { return sgn(z) == 0 ? 0 : mpz_sizeinbase(z.get_mpz_t(), 2); }

/// out[mu] = sum_t numerator(t) * sum over facets of the integer products of pattern t, for
/// integer coordinates xs, ys (indices wrap; facets k in [first, last)).
template <int D>
void integer_patterns(const exact_form_view& form, const std::vector<mpz_class>& xs, const std::vector<mpz_class>& ys,
                      std::size_t first, std::size_t last, mpz_class (&out)[moment_count(D)]) {
    const std::size_t n = xs.size();
    const int m = form.support;
    mpz_class product;
    mpz_class pattern_sum;
    std::vector<std::size_t> at(static_cast<std::size_t>(m));
    int mu = 0;
    for (int d = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q, ++mu) {
            const int p = d - q;
            out[mu] = 0;
            for (std::size_t t = form.term_begin[mu]; t < form.term_begin[mu + 1]; ++t) {
                const std::uint8_t* o = form.offsets(t);
                pattern_sum = 0;
                for (std::size_t k = first; k < last; ++k) {
                    for (int j = 0; j < m; ++j) at[j] = (k + static_cast<std::size_t>(j)) % n;
                    product = xs[at[o[0]]];
                    for (int i = 1; i <= p; ++i) mpz_mul(product.get_mpz_t(), product.get_mpz_t(), xs[at[o[i]]].get_mpz_t());
                    for (int i = 0; i <= q; ++i) {
                        mpz_mul(product.get_mpz_t(), product.get_mpz_t(), ys[at[o[p + 1 + i]]].get_mpz_t());
                    }
                    pattern_sum += product;
                }
                mpz_addmul(out[mu].get_mpz_t(), form.numerator(t).get_mpz_t(), pattern_sum.get_mpz_t());
            }
        }
    }
}

/// out[mu] = numerators[mu] / (lx^(p+1) ly^(q+1)): undoes the scaling of integer coordinates
/// x = X / lx, y = Y / ly in a moment with p+1 x factors and q+1 y factors.
template <int D>
void over_coordinate_denominators(const mpz_class (&numerators)[moment_count(D)], const mpz_class& lx,
                                  const mpz_class& ly, mpq_class* out) {
    mpz_class power;
    int mu = 0;
    for (int d = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q, ++mu) {
            mpq_class& r = out[mu];
            mpz_pow_ui(r.get_den_mpz_t(), lx.get_mpz_t(), static_cast<unsigned long>(d - q + 1));
            mpz_pow_ui(power.get_mpz_t(), ly.get_mpz_t(), static_cast<unsigned long>(q + 1));
            r.get_den() *= power;
            r.get_num() = numerators[mu];
            r.canonicalize();
        }
    }
}

/// Divides every moment of degree d by the table's common denominator of that degree.
template <int D>
void divide_by_table_denominators(const exact_form_view& form, mpq_class* out) {
    int mu = 0;
    for (int d = 0; d <= D; ++d)
        for (int q = 0; q <= d; ++q, ++mu) out[mu] /= mpq_class(form.denominator(d));
}

/// The common denominators lx, ly of the x and y coordinates of the n points; false (and lx, ly
/// left partial) as soon as they grow past a few times the largest single denominator, when
/// products over them would be huge (many distinct primes).
template <class Access>
bool common_denominators(const Access& points, std::size_t n, mpz_class& lx, mpz_class& ly) {
    lx = 1;
    ly = 1;
    std::size_t largest = 1;
    for (std::size_t i = 0; i < n; ++i) {
        const mpz_class& dx = points.x(i).get_den();
        const mpz_class& dy = points.y(i).get_den();
        largest = std::max({largest, bit_size(dx), bit_size(dy)});
        mpz_lcm(lx.get_mpz_t(), lx.get_mpz_t(), dx.get_mpz_t());
        mpz_lcm(ly.get_mpz_t(), ly.get_mpz_t(), dy.get_mpz_t());
        if (std::max(bit_size(lx), bit_size(ly)) > 4 * largest + 64) return false;
    }
    return true;
}

/// The integers X_i = x_i lx, Y_i = y_i ly of the n points over their common denominators.
template <class Access>
void integer_coordinates(const Access& points, std::size_t n, const mpz_class& lx, const mpz_class& ly,
                         std::vector<mpz_class>& xs, std::vector<mpz_class>& ys) {
    xs.resize(n);
    ys.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        mpz_divexact(xs[i].get_mpz_t(), lx.get_mpz_t(), points.x(i).get_den_mpz_t());
        xs[i] *= points.x(i).get_num();
        mpz_divexact(ys[i].get_mpz_t(), ly.get_mpz_t(), points.y(i).get_den_mpz_t());
        ys[i] *= points.y(i).get_num();
    }
}

/// Raw moments M_{p,q}, p + q <= D, in the order of moment_index, of n >= 1 points (indices wrap).
///
/// Two ways, chosen by the size of the common denominators:
///  - when the lcm of all denominators stays small (decimals, a few distinct denominators), all
///    coordinates are brought to it and every product is an integer: one big-integer sum per
///    monomial pattern, one division at the end;
///  - otherwise (many distinct prime denominators: the lcm grows with n, and so would every
///    product) each facet is evaluated with the lcm of its own m points only, and the facets'
///    rational values are added in a balanced tree, so that denominators grow only where sums
///    need them.
template <int D, class Access>
void contract_exact(const exact_form_view& form, const Access& points, std::size_t n, mpq_class (&out)[moment_count(D)]) {
    constexpr int count = moment_count(D);
    const int m = form.support;

    mpz_class lx;
    mpz_class ly;
    mpz_class numerators[count];
    if (common_denominators(points, n, lx, ly)) {
        std::vector<mpz_class> xs;
        std::vector<mpz_class> ys;
        integer_coordinates(points, n, lx, ly, xs, ys);
        integer_patterns<D>(form, xs, ys, 0, n, numerators);
        over_coordinate_denominators<D>(numerators, lx, ly, out);
        divide_by_table_denominators<D>(form, out);
        return;
    }

    // Facet by facet: the m points of facet k as integers over their own common denominators.
    std::vector<mpq_class> facets(n * count);  // facet k, moment mu at k * count + mu
    std::vector<mpz_class> xs(static_cast<std::size_t>(m));
    std::vector<mpz_class> ys(static_cast<std::size_t>(m));
    for (std::size_t k = 0; k < n; ++k) {
        lx = 1;
        ly = 1;
        for (int j = 0; j < m; ++j) {
            const std::size_t i = (k + static_cast<std::size_t>(j)) % n;
            mpz_lcm(lx.get_mpz_t(), lx.get_mpz_t(), points.x(i).get_den_mpz_t());
            mpz_lcm(ly.get_mpz_t(), ly.get_mpz_t(), points.y(i).get_den_mpz_t());
        }
        for (int j = 0; j < m; ++j) {
            const std::size_t i = (k + static_cast<std::size_t>(j)) % n;
            mpz_divexact(xs[j].get_mpz_t(), lx.get_mpz_t(), points.x(i).get_den_mpz_t());
            xs[j] *= points.x(i).get_num();
            mpz_divexact(ys[j].get_mpz_t(), ly.get_mpz_t(), points.y(i).get_den_mpz_t());
            ys[j] *= points.y(i).get_num();
        }
        // Facet 0 of the m-point window; m >= the offsets, so no wrap inside the window.
        integer_patterns<D>(form, xs, ys, 0, 1, numerators);
        over_coordinate_denominators<D>(numerators, lx, ly, &facets[k * count]);
    }
    // Balanced pairwise sums: after the pass of width w, facet k (a multiple of 2w) holds the
    // sum of facets k .. k + 2w - 1.
    for (std::size_t width = 1; width < n; width *= 2) {
        for (std::size_t k = 0; k + width < n; k += 2 * width) {
            for (int mu = 0; mu < count; ++mu) {
                facets[k * count + static_cast<std::size_t>(mu)] += facets[(k + width) * count + static_cast<std::size_t>(mu)];
            }
        }
    }
    for (int mu = 0; mu < count; ++mu) out[mu] = facets[static_cast<std::size_t>(mu)];
    divide_by_table_denominators<D>(form, out);
}

/// The exact gradients of n >= 1 mpq_class points into grad (2 moment_count(D) per point). As
/// contract_exact does, with coordinates over common denominators (x = X / lx, y = Y / ly) every
/// product is an integer, summed without any gcd and divided once at the end; when those
/// denominators would be huge (many distinct primes), in rationals throughout instead.
template <int D, class Form, class Access, class Q>
void exact_gradients(const Form& form, const Access& points, std::vector<Q>& grad) {
    constexpr int count = moment_count(D);
    const std::size_t n = points.size();
    using Z = mpz_class;
    Z lx;
    Z ly;
    if (!common_denominators(points, n, lx, ly)) {
        add_gradients<D, Q>(
            form, [&](std::size_t t, int d) { return exact_coefficient<Q>(form, t, d); }, n,
            [&](std::size_t i) { return Q(points.x(i)); }, [&](std::size_t i) { return Q(points.y(i)); }, grad.data());
        return;
    }
    std::vector<Z> xs;
    std::vector<Z> ys;
    integer_coordinates(points, n, lx, ly, xs, ys);
    std::vector<Z> sums(n * 2 * count, Z(0));
    add_gradients<D, Z>(
        form, [&](std::size_t t, int) -> const Z& { return form.numerator(t); }, n,
        [&](std::size_t i) -> const Z& { return xs[i]; }, [&](std::size_t i) -> const Z& { return ys[i]; },
        sums.data());
    // A derivative in x of a moment with p+1 x and q+1 y factors keeps p x and q+1 y factors.
    Z power;
    for (int d = 0, mu = 0; d <= D; ++d) {
        for (int q = 0; q <= d; ++q, ++mu) {
            const int p = d - q;
            for (int axis = 0; axis < 2; ++axis) {
                Z scale = form.denominator(d);
                mpz_pow_ui(power.get_mpz_t(), lx.get_mpz_t(), static_cast<unsigned long>(axis == 0 ? p : p + 1));
                scale *= power;
                mpz_pow_ui(power.get_mpz_t(), ly.get_mpz_t(), static_cast<unsigned long>(axis == 0 ? q + 1 : q));
                scale *= power;
                for (std::size_t k = 0; k < n; ++k) {
                    const std::size_t slot = k * 2 * count + static_cast<std::size_t>(axis * count + mu);
                    Q& g = grad[slot];
                    g.get_num() = sums[slot];
                    g.get_den() = scale;
                    g.canonicalize();
                }
            }
        }
    }
}

}  // namespace submoments::detail
