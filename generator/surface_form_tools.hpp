// SPDX-License-Identifier: MIT
#pragma once
// What the surface forms' solvers share (generator/surface_forms.cpp, surface_moment_forms.cpp):
// the patch bases as exact polynomials, common denominators, and an exact solver of dense
// integer systems by Dixon lifting.

#include <submoments/detail/surfaces/exact_patch.hpp>
#include <submoments/detail/surfaces/scheme_rules.hpp>
#include <submoments/solver/dixon.hpp>
#include <submoments/solver/modular.hpp>

#include <gmpxx.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace generator {

using submoments::detail::bivariate;
using submoments::detail::mesh_index;
using submoments::detail::patch_shape;

[[noreturn]] inline void fail(const std::string& what) { throw std::runtime_error("surface forms: " + what); }

// The basis polynomials N_k(u, v) of a regular patch.
template <class Rules>
std::vector<bivariate<mpq_class>> patch_basis() {
    std::vector<bivariate<mpq_class>> basis;
    constexpr int P = Rules::net_size;
    for (int k = 0; k < P; ++k) {
        std::vector<std::array<mpq_class, 3>> net(P, {0, 0, 0});
        net[static_cast<std::size_t>(k)][0] = 1;
        if constexpr (Rules::shape == patch_shape::loop_triangle)
            basis.push_back(submoments::detail::loop_coordinate<mpq_class>(net, 0));
        else
            basis.push_back(submoments::detail::tensor_coordinate<Rules::shape == patch_shape::bicubic ? 4 : 3, mpq_class>(net, 0));
    }
    return basis;
}

inline mpz_class lcm_of_denominators(const std::vector<mpq_class>& v) {
    mpz_class d = 1;
    for (const auto& x : v) mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), x.get_den().get_mpz_t());
    return d;
}

// Solves the dense integer system B y = c exactly (B int64, nonsingular; c big integers) by
// Dixon lifting modulo 2^31 - 1, and checks the result.
inline std::vector<mpq_class> dixon(const std::vector<std::vector<std::int64_t>>& b, const std::vector<mpz_class>& c) {
    constexpr std::uint64_t P = 2147483647;
    using F = submoments::solver::modular<P>;
    const std::size_t n = b.size();
    if (n == 0) return {};
    submoments::solver::residue_matrix m;
    m.size = n;
    m.entries.assign(n * n, 0);
    for (std::size_t r = 0; r < n; ++r)
        for (std::size_t k = 0; k < n; ++k) m.row(r)[k] = static_cast<std::uint32_t>(F::from_signed(b[r][k]));
    submoments::solver::lu_factors<P> lu;
    if (!lu.factor(std::move(m))) fail("a stage is singular modulo 2^31 - 1");
    std::vector<mpz_class> residual = c, value(n, 0);
    mpz_class modulus = 1, scaled;
    std::vector<std::uint64_t> reduced(n);
    for (int step = 0; step < 200000; ++step) {
        for (std::size_t i = 0; i < n; ++i) {
            scaled = residual[i] % static_cast<unsigned long>(P);
            if (scaled < 0) scaled += static_cast<unsigned long>(P);
            reduced[i] = scaled.get_ui();
        }
        const std::vector<std::uint64_t> x = lu.solve(reduced);
        for (std::size_t i = 0; i < n; ++i) value[i] += modulus * static_cast<unsigned long>(x[i]);
        modulus *= static_cast<unsigned long>(P);
        for (std::size_t r = 0; r < n; ++r) {
            mpz_class s = residual[r];
            for (std::size_t k = 0; k < n; ++k)
                if (b[r][k] != 0 && x[k] != 0) {
                    const mpz_class term = mpz_class(static_cast<long>(b[r][k])) * static_cast<unsigned long>(x[k]);
                    s -= term;
                }
            mpz_divexact_ui(s.get_mpz_t(), s.get_mpz_t(), static_cast<unsigned long>(P));
            residual[r] = s;
        }
        if (step % 8 != 7) continue;
        const auto y = submoments::solver::detail::reconstruct_vector(value, modulus);
        if (!y) continue;
        // exact check
        bool good = true;
        for (std::size_t r = 0; r < n && good; ++r) {
            mpq_class s = 0;
            for (std::size_t k = 0; k < n; ++k)
                if (b[r][k] != 0) s += mpq_class(mpz_class(static_cast<long>(b[r][k]))) * (*y)[k];
            good = s == mpq_class(c[r]);
        }
        if (good) return *y;
    }
    fail("the lifting did not converge");
}


}  // namespace generator
