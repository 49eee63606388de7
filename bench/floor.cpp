// SPDX-License-Identifier: MIT
// Contender: the floor (polygon mass and shoelace area of the control polygon).

#include "curves.hpp"
#include "floor.hpp"
#include "registry.hpp"

namespace submoments_bench {
namespace {

template <class T>
void register_floor() {
    for (std::size_t n : curve_sizes) {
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
    }
}

const registrar floor_benchmarks([] {
    register_floor<double>();
    register_floor<float>();
});

}  // namespace
}  // namespace submoments_bench
