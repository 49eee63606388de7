// SPDX-License-Identifier: MIT
#include <submoments/schemes.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace sm = submoments;

TEST_CASE("schemes: tags carry the contract's names, supports, degrees and tensions") {
    CHECK(sm::linear_scheme::name == "linear");
    CHECK(sm::chaikin_scheme::name == "chaikin");
    CHECK(sm::cubic_bspline_scheme::name == "cubic-bspline");
    CHECK(sm::dual_three_point_scheme::name == "dual-three-point");
    CHECK(sm::four_point_scheme::name == "four-point");
    CHECK(sm::dual_c2_four_point_scheme::name == "dual-c2-four-point");
    CHECK(sm::six_point_scheme::name == "six-point");

    CHECK(sm::linear_scheme::support == 2);
    CHECK(sm::chaikin_scheme::support == 3);
    CHECK(sm::cubic_bspline_scheme::support == 4);
    CHECK(sm::dual_three_point_scheme::support == 5);
    CHECK(sm::four_point_scheme::support == 6);
    CHECK(sm::dual_c2_four_point_scheme::support == 7);
    CHECK(sm::six_point_scheme::support == 10);

    CHECK(sm::linear_scheme::tension.empty());
    CHECK(sm::chaikin_scheme::tension.empty());
    CHECK(sm::cubic_bspline_scheme::tension.empty());
    CHECK(sm::dual_three_point_scheme::tension == "1/32");
    CHECK(sm::four_point_scheme::tension == "1/16");
    CHECK(sm::dual_c2_four_point_scheme::tension == "1/128");
    CHECK(sm::six_point_scheme::tension == "1/96");

    CHECK(sm::linear_scheme::max_degree >= 3);
    CHECK(sm::six_point_scheme::max_degree >= 2);
}

TEST_CASE("schemes: for_each_scheme visits the seven in the contract's order") {
    std::vector<std::string> names;
    std::vector<int> supports;
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        names.emplace_back(scheme::name);
        supports.push_back(scheme::support);
        CHECK(scheme::max_degree >= 2);  // mass properties need degree 2 everywhere
    });
    CHECK(names == std::vector<std::string>{"linear", "chaikin", "cubic-bspline", "dual-three-point",
                                            "four-point", "dual-c2-four-point", "six-point"});
    CHECK(supports == std::vector<int>{2, 3, 4, 5, 6, 7, 10});
}
