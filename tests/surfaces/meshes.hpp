// SPDX-License-Identifier: MIT
#pragma once
// Control meshes for the surface tests, built in code, in any coordinate type (double or
// mpq_class): cubes, boxes, tori whose vertices all have valence 4 (quads) or 6 (triangles),
// octahedra, and the maps that move them.

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <vector>

namespace surface_test {

template <class T>
struct test_mesh {
    std::vector<std::array<T, 3>> vertices;
    std::vector<std::vector<int>> faces;
};

/// The box [0, a] x [0, b] x [0, c] as 6 quads, counter-clockwise seen from outside.
template <class T>
test_mesh<T> box(const T& a = 1, const T& b = 1, const T& c = 1) {
    test_mesh<T> m;
    m.vertices = {{T(0), T(0), T(0)}, {a, T(0), T(0)}, {a, b, T(0)}, {T(0), b, T(0)},
                  {T(0), T(0), c},    {a, T(0), c},    {a, b, c},    {T(0), b, c}};
    m.faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    return m;
}

/// The unit cube's faces split into two triangles each (every corner of valence 4 or 5).
template <class T>
test_mesh<T> triangulated_cube() {
    test_mesh<T> m = box<T>();
    std::vector<std::vector<int>> triangles;
    for (const auto& q : m.faces) {
        triangles.push_back({q[0], q[1], q[2]});
        triangles.push_back({q[0], q[2], q[3]});
    }
    m.faces = triangles;
    return m;
}

/// The octahedron with vertices at +-e_i (every vertex of valence 4).
template <class T>
test_mesh<T> octahedron() {
    test_mesh<T> m;
    m.vertices = {{T(1), T(0), T(0)}, {T(-1), T(0), T(0)}, {T(0), T(1), T(0)},
                  {T(0), T(-1), T(0)}, {T(0), T(0), T(1)}, {T(0), T(0), T(-1)}};
    m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return m;
}

/// A torus of m x n quads whose vertices all have valence 4: around the z axis through the
/// m corners of a convex polygon (rational, not regular), with a cross-section of n points.
template <class T>
test_mesh<T> quad_torus(int m = 6, int n = 4) {
    // major polygon corners (rational) and cross-section offsets (radial, height)
    const std::vector<std::array<T, 2>> major8 = {{T(3), T(0)},  {T(2), T(2)},   {T(0), T(3)},  {T(-2), T(2)},
                                                  {T(-3), T(0)}, {T(-2), T(-2)}, {T(0), T(-3)}, {T(2), T(-2)}};
    const std::vector<std::array<T, 2>> major6 = {{T(4), T(0)},  {T(2), T(3)},   {T(-2), T(3)},
                                                  {T(-4), T(0)}, {T(-2), T(-3)}, {T(2), T(-3)}};
    const std::vector<std::array<T, 2>> section4 = {{T(1), T(0)}, {T(0), T(1)}, {T(-1), T(0)}, {T(0), T(-1)}};
    const std::vector<std::array<T, 2>> section5 = {
        {T(1), T(0)}, {T(1) / 3, T(1)}, {T(-1), T(2) / 3}, {T(-1), T(-2) / 3}, {T(1) / 3, T(-1)}};
    const auto& major = m == 8 ? major8 : major6;
    const auto& section = n == 5 ? section5 : section4;
    m = static_cast<int>(major.size());
    n = static_cast<int>(section.size());
    test_mesh<T> r;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) {
            const auto& c = major[static_cast<std::size_t>(i)];
            const auto& s = section[static_cast<std::size_t>(j)];
            const T scale = 1 + s[0] / 3;  // radially out from the axis by the section's first offset
            r.vertices.push_back({c[0] * scale, c[1] * scale, s[1]});
        }
    const auto id = [&](int i, int j) { return ((i % m + m) % m) * n + ((j % n + n) % n); };
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) r.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    return r;
}

/// The quad torus with every quad split along the same diagonal: every vertex of valence 6.
template <class T>
test_mesh<T> triangle_torus(int m = 6, int n = 4) {
    test_mesh<T> r = quad_torus<T>(m, n);
    std::vector<std::vector<int>> triangles;
    for (const auto& q : r.faces) {
        triangles.push_back({q[0], q[1], q[2]});
        triangles.push_back({q[0], q[2], q[3]});
    }
    r.faces = triangles;
    return r;
}

/// Every face reversed.
template <class T>
test_mesh<T> reversed(test_mesh<T> m) {
    for (auto& f : m.faces) f = std::vector<int>(f.rbegin(), f.rend());
    return m;
}

/// x -> A x + b.
template <class T>
test_mesh<T> mapped(test_mesh<T> m, const std::array<std::array<T, 3>, 3>& a, const std::array<T, 3>& b) {
    for (auto& v : m.vertices) {
        const std::array<T, 3> p = v;
        for (std::size_t i = 0; i < 3; ++i) v[i] = a[i][0] * p[0] + a[i][1] * p[1] + a[i][2] * p[2] + b[i];
    }
    return m;
}

template <class T>
test_mesh<T> converted(const test_mesh<mpq_class>& m) {
    test_mesh<T> r;
    r.faces = m.faces;
    for (const auto& v : m.vertices) r.vertices.push_back({T(v[0].get_d()), T(v[1].get_d()), T(v[2].get_d())});
    return r;
}

}  // namespace surface_test
