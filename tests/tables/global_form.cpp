// SPDX-License-Identifier: MIT
// The global forms that the evaluators contract, against the per-facet tensors they
// were derived from, and the double tables against the exact ones.

#include "table_access.hpp"
#include "tensor_math.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

using namespace table_test;

namespace {

/// M_{p,q} of integer points from the exact global form, times the degree's denominator.
mpz_class global_sum(const scheme_tables& s, int p, int q, const std::vector<long>& x, const std::vector<long>& y) {
    const int d = p + q, mu = d * (d + 1) / 2 + q;
    const std::size_t n = x.size();
    mpz_class sum = 0;
    for (std::uint32_t t = s.term_begin[mu]; t < s.term_begin[mu + 1]; ++t) {
        const std::uint8_t* o = s.term_offsets + t * static_cast<std::size_t>(s.term_width);
        mpz_class over_facets = 0;
        for (std::size_t k = 0; k < n; ++k) {
            long monomial = 1;
            for (int l = 0; l <= p; ++l) monomial *= x[(k + o[l]) % n];
            for (int l = 0; l <= q; ++l) monomial *= y[(k + o[p + 1 + l]) % n];
            over_facets += monomial;
        }
        sum += s.exact_numbers[s.term_numerator[t]] * over_facets;
    }
    return sum;
}

mpq_class exact_of(double v) {
    mpq_class r(v);
    return r;
}

}  // namespace

TEST_CASE("global form: equals the per-facet tensor summed over facets, for every n", "[tables]") {
    std::mt19937 random(20141);
    std::uniform_int_distribution<long> coordinate(-9, 9);
    for (const auto& s : all_schemes())
        for (int d = 0; d <= s.max_degree; ++d) {
            const auto a = tensor_of(s, d, false);
            const auto full = expand(a, s.support, d);
            // n below, at and above the support, so that indices wrap around facets.
            for (std::size_t n : {std::size_t{1}, std::size_t{2}, static_cast<std::size_t>(s.support) - 1,
                                  static_cast<std::size_t>(s.support) + 3}) {
                std::vector<long> x(n), y(n);
                for (std::size_t k = 0; k < n; ++k) {
                    x[k] = coordinate(random);
                    y[k] = coordinate(random);
                }
                for (int p = 0; p <= d; ++p) {
                    INFO(s.stem << " n=" << n << " M_{" << p << "," << d - p << "}");
                    mpq_class from_tensor(facet_sum(full, s.support, d, p, x, y), a.denominator * (p + 1));
                    mpq_class from_global(global_sum(s, p, d - p, x, y), s.exact_numbers[s.degree_denominator[d]]);
                    from_tensor.canonicalize();
                    from_global.canonicalize();
                    CHECK(from_global == from_tensor);
                }
            }
        }
}

TEST_CASE("global form: terms are normalised and sorted as the layout says", "[tables]") {
    for (const auto& s : all_schemes()) {
        INFO(s.stem);
        CHECK(s.term_begin[s.double_moment_count()] == s.term_count);
        int d = 0, q = 0;
        for (int mu = 0; mu < s.double_moment_count(); ++mu) {
            const int p = d - q;
            for (std::uint32_t t = s.term_begin[mu]; t < s.term_begin[mu + 1]; ++t) {
                const std::uint8_t* o = s.term_offsets + t * static_cast<std::size_t>(s.term_width);
                int low = s.support;
                for (int l = 0; l < s.term_width; ++l) {
                    if (l < d + 2) {
                        CHECK(int(o[l]) < s.support);
                        low = std::min(low, int(o[l]));
                    } else {
                        CHECK(o[l] == 0);
                    }
                }
                CHECK(low == 0);
                for (int l = 1; l <= p; ++l) CHECK(o[l - 1] <= o[l]);
                for (int l = p + 2; l < d + 2; ++l) CHECK(o[l - 1] <= o[l]);
                if (t > s.term_begin[mu])
                    CHECK(std::lexicographical_compare(o - s.term_width, o, o, o + s.term_width));
            }
            if (++q > d) q = 0, ++d;
        }
    }
}

TEST_CASE("global form: every double is the exact rational rounded to nearest", "[tables]") {
    for (const auto& s : all_schemes()) {
        int d = 0, q = 0;
        for (int mu = 0; mu < s.moment_count(); ++mu) {
            for (std::uint32_t t = s.term_begin[mu]; t < s.term_begin[mu + 1]; ++t) {
                const mpq_class exact = s.exact_coefficient(t, d);
                const double stored = s.term_coefficients[t];
                INFO(s.stem << " term " << t << " exact " << exact.get_str());
                REQUIRE(std::isfinite(stored));
                REQUIRE(exact != 0);
                // Closer to the exact value than either neighbour; on a tie, the even one.
                const mpq_class here = abs(exact - exact_of(stored));
                const mpq_class below = abs(exact - exact_of(std::nextafter(stored, -INFINITY)));
                const mpq_class above = abs(exact - exact_of(std::nextafter(stored, INFINITY)));
                CHECK(here <= below);
                CHECK(here <= above);
                if (here == below || here == above) {
                    int exponent = 0;
                    const double mantissa = std::frexp(stored, &exponent);
                    CHECK(std::fmod(std::ldexp(mantissa, 53), 2.0) == 0.0);
                }
            }
            if (++q > d) q = 0, ++d;
        }
    }
}

TEST_CASE("global form: the four-point area is the formula of Warren and Weimer", "[tables][paper]") {
    // area = sum_k x_k sum_r c_r (y_{k+r} - y_{k-r}), r = 1 .. 5, as quoted in the paper.
    const mpq_class c[6] = {0, mpq_class(3659, 5280), mpq_class(-731, 6930), mpq_class(481, 73920),
                            mpq_class(-4, 10395), mpq_class(-1, 665280)};
    const auto& s = scheme_named("four_point");
    std::map<std::pair<int, int>, mpq_class> expected;
    for (int r = 1; r <= 5; ++r) {
        expected[{0, r}] = c[r];   // x_k y_{k+r}
        expected[{r, 0}] = -c[r];  // x_k y_{k-r}, shifted to start at 0
    }
    std::map<std::pair<int, int>, mpq_class> stored;
    for (std::uint32_t t = s.term_begin[0]; t < s.term_begin[1]; ++t) {
        const std::uint8_t* o = s.term_offsets + t * static_cast<std::size_t>(s.term_width);
        stored[{o[0], o[1]}] = s.exact_coefficient(t, 0);
    }
    for (auto& e : expected) e.second.canonicalize();
    CHECK(stored == expected);
}
