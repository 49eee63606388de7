// SPDX-License-Identifier: MIT
// Contender: the exact evaluators, submoments::moments<Scheme, D> on mpq_class coordinates
// (the double curve converted exactly), for the small sizes.

#include <submoments/rational.hpp>
#include <submoments/submoments.hpp>

#include <gmpxx.h>

#include <array>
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

const registrar exact_benchmarks([] {
    submoments::for_each_scheme([](auto scheme) {
        using Scheme = decltype(scheme);
        register_degrees<Scheme>(std::make_integer_sequence<int, Scheme::exact_max_degree + 1>{});
    });
});

}  // namespace
}  // namespace submoments_bench
