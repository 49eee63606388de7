// SPDX-License-Identifier: MIT
// Contender: the small curves of a physics engine's shapes, n = 4 and 16 (n = 8 and 64 are in
// curve_sizes, registered by the other files): the floors, mass_properties and the area
// (moments<Scheme, 0>) of every scheme, under the same names, so that bench/ratios --small
// prints the fixed cost of a call from one run.

#include <submoments/submoments.hpp>

#include "curves.hpp"
#include "floor.hpp"
#include "registry.hpp"

namespace submoments_bench {
namespace {

template <class T>
void register_small(std::size_t n) {
    add(bench_name("polygon_mass", "T", type_name<T>(), "n", n), n, [n](benchmark::State& state) {
        const auto& points = smooth_curve<T>(n);
        for (auto _ : state) {
            auto r = polygon_mass(points);
            benchmark::DoNotOptimize(r);
        }
    });
    add(bench_name("shoelace", "T", type_name<T>(), "n", n), n, [n](benchmark::State& state) {
        const auto& points = smooth_curve<T>(n);
        for (auto _ : state) {
            auto r = shoelace_area(points);
            benchmark::DoNotOptimize(r);
        }
    });
    submoments::for_each_scheme([n](auto tag) {
        using Scheme = decltype(tag);
        add(bench_name("mass_properties", "scheme", Scheme::name.data(), "T", type_name<T>(), "n", n), n,
            [n](benchmark::State& state) {
                const auto& points = smooth_curve<T>(n);
                for (auto _ : state) {
                    auto r = submoments::mass_properties(Scheme{}, points);
                    benchmark::DoNotOptimize(r);
                }
                if (!submoments::mass_properties(Scheme{}, points)) state.SkipWithError("not ok");
                state.counters["m"] = Scheme::support;
            });
        add(bench_name("moments", "scheme", Scheme::name.data(), "D", 0, "T", type_name<T>(), "n", n), n,
            [n](benchmark::State& state) {
                const auto& points = smooth_curve<T>(n);
                for (auto _ : state) {
                    auto r = submoments::moments<0>(Scheme{}, points);
                    benchmark::DoNotOptimize(r);
                }
                state.counters["m"] = Scheme::support;
            });
    });
}

const registrar small_curve_benchmarks([] {
    for (std::size_t n : small_curve_sizes) {
        register_small<double>(n);
        register_small<float>(n);
    }
});

}  // namespace
}  // namespace submoments_bench
