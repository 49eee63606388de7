// SPDX-License-Identifier: MIT
// batch.hpp: every body's result is the single call's, bit for bit and status for status, for
// both layouts of the bodies; nothing is allocated; sub-ranges can be evaluated on their own.
#include <submoments/batch.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "allocations.hpp"
#include "curves.hpp"
#include "support/fp_traps.hpp"

namespace sm = submoments;

namespace {

// Bit-for-bit equality of two mass_data (NaN-free by construction here).
template <class T>
bool same(const sm::mass_data<T>& a, const sm::mass_data<T>& b) {
    return a.mass == b.mass && a.center == b.center && a.rotational_inertia == b.rotational_inertia &&
           a.mu20 == b.mu20 && a.mu11 == b.mu11 && a.mu02 == b.mu02;
}

// Bodies of 8 points around different centers, some far from the origin, one empty, one with a
// NaN and one degenerate (collinear): every status a single call can give.
std::vector<std::vector<test::point>> some_bodies(std::mt19937_64& rng) {
    std::vector<std::vector<test::point>> bodies;
    for (int i = 0; i < 40; ++i) bodies.push_back(test::translated(test::random_star(rng, 8), 10.0 * i, i % 3 ? 0.0 : 1e6));
    bodies.push_back({});
    bodies.push_back({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
    bodies.push_back(test::random_star(rng, 8));
    bodies.back()[3][1] = std::numeric_limits<double>::quiet_NaN();
    return bodies;
}

}  // namespace

TEST_CASE("batch: every body's mass properties, area and moments are the single call's") {
    const submoments_test::fp_traps_off traps_off;  // one body holds a NaN on purpose
    std::mt19937_64 rng(18);
    const auto bodies = some_bodies(rng);
    sm::for_each_scheme([&](const auto& scheme) {
        INFO(scheme.name);
        std::vector<sm::result<sm::mass_data<double>>> mass(bodies.size());
        std::vector<sm::result<double>> area(bodies.size());
        std::vector<sm::result<sm::moment_set<double, 2>>> moments(bodies.size());
        const std::size_t ok = sm::mass_properties_batch(scheme, bodies, mass.data(), 2.5);
        sm::area_batch(scheme, bodies, area.data());
        sm::moments_batch<2>(scheme, bodies, moments.data());
        std::size_t expected_ok = 0;
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            INFO("body " << i);
            const auto single = sm::mass_properties(scheme, bodies[i], 2.5);
            expected_ok += static_cast<bool>(single);
            REQUIRE(mass[i].status() == single.status());
            if (single) CHECK(same(*mass[i], *single));
            const auto a = sm::area(scheme, bodies[i]);
            REQUIRE(area[i].status() == a.status());
            if (a) CHECK(*area[i] == *a);
            const auto m = sm::moments<2>(scheme, bodies[i]);
            REQUIRE(moments[i].status() == m.status());
            if (m)
                for (int d = 0; d <= 2; ++d)
                    for (int q = 0; q <= d; ++q) CHECK((*moments[i])(d - q, q) == (*m)(d - q, q));
        }
        CHECK(ok == expected_ok);
        CHECK(ok == bodies.size() - 3);  // the empty, the collinear and the NaN body
        CHECK(mass[bodies.size() - 3].status() == sm::status::no_points);
        CHECK(mass[bodies.size() - 2].status() == sm::status::zero_area);
        CHECK(mass[bodies.size() - 1].status() == sm::status::non_finite_input);
    });
}

TEST_CASE("batch: bodies of equal size back to back (interleaved_bodies), float, and sub-ranges") {
    std::mt19937_64 rng(19);
    constexpr std::size_t count = 25;
    constexpr std::size_t n = 8;
    std::vector<float> xy;
    std::vector<std::vector<std::array<float, 2>>> separate(count);
    for (std::size_t i = 0; i < count; ++i)
        for (const auto& v : test::translated(test::random_star(rng, n), 3.0 * static_cast<double>(i), -2.0 * static_cast<double>(i))) {
            xy.push_back(static_cast<float>(v[0]));
            xy.push_back(static_cast<float>(v[1]));
            separate[i].push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
        }
    std::vector<sm::result<sm::mass_data<float>>> from_array(count);
    std::vector<sm::result<sm::mass_data<float>>> from_vectors(count);
    CHECK(sm::mass_properties_batch(sm::cubic_bspline, sm::interleaved_bodies(xy.data(), count, n), from_array.data()) ==
          count);
    sm::mass_properties_batch(sm::cubic_bspline, separate, from_vectors.data());
    // Two halves, as a job system would hand them out.
    std::vector<sm::result<sm::mass_data<float>>> halves(count);
    const std::size_t half = count / 2;
    sm::mass_properties_batch(sm::cubic_bspline, sm::interleaved_bodies(xy.data(), half, n), halves.data());
    sm::mass_properties_batch(sm::cubic_bspline, sm::interleaved_bodies(xy.data() + 2 * n * half, count - half, n),
                              halves.data() + half);
    for (std::size_t i = 0; i < count; ++i) {
        const auto single = sm::mass_properties(sm::cubic_bspline, separate[i]);
        REQUIRE(single);
        CHECK(same(*from_array[i], *single));
        CHECK(same(*from_vectors[i], *single));
        CHECK(same(*halves[i], *single));
    }
    // Results not yet filled read as not ok.
    const sm::result<sm::mass_data<float>> unfilled;
    CHECK_FALSE(unfilled);
    CHECK(unfilled->mass == 0);
}

TEST_CASE("batch: no heap allocation for float and double") {
    std::mt19937_64 rng(20);
    std::vector<double> xy;
    for (int i = 0; i < 16; ++i)
        for (const auto& v : test::random_star(rng, 8)) {
            xy.push_back(v[0]);
            xy.push_back(v[1]);
        }
    std::vector<sm::result<sm::mass_data<double>>> out(16);
    std::vector<sm::result<double>> areas(16);
    const std::size_t made = test::allocations_while([&](const auto&, const auto&) {
        sm::for_each_scheme([&](const auto& scheme) {
            sm::mass_properties_batch(scheme, sm::interleaved_bodies(xy.data(), 16, 8), out.data());
            sm::area_batch(scheme, sm::interleaved_bodies(xy.data(), 16, 8), areas.data());
        });
    });
    CHECK(made == 0);
}
