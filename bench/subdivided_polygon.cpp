// SPDX-License-Identifier: MIT
// Contender: subdivide the control polygon k times, then take the polygon mass, for the
// smallest k whose result is within a given relative error of the exact mass properties.
// The counters report k and the error reached.

#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "curves.hpp"
#include "floor.hpp"
#include "plain_subdivision.hpp"
#include "reference.hpp"
#include "registry.hpp"
#include <submoments/schemes.hpp>

namespace submoments_bench {
namespace {

// Subdivided polygons stop growing here (2^24 points, 256 MiB in double).
constexpr std::size_t largest_polygon = std::size_t{1} << 24;

/// Errors of the k-times subdivided polygon, k = 0, 1, ..., until the finest tolerance is met
/// or the polygon would exceed largest_polygon. Computed once per (scheme, T, n).
template <class Table, class T>
const std::vector<long double>& errors_by_steps(std::size_t n, long double finest) {
    static std::map<std::size_t, std::vector<long double>> cache;
    auto found = cache.find(n);
    if (found != cache.end()) return found->second;
    const auto& points = smooth_curve<T>(n);
    const auto& exact = reference_mass<Table>(points);
    const long double length = diameter(points);
    std::vector<long double> errors;
    std::vector<point<T>> current = points, next;
    for (;;) {
        errors.push_back(mass_error(polygon_mass(current), exact, length));
        if (errors.back() <= finest || 2 * current.size() > largest_polygon) break;
        subdivide_once<Table>(current, next);
        current.swap(next);
    }
    return cache.emplace(n, std::move(errors)).first->second;
}

template <class Table, class T>
void register_scheme(Table) {
    struct tolerance {
        const char* name;
        long double value;
    };
    std::vector<tolerance> tolerances = {{"1e-6", 1e-6L}};
    if constexpr (!std::is_same_v<T, float>) tolerances.insert(tolerances.end(), {{"1e-9", 1e-9L}, {"1e-12", 1e-12L}});
    const long double finest = tolerances.back().value;
    for (std::size_t n : curve_sizes) {
        for (const tolerance& tol : tolerances) {
            const std::string name = bench_name("subdivided_polygon", "scheme", Table::name.data(), "tol", tol.name,
                                                "T", type_name<T>(), "n", n);
            add(name, n, [n, tol, finest](benchmark::State& state) {
                const auto& errors = errors_by_steps<Table, T>(n, finest);
                int k = 0;
                while (k < static_cast<int>(errors.size()) && errors[k] > tol.value) ++k;
                if (k == static_cast<int>(errors.size())) {
                    state.SkipWithError("tolerance not reached within 2^24 points");
                    for (auto _ : state) {}
                    return;
                }
                const auto& points = smooth_curve<T>(n);
                std::vector<point<T>> a, b;
                a.reserve(n << k);
                b.reserve(n << k);
                for (auto _ : state) {
                    auto r = polygon_mass(subdivide_times<Table>(points, k, a, b));
                    benchmark::DoNotOptimize(r);
                }
                state.counters["k"] = k;
                state.counters["err"] = static_cast<double>(errors[k]);
            });
        }
    }
}

const registrar subdivided_polygon_benchmarks([] {
    submoments::for_each_scheme([](auto scheme) { register_scheme<decltype(scheme), double>(scheme); });
    submoments::for_each_scheme([](auto scheme) { register_scheme<decltype(scheme), float>(scheme); });
});

}  // namespace
}  // namespace submoments_bench
