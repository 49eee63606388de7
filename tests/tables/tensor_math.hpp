// SPDX-License-Identifier: MIT
#pragma once
// Exact tensor arithmetic for the table tests, written apart from the generator:
// full tensors from the stored ones, the refinement operator, facet sums.

#include "table_access.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <map>
#include <vector>

namespace table_test {

/// Position of A_{i_1..i_{d+1}, i_{d+2}} (any order of the first d+1) in the stored layout.
class stored_layout {
public:
    stored_layout(int m, int d) : m_(m), d_(d) {
        // Non-decreasing tuples in lexicographic order, counted as they come.
        std::vector<int> t(static_cast<std::size_t>(d + 1), 0);
        std::size_t rank = 0;
        for (;;) {
            rank_[t] = rank++;
            int l = d;
            while (l >= 0 && t[static_cast<std::size_t>(l)] == m - 1) --l;
            if (l < 0) break;
            const int v = t[static_cast<std::size_t>(l)] + 1;
            std::fill(t.begin() + l, t.end(), v);
        }
    }
    std::size_t entries() const { return rank_.size() * static_cast<std::size_t>(m_); }
    std::size_t position(const std::vector<int>& full) const {
        std::vector<int> first(full.begin(), full.end() - 1);
        std::sort(first.begin(), first.end());
        return rank_.at(first) * static_cast<std::size_t>(m_) + static_cast<std::size_t>(full.back());
    }

private:
    int m_, d_;
    std::map<std::vector<int>, std::size_t> rank_;
};

/// Calls f(index) for every full index in [0, m)^length, in lexicographic order.
template <class F>
void for_each_index(int m, int length, F&& f) {
    std::vector<int> i(static_cast<std::size_t>(length), 0);
    for (;;) {
        f(static_cast<const std::vector<int>&>(i));
        int l = length - 1;
        while (l >= 0 && ++i[static_cast<std::size_t>(l)] == m) i[static_cast<std::size_t>(l--)] = 0;
        if (l < 0) return;
    }
}

/// All m^(d+2) numerators, i_1 most significant.
inline std::vector<mpz_class> expand(const stored_tensor& t, int m, int d) {
    const stored_layout layout(m, d);
    std::vector<mpz_class> full;
    for_each_index(m, d + 2, [&](const std::vector<int>& i) { full.push_back(t.numerators[layout.position(i)]); });
    return full;
}

/// S^h (h = 0, 1) times the mask denominator: S1[r][i] = a(m + r - 2i), S2[r][i] = a(m + r + 1 - 2i), 1-based.
inline std::vector<std::vector<long>> scaled_refinement(const scheme_tables& s, int h) {
    const int m = s.support;
    std::vector<std::vector<long>> out(static_cast<std::size_t>(m), std::vector<long>(static_cast<std::size_t>(m), 0));
    for (int r = 1; r <= m; ++r)
        for (int i = 1; i <= m; ++i) {
            const int j = m + r + h - 2 * i;
            if (j >= 0 && j <= m) out[r - 1][i - 1] = static_cast<long>(s.mask_numerators[j]);
        }
    return out;
}

/// sum_h (S^h)^T (x) .. (x) (S^h)^T applied to a full tensor, one axis at a time;
/// the result carries the factor mask_denominator^(d+2).
inline std::vector<mpz_class> refine(const scheme_tables& s, int d, const std::vector<mpz_class>& full) {
    const int m = s.support;
    std::vector<mpz_class> total(full.size(), 0);
    for (int h = 0; h < 2; ++h) {
        const auto S = scaled_refinement(s, h);
        std::vector<mpz_class> t = full;
        std::size_t stride = 1;
        for (int axis = d + 1; axis >= 0; --axis, stride *= static_cast<std::size_t>(m)) {
            std::vector<mpz_class> next(t.size(), 0);
            for (std::size_t flat = 0; flat < t.size(); ++flat) {
                const std::size_t i = flat / stride % static_cast<std::size_t>(m);
                for (int a = 0; a < m; ++a)
                    if (S[a][i] != 0) next[flat] += t[flat + (a - static_cast<long>(i)) * static_cast<long>(stride)] * S[a][i];
            }
            t = std::move(next);
        }
        for (std::size_t k = 0; k < t.size(); ++k) total[k] += t[k];
    }
    return total;
}

/// sum over facets k of sum over full indices of A_i x_{k+i_1}..x_{k+i_{p+1}} y_{k+i_{p+2}}..y_{k+i_{d+2}},
/// for integer points (x, y); still to be divided by (p+1) and the tensor's denominator.
inline mpz_class facet_sum(const std::vector<mpz_class>& full, int m, int d, int p, const std::vector<long>& x,
                           const std::vector<long>& y) {
    const std::size_t n = x.size();
    mpz_class sum = 0;
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t flat = 0;
        for_each_index(m, d + 2, [&](const std::vector<int>& i) {
            const mpz_class& a = full[flat++];
            if (a == 0) return;
            long monomial = 1;
            for (int l = 0; l < d + 2 && monomial != 0; ++l) {
                const std::size_t at = (k + static_cast<std::size_t>(i[static_cast<std::size_t>(l)])) % n;
                monomial *= l <= p ? x[at] : y[at];
            }
            if (monomial != 0) sum += a * monomial;
        });
    }
    return sum;
}

}  // namespace table_test
