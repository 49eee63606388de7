// SPDX-License-Identifier: MIT
#include <submoments/eigen.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <random>
#include <vector>

#include "curves.hpp"

namespace sm = submoments;

TEST_CASE("eigen: 2xN matrices, maps, blocks and vectors of Vector2d are point ranges") {
    std::mt19937_64 rng(71);
    const auto p = test::random_star(rng, 12);
    const auto expected = sm::moments<2>(sm::dual_three_point, p);
    REQUIRE(expected);

    Eigen::Matrix2Xd matrix(2, static_cast<Eigen::Index>(p.size()));
    std::vector<Eigen::Vector2d> vectors;
    for (std::size_t i = 0; i < p.size(); ++i) {
        matrix(0, static_cast<Eigen::Index>(i)) = p[i][0];
        matrix(1, static_cast<Eigen::Index>(i)) = p[i][1];
        vectors.emplace_back(p[i][0], p[i][1]);
    }
    const Eigen::Map<const Eigen::Matrix2Xd> map(&p[0][0], 2, static_cast<Eigen::Index>(p.size()));
    Eigen::MatrixXd wide(3, static_cast<Eigen::Index>(p.size()));
    wide.topRows<2>() = matrix;

    const auto check = [&](const auto& m) {
        REQUIRE(m);
        for (int d = 0; d <= 2; ++d)
            for (int q = 0; q <= d; ++q) CHECK((*m)(d - q, q) == (*expected)(d - q, q));
    };
    check(sm::moments<2>(sm::dual_three_point, matrix));
    check(sm::moments<2>(sm::dual_three_point, map));
    check(sm::moments<2>(sm::dual_three_point, vectors));
    check(sm::moments<2>(sm::dual_three_point, wide.topRows<2>()));

    const auto c = sm::centroid(sm::dual_three_point, matrix);
    REQUIRE(c);
    const Eigen::Matrix2Xf single = matrix.cast<float>();
    const auto mf = sm::mass_properties(sm::dual_three_point, single, 2.0f);
    REQUIRE(mf);
    CHECK(mf->center[0] == Approx((*c)[0]).margin(1e-6));
    CHECK(sm::subdivide(sm::dual_three_point, matrix).size() == 2 * p.size());
    CHECK(sm::area(sm::chaikin, Eigen::Matrix2Xd(2, 0)).status() == sm::status::no_points);
}
