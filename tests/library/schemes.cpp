// SPDX-License-Identifier: MIT
// schemes.hpp: the built-in schemes against what defines them independently of the generated
// tables: the paper's masks (docs/method.md), the families' formulas in masks.hpp, the algebra
// of a mask (support, arity, B-spline order), and every scheme visited once.
#include <submoments/masks.hpp>
#include <submoments/schemes.hpp>

#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <set>
#include <string>
#include <vector>

namespace sm = submoments;

namespace {

std::vector<mpq_class> mask_of(const std::int64_t* numerators, int size, std::int64_t denominator) {
    std::vector<mpq_class> a;
    for (int j = 0; j < size; ++j) {
        a.emplace_back(numerators[j], denominator);
        a.back().canonicalize();
    }
    return a;
}

mpq_class q(long n, long d) {
    mpq_class r(n, d);
    r.canonicalize();
    return r;
}

}  // namespace

TEST_CASE("schemes: the masks are the paper's, and each family's at its default tension") {
    // The paper's masks a_0 .. a_m (docs/method.md) for the three B-splines; the families' from
    // their formulas in ω (masks.hpp) at the tension each scheme names.
    const std::vector<std::vector<mpq_class>> bsplines = {
        {q(1, 2), 1, q(1, 2)}, {q(1, 4), q(3, 4), q(3, 4), q(1, 4)}, {q(1, 8), q(1, 2), q(3, 4), q(1, 2), q(1, 8)}};
    int families = 0;
    int splines = 0;
    sm::for_each_scheme([&](const auto& scheme) {
        using S = std::decay_t<decltype(scheme)>;
        INFO(S::name);
        const auto mask = mask_of(S::mask_numerators, S::mask_size, S::mask_denominator);
        if (S::tension.empty()) {
            REQUIRE(splines < 3);
            CHECK(mask == bsplines[static_cast<std::size_t>(splines++)]);
        } else {
            const auto family = sm::family_mask(S::name, *sm::parse_rational(S::tension));
            REQUIRE(family);
            CHECK(mask == *family);
            ++families;
        }
        // What the mask implies, computed from it alone.
        const auto checked = sm::checked_mask(mask);
        REQUIRE(checked);
        CHECK(S::support == sm::facet_support(mask));
        CHECK(S::arity == sm::mask_arity(mask));
        CHECK(S::bspline_order == sm::bspline_order(mask));
        CHECK(S::max_degree >= 2);
        CHECK(S::exact_max_degree <= S::max_degree);
    });
    CHECK(splines == 3);
    CHECK(families == 4);
}

TEST_CASE("schemes: for_each_scheme visits every built-in scheme once, under its command-line name") {
    std::set<std::string> names;
    int visits = 0;
    sm::for_each_scheme([&](const auto& scheme) {
        names.emplace(scheme.name);
        ++visits;
        // A family's name is the name of its scheme at the default tension.
        if (!scheme.tension.empty()) CHECK(sm::find_family(scheme.name) != nullptr);
    });
    CHECK(visits == sm::builtin_scheme_count);
    CHECK(names.size() == static_cast<std::size_t>(visits));
    CHECK(names.count("cubic-bspline") == 1);  // the name the command and README use
}
