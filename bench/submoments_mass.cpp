// Contender: submoments::mass_properties (all moments through degree 2, then the b2MassData
// quantities, central moments and principal axes). The counter "err" is its error against the
// long double reference, in the measure of the subdivided-polygon contender.

#include <submoments/submoments.hpp>

#include "curves.hpp"
#include "reference.hpp"
#include "registry.hpp"
#include "scheme_tables.hpp"

namespace submoments_bench {
namespace {

template <class Scheme, class Table, class T>
void register_scheme() {
    for (std::size_t n : curve_sizes) {
        add(bench_name("mass_properties", "scheme", Scheme::name.data(), "T", type_name<T>(), "n", n), n,
            [n](benchmark::State& state) {
                const auto& points = smooth_curve<T>(n);
                for (auto _ : state) {
                    auto r = submoments::mass_properties<Scheme>(points);
                    benchmark::DoNotOptimize(r);
                }
                const auto r = submoments::mass_properties<Scheme>(points);
                if (!r) {
                    state.SkipWithError(submoments::describe(r.status()));
                    return;
                }
                state.counters["err"] = static_cast<double>(mass_error(*r, reference_mass<Table>(points), diameter(points)));
            });
    }
}

template <class T>
void register_type() {
    register_scheme<submoments::linear, table::linear, T>();
    register_scheme<submoments::chaikin, table::chaikin, T>();
    register_scheme<submoments::cubic_bspline, table::cubic_bspline, T>();
    register_scheme<submoments::dual_three_point, table::dual_three_point, T>();
    register_scheme<submoments::four_point, table::four_point, T>();
    register_scheme<submoments::dual_c2_four_point, table::dual_c2_four_point, T>();
    register_scheme<submoments::six_point, table::six_point, T>();
}

const registrar mass_benchmarks([] {
    register_type<double>();
    register_type<float>();
});

}  // namespace
}  // namespace submoments_bench
