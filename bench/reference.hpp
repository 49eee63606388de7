// SPDX-License-Identifier: MIT
#pragma once
// Reference values for the error columns: the tables contracted in long double (64-bit
// significand), and mass properties derived from raw moments.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

#include <submoments/schemes.hpp>

namespace submoments_bench {

/// Area, centroid and polar moment about the centroid, positive for a counter-clockwise curve.
template <class T>
struct mass_summary {
    T mass;
    std::array<T, 2> center;
    T rotational_inertia;
};

/// Moment index mu(p, q) of the tables.
constexpr int moment_index(int p, int q) { return (p + q) * (p + q + 1) / 2 + q; }

/// From raw moments m[mu(p,q)] through degree 2.
template <class T>
mass_summary<T> summarise(const T* m) {
    const T area = m[moment_index(0, 0)];
    const T cx = m[moment_index(1, 0)] / area, cy = m[moment_index(0, 1)] / area;
    const T mu20 = m[moment_index(2, 0)] - cx * m[moment_index(1, 0)];
    const T mu02 = m[moment_index(0, 2)] - cy * m[moment_index(0, 1)];
    return {area, {cx, cy}, mu20 + mu02};
}

/// All moments through the tag's degree, in long double, by the global form of its double table.
template <class Table, class T>
std::vector<long double> reference_moments(const std::vector<std::array<T, 2>>& points) {
    constexpr int m = Table::support;
    const std::size_t n = points.size();
    // Coordinates with the wrap-around unrolled, so that window k is [k, k + m).
    std::vector<long double> x(n + m), y(n + m);
    for (std::size_t j = 0; j < n + m; ++j) {
        x[j] = points[j % n][0];
        y[j] = points[j % n][1];
    }
    std::vector<long double> result(Table::moment_count, 0.0L);
    for (int p = 0; p + 0 <= Table::max_degree; ++p) {
        for (int q = 0; p + q <= Table::max_degree; ++q) {
            const int mu = moment_index(p, q);
            const int width = p + q + 2;
            long double sum = 0;
            for (std::size_t k = 0; k < n; ++k) {
                const long double* xk = &x[k];
                const long double* yk = &y[k];
                // Consecutive terms share all but the last offset: reuse that partial product.
                long double prefix = 0;
                int previous = -1;
                for (std::uint32_t t = Table::term_begin[mu]; t < Table::term_begin[mu + 1]; ++t) {
                    const std::uint8_t* o = Table::term_offsets + t * Table::term_width;
                    if (previous < 0 ||
                        !std::equal(o, o + width - 1, Table::term_offsets + previous * Table::term_width)) {
                        prefix = 1;
                        for (int i = 0; i <= p; ++i) prefix *= xk[o[i]];
                        for (int i = 0; i < q; ++i) prefix *= yk[o[p + 1 + i]];
                    }
                    previous = static_cast<int>(t);
                    sum += Table::term_coefficients[t] * prefix * yk[o[width - 1]];
                }
            }
            result[mu] = sum;
        }
    }
    return result;
}

/// Reference mass properties of the given points, computed once per (scheme, input) and kept.
template <class Table, class T>
const mass_summary<long double>& reference_mass(const std::vector<std::array<T, 2>>& points) {
    static std::map<const void*, mass_summary<long double>> cache;
    auto found = cache.find(points.data());
    if (found == cache.end()) found = cache.emplace(points.data(), summarise(reference_moments<Table>(points).data())).first;
    return found->second;
}

/// Length scale for centroid errors: the diagonal of the bounding box.
template <class T>
long double diameter(const std::vector<std::array<T, 2>>& points) {
    long double lo[2] = {points[0][0], points[0][1]}, hi[2] = {lo[0], lo[1]};
    for (const auto& p : points)
        for (int c = 0; c < 2; ++c) {
            lo[c] = std::min<long double>(lo[c], p[c]);
            hi[c] = std::max<long double>(hi[c], p[c]);
        }
    return std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
}

/// Largest of the relative errors of mass and inertia and of the centroid error over `length`.
template <class A>
long double mass_error(const A& approx, const mass_summary<long double>& exact, long double length) {
    const long double mass = std::fabs((approx.mass - exact.mass) / exact.mass);
    const long double center = std::hypot(approx.center[0] - exact.center[0], approx.center[1] - exact.center[1]) / length;
    const long double inertia = std::fabs((approx.rotational_inertia - exact.rotational_inertia) / exact.rotational_inertia);
    return std::max({mass, center, inertia});
}

}  // namespace submoments_bench
