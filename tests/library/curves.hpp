// SPDX-License-Identifier: MIT
#pragma once
// Test curves and independent reference computations: random curves, the polygon formulas,
// and exact integration of polynomial curve segments. Nothing here uses the library.

#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#if SUBMOMENTS_TEST_RATIONAL
#include <gmpxx.h>
#endif

namespace test {

using point = std::array<double, 2>;

/// A random star-shaped, counter-clockwise curve around (0, 0): radius in [0.6, 1.4] times
/// `scale`, angles jittered around n equal steps.
inline std::vector<point> random_star(std::mt19937_64& rng, std::size_t n, double scale = 1) {
    std::uniform_real_distribution<double> radius(0.6, 1.4);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    const double step = 2 * std::acos(-1.0) / static_cast<double>(n);
    std::vector<point> p(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double angle = step * (static_cast<double>(k) + jitter(rng));
        const double r = scale * radius(rng);
        p[k] = {r * std::cos(angle), r * std::sin(angle)};
    }
    return p;
}

template <class P>
std::vector<P> translated(std::vector<P> p, double dx, double dy) {
    for (auto& v : p) {
        v[0] += dx;
        v[1] += dy;
    }
    return p;
}

template <class P>
std::vector<P> reversed(const std::vector<P>& p) {
    return std::vector<P>(p.rbegin(), p.rend());
}

/// A w x h rectangle centred at (cx, cy), its side of length w at `angle` to the x axis,
/// counter-clockwise.
inline std::vector<point> rectangle(double w, double h, double angle, double cx, double cy) {
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    std::vector<point> p;
    for (const auto& v : std::vector<point>{{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}})
        p.push_back({cx + c * v[0] - s * v[1], cy + s * v[0] + c * v[1]});
    return p;
}

/// Control points on the slanted line y = 3x, out of order so that the curve runs back and
/// forth: the enclosed area is zero. Written as decimals, so the doubles are collinear only up
/// to their own rounding.
inline std::vector<point> slanted_collinear() { return {{0, 0}, {0.1, 0.3}, {0.7, 2.1}, {0.3, 0.9}}; }

/// Exactly collinear doubles far from the origin: (1e8, -2e8) + t (1, -1.25), dyadic t.
inline std::vector<point> far_collinear() {
    std::vector<point> p;
    for (double t : {0.0, 0.5, 2.25, 1.0, 3.5, 0.75, 3.0}) p.push_back({1e8 + t, -2e8 - 1.25 * t});
    return p;
}

/// A thin triangle along y = 3x, its third vertex `thickness` above the line. Every scheme is
/// affinely invariant and symmetric, so the centroid is the mean of the three vertices.
inline std::vector<point> sliver(double thickness) { return {{0, 0}, {0.7, 2.1}, {0.3, 0.9 + thickness}}; }

/// The largest distance between two points.
inline double diameter(const std::vector<point>& p) {
    double d = 0;
    for (const auto& a : p)
        for (const auto& b : p) d = std::max(d, std::hypot(a[0] - b[0], a[1] - b[1]));
    return d;
}

/// Polygon moments by triangle fans from the first vertex (area, first and second moments),
/// in the order m00, m10, m01, m20, m11, m02.
inline std::array<double, 6> polygon_moments(const std::vector<point>& p) {
    std::array<double, 6> m{};
    const std::size_t n = p.size();
    for (std::size_t k = 0; k < n; ++k) {
        const point& a = p[k];
        const point& b = p[(k + 1) % n];
        const double cross = a[0] * b[1] - b[0] * a[1];  // twice the triangle (0, a, b)
        m[0] += cross / 2;
        m[1] += cross * (a[0] + b[0]) / 6;
        m[2] += cross * (a[1] + b[1]) / 6;
        m[3] += cross * (a[0] * a[0] + a[0] * b[0] + b[0] * b[0]) / 12;
        m[4] += cross * (2 * a[0] * a[1] + a[0] * b[1] + b[0] * a[1] + 2 * b[0] * b[1]) / 24;
        m[5] += cross * (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]) / 12;
    }
    return m;
}

#if SUBMOMENTS_TEST_RATIONAL

using qpoint = std::array<mpq_class, 2>;

/// A random polygon with small rational coordinates (numerators in [-20, 20], denominators in
/// [1, 9]); not necessarily simple, which the moment formulas do not need.
inline std::vector<qpoint> random_rational_polygon(std::mt19937_64& rng, std::size_t n) {
    std::uniform_int_distribution<int> numerator(-20, 20);
    std::uniform_int_distribution<int> denominator(1, 9);
    std::vector<qpoint> p(n);
    for (auto& v : p) {
        for (auto& c : v) {
            c = mpq_class(numerator(rng), denominator(rng));
            c.canonicalize();
        }
    }
    return p;
}

/// A polygon around the origin whose 2n coordinates have 2n distinct prime denominators (the
/// primes from `first_prime` on, in order): their common denominator has thousands of digits.
inline std::vector<qpoint> prime_denominator_polygon(std::size_t n, long first_prime = 101) {
    std::vector<long> primes;
    for (long k = first_prime; primes.size() < 2 * n; ++k) {
        bool prime = k > 1;
        for (long d = 2; d * d <= k && prime; ++d) prime = k % d != 0;
        if (prime) primes.push_back(k);
    }
    std::vector<qpoint> p(n);
    const double step = 2 * std::acos(-1.0) / static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) {
        const long dx = primes[2 * k];
        const long dy = primes[2 * k + 1];
        const double angle = step * static_cast<double>(k);
        p[k] = {mpq_class(std::lround(std::cos(angle) * static_cast<double>(dx) * 7), dx),
                mpq_class(std::lround(std::sin(angle) * static_cast<double>(dy) * 7), dy)};
        p[k][0].canonicalize();
        p[k][1].canonicalize();
    }
    return p;
}

/// The exact values of double coordinates.
inline std::vector<qpoint> to_rational(const std::vector<point>& p) {
    std::vector<qpoint> q(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) q[i] = {mpq_class(p[i][0]), mpq_class(p[i][1])};
    return q;
}

/// A polynomial in t with rational coefficients, lowest degree first.
struct polynomial {
    std::vector<mpq_class> c;
};

inline polynomial operator*(const polynomial& a, const polynomial& b) {
    polynomial r{std::vector<mpq_class>(a.c.size() + b.c.size() - 1)};
    for (std::size_t i = 0; i < a.c.size(); ++i)
        for (std::size_t j = 0; j < b.c.size(); ++j) r.c[i + j] += a.c[i] * b.c[j];
    return r;
}

inline polynomial operator+(const polynomial& a, const polynomial& b) {
    polynomial r{std::vector<mpq_class>(std::max(a.c.size(), b.c.size()))};
    for (std::size_t i = 0; i < a.c.size(); ++i) r.c[i] += a.c[i];
    for (std::size_t i = 0; i < b.c.size(); ++i) r.c[i] += b.c[i];
    return r;
}

inline polynomial scaled(const polynomial& a, const mpq_class& s) {
    polynomial r = a;
    for (auto& v : r.c) v *= s;
    return r;
}

inline polynomial derivative(const polynomial& a) {
    polynomial r{std::vector<mpq_class>(a.c.size() > 1 ? a.c.size() - 1 : 1)};
    for (std::size_t i = 1; i < a.c.size(); ++i) r.c[i - 1] = a.c[i] * static_cast<unsigned long>(i);
    return r;
}

inline mpq_class integral_0_1(const polynomial& a) {
    mpq_class s = 0;
    for (std::size_t i = 0; i < a.c.size(); ++i) s += a.c[i] / mpq_class(static_cast<unsigned long>(i + 1));
    return s;
}

inline polynomial power(const polynomial& a, int e) {
    polynomial r{{mpq_class(1)}};
    for (int i = 0; i < e; ++i) r = r * a;
    return r;
}

/// M_{p,q} of the region bounded by closed polynomial segments (x_k(t), y_k(t)), t in [0, 1],
/// by Green's theorem: M_{p,q} = sum_k 1/(p+1) ∫ x^(p+1) y^q y' dt.
inline mpq_class segment_moment(const std::vector<std::array<polynomial, 2>>& segments, int p, int q) {
    mpq_class m = 0;
    for (const auto& s : segments)
        m += integral_0_1(power(s[0], p + 1) * power(s[1], q) * derivative(s[1])) / mpq_class(p + 1);
    return m;
}

/// The B-spline basis segments b_1 .. b_m on [0, 1] of the paper: linear (m = 2),
/// quadratic/Chaikin (m = 3), cubic (m = 4) and quartic (m = 5, printed with the dual
/// three-point scheme).
inline std::vector<polynomial> bspline_basis(int m) {
    const auto q = [](long a, long b) {
        mpq_class v(a, b);
        v.canonicalize();
        return v;
    };
    switch (m) {
        case 2:  // 1 - t, t
            return {{{1, -1}}, {{0, 1}}};
        case 3:  // (1-t)^2 / 2, (1 + 2t - 2t^2) / 2, t^2 / 2
            return {{{q(1, 2), -1, q(1, 2)}}, {{q(1, 2), 1, -1}}, {{0, 0, q(1, 2)}}};
        case 4:  // (1-t)^3 / 6, (4 - 6t^2 + 3t^3) / 6, (1 + 3t + 3t^2 - 3t^3) / 6, t^3 / 6
            return {{{q(1, 6), q(-1, 2), q(1, 2), q(-1, 6)}},
                    {{q(2, 3), 0, -1, q(1, 2)}},
                    {{q(1, 6), q(1, 2), q(1, 2), q(-1, 2)}},
                    {{0, 0, 0, q(1, 6)}}};
        default:  // (1-t)^4, 11 - 12t - 6t^2 + 12t^3 - 4t^4, 11 + 12t - 6t^2 - 12t^3 + 6t^4,
                  // 1 + 4t + 6t^2 + 4t^3 - 4t^4, t^4, each / 24
            return {{{q(1, 24), q(-4, 24), q(6, 24), q(-4, 24), q(1, 24)}},
                    {{q(11, 24), q(-12, 24), q(-6, 24), q(12, 24), q(-4, 24)}},
                    {{q(11, 24), q(12, 24), q(-6, 24), q(-12, 24), q(6, 24)}},
                    {{q(1, 24), q(4, 24), q(6, 24), q(4, 24), q(-4, 24)}},
                    {{0, 0, 0, 0, q(1, 24)}}};
    }
}

/// The facets of the B-spline curve of degree m - 1 on the closed polygon p: facet k is
/// sum_i b_i(t) p[k + i] (0-based i, indices mod n).
inline std::vector<std::array<polynomial, 2>> bspline_segments(const std::vector<qpoint>& p, int m) {
    const auto basis = bspline_basis(m);
    std::vector<std::array<polynomial, 2>> segments;
    for (std::size_t k = 0; k < p.size(); ++k) {
        std::array<polynomial, 2> s{polynomial{{0}}, polynomial{{0}}};
        for (int i = 0; i < m; ++i) {
            const qpoint& v = p[(k + static_cast<std::size_t>(i)) % p.size()];
            s[0] = s[0] + scaled(basis[static_cast<std::size_t>(i)], v[0]);
            s[1] = s[1] + scaled(basis[static_cast<std::size_t>(i)], v[1]);
        }
        segments.push_back(s);
    }
    return segments;
}

#endif

}  // namespace test
