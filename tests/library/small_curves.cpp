// SPDX-License-Identifier: MIT
// The small curves' paths (n <= 64, detail/kernels/small_area.hpp and small_polygon.hpp) against
// the chunk kernels that every larger curve takes: the same moments within rounding, near the
// origin and far from it, every n up to and past the limit, and NaN or infinity found wherever
// it is.

#include <submoments/submoments.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "curves.hpp"
#include "support/fp_traps.hpp"

namespace sm = submoments;
namespace dt = submoments::detail;

namespace {

/// The moments through degree D by the chunk kernels (table or quadrature) about `origin`.
template <class Scheme, int D>
std::array<double, dt::moment_count(D)> chunk_moments(const std::vector<test::point>& curve, test::point origin) {
    const auto local = [&](std::size_t i) {
        return std::array<double, 2>{curve[i][0] - origin[0], curve[i][1] - origin[1]};
    };
    double out[dt::moment_count(D)] = {};
    double magnitude = 0;
    REQUIRE(dt::contract_scheme<Scheme, D>(local, curve.size(), out, magnitude));
    std::array<double, dt::moment_count(D)> r{};
    std::copy(out, out + dt::moment_count(D), r.begin());
    return r;
}

}  // namespace

TEST_CASE("moments: a small curve's area equals the chunk kernels', every scheme and n, far away too") {
    std::mt19937_64 rng(20260118);
    for (double offset : {0.0, 1e6}) {
        for (std::size_t n = 1; n <= 66; ++n) {
            const auto curve = test::translated(test::random_star(rng, n), offset + 0.3, -0.2 - offset);
            sm::for_each_scheme([&](auto tag) {
                using S = decltype(tag);
                const auto a = sm::area(S{}, curve);
                REQUIRE(a);
                // the chunk kernels about the curve's first point: no cancellation either
                const double expected = chunk_moments<S, 0>(curve, curve[0])[0];
                CAPTURE(S::name, n, offset, *a, expected);
                CHECK(std::fabs(*a - expected) <= 1e-13 * std::max(std::fabs(expected), 1e-3));
            });
        }
    }
}

TEST_CASE("moments: a small polygon's closed form equals the chunk kernels through degree 3") {
    std::mt19937_64 rng(20260119);
    for (std::size_t n = 1; n <= 66; ++n) {
        const auto curve = test::translated(test::random_star(rng, n), 0.3, -0.2);
        const auto m = sm::moments<3>(sm::linear, curve);
        REQUIRE(m);
        const auto expected = chunk_moments<sm::linear_scheme, 3>(curve, {0, 0});
        for (int p = 0; p <= 3; ++p)
            for (int q = 0; p + q <= 3; ++q) {
                CAPTURE(n, p, q, (*m)(p, q), expected[dt::moment_index(p, q)]);
                CHECK(std::fabs((*m)(p, q) - expected[dt::moment_index(p, q)]) <= 1e-13 * 8);
            }
        const auto c = sm::centroid(sm::linear, curve);
        const auto c_expected = chunk_moments<sm::linear_scheme, 1>(curve, {0, 0});
        if (std::fabs(c_expected[0]) > 1e-6) {
            REQUIRE(c);
            CHECK((*c)[0] == Approx(c_expected[1] / c_expected[0]).margin(1e-13));
            CHECK((*c)[1] == Approx(c_expected[2] / c_expected[0]).margin(1e-13));
        }
    }
}

TEST_CASE("moments: a NaN or an infinity anywhere in a small curve is non_finite_input") {
    const submoments_test::fp_traps_off traps_off;  // non-finite input on purpose
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
    std::mt19937_64 rng(20260120);
    for (std::size_t n : {1, 2, 3, 4, 5, 8, 13, 64}) {
        const auto curve = test::random_star(rng, n);
        for (std::size_t i = 0; i < n; ++i)
            for (int axis = 0; axis < 2; ++axis)
                for (double v : bad) {
                    auto broken = curve;
                    broken[i][static_cast<std::size_t>(axis)] = v;
                    CAPTURE(n, i, axis, v);
                    sm::for_each_scheme([&](auto tag) {
                        using S = decltype(tag);
                        CAPTURE(S::name);
                        CHECK(sm::area(S{}, broken).status() == sm::status::non_finite_input);
                        CHECK(sm::mass_properties(S{}, broken).status() == sm::status::non_finite_input);
                    });
                    CHECK(sm::moments<1>(sm::linear, broken).status() == sm::status::non_finite_input);
                    CHECK(sm::moments<2>(sm::linear, broken).status() == sm::status::non_finite_input);
                    CHECK(sm::moments<3>(sm::linear, broken).status() == sm::status::non_finite_input);
                }
    }
}
