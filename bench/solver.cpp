// SPDX-License-Identifier: MIT
// Contenders: the exact solver at run time (custom.hpp's solve_scheme, every family at its
// default tension through degree 2) and moments_in_tension (the area and first moments as
// rational functions of the tension, for the unit square and the paper's whale). Seconds, not
// nanoseconds: run them on their own, e.g.
//   build/bench/submoments-bench --benchmark_filter='^(solve_scheme|moments_in_tension)/'
// (the CI's quick run at n = 8 leaves them out).

#include <submoments/custom.hpp>
#include <submoments/tension_function.hpp>

#include <gmpxx.h>

#include <array>
#include <string>
#include <vector>

#include "registry.hpp"

namespace submoments_bench {
namespace {

using qpoint = std::array<mpq_class, 2>;

const std::vector<qpoint>& unit_square() {
    static const std::vector<qpoint> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    return square;
}

const std::vector<qpoint>& whale() {
    static const std::vector<qpoint> w = {{0, 0}, {2, 0}, {2, 1}, {mpq_class(1, 3), mpq_class(1, 4)}, {0, 1}};
    return w;
}

const registrar solver_benchmarks([] {
    for (const auto& family : submoments::scheme_families()) {
        const std::string name(family.name);
        add(bench_name("solve_scheme", "family", name.c_str(), "D", 2), 1, [name](benchmark::State& state) {
            const mpq_class tension = *submoments::parse_rational(submoments::find_family(name)->tension);
            for (auto _ : state) {
                auto s = submoments::solve_scheme(submoments::family_mask(name, tension), 2);
                if (!s) state.SkipWithError(std::string(s.message()).c_str());
                benchmark::DoNotOptimize(s);
            }
        });
        for (const char* curve : {"unit-square", "whale"}) {
            add(bench_name("moments_in_tension", "family", name.c_str(), "curve", curve), 1,
                [name, curve](benchmark::State& state) {
                    const auto& points = std::string(curve) == "whale" ? whale() : unit_square();
                    for (auto _ : state) {
                        auto f = submoments::moments_in_tension(name, points, 1);
                        if (!f) state.SkipWithError(std::string(f.message()).c_str());
                        if (f) state.counters["tensions"] = f->tensions;
                        benchmark::DoNotOptimize(f);
                    }
                });
        }
    }
});

}  // namespace
}  // namespace submoments_bench
