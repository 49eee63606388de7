// SPDX-License-Identifier: MIT
// Contender: schemes solved at run time (custom.hpp), each built-in scheme's mask solved when
// the program starts and evaluated with the run-time table kernel, beside the generated tag of
// the same scheme (submoments_mass.cpp): rows "custom_mass_properties/scheme:NAME/...".

#include <submoments/custom.hpp>

#include <memory>
#include <string>
#include <vector>

#include "curves.hpp"
#include "registry.hpp"

namespace submoments_bench {
namespace {

template <class Scheme>
std::vector<mpq_class> mask_of() {
    std::vector<mpq_class> mask;
    for (int j = 0; j <= Scheme::support; ++j) {
        mask.emplace_back(Scheme::mask_numerators[j], Scheme::mask_denominator);
        mask.back().canonicalize();
    }
    return mask;
}

template <class T>
void register_type() {
    submoments::for_each_scheme([](auto tag) {
        using Scheme = decltype(tag);
        // Solved once, on first use (registration runs before main; keep it cheap).
        auto scheme = std::make_shared<submoments::result<submoments::custom_scheme>>();
        for (std::size_t n : curve_sizes) {
            add(bench_name("custom_mass_properties", "scheme", Scheme::name.data(), "T", type_name<T>(), "n", n), n,
                [n, scheme](benchmark::State& state) {
                    if (!*scheme) *scheme = submoments::solve_scheme(mask_of<Scheme>(), 2, std::string(Scheme::name));
                    if (!*scheme) {
                        state.SkipWithError(std::string(scheme->message()).c_str());
                        return;
                    }
                    const auto& points = smooth_curve<T>(n);
                    for (auto _ : state) {
                        auto r = submoments::mass_properties(**scheme, points);
                        benchmark::DoNotOptimize(r);
                    }
                });
        }
    });
}

const registrar custom_benchmarks([] {
    register_type<double>();
    register_type<float>();
});

}  // namespace
}  // namespace submoments_bench
