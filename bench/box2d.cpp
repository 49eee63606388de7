// SPDX-License-Identifier: MIT
// Contender: Box2D 2.4's b2PolygonShape::ComputeMass (float, at most b2_maxPolygonVertices = 8
// vertices) on the same points as the others, what a physics engine pays for a polygon's mass
// today. Built only when the benchmarks find Box2D 2.4 (Debian's libbox2d-dev).

#include <box2d/box2d.h>

#include "curves.hpp"
#include "registry.hpp"

namespace submoments_bench {
namespace {

void register_box2d(std::size_t n) {
    add(bench_name("box2d_mass", "T", "float", "n", n), n, [n](benchmark::State& state) {
        const auto& points = smooth_curve<float>(n);
        std::vector<b2Vec2> vertices;
        for (const auto& p : points) vertices.emplace_back(p[0], p[1]);
        b2PolygonShape shape;
        shape.Set(vertices.data(), static_cast<int32>(vertices.size()));  // the convex hull
        if (shape.m_count != static_cast<int32>(n)) {
            state.SkipWithError("the curve is not convex: Box2D's hull has other vertices");
            return;
        }
        for (auto _ : state) {
            b2MassData mass;
            shape.ComputeMass(&mass, 1.0f);
            benchmark::DoNotOptimize(mass);
        }
    });
}

const registrar box2d_benchmarks([] {
    for (std::size_t n : curve_sizes)
        if (n <= b2_maxPolygonVertices) register_box2d(n);
    for (std::size_t n : small_curve_sizes)
        if (n <= b2_maxPolygonVertices) register_box2d(n);
});

}  // namespace
}  // namespace submoments_bench
