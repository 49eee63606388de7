// SPDX-License-Identifier: MIT
#pragma once
// Linear algebra modulo a word-size prime: the fast half of the exact solver (solver/forms.hpp).
// The prime is a template constant so that `% P` compiles to multiplications.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace submoments::solver {

template <std::uint64_t P>
struct modular {
    static_assert(P < (std::uint64_t{1} << 31), "products of two residues must fit in 64 bits");
    static constexpr std::uint64_t prime = P;

    static std::uint64_t from_signed(std::int64_t v) {
        std::int64_t r = v % static_cast<std::int64_t>(P);
        return static_cast<std::uint64_t>(r < 0 ? r + static_cast<std::int64_t>(P) : r);
    }
    static std::uint64_t mul(std::uint64_t a, std::uint64_t b) { return a * b % P; }
    static std::uint64_t power(std::uint64_t a, std::uint64_t e) {
        std::uint64_t r = 1;
        for (; e != 0; e >>= 1, a = mul(a, a))
            if (e & 1) r = mul(r, a);
        return r;
    }
    static std::uint64_t inverse(std::uint64_t a) { return power(a, P - 2); }
};

/// Dense square matrix of residues, row-major.
struct residue_matrix {
    std::size_t size = 0;
    std::vector<std::uint32_t> entries;
    std::uint32_t* row(std::size_t r) { return entries.data() + r * size; }
    const std::uint32_t* row(std::size_t r) const { return entries.data() + r * size; }
};

/// Which rows and columns carry the pivots of a matrix modulo P.
struct echelon_shape {
    std::vector<std::size_t> pivot_rows;     // original row indices, one per pivot
    std::vector<std::size_t> pivot_columns;  // increasing
    std::vector<std::size_t> free_columns;   // increasing; their count is the nullity mod P
};

/// Gaussian elimination with row pivoting, columns taken in order.
template <std::uint64_t P>
echelon_shape row_echelon(residue_matrix m) {
    using F = modular<P>;
    const std::size_t n = m.size;
    std::vector<std::size_t> original(n);
    for (std::size_t r = 0; r < n; ++r) original[r] = r;
    echelon_shape shape;
    std::size_t rank = 0;
    for (std::size_t c = 0; c < n; ++c) {
        std::size_t r = rank;
        while (r < n && m.row(r)[c] == 0) ++r;
        if (r == n) {
            shape.free_columns.push_back(c);
            continue;
        }
        if (r != rank) {
            for (std::size_t k = 0; k < n; ++k) std::swap(m.row(r)[k], m.row(rank)[k]);
            std::swap(original[r], original[rank]);
        }
        const std::uint32_t* pivot = m.row(rank);
        const std::uint64_t inverse = F::inverse(pivot[c]);
        for (std::size_t below = rank + 1; below < n; ++below) {
            std::uint32_t* target = m.row(below);
            if (target[c] == 0) continue;
            const std::uint64_t factor = P - F::mul(target[c], inverse);
            for (std::size_t k = c; k < n; ++k)
                target[k] = static_cast<std::uint32_t>((target[k] + factor * pivot[k]) % P);
        }
        shape.pivot_rows.push_back(original[rank]);
        shape.pivot_columns.push_back(c);
        ++rank;
    }
    return shape;
}

/// LU factorisation of a nonsingular matrix modulo P, for repeated solves.
template <std::uint64_t P>
class lu_factors {
public:
    using F = modular<P>;

    /// Returns false when the matrix is singular modulo P.
    bool factor(residue_matrix m) {
        lu_ = std::move(m);
        const std::size_t n = lu_.size;
        permutation_.resize(n);
        for (std::size_t r = 0; r < n; ++r) permutation_[r] = r;
        for (std::size_t c = 0; c < n; ++c) {
            std::size_t r = c;
            while (r < n && lu_.row(r)[c] == 0) ++r;
            if (r == n) return false;
            if (r != c) {
                for (std::size_t k = 0; k < n; ++k) std::swap(lu_.row(r)[k], lu_.row(c)[k]);
                std::swap(permutation_[r], permutation_[c]);
            }
            const std::uint32_t* pivot = lu_.row(c);
            const std::uint64_t inverse = F::inverse(pivot[c]);
            for (std::size_t below = c + 1; below < n; ++below) {
                std::uint32_t* target = lu_.row(below);
                if (target[c] == 0) continue;
                const std::uint64_t multiplier = F::mul(target[c], inverse);
                const std::uint64_t factor = P - multiplier;
                for (std::size_t k = c + 1; k < n; ++k)
                    target[k] = static_cast<std::uint32_t>((target[k] + factor * pivot[k]) % P);
                target[c] = static_cast<std::uint32_t>(multiplier);  // L below the diagonal
            }
        }
        inverse_diagonal_.resize(n);
        for (std::size_t c = 0; c < n; ++c) inverse_diagonal_[c] = F::inverse(lu_.row(c)[c]);
        return true;
    }

    /// Solves M x = b modulo P; b and x are residues.
    std::vector<std::uint64_t> solve(const std::vector<std::uint64_t>& b) const {
        const std::size_t n = lu_.size;
        std::vector<std::uint64_t> x(n);
        for (std::size_t r = 0; r < n; ++r) {
            const std::uint32_t* row = lu_.row(r);
            std::uint64_t s = b[permutation_[r]];
            for (std::size_t k = 0; k < r; ++k) s = (s + (P - row[k]) * x[k]) % P;
            x[r] = s;
        }
        for (std::size_t r = n; r-- > 0;) {
            const std::uint32_t* row = lu_.row(r);
            std::uint64_t s = x[r];
            for (std::size_t k = r + 1; k < n; ++k) s = (s + (P - row[k]) * x[k]) % P;
            x[r] = F::mul(s, inverse_diagonal_[r]);
        }
        return x;
    }

private:
    residue_matrix lu_;
    std::vector<std::size_t> permutation_;
    std::vector<std::uint64_t> inverse_diagonal_;
};

}  // namespace submoments::solver
