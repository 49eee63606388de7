// SPDX-License-Identifier: MIT
// Every stored tensor, recomputed here in exact arithmetic and apart from the solver:
// invariance under one subdivision step, the unit-square calibration, the gauge rule.

#include "table_access.hpp"
#include "tensor_math.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace table_test;

namespace {

/// The unit square with each corner repeated m - 1 times, counter-clockwise.
void calibration_square(int m, std::vector<long>& x, std::vector<long>& y) {
    const long cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
    x.clear();
    y.clear();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < m - 1; ++r) {
            x.push_back(cx[c]);
            y.push_back(cy[c]);
        }
}

mpz_class power(long base, int e) {
    mpz_class r;
    mpz_ui_pow_ui(r.get_mpz_t(), static_cast<unsigned long>(base), static_cast<unsigned long>(e));
    return r;
}

}  // namespace

TEST_CASE("table invariance: A and X are fixed by one subdivision step", "[tables]") {
    for (const auto& s : all_schemes())
        for (int d = 0; d <= s.max_degree; ++d)
            for (bool gauge : {false, true}) {
                INFO(s.stem << " d=" << d << (gauge ? " X" : " A"));
                const auto full = expand(tensor_of(s, d, gauge), s.support, d);
                const auto refined = refine(s, d, full);
                const mpz_class scale = power(s.mask_denominator, d + 2);
                bool same = true;
                for (std::size_t k = 0; k < full.size(); ++k) same = same && refined[k] == scale * full[k];
                CHECK(same);
            }
}

TEST_CASE("table invariance: the unit square gets M_pq = 1/((p+1)(q+1)), the gauge gets 0", "[tables]") {
    std::vector<long> x, y;
    for (const auto& s : all_schemes()) {
        calibration_square(s.support, x, y);
        for (int d = 0; d <= s.max_degree; ++d) {
            const auto a = tensor_of(s, d, false), g = tensor_of(s, d, true);
            const auto full_a = expand(a, s.support, d), full_g = expand(g, s.support, d);
            for (int p = 0; p <= d; ++p) {
                INFO(s.stem << " M_{" << p << "," << d - p << "}");
                mpq_class value(facet_sum(full_a, s.support, d, p, x, y), a.denominator * (p + 1));
                value.canonicalize();
                CHECK(value == mpq_class(1, (p + 1) * (d - p + 1)));
                CHECK(facet_sum(full_g, s.support, d, p, x, y) == 0);
            }
        }
    }
}

TEST_CASE("table invariance: A vanishes at the first index where X does not, X is -1 there", "[tables]") {
    for (const auto& s : all_schemes())
        for (int d = 0; d <= s.max_degree; ++d) {
            INFO(s.stem << " d=" << d);
            const auto a = expand(tensor_of(s, d, false), s.support, d);
            const auto x = expand(tensor_of(s, d, true), s.support, d);
            std::size_t first = 0;
            while (first < x.size() && x[first] == 0) ++first;
            REQUIRE(first < x.size());
            CHECK(a[first] == 0);
            CHECK(x[first] == -tensor_of(s, d, true).denominator);
            // The stored gauge index names the same entry.
            std::size_t flat = 0;
            for (int l = 0; l < d + 2; ++l)
                flat = flat * static_cast<std::size_t>(s.support) + s.gauge_index[d * (s.max_degree + 2) + l];
            CHECK(flat == first);
        }
}

TEST_CASE("table invariance: the gauge rule gives the paper's choices", "[tables]") {
    // B-spline and dual schemes: A_{1,..,1} = 0; interpolatory schemes: a central diagonal entry.
    for (const auto& s : all_schemes()) {
        const std::string stem = s.stem;
        const bool interpolatory = stem == "four_point" || stem == "six_point";
        for (int d = 0; d <= s.max_degree; ++d) {
            INFO(stem << " d=" << d);
            const std::uint8_t* g = s.gauge_index + d * (s.max_degree + 2);
            for (int l = 1; l < d + 2; ++l) CHECK(g[l] == g[0]);
            if (!interpolatory) CHECK(int(g[0]) == 0);
            if (!interpolatory) continue;
            // X lives on the two central diagonal entries only, with opposite signs.
            const int centre = s.support / 2 - 1;  // 0-based: A_{3,3} for the four-point scheme
            CHECK(int(g[0]) == centre);
            const auto x = expand(tensor_of(s, d, true), s.support, d);
            std::size_t low = 0, high = 0, step = 0;
            for (int l = 0; l < d + 2; ++l) {
                step = step * static_cast<std::size_t>(s.support) + 1;
                low = low * static_cast<std::size_t>(s.support) + static_cast<std::size_t>(centre);
            }
            high = low + step;
            for (std::size_t k = 0; k < x.size(); ++k)
                if (k != low && k != high) CHECK(x[k] == 0);
            CHECK(x[high] == -x[low]);
        }
    }
}
