// SPDX-License-Identifier: MIT
// The regular patches: the generated Loop basis, the B-spline pieces, and the double
// quadrature against exact integration of the same patch.
#include <submoments/detail/surfaces/patch_accumulator.hpp>
#include <submoments/rational.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <random>

using namespace submoments::detail;

TEST_CASE("surface: the Loop patch basis is a partition of unity that reproduces linear functions") {
    // lattice coordinates of the 12 control points, in the table's order
    const int at[12][2] = {{0, 0}, {1, 0}, {0, 1}, {1, -1}, {1, 1}, {-1, 1}, {-1, 0}, {0, -1}, {2, -1}, {2, 0}, {0, 2}, {-1, 2}};
    for (int t = 0; t < loop_basis::monomials; ++t) {
        long long sum = 0, su = 0, sv = 0;
        for (int k = 0; k < 12; ++k) {
            sum += loop_basis::numerator[k][t];
            su += loop_basis::numerator[k][t] * at[k][0];
            sv += loop_basis::numerator[k][t] * at[k][1];
        }
        CHECK(sum == (t == 0 ? loop_basis::denominator : 0));                  // sum B_k = 1
        CHECK(su == (t == 1 ? loop_basis::denominator : 0));                   // sum u_k B_k = u
        CHECK(sv == (t == 2 ? loop_basis::denominator : 0));                   // sum v_k B_k = v
    }
    // symmetric under swapping u and v (with the control points mirrored)
    const int mirror[12] = {0, 2, 1, 5, 4, 3, 7, 6, 11, 10, 9, 8};
    for (int k = 0; k < 12; ++k)
        for (int t = 0; t < loop_basis::monomials; ++t) {
            const int a = loop_monomial_u(t), b = loop_monomial_v(t);
            int swapped = 0;
            for (int s = 0; s < loop_basis::monomials; ++s)
                if (loop_monomial_u(s) == b && loop_monomial_v(s) == a) swapped = s;
            CHECK(loop_basis::numerator[k][t] == loop_basis::numerator[mirror[k]][swapped]);
        }
}

TEST_CASE("surface: the B-spline pieces are partitions of unity") {
    for (int e = 0; e < 4; ++e) {
        int s = 0;
        for (int i = 0; i < 4; ++i) s += bspline_piece<4>::coefficient[i][e];
        CHECK(s == (e == 0 ? 6 : 0));
    }
    for (int e = 0; e < 3; ++e) {
        int s = 0;
        for (int i = 0; i < 3; ++i) s += bspline_piece<3>::coefficient[i][e];
        CHECK(s == (e == 0 ? 2 : 0));
    }
}

namespace {

template <patch_shape S>
void compare_quadrature_with_exact() {
    constexpr int P = patch_points<S>;
    std::mt19937 random(7);
    std::uniform_int_distribution<int> coordinate(-40, 40);
    for (int trial = 0; trial < 5; ++trial) {
        std::array<std::array<mpq_class, 3>, P> exact_net;
        std::array<std::array<double, 3>, P> net;
        for (int k = 0; k < P; ++k)
            for (int a = 0; a < 3; ++a) {
                exact_net[k][a] = mpq_class(coordinate(random)) / 16;
                net[k][a] = exact_net[k][a].get_d();
            }
        patch_accumulator<S, 2, double> fast;
        patch_accumulator<S, 2, mpq_class> exact;
        for (int copies = 0; copies < 11; ++copies) fast.add([&](int k) -> const std::array<double, 3>& { return net[k]; });
        exact.add([&](int k) -> const std::array<mpq_class, 3>& { return exact_net[k]; });
        double m[10], magnitude;
        mpq_class e[10], unused;
        fast.result(m, magnitude);
        exact.result(e, unused);
        // the fields of the volume and the first moments differ (the x field in double, the cone
        // fields exactly): per patch only the second moments compare; closed surfaces compare all
        // (moments.cpp)
        for (int mu = 4; mu < 10; ++mu) {
            INFO("moment " << mu);
            CHECK(m[mu] == Approx(11 * e[mu].get_d()).epsilon(1e-13).margin(1e-12 * magnitude));
        }
    }
}

}  // namespace

TEST_CASE("surface: quadrature equals exact integration, patch by patch (the second moments)") {
    compare_quadrature_with_exact<patch_shape::bicubic>();
    compare_quadrature_with_exact<patch_shape::biquadratic>();
    compare_quadrature_with_exact<patch_shape::loop_triangle>();
}
