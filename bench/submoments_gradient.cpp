// SPDX-License-Identifier: MIT
// Contender: submoments::moment_gradient<Scheme, 2> into a caller's buffer (no allocation after
// the first run), against moments<Scheme, 2> of the same points (bench/ratios prints the ratio).

#include <submoments/submoments.hpp>

#include <vector>

#include "curves.hpp"
#include "registry.hpp"

namespace submoments_bench {
namespace {

template <class Scheme>
void register_scheme() {
    for (std::size_t n : curve_sizes) {
        if (n > 4096) continue;  // seconds per evaluation for the larger schemes
        add(bench_name("moment_gradient", "scheme", Scheme::name.data(), "D", 2, "T", "double", "n", n), n,
            [n](benchmark::State& state) {
                const auto& points = smooth_curve<double>(n);
                std::vector<submoments::point_gradient<double, 2>> out(points.size());
                std::vector<double> scratch;
                for (auto _ : state) {
                    auto s = submoments::moment_gradient<2>(Scheme{}, points, out.data(), scratch);
                    benchmark::DoNotOptimize(s);
                    benchmark::DoNotOptimize(out.data());
                }
            });
    }
}

const registrar gradient_benchmarks([] {
    submoments::for_each_scheme([](auto tag) { register_scheme<decltype(tag)>(); });
});

}  // namespace
}  // namespace submoments_bench
