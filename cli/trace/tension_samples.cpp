// SPDX-License-Identifier: MIT
#include "trace/tension_samples.hpp"

namespace submoments_cli {

mpq_class simplest_between(const mpq_class& low, const mpq_class& high) {
    if (sgn(low) < 0 && sgn(high) > 0) return 0;
    if (sgn(high) <= 0) return -simplest_between(-high, -low);
    // 0 <= low < high: the first integer above low, when it is below high; otherwise both
    // lie in [n, n + 1] and the answer is n + 1 / y for the simplest y in (1 / (high - n),
    // 1 / (low - n)), continued fractions step by step.
    mpz_class n;
    mpz_fdiv_q(n.get_mpz_t(), low.get_num_mpz_t(), low.get_den_mpz_t());
    if (n + 1 < high) return mpq_class(n + 1);
    const mpq_class above = 1 / mpq_class(high - n);
    if (low == n) {
        mpz_class y;
        mpz_fdiv_q(y.get_mpz_t(), above.get_num_mpz_t(), above.get_den_mpz_t());
        return n + 1 / mpq_class(y + 1);
    }
    return n + 1 / simplest_between(above, 1 / mpq_class(low - n));
}

std::vector<mpq_class> sample_tensions(const mpq_class& low, const mpq_class& high, int n) {
    std::vector<mpq_class> tensions;
    if (n <= 0) return tensions;
    const mpq_class step = (high - low) / (n + 1), half = step / 2;
    for (int k = 1; k <= n; ++k) {
        const mpq_class centre = low + k * step;
        tensions.push_back(simplest_between(centre - half, centre + half));
    }
    return tensions;
}

}  // namespace submoments_cli
