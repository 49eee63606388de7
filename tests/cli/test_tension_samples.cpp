// SPDX-License-Identifier: MIT
// sample_tensions: the tensions of a trace lie strictly inside its range, increase, and are
// the simplest fractions near equally spaced points.
#include "trace/tension_samples.hpp"

#include <catch2/catch.hpp>

#include <vector>

using submoments_cli::sample_tensions;
using submoments_cli::simplest_between;

namespace {

mpq_class fraction(long a, long b) {
    mpq_class q(a, b);
    q.canonicalize();
    return q;
}

}  // namespace

TEST_CASE("simplest_between: the smallest denominator strictly inside, nearest to 0") {
    CHECK(simplest_between(fraction(-1, 3), fraction(1, 2)) == 0);
    CHECK(simplest_between(fraction(1, 3), fraction(5, 2)) == 1);
    CHECK(simplest_between(fraction(-5, 2), fraction(-1, 3)) == -1);
    CHECK(simplest_between(fraction(3, 10), fraction(2, 5)) == fraction(1, 3));
    CHECK(simplest_between(fraction(-2, 5), fraction(-3, 10)) == fraction(-1, 3));
    CHECK(simplest_between(0, fraction(1, 10)) == fraction(1, 11));  // the ends are not inside
    CHECK(simplest_between(fraction(49, 100), fraction(51, 100)) == fraction(1, 2));
    CHECK(simplest_between(2, 3) == fraction(5, 2));
    CHECK(simplest_between(fraction(314, 100), fraction(315, 100)) == fraction(22, 7));
    const mpq_class pi_like = simplest_between(fraction(3141592, 1000000), fraction(3141593, 1000000));
    CHECK(pi_like > fraction(3141592, 1000000));
    CHECK(pi_like < fraction(3141593, 1000000));
    CHECK(pi_like == fraction(355, 113));
}

TEST_CASE("sample_tensions: increasing, strictly inside, within half a step of equal spacing") {
    const mpq_class low = fraction(-5, 8), high = fraction(19, 40);
    for (int n : {1, 2, 7, 200}) {
        INFO("n = " << n);
        const std::vector<mpq_class> w = sample_tensions(low, high, n);
        REQUIRE(w.size() == static_cast<std::size_t>(n));
        const mpq_class step = (high - low) / (n + 1);
        for (int k = 0; k < n; ++k) {
            CHECK(w[k] > low);
            CHECK(w[k] < high);
            CHECK(abs(w[k] - (low + (k + 1) * step)) < step / 2);
            if (k > 0) CHECK(w[k] > w[k - 1]);
        }
    }
    CHECK(sample_tensions(low, high, 0).empty());
    CHECK(sample_tensions(fraction(-1, 8), fraction(1, 7), 1) == std::vector<mpq_class>{0});
}
