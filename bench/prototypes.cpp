// Contender: the prototype kernels of prototype_kernels.hpp, at the sizes the targets are
// measured at. The counter "err" is the largest error of any raw moment against the long double
// reference, relative to |M_00| * diameter^(p+q).

#include <cmath>
#include <string>

#include "curves.hpp"
#include "prototype_kernels.hpp"
#include "reference.hpp"
#include "registry.hpp"
#include "scheme_tables.hpp"

namespace submoments_bench {
namespace {

constexpr std::size_t prototype_sizes[] = {8, 64, 4096};

template <class Table, int D, class C>
double moment_error(const std::vector<point<double>>& points, const proto::local_moments<C, D>& r) {
    std::vector<std::array<long double, 2>> local;
    for (const auto& p : points) local.push_back({(long double)p[0] - r.ref_x, (long double)p[1] - r.ref_y});
    const auto exact = reference_moments<Table>(local);
    const long double length = diameter(points), area = std::fabs(exact[0]);
    long double worst = 0;
    for (int p = 0; p <= D; ++p)
        for (int q = 0; p + q <= D; ++q) {
            const int mu = table::moment_index(p, q);
            worst = std::max(worst, std::fabs(r.m[mu] - exact[mu]) / (area * std::pow(length, p + q)));
        }
    return static_cast<double>(worst);
}

template <class Table, int D, class Kernel>
void add_kernel(const std::string& kernel, Kernel run) {
    for (std::size_t n : prototype_sizes) {
        add(bench_name("prototype", "kernel", kernel.c_str(), "scheme", Table::name.data(), "D", D, "T", "double", "n", n), n,
            [n, run](benchmark::State& state) {
                const auto& points = smooth_curve<double>(n);
                for (auto _ : state) {
                    auto r = run(points);
                    benchmark::DoNotOptimize(r);
                }
                state.counters["err"] = moment_error<Table, D>(points, run(points));
            });
    }
}

template <class Table, int D>
void register_degree() {
    constexpr int m = Table::support;
    if constexpr (m <= 4) {
        add_kernel<Table, D>("gauss-L4", [](const auto& p) { return proto::gauss<m, D, 4>(p); });
        add_kernel<Table, D>("gauss-L8", [](const auto& p) { return proto::gauss<m, D, 8>(p); });
    }
    add_kernel<Table, D>("grouped-L8", [](const auto& p) { return proto::grouped<Table, D, 8>(p); });
    add_kernel<Table, D>("grouped-L16", [](const auto& p) { return proto::grouped<Table, D, 16>(p); });
    // The unrolled kernels compile slowly (seconds per table): only the degrees of the targets.
    if constexpr (D == 0 || D == 2) {
        add_kernel<Table, D>("unrolled", [](const auto& p) { return proto::unrolled<Table, D, 8>(p); });
        add_kernel<Table, D>("unrolled-split", [](const auto& p) { return proto::unrolled_split<Table, D, 8>(p); });
    }
}

template <class Table, int... D>
void register_degrees(std::integer_sequence<int, D...>) {
    (register_degree<Table, D>(), ...);
}

const registrar prototype_benchmarks([] {
    table::for_each([](auto scheme) {
        using Table = decltype(scheme);
        register_degrees<Table>(std::make_integer_sequence<int, Table::max_degree + 1>{});
    });
});

}  // namespace
}  // namespace submoments_bench
