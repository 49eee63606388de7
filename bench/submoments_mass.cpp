// SPDX-License-Identifier: MIT
// Contender: submoments::mass_properties (all moments through degree 2, then the b2MassData
// quantities, central moments and principal axes). The counter "err" is its error against the
// long double reference, in the measure of the subdivided-polygon contender.

#include <submoments/submoments.hpp>

#include "curves.hpp"
#include "reference.hpp"
#include "registry.hpp"

namespace submoments_bench {
namespace {

template <class Scheme, class T>
void register_scheme() {
    for (std::size_t n : curve_sizes) {
        add(bench_name("mass_properties", "scheme", Scheme::name.data(), "T", type_name<T>(), "n", n), n,
            [n](benchmark::State& state) {
                const auto& points = smooth_curve<T>(n);
                for (auto _ : state) {
                    auto r = submoments::mass_properties(Scheme{}, points);
                    benchmark::DoNotOptimize(r);
                }
                const auto r = submoments::mass_properties(Scheme{}, points);
                if (!r) {
                    state.SkipWithError(submoments::describe(r.status()));
                    return;
                }
                state.counters["m"] = Scheme::support;  // for the ratios script's list of schemes
                state.counters["err"] = static_cast<double>(mass_error(*r, reference_mass<Scheme>(points), diameter(points)));
            });
    }
}

template <class T>
void register_type() {
    submoments::for_each_scheme([](auto tag) {
        using scheme = decltype(tag);
        register_scheme<scheme, T>();
    });
}

const registrar mass_benchmarks([] {
    register_type<double>();
    register_type<float>();
});

}  // namespace
}  // namespace submoments_bench
