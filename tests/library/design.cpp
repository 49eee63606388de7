// SPDX-License-Identifier: MIT
// design.hpp: the moments of an affine image from the moments alone equal, exactly, the moments
// of the mapped control points (subdivision commutes with affine maps), for every scheme and maps
// of both orientations; prescribed centroids and areas are met exactly with mpq_class, and an
// affine map keeps det(mu) / area^4.
#include <submoments/design.hpp>

#include <submoments/central_moments.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "curves.hpp"

#if SUBMOMENTS_TEST_RATIONAL
#include <submoments/rational.hpp>
#endif

namespace sm = submoments;

#if SUBMOMENTS_TEST_RATIONAL
namespace {

sm::affine_map<mpq_class> random_map(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> numerator(-9, 9);
    std::uniform_int_distribution<int> denominator(1, 5);
    sm::affine_map<mpq_class> f;
    do {
        for (auto& row : f.a)
            for (auto& v : row) v = mpq_class(numerator(rng), denominator(rng));
        for (auto& v : f.b) v = mpq_class(numerator(rng), denominator(rng));
        for (auto& row : f.a)
            for (auto& v : row) v.canonicalize();
        for (auto& v : f.b) v.canonicalize();
    } while (f.determinant() == 0);
    return f;
}

}  // namespace

TEST_CASE("affine_moments: the image's moments from the moments alone equal those of the mapped points, exactly") {
    std::mt19937_64 rng(91);
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        constexpr int D = S::exact_max_degree < 3 ? S::exact_max_degree : 3;  // rational points
        int negative = 0;
        for (int trial = 0; trial < 4; ++trial) {
            const auto p = test::random_rational_polygon(rng, 7);
            const auto f = random_map(rng);
            negative += f.determinant() < 0;
            const auto m = sm::moments<D>(S{}, p);
            const auto image = sm::moments<D>(S{}, sm::transformed(p, f));
            REQUIRE(m);
            REQUIRE(image);
            const auto predicted = sm::affine_moments(*m, f);
            for (int d = 0; d <= D; ++d)
                for (int q = 0; q <= d; ++q) CHECK(predicted(d - q, q) == (*image)(d - q, q));
        }
        INFO("maps that reverse orientation among the trials: " << negative);
    });
}

TEST_CASE("design: prescribed centroid and area exactly, and an affine map keeps det(mu) / area^4") {
    std::mt19937_64 rng(92);
    using S = sm::dual_three_point_scheme;
    auto p = test::random_rational_polygon(rng, 8);
    // A star-shaped rational curve, so that its area is clearly nonzero.
    for (std::size_t k = 0; k < p.size(); ++k) {
        const double t = 6.283185307179586 * static_cast<double>(k) / static_cast<double>(p.size());
        p[k] = {mpq_class(std::lround(100 * std::cos(t)), 50) + p[k][0] / 100,
                mpq_class(std::lround(100 * std::sin(t)), 50) + p[k][1] / 100};
    }
    const std::array<mpq_class, 2> target = {mpq_class(3, 7), mpq_class(-5, 2)};
    const auto moved = sm::translated_to_centroid(S{}, p, target);
    REQUIRE(moved);
    const auto c = sm::centroid(S{}, *moved);
    REQUIRE(c);
    CHECK((*c)[0] == target[0]);
    CHECK((*c)[1] == target[1]);

    const auto area = *sm::area(S{}, p);
    const auto scaled = sm::scaled_to_area(S{}, p, area * mpq_class(9, 4));  // scale 3/2
    REQUIRE(scaled);
    CHECK(*sm::area(S{}, *scaled) == area * mpq_class(9, 4));
    CHECK(*sm::centroid(S{}, *scaled) == *sm::centroid(S{}, p));
    CHECK(sm::scaled_to_area(S{}, p, area * 2).status() == sm::status::unreachable);   // sqrt 2
    CHECK(sm::scaled_to_area(S{}, p, -area).status() == sm::status::unreachable);      // other sign
    CHECK(sm::scaled_to_area(S{}, p, mpq_class(0)).status() == sm::status::unreachable);

    // det(mu) / area^4 is the same for every affine image.
    const auto invariant = [](const auto& m) -> mpq_class {
        return ((*m)(2, 0) * (*m)(0, 2) - (*m)(1, 1) * (*m)(1, 1)) / (m->area * m->area * m->area * m->area);
    };
    const auto before = sm::central_moments<2>(S{}, p);
    const auto after = sm::central_moments<2>(S{}, sm::transformed(p, random_map(rng)));
    REQUIRE(before);
    REQUIRE(after);
    CHECK(invariant(before) == invariant(after));
}
#endif

TEST_CASE("design: double, far from the origin") {
    std::mt19937_64 rng(93);
    using S = sm::four_point_scheme;
    const auto p = test::translated(test::random_star(rng, 20), 1e5, 2e5);
    const auto moved = sm::translated_to_centroid(S{}, p, {1.0, -2.0});
    REQUIRE(moved);
    const auto c = sm::centroid(S{}, *moved);
    CHECK(std::fabs((*c)[0] - 1.0) < 1e-9);
    CHECK(std::fabs((*c)[1] + 2.0) < 1e-9);
    const auto scaled = sm::scaled_to_area(S{}, *moved, 5.0);
    REQUIRE(scaled);
    CHECK(*sm::area(S{}, *scaled) == Approx(5.0).epsilon(1e-14));
    sm::affine_map<double> f;
    f.a = {{{0.0, -1.0}, {1.0, 0.0}}};  // a quarter turn
    const auto m = sm::moments<2>(S{}, *scaled);
    const auto turned = sm::moments<2>(S{}, sm::transformed(*scaled, f));
    const auto predicted = sm::affine_moments(*m, f);
    for (int d = 0; d <= 2; ++d)
        for (int q = 0; q <= d; ++q) CHECK(predicted(d - q, q) == Approx((*turned)(d - q, q)).epsilon(1e-13).margin(1e-13));
    CHECK(sm::translated_to_centroid(S{}, test::slanted_collinear(), {0.0, 0.0}).status() == sm::status::zero_area);
    CHECK(sm::scaled_to_area(S{}, std::vector<test::point>{}, 1.0).status() == sm::status::no_points);
}

TEST_CASE("design: prescribed principal axes and moments by an affine map, every scheme, far from the origin") {
    std::mt19937_64 rng(94);
    sm::for_each_scheme([&](auto tag) {
        using S = decltype(tag);
        for (double offset : {0.0, 1e4}) {
            const auto p = test::translated(test::random_star(rng, 16), offset, offset / 2);
            // Principal moments 0.3 and 0.05 along an axis at 0.4 rad.
            const double c = std::cos(0.4), s = std::sin(0.4), l1 = 0.3, l2 = 0.05;
            const std::array<double, 3> target = {l1 * c * c + l2 * s * s, (l1 - l2) * c * s, l1 * s * s + l2 * c * c};
            const auto before = sm::central_moments<2>(S{}, p);
            const auto r = sm::shaped_to_second_moments(S{}, p, target);
            INFO(S::name << " offset " << offset);
            REQUIRE(before);
            REQUIRE(r);
            const auto after = sm::central_moments<2>(S{}, *r);
            REQUIRE(after);
            const double scale = l1;
            CHECK(std::fabs((*after)(2, 0) - target[0]) <= 1e-12 * scale * (1 + offset * 1e-2));
            CHECK(std::fabs((*after)(1, 1) - target[1]) <= 1e-12 * scale * (1 + offset * 1e-2));
            CHECK(std::fabs((*after)(0, 2) - target[2]) <= 1e-12 * scale * (1 + offset * 1e-2));
            // The centroid stays; the area follows the invariant det(mu) / area^4.
            CHECK(std::fabs(after->center[0] - before->center[0]) <= 1e-9 * (1 + offset));
            const double det_before = (*before)(2, 0) * (*before)(0, 2) - (*before)(1, 1) * (*before)(1, 1);
            const double expected_area = before->area * std::pow(l1 * l2 / det_before, 0.25);
            CHECK(after->area == Approx(expected_area).epsilon(1e-11));
            const auto mass = sm::mass_properties(S{}, *r);
            CHECK(sm::principal_axes(*mass).angle == Approx(0.4).epsilon(1e-10));
        }
    });
    // Curves so large or small that det(mu) overflows or underflows in double (mu ~ size^4, its
    // determinant ~ size^8), though every moment and every result point fits.
    for (double size : {1e-60, 1e60}) {
        using S = sm::cubic_bspline_scheme;
        auto star = test::random_star(rng, 12);
        for (auto& v : star) v = {v[0] * size, v[1] * size};
        const double c = std::cos(0.4), s = std::sin(0.4), size4 = size * size * size * size;
        const double l1 = 0.3 * size4, l2 = 0.05 * size4;
        const std::array<double, 3> target = {l1 * c * c + l2 * s * s, (l1 - l2) * c * s, l1 * s * s + l2 * c * c};
        const auto r = sm::shaped_to_second_moments(S{}, star, target);
        INFO("size " << size);
        REQUIRE(r);
        const auto after = sm::central_moments<2>(S{}, *r);
        REQUIRE(after);
        CHECK(std::fabs((*after)(2, 0) - target[0]) <= 1e-12 * l1);
        CHECK(std::fabs((*after)(1, 1) - target[1]) <= 1e-12 * l1);
        CHECK(std::fabs((*after)(0, 2) - target[2]) <= 1e-12 * l1);
    }
    const auto p = test::random_star(rng, 10);
    CHECK(sm::shaped_to_second_moments(sm::chaikin, p, {1.0, 2.0, 1.0}).status() == sm::status::unreachable);
    CHECK(sm::shaped_to_second_moments(sm::chaikin, test::reversed(p), {1.0, 0.0, 1.0}).status() ==
          sm::status::unreachable);
    CHECK(sm::shaped_to_second_moments(sm::chaikin, test::slanted_collinear(), {1.0, 0.0, 1.0}).status() ==
          sm::status::zero_area);
}
