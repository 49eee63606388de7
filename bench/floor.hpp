#pragma once
// The floor: what the control polygon itself costs. polygon_mass follows the triangle-fan
// formula of Box2D's b2ComputePolygonMass (reference point = first vertex, to limit round-off),
// returning the inertia about the centroid; shoelace_area is the plain signed area.

#include <array>
#include <cstddef>
#include <vector>

namespace submoments_bench {

template <class T>
struct polygon_mass_data {
    T mass;
    std::array<T, 2> center;
    T rotational_inertia;  // about the center
};

/// Area, centroid and polar moment about the centroid of a counter-clockwise polygon, unit density.
template <class T>
polygon_mass_data<T> polygon_mass(const std::array<T, 2>* v, std::size_t count) {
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

template <class T>
polygon_mass_data<T> polygon_mass(const std::vector<std::array<T, 2>>& v) {
    return polygon_mass(v.data(), v.size());
}

/// Signed area by the shoelace formula.
template <class T>
T shoelace_area(const std::vector<std::array<T, 2>>& v) {
    const std::size_t n = v.size();
    T twice = v[n - 1][0] * v[0][1] - v[0][0] * v[n - 1][1];
    for (std::size_t i = 0; i + 1 < n; ++i) twice += v[i][0] * v[i + 1][1] - v[i + 1][0] * v[i][1];
    return twice / 2;
}

}  // namespace submoments_bench
