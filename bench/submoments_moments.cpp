// SPDX-License-Identifier: MIT
// Contender: submoments::moments<Scheme, D> for every scheme and every degree its tables hold.

#include <submoments/submoments.hpp>

#include <utility>

#include "curves.hpp"
#include "registry.hpp"

namespace submoments_bench {
namespace {

template <class Scheme, class T, int D>
void register_degree() {
    for (std::size_t n : curve_sizes) {
        add(bench_name("moments", "scheme", Scheme::name.data(), "D", D, "T", type_name<T>(), "n", n), n,
            [n](benchmark::State& state) {
                const auto& points = smooth_curve<T>(n);
                for (auto _ : state) {
                    auto r = submoments::moments<D>(Scheme{}, points);
                    benchmark::DoNotOptimize(r);
                }
                state.counters["m"] = Scheme::support;  // for the ratios script's list of schemes
            });
    }
}

template <class Scheme, class T, int... D>
void register_degrees(std::integer_sequence<int, D...>) {
    (register_degree<Scheme, T, D>(), ...);
}

template <class T>
void register_type() {
    submoments::for_each_scheme([](auto scheme) {
        using Scheme = decltype(scheme);
        register_degrees<Scheme, T>(std::make_integer_sequence<int, Scheme::max_degree + 1>{});
    });
}

const registrar moments_benchmarks([] {
    register_type<double>();
    register_type<float>();
});

}  // namespace
}  // namespace submoments_bench
