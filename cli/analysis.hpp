#pragma once
// What the command reports for one scheme: the library's moments, the centroid
// and the central moments, kept both as exact text (in --exact mode) and as doubles.

#include "number.hpp"

#include <submoments/rational.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

/// One reported value: `value` always, `exact` (e.g. "-21/110") in exact mode only.
struct quantity {
    double value = 0;
    std::string exact;
};

/// Index of M_{p,q} in the moment vectors: degree by degree, q increasing (m00, m10, m01, m20, ...).
constexpr std::size_t moment_index(int p, int q) {
    return static_cast<std::size_t>((p + q) * (p + q + 1) / 2 + q);
}

struct scheme_report {
    std::string_view scheme;   ///< command-line name
    std::string_view tension;  ///< "" when the scheme has none
    int support = 0;
    std::size_t n = 0;
    bool exact = false;
    int degree = 0;                   ///< what is printed: moments with p + q <= degree
    bool finite = true;               ///< false when a double result overflowed
    quantity area;                    ///< M_{0,0}, signed: negative for a clockwise curve
    bool has_centroid = false;        ///< false when the area is zero
    std::array<quantity, 2> centroid;
    std::vector<quantity> raw;        ///< M_{p,q} about the origin, p + q <= max degree
    std::vector<quantity> central;    ///< mu_{p,q} about the centroid, when has_centroid
};

inline quantity make_quantity(double v) { return {v, {}}; }
inline quantity make_quantity(const mpq_class& v) { return {to_double(v), v.get_str()}; }

inline bool is_exact(double) { return false; }
inline bool is_exact(const mpq_class&) { return true; }

/// Moments of the region bounded by the `Scheme` curve with control points `points`
/// (non-empty, finite), T = double or mpq_class. The central moments come from moments
/// taken about the first control point, so that a curve far from the origin keeps its
/// precision in double.
template <class Scheme, class T>
scheme_report analyse(const std::vector<std::array<T, 2>>& points, int degree) {
    constexpr int max_degree = Scheme::max_degree;
    scheme_report r;
    r.scheme = Scheme::name;
    r.tension = Scheme::tension;
    r.support = Scheme::support;
    r.n = points.size();
    r.exact = is_exact(T{});
    r.degree = degree;

    const auto raw = submoments::moments<Scheme, max_degree>(points);
    const std::array<T, 2> origin = points.front();
    std::vector<std::array<T, 2>> shifted(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        shifted[i] = {T(points[i][0] - origin[0]), T(points[i][1] - origin[1])};
    const auto local = submoments::moments<Scheme, max_degree>(shifted);

    for (int d = 0; d <= max_degree; ++d)
        for (int q = 0; q <= d; ++q) r.raw.push_back(make_quantity(T(raw(d - q, q))));
    r.area = r.raw[0];

    const T area = local(0, 0);
    if (area != 0) {
        r.has_centroid = true;
        const T cx = local(1, 0) / area, cy = local(0, 1) / area;  // relative to origin
        r.centroid = {make_quantity(T(origin[0] + cx)), make_quantity(T(origin[1] + cy))};
        // mu_{p,q} = sum_{i,j} C(p,i) C(q,j) (-cx)^(p-i) (-cy)^(q-j) M'_{i,j}
        for (int d = 0; d <= max_degree; ++d)
            for (int q = 0; q <= d; ++q) {
                const int p = d - q;
                T sum = 0;
                for (int i = 0; i <= p; ++i)
                    for (int j = 0; j <= q; ++j) {
                        T term = local(i, j);
                        T binomial = 1;
                        for (int k = 0; k < p - i; ++k) term *= -cx;
                        for (int k = 0; k < q - j; ++k) term *= -cy;
                        for (int k = 1; k <= p - i; ++k) binomial = binomial * (i + k) / k;
                        for (int k = 1; k <= q - j; ++k) binomial = binomial * (j + k) / k;
                        sum += binomial * term;
                    }
                r.central.push_back(make_quantity(sum));
            }
    }

    // Only the double path can overflow; in exact mode the doubles are approximations.
    auto check = [&](const quantity& v) { r.finite = r.finite && (r.exact || std::isfinite(v.value)); };
    for (const auto& v : r.raw) check(v);
    for (const auto& v : r.central) check(v);
    for (const auto& v : r.centroid) check(v);
    return r;
}

/// Points close to the limit curve: the control polygon subdivided until it has a few
/// hundred points (at least three steps, fewer for very large inputs).
template <class Scheme>
std::vector<std::array<double, 2>> limit_curve(std::vector<std::array<double, 2>> points) {
    constexpr std::size_t wanted = 400, ceiling = 100000;
    for (int step = 0; step < 12; ++step) {
        if (step >= 3 && points.size() >= wanted) break;
        if (2 * points.size() > ceiling) break;
        points = submoments::subdivide<Scheme>(points);
    }
    return points;
}

}  // namespace submoments_cli
