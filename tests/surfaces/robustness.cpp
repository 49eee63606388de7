// SPDX-License-Identifier: MIT
// No input makes the surface functions misbehave: random index lists (out of range, negative,
// repeated, too short), random coordinates (NaN, infinities, huge, tiny, coincident), random
// closed meshes with their faces flipped; every call returns a status, a sentence when it is
// not ok, and finite values when it is.
#include <submoments/polyhedron.hpp>
#include <submoments/rational.hpp>
#include <submoments/surface.hpp>
#include <submoments/surface_subdivision.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "meshes.hpp"
#include "support/fp_traps.hpp"

namespace {

template <class R>
void sane(const R& r) {
    if (r.status() != submoments::status::ok) {
        CHECK(!r.message().empty());
        return;
    }
    for (int p = 0; p <= 2; ++p)
        for (int q = 0; p + q <= 2; ++q)
            for (int t = 0; p + q + t <= 2; ++t) CHECK(std::isfinite((*r)(p, q, t)));
}

template <class Faces>
void every_call(const std::vector<std::array<double, 3>>& v, const Faces& f) {
    sane(submoments::surface_moments<2>(submoments::catmull_clark, v, f));
    sane(submoments::surface_moments<2>(submoments::doo_sabin, v, f));
    sane(submoments::surface_moments<2>(submoments::loop, v, f));
    sane(submoments::polyhedron_moments<2>(v, f));
    const auto m = submoments::surface_mass_properties(submoments::catmull_clark, v, f);
    if (m) CHECK(std::isfinite(m->mass));
    else CHECK(!m.message().empty());
    const auto s = submoments::subdivide_surface(submoments::doo_sabin, v, f);
    if (!s) CHECK(!s.message().empty());
}

}  // namespace

TEST_CASE("surface: random index lists and coordinates give statuses, never trouble") {
    submoments_test::fp_traps_off quiet;  // NaN and overflow on purpose
    std::mt19937 random(12345);
    const double specials[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity(), 1e300, -1e300, 1e-300, 0.0};
    for (int trial = 0; trial < 300; ++trial) {
        const int n = std::uniform_int_distribution<int>(0, 12)(random);
        std::vector<std::array<double, 3>> v(static_cast<std::size_t>(n));
        for (auto& p : v)
            for (double& c : p) {
                const int kind = std::uniform_int_distribution<int>(0, 20)(random);
                c = kind < 7 ? specials[kind] : std::uniform_real_distribution<double>(-2, 2)(random);
            }
        std::vector<std::vector<int>> f(static_cast<std::size_t>(std::uniform_int_distribution<int>(0, 10)(random)));
        for (auto& face : f) {
            face.resize(static_cast<std::size_t>(std::uniform_int_distribution<int>(0, 6)(random)));
            for (int& i : face) i = std::uniform_int_distribution<int>(-2, n + 1)(random);
        }
        every_call(v, f);
    }
}

TEST_CASE("surface: closed meshes with some faces flipped, huge or collapsed, give statuses") {
    submoments_test::fp_traps_off quiet;
    std::mt19937 random(777);
    const auto cube = surface_test::box<double>();
    const auto torus = surface_test::converted<double>(surface_test::quad_torus<mpq_class>(6, 4));
    for (int trial = 0; trial < 60; ++trial) {
        auto m = trial % 2 ? cube : torus;
        for (auto& face : m.faces)
            if (std::uniform_int_distribution<int>(0, 9)(random) == 0) face = std::vector<int>(face.rbegin(), face.rend());
        const int kind = trial % 6;
        for (auto& p : m.vertices)
            for (double& c : p) {
                if (kind == 1) c *= 1e200;   // moments overflow double
                if (kind == 2) c *= 1e-200;  // and underflow
                if (kind == 3) c = 0;        // every vertex at the origin
                if (kind == 4) c = c * 1e-9 + 1e9;
            }
        every_call(m.vertices, m.faces);
        // the faces as flat views of every kind of index
        std::vector<long long> flat;
        std::vector<unsigned char> sizes;
        for (const auto& face : m.faces) {
            for (int i : face) flat.push_back(i);
            sizes.push_back(static_cast<unsigned char>(face.size()));
        }
        every_call(m.vertices, submoments::face_list<long long, unsigned char>(flat.data(), sizes.data(), sizes.size()));
    }
    // valid but degenerate: the result is zero_area or finite
    const auto flat = surface_test::box<double>(1, 1, 0);
    CHECK(submoments::surface_mass_properties(submoments::doo_sabin, flat.vertices, flat.faces).status() ==
          submoments::status::zero_area);
    const auto huge = surface_test::mapped(cube, {{{1e200, 0, 0}, {0, 1e200, 0}, {0, 0, 1e200}}}, {0, 0, 0});
    CHECK(submoments::surface_mass_properties(submoments::catmull_clark, huge.vertices, huge.faces).status() ==
          submoments::status::non_finite_input);
}
