// SPDX-License-Identifier: MIT
// Contender: the exact evaluators, submoments::moments<Scheme, D> on mpq_class coordinates
// (the double curve converted exactly), for the small sizes.

#include <submoments/rational.hpp>
#include <submoments/submoments.hpp>

#include <gmpxx.h>

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "curves.hpp"
#include "registry.hpp"

namespace submoments_bench {
namespace {

const std::vector<std::array<mpq_class, 2>>& rational_curve(std::size_t n) {
    static std::map<std::size_t, std::vector<std::array<mpq_class, 2>>> cache;
    auto found = cache.find(n);
    if (found == cache.end()) {
        std::vector<std::array<mpq_class, 2>> points;
        for (const auto& p : smooth_curve<double>(n)) points.push_back({mpq_class(p[0]), mpq_class(p[1])});
        found = cache.emplace(n, std::move(points)).first;
    }
    return found->second;
}

constexpr std::size_t exact_sizes[] = {8, 64};

template <class Scheme, int D>
void register_degree() {
    for (std::size_t n : exact_sizes) {
        add(bench_name("exact_moments", "scheme", Scheme::name.data(), "D", D, "T", "mpq", "n", n), n,
            [n](benchmark::State& state) {
                const auto& points = rational_curve(n);
                for (auto _ : state) {
                    auto r = submoments::moments<D>(Scheme{}, points);
                    benchmark::DoNotOptimize(r);
                }
            });
    }
}

template <class Scheme, int... D>
void register_degrees(std::integer_sequence<int, D...>) {
    (register_degree<Scheme, D>(), ...);
}

// A circle of n points whose coordinates have distinct prime denominators: one common
// denominator of thousands of bits, the exact path's hardest case.
std::vector<std::array<mpq_class, 2>> prime_denominator_circle(std::size_t n) {
    std::vector<long> primes;
    for (long k = 101; primes.size() < 2 * n; ++k) {
        bool prime = true;
        for (long d = 2; d * d <= k && prime; ++d) prime = k % d != 0;
        if (prime) primes.push_back(k);
    }
    std::vector<std::array<mpq_class, 2>> p(n);
    const double step = 2 * 3.141592653589793 / static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) {
        const long dx = primes[2 * k], dy = primes[2 * k + 1];
        const double angle = step * static_cast<double>(k);
        p[k] = {mpq_class(static_cast<long>(std::cos(angle) * static_cast<double>(dx) * 7), dx),
                mpq_class(static_cast<long>(std::sin(angle) * static_cast<double>(dy) * 7), dy)};
        p[k][0].canonicalize();
        p[k][1].canonicalize();
    }
    return p;
}

const registrar exact_benchmarks([] {
    add(bench_name("exact_moments_distinct_denominators", "scheme", "cubic-bspline", "D", 2, "T", "mpq", "n", 800), 800,
        [](benchmark::State& state) {
            static const auto points = prime_denominator_circle(800);
            for (auto _ : state) {
                auto r = submoments::moments<2>(submoments::cubic_bspline, points);
                benchmark::DoNotOptimize(r);
            }
        });
    submoments::for_each_scheme([](auto scheme) {
        using Scheme = decltype(scheme);
        register_degrees<Scheme>(std::make_integer_sequence<int, Scheme::exact_max_degree + 1>{});
    });
});

}  // namespace
}  // namespace submoments_bench
