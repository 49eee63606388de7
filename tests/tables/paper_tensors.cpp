// SPDX-License-Identifier: MIT
// The generated per-facet tensors against the values printed in the paper, in the
// paper's gauge. Slices are written as printed: 1-based, A_{..,k,l} is the matrix over
// (i_1, i_2) with the trailing indices fixed; the d = 0 matrices are printed transposed
// (erratum 1 of the notes), so they are transposed back here.

#include "table_access.hpp"
#include "tensor_math.hpp"

#include <catch2/catch.hpp>

#include <vector>

using table_test::scheme_named;
using matrix = std::vector<std::vector<long>>;

namespace {

mpq_class stored_value(const char* stem, int d, bool gauge, const std::vector<int>& one_based) {
    const auto& s = scheme_named(stem);
    const auto t = table_test::tensor_of(s, d, gauge);
    std::vector<int> i;
    for (int v : one_based) i.push_back(v - 1);
    mpq_class v(t.numerators[table_test::stored_layout(s.support, d).position(i)], t.denominator);
    v.canonicalize();
    return v;
}

/// Checks the slice with trailing (1-based) indices fixed against matrix / denominator.
void check_slice(const char* stem, int d, bool gauge, const std::vector<int>& trailing, const matrix& expected,
                 long denominator, bool transposed = false) {
    for (std::size_t r = 0; r < expected.size(); ++r)
        for (std::size_t c = 0; c < expected.size(); ++c) {
            std::vector<int> index{static_cast<int>(r) + 1, static_cast<int>(c) + 1};
            if (transposed) std::swap(index[0], index[1]);
            index.insert(index.end(), trailing.begin(), trailing.end());
            INFO(stem << " d=" << d << (gauge ? " X" : " A") << " at row " << r + 1 << ", column " << c + 1);
            mpq_class value(expected[r][c], denominator);
            value.canonicalize();
            CHECK(stored_value(stem, d, gauge, index) == value);
        }
}

}  // namespace

TEST_CASE("paper tensors: linear scheme, d = 0 .. 3", "[tables][paper]") {
    check_slice("linear", 0, false, {}, {{0, -1}, {1, 0}}, 2, true);
    check_slice("linear", 0, true, {}, {{-1, 0}, {0, 1}}, 1);
    check_slice("linear", 1, false, {1}, {{0, -1}, {-1, -2}}, 6);
    check_slice("linear", 1, false, {2}, {{2, 1}, {1, 0}}, 6);
    check_slice("linear", 2, false, {1, 1}, {{0, -1}, {-1, -1}}, 12);
    check_slice("linear", 2, false, {2, 1}, {{-1, -1}, {-1, -3}}, 12);
    check_slice("linear", 2, false, {1, 2}, {{3, 1}, {1, 1}}, 12);
    check_slice("linear", 2, false, {2, 2}, {{1, 1}, {1, 0}}, 12);
    check_slice("linear", 3, false, {1, 1, 1}, {{0, -3}, {-3, -2}}, 60);
    check_slice("linear", 3, false, {2, 1, 1}, {{-3, -2}, {-2, -3}}, 60);
    check_slice("linear", 3, false, {1, 2, 1}, {{-3, -2}, {-2, -3}}, 60);
    check_slice("linear", 3, false, {2, 2, 1}, {{-2, -3}, {-3, -12}}, 60);
    check_slice("linear", 3, false, {1, 1, 2}, {{12, 3}, {3, 2}}, 60);
    check_slice("linear", 3, false, {2, 1, 2}, {{3, 2}, {2, 3}}, 60);
    check_slice("linear", 3, false, {1, 2, 2}, {{3, 2}, {2, 3}}, 60);
    check_slice("linear", 3, false, {2, 2, 2}, {{2, 3}, {3, 0}}, 60);
    // The gauge direction: -A_{1,..,1} = A_{2,..,2} = lambda, nothing else.
    for (int d = 1; d <= 3; ++d) {
        std::vector<int> first(static_cast<std::size_t>(d) - 1, 1), last(static_cast<std::size_t>(d) - 1, 2);
        first.push_back(1);
        last.push_back(2);
        check_slice("linear", d, true, first, {{-1, 0}, {0, 0}}, 1);
        check_slice("linear", d, true, last, {{0, 0}, {0, 1}}, 1);
    }
}

TEST_CASE("paper tensors: Chaikin, Y and X for d = 0 .. 2", "[tables][paper]") {
    check_slice("chaikin", 0, false, {}, {{0, -5, -1}, {5, 0, -5}, {1, 5, 0}}, 24, true);
    check_slice("chaikin", 0, true, {}, {{-1, -1, 0}, {-1, 0, 1}, {0, 1, 1}}, 1, true);

    check_slice("chaikin", 1, false, {1}, {{0, -9, -1}, {-9, -44, -7}, {-1, -7, -2}}, 240);
    check_slice("chaikin", 1, false, {2}, {{18, 22, 0}, {22, 0, -22}, {0, -22, -18}}, 240);
    check_slice("chaikin", 1, false, {3}, {{2, 7, 1}, {7, 44, 9}, {1, 9, 0}}, 240);
    check_slice("chaikin", 1, true, {1}, {{-1, -1, 0}, {-1, -1, 0}, {0, 0, 0}}, 1);
    check_slice("chaikin", 1, true, {2}, {{-1, -1, 0}, {-1, 0, 1}, {0, 1, 1}}, 1);
    check_slice("chaikin", 1, true, {3}, {{0, 0, 0}, {0, 1, 1}, {0, 1, 1}}, 1);

    const long F = 6720;
    check_slice("chaikin", 2, false, {1, 1}, {{0, -65, -5}, {-65, -237, -20}, {-5, -20, -3}}, F);
    check_slice("chaikin", 2, false, {2, 1}, {{-65, -237, -20}, {-237, -927, -138}, {-20, -138, -38}}, F);
    check_slice("chaikin", 2, false, {3, 1}, {{-5, -20, -3}, {-20, -138, -38}, {-3, -38, -15}}, F);
    check_slice("chaikin", 2, false, {1, 2}, {{195, 237, 2}, {237, 309, 0}, {2, 0, -2}}, F);
    check_slice("chaikin", 2, false, {2, 2}, {{237, 309, 0}, {309, 0, -309}, {0, -309, -237}}, F);
    check_slice("chaikin", 2, false, {3, 2}, {{2, 0, -2}, {0, -309, -237}, {-2, -237, -195}}, F);
    check_slice("chaikin", 2, false, {1, 3}, {{15, 38, 3}, {38, 138, 20}, {3, 20, 5}}, F);
    check_slice("chaikin", 2, false, {2, 3}, {{38, 138, 20}, {138, 927, 237}, {20, 237, 65}}, F);
    check_slice("chaikin", 2, false, {3, 3}, {{3, 20, 5}, {20, 237, 65}, {5, 65, 0}}, F);
    check_slice("chaikin", 2, true, {1, 1}, {{-1, -1, 0}, {-1, -1, 0}, {0, 0, 0}}, 1);
    check_slice("chaikin", 2, true, {2, 1}, {{-1, -1, 0}, {-1, -1, 0}, {0, 0, 0}}, 1);
    check_slice("chaikin", 2, true, {3, 1}, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, 1);
    check_slice("chaikin", 2, true, {1, 2}, {{-1, -1, 0}, {-1, -1, 0}, {0, 0, 0}}, 1);
    check_slice("chaikin", 2, true, {2, 2}, {{-1, -1, 0}, {-1, 0, 1}, {0, 1, 1}}, 1);
    check_slice("chaikin", 2, true, {3, 2}, {{0, 0, 0}, {0, 1, 1}, {0, 1, 1}}, 1);
    // The last two are both labelled X_{..,3,3}. The notes read the first as X_{..,1,3}, but
    // X_{..,1,3} is the mirror image of -X_{..,3,1} = 0 (X is antisymmetric under i -> 4-i and
    // symmetric in its first three indices), so the first is X_{..,2,3}, and X_{..,1,3} = 0
    // is the one not printed.
    check_slice("chaikin", 2, true, {2, 3}, {{0, 0, 0}, {0, 1, 1}, {0, 1, 1}}, 1);
    check_slice("chaikin", 2, true, {3, 3}, {{0, 0, 0}, {0, 1, 1}, {0, 1, 1}}, 1);
    check_slice("chaikin", 2, true, {1, 3}, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, 1);
}

TEST_CASE("paper tensors: cubic B-spline, d = 0 and the printed slices of d = 1, 2", "[tables][paper]") {
    check_slice("cubic_bspline", 0, false, {}, {{0, -31, -28, -1}, {31, 0, -183, -28}, {28, 183, 0, -31}, {1, 28, 31, 0}},
                720, true);
    check_slice("cubic_bspline", 0, true, {}, {{-1, -4, -1, 0}, {-4, -15, 0, 1}, {-1, 0, 15, 4}, {0, 1, 4, 1}}, 1, true);

    const long F1 = 181440;
    check_slice("cubic_bspline", 1, false, {1},
                {{0, -485, -350, -5}, {-485, -6350, -4229, -108}, {-350, -4229, -3188, -129}, {-5, -108, -129, -10}}, F1);
    check_slice("cubic_bspline", 1, false, {2},
                {{970, 3175, 328, -21}, {3175, 0, -14181, -1594}, {328, -14181, -28362, -3901}, {-21, -1594, -3901, -700}},
                F1);
    check_slice("cubic_bspline", 1, true, {1}, {{-1, -4, -1, 0}, {-4, -16, -4, 0}, {-1, -4, -1, 0}, {0, 0, 0, 0}}, 1);
    check_slice("cubic_bspline", 1, true, {2}, {{-4, -16, -4, 0}, {-16, -63, -12, 1}, {-4, -12, 12, 4}, {0, 1, 4, 1}}, 1);
    // The worked example of the symmetry: A_{4,2,3} = -A_{1,3,2} = -328/181440 + 4 lambda.
    CHECK(stored_value("cubic_bspline", 1, false, {4, 2, 3}) == mpq_class(-41, 22680));  // -328/181440
    CHECK(stored_value("cubic_bspline", 1, true, {4, 2, 3}) == 4);

    check_slice("cubic_bspline", 2, false, {1, 1},
                {{0, -2786, -1820, -14}, {-2786, -30837, -16692, -175}, {-1820, -16692, -9072, -136}, {-14, -175, -136, -5}},
                11975040);
    check_slice("cubic_bspline", 2, true, {1, 1}, {{-1, -4, -1, 0}, {-4, -16, -4, 0}, {-1, -4, -1, 0}, {0, 0, 0, 0}}, 1);
}

TEST_CASE("paper tensors: four-point d = 0 from the paper's formulas at omega = 1/16", "[tables][paper]") {
    const mpq_class w(1, 16);
    auto poly = [&](std::vector<long> c) {  // c[0] + c[1] w + c[2] w^2 + ...
        mpq_class v = 0, power = 1;
        for (long k : c) {
            v += power * k;
            power *= w;
        }
        return v;
    };
    const mpq_class F = poly({6, -24, 72, -102, 144, -96});
    const mpq_class a12 = poly({0, 0, 0, 4, 4, 8, 8}), a13 = poly({0, 0, 2, -10, 6, -16}),
                    a14 = poly({0, 0, -2, 2, -6}), a15 = poly({0, 0, 0, 4, -4}), a16 = poly({0, 0, 0, 0, 0, 8, -8}),
                    a23 = poly({0, -4, 6, -12, 16, -12}), a24 = poly({0, 4, -2, 14, -6, 8}),
                    a25 = poly({0, 0, -4, -2, -2, 12, 8}), a34 = poly({-3, 4, -24, 13, -38, 12});
    // As printed (with lambda = 0, the gauge A_{3,3} = 0), then transposed back.
    const std::vector<std::vector<mpq_class>> printed{
        {0, a12, a13, a14, a15, a16},      {-a12, 0, a23, a24, a25, a15}, {-a13, -a23, 0, a34, a24, a14},
        {-a14, -a24, -a34, 0, a23, a13}, {-a15, -a25, -a24, -a23, 0, a12}, {-a16, -a15, -a14, -a13, -a12, 0}};
    for (int r = 1; r <= 6; ++r)
        for (int c = 1; c <= 6; ++c) {
            INFO("A_{" << r << "," << c << "}");
            CHECK(stored_value("four_point", 0, false, {r, c}) == printed[c - 1][r - 1] / F);
            const long gauge = r == c && r == 3 ? -1 : r == c && r == 4 ? 1 : 0;
            CHECK(stored_value("four_point", 0, true, {r, c}) == gauge);
        }
}
