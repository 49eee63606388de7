// SPDX-License-Identifier: MIT
#pragma once
// The floor: what the control polygon itself costs. polygon_mass follows the triangle-fan
// formula of Box2D's b2ComputePolygonMass (reference point = first vertex, to limit round-off),
// returning the inertia about the centroid; shoelace_area is the plain signed area.
//
// A fair floor runs on the same instruction set as the kernels it is compared with: like them it
// is compiled for the baseline, AVX2+FMA and AVX-512 and the widest the CPU has is taken
// (submoments' own detected_isa), so both sides get fused multiply-adds and wide registers.

#include <submoments/detail/kernels/dispatch.hpp>

#include <array>
#include <cstddef>
#include <vector>

#if defined(__GNUC__) && defined(__OPTIMIZE__)
#define SUBMOMENTS_BENCH_INLINE [[gnu::always_inline]] inline
#else
#define SUBMOMENTS_BENCH_INLINE inline
#endif

namespace submoments_bench {

template <class T>
struct polygon_mass_data {
    T mass;
    std::array<T, 2> center;
    T rotational_inertia;  // about the center
};

/// Area, centroid and polar moment about the centroid of a counter-clockwise polygon, unit density.
template <class T>
SUBMOMENTS_BENCH_INLINE polygon_mass_data<T> polygon_mass_body(const std::array<T, 2>* v, std::size_t count) {
    const T ox = v[0][0], oy = v[0][1];
    const T inv3 = T(1) / T(3);
    T area = 0, cx = 0, cy = 0, inertia = 0;
    for (std::size_t i = 1; i + 1 < count; ++i) {
        const T ex1 = v[i][0] - ox, ey1 = v[i][1] - oy;
        const T ex2 = v[i + 1][0] - ox, ey2 = v[i + 1][1] - oy;
        const T d = ex1 * ey2 - ey1 * ex2;
        const T triangle_area = T(0.5) * d;
        area += triangle_area;
        cx += triangle_area * inv3 * (ex1 + ex2);
        cy += triangle_area * inv3 * (ey1 + ey2);
        const T intx2 = ex1 * ex1 + ex2 * ex1 + ex2 * ex2;
        const T inty2 = ey1 * ey1 + ey2 * ey1 + ey2 * ey2;
        inertia += (T(0.25) * inv3 * d) * (intx2 + inty2);
    }
    polygon_mass_data<T> r;
    r.mass = area;
    cx /= area;
    cy /= area;
    r.center = {ox + cx, oy + cy};
    // inertia is about the first vertex; move it to the centroid.
    r.rotational_inertia = inertia - area * (cx * cx + cy * cy);
    return r;
}

/// Signed area by the shoelace formula.
template <class T>
SUBMOMENTS_BENCH_INLINE T shoelace_body(const std::array<T, 2>* v, std::size_t n) {
    T twice = v[n - 1][0] * v[0][1] - v[0][0] * v[n - 1][1];
    for (std::size_t i = 0; i + 1 < n; ++i) twice += v[i][0] * v[i + 1][1] - v[i + 1][0] * v[i][1];
    return twice / 2;
}

// The same loops compiled for each instruction set the kernels use.
template <class T>
[[gnu::noinline]] polygon_mass_data<T> polygon_mass_baseline(const std::array<T, 2>* v, std::size_t n) {
    return polygon_mass_body(v, n);
}
template <class T>
[[gnu::noinline]] T shoelace_baseline(const std::array<T, 2>* v, std::size_t n) {
    return shoelace_body(v, n);
}
#if SUBMOMENTS_X86_DISPATCH
template <class T>
[[gnu::target("avx2,fma"), gnu::noinline]] polygon_mass_data<T> polygon_mass_avx2(const std::array<T, 2>* v,
                                                                               std::size_t n) {
    return polygon_mass_body(v, n);
}
template <class T>
[[gnu::target("avx512f,avx512dq,avx2,fma"), gnu::noinline]] polygon_mass_data<T> polygon_mass_avx512(
    const std::array<T, 2>* v, std::size_t n) {
    return polygon_mass_body(v, n);
}
template <class T>
[[gnu::target("avx2,fma"), gnu::noinline]] T shoelace_avx2(const std::array<T, 2>* v, std::size_t n) {
    return shoelace_body(v, n);
}
template <class T>
[[gnu::target("avx512f,avx512dq,avx2,fma"), gnu::noinline]] T shoelace_avx512(const std::array<T, 2>* v,
                                                                             std::size_t n) {
    return shoelace_body(v, n);
}
#endif

/// The floors on the widest instruction set the CPU has, as the kernels choose it.
template <class T>
polygon_mass_data<T> polygon_mass(const std::vector<std::array<T, 2>>& v) {
#if SUBMOMENTS_X86_DISPATCH
    using submoments::detail::isa;
    const isa level = submoments::detail::detected_isa();
    if (level == isa::avx512) return polygon_mass_avx512(v.data(), v.size());
    if (level == isa::avx2) return polygon_mass_avx2(v.data(), v.size());
#endif
    return polygon_mass_baseline(v.data(), v.size());
}

template <class T>
T shoelace_area(const std::vector<std::array<T, 2>>& v) {
#if SUBMOMENTS_X86_DISPATCH
    using submoments::detail::isa;
    const isa level = submoments::detail::detected_isa();
    if (level == isa::avx512) return shoelace_avx512(v.data(), v.size());
    if (level == isa::avx2) return shoelace_avx2(v.data(), v.size());
#endif
    return shoelace_baseline(v.data(), v.size());
}

}  // namespace submoments_bench
