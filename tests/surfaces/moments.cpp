// SPDX-License-Identifier: MIT
// surface.hpp's surface_moments against independent things: the regular tori integrated patch
// by patch by other code (another basis evaluation, another field, rational quadrature), the
// polyhedra of the subdivided mesh (Richardson extrapolation), subdivision invariance, rigid
// motions, far from the origin, float.
#include <submoments/polyhedron.hpp>
#include <submoments/rational.hpp>
#include <submoments/surface.hpp>
#include <submoments/surface_subdivision.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "meshes.hpp"

using surface_test::test_mesh;
using moments10 = std::array<mpq_class, 10>;

namespace {

constexpr int index_of(int p, int q, int r) { return submoments::detail::solid_moment_index(p, q, r); }

template <class Set>
moments10 all_of(const Set& s) {
    moments10 m;
    for (int p = 0; p <= 2; ++p)
        for (int q = 0; p + q <= 2; ++q)
            for (int r = 0; p + q + r <= 2; ++r) m[index_of(p, q, r)] = s(p, q, r);
    return m;
}

// Closed Newton-Cotes weights on [0, 1] with n + 1 equally spaced nodes, exactly: sum w_k
// (k/n)^e = 1 / (e + 1) for e = 0 .. n.
std::vector<mpq_class> newton_cotes(int n) {
    const int size = n + 1;
    std::vector<std::vector<mpq_class>> a(size, std::vector<mpq_class>(size));
    std::vector<mpq_class> b(size);
    for (int e = 0; e < size; ++e) {
        for (int k = 0; k < size; ++k) {
            mpq_class x = mpq_class(k) / n, p = 1;
            for (int i = 0; i < e; ++i) p *= x;
            a[e][k] = p;
        }
        b[e] = mpq_class(1, e + 1);
    }
    for (int c = 0; c < size; ++c) {
        int r = c;
        while (a[r][c] == 0) ++r;
        std::swap(a[r], a[c]);
        std::swap(b[r], b[c]);
        for (int k = 0; k < size; ++k) {
            if (k == c || a[k][c] == 0) continue;
            const mpq_class f = a[k][c] / a[c][c];
            for (int j = 0; j < size; ++j) a[k][j] -= f * a[c][j];
            b[k] -= f * b[c];
        }
    }
    for (int c = 0; c < size; ++c) b[c] /= a[c][c];
    return b;
}

// The uniform B-spline of degree `degree` on the knots 0, 1, ..., by the Cox-de Boor recursion:
// N(t) on [0, degree + 1], and its derivative.
mpq_class cox_de_boor(int degree, const mpq_class& t) {
    if (degree == 0) return t >= 0 && t < 1 ? mpq_class(1) : mpq_class(0);
    return (t * cox_de_boor(degree - 1, t) + (degree + 1 - t) * cox_de_boor(degree - 1, t - 1)) / degree;
}
mpq_class cox_de_boor_derivative(int degree, const mpq_class& t) {
    return cox_de_boor(degree - 1, t) - cox_de_boor(degree - 1, t - 1);
}

// One point of a patch: position and partial derivatives.
struct surface_point {
    std::array<mpq_class, 3> x, xu, xv;
};

// The z field's integrand at a point: for M_{p,q,r}, x^p y^q z^(r+1) / (r+1) (x_u y_v - x_v y_u).
void add_z_flux(const surface_point& s, const mpq_class& weight, moments10& m) {
    const mpq_class nz = (s.xu[0] * s.xv[1] - s.xv[0] * s.xu[1]) * weight;
    for (int p = 0; p <= 2; ++p)
        for (int q = 0; p + q <= 2; ++q)
            for (int r = 0; p + q + r <= 2; ++r) {
                mpq_class v = nz / (r + 1);
                for (int i = 0; i < p; ++i) v *= s.x[0];
                for (int i = 0; i < q; ++i) v *= s.x[1];
                for (int i = 0; i <= r; ++i) v *= s.x[2];
                m[index_of(p, q, r)] += v;
            }
}

// A tensor B-spline torus (Catmull-Clark: degree 3; Doo-Sabin: degree 2) integrated directly:
// patch (i, j) has the net of grid points (i - o + a, j - o + b), a, b = 0 .. degree.
moments10 direct_tensor_torus(const test_mesh<mpq_class>& torus, int m, int n, int degree) {
    const int nodes = degree == 3 ? 14 : 9;  // the integrand's degree in each of u and v
    const std::vector<mpq_class> w = newton_cotes(nodes);
    std::vector<std::vector<mpq_class>> basis(nodes + 1), slope(nodes + 1);
    for (int k = 0; k <= nodes; ++k)
        for (int a = 0; a <= degree; ++a) {
            const mpq_class t = mpq_class(k) / nodes + degree - a;  // the piece of control point a
            basis[k].push_back(cox_de_boor(degree, t));
            slope[k].push_back(cox_de_boor_derivative(degree, t));
        }
    const int offset = degree == 3 ? 1 : 1;
    moments10 total;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j)
            for (int ku = 0; ku <= nodes; ++ku)
                for (int kv = 0; kv <= nodes; ++kv) {
                    surface_point s;
                    for (int a = 0; a <= degree; ++a)
                        for (int b = 0; b <= degree; ++b) {
                            const int gi = ((i - offset + a) % m + m) % m, gj = ((j - offset + b) % n + n) % n;
                            const auto& p = torus.vertices[static_cast<std::size_t>(gi * n + gj)];
                            for (std::size_t c = 0; c < 3; ++c) {
                                s.x[c] += basis[ku][a] * basis[kv][b] * p[c];
                                s.xu[c] += slope[ku][a] * basis[kv][b] * p[c];
                                s.xv[c] += basis[ku][a] * slope[kv][b] * p[c];
                            }
                        }
                    add_z_flux(s, w[ku] * w[kv], total);
                }
    return total;
}

// The Loop torus (triangle_torus) integrated directly: each triangle's 12 control points from
// the grid, the generated basis, the z field, a collapsed rational rule.
moments10 direct_loop_torus(const test_mesh<mpq_class>& torus, int m, int n) {
    using basis = submoments::tables::surfaces::loop_patch_basis;
    // grid offsets of the table's 12 points for the triangles (i,j),(i+1,j),(i+1,j+1) and (i,j),(i+1,j+1),(i,j+1)
    const int lower[12][2] = {{0, 0}, {1, 0}, {1, 1}, {0, -1}, {2, 1}, {0, 1}, {-1, 0}, {-1, -1}, {1, -1}, {2, 0}, {2, 2}, {1, 2}};
    const int upper[12][2] = {{0, 0}, {1, 1}, {0, 1}, {1, 0}, {1, 2}, {-1, 0}, {-1, -1}, {0, -1}, {2, 1}, {2, 2}, {0, 2}, {-1, 1}};
    const int ns = 19, nt = 18;  // degrees 19 in s (with the Jacobian), 18 in t
    const std::vector<mpq_class> ws = newton_cotes(ns), wt = newton_cotes(nt);
    struct node {
        mpq_class weight;
        std::array<mpq_class, 12> b, bu, bv;
    };
    std::vector<node> nodes;
    for (int a = 0; a <= ns; ++a)
        for (int c = 0; c <= nt; ++c) {
            node k;
            const mpq_class u = mpq_class(a) / ns, v = (1 - u) * mpq_class(c) / nt;
            k.weight = ws[a] * wt[c] * (1 - u);
            for (int p = 0; p < 12; ++p)
                for (int t = 0, d = 0; d <= 4; ++d)
                    for (int e = 0; e <= d; ++e, ++t) {  // monomial u^(d-e) v^e
                        const mpq_class coefficient(static_cast<long>(basis::numerator[p][t]), static_cast<long>(basis::denominator));
                        mpq_class pu = 1, pv = 1, du = 0, dv = 0;
                        for (int i = 0; i < d - e; ++i) pu *= u;
                        for (int i = 0; i < e; ++i) pv *= v;
                        if (d - e > 0) {
                            du = d - e;
                            for (int i = 0; i < d - e - 1; ++i) du *= u;
                        }
                        if (e > 0) {
                            dv = e;
                            for (int i = 0; i < e - 1; ++i) dv *= v;
                        }
                        k.b[p] += coefficient * pu * pv;
                        k.bu[p] += coefficient * du * pv;
                        k.bv[p] += coefficient * pu * dv;
                    }
            nodes.push_back(k);
        }
    moments10 total;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j)
            for (const auto* offsets : {lower, upper})
                for (const node& k : nodes) {
                    surface_point s;
                    for (int p = 0; p < 12; ++p) {
                        const int gi = ((i + offsets[p][0]) % m + m) % m, gj = ((j + offsets[p][1]) % n + n) % n;
                        const auto& q = torus.vertices[static_cast<std::size_t>(gi * n + gj)];
                        for (std::size_t c = 0; c < 3; ++c) {
                            s.x[c] += k.b[p] * q[c];
                            s.xu[c] += k.bu[p] * q[c];
                            s.xv[c] += k.bv[p] * q[c];
                        }
                    }
                    add_z_flux(s, k.weight, total);
                }
    return total;
}

template <class Scheme, class Faces>
moments10 exact_moments(Scheme s, const std::vector<std::array<mpq_class, 3>>& v, const Faces& f) {
    const auto r = submoments::surface_moments<2>(s, v, f);
    INFO(r.message());
    REQUIRE(r);
    return all_of(*r);
}

template <class Scheme>
void double_agrees(Scheme s, const test_mesh<mpq_class>& mesh, const moments10& exact) {
    const auto d = surface_test::converted<double>(mesh);
    const auto r = submoments::surface_moments<2>(s, d.vertices, d.faces);
    REQUIRE(r);
    const double size = std::fabs(exact[0].get_d());
    for (int p = 0; p <= 2; ++p)
        for (int q = 0; p + q <= 2; ++q)
            for (int t = 0; p + q + t <= 2; ++t) {
                INFO("M" << p << q << t);
                CHECK((*r)(p, q, t) == Approx(exact[index_of(p, q, t)].get_d()).epsilon(1e-14).margin(3e-15 * size * 16));
            }
}

}  // namespace

TEST_CASE("surface: a regular Catmull-Clark torus, exactly its bicubic patches integrated directly") {
    const auto torus = surface_test::quad_torus<mpq_class>(8, 5);
    const moments10 exact = exact_moments(submoments::catmull_clark, torus.vertices, torus.faces);
    CHECK(exact == direct_tensor_torus(torus, 8, 5, 3));
    CHECK(exact[0] > 0);
    double_agrees(submoments::catmull_clark, torus, exact);
}

TEST_CASE("surface: a regular Doo-Sabin torus, exactly its biquadratic patches integrated directly") {
    const auto torus = surface_test::quad_torus<mpq_class>(6, 4);
    const moments10 exact = exact_moments(submoments::doo_sabin, torus.vertices, torus.faces);
    CHECK(exact == direct_tensor_torus(torus, 6, 4, 2));
    double_agrees(submoments::doo_sabin, torus, exact);
}

TEST_CASE("surface: a regular Loop torus, exactly its box-spline patches integrated directly") {
    const auto torus = surface_test::triangle_torus<mpq_class>(6, 4);
    const moments10 exact = exact_moments(submoments::loop, torus.vertices, torus.faces);
    CHECK(exact == direct_loop_torus(torus, 6, 4));
    double_agrees(submoments::loop, torus, exact);
}

TEST_CASE("surface: one subdivision step leaves the moments unchanged, exactly on regular tori") {
    const auto quads = surface_test::quad_torus<mpq_class>(6, 5);
    const auto triangles = surface_test::triangle_torus<mpq_class>(6, 4);
    const auto check = [](auto scheme, const test_mesh<mpq_class>& m) {
        const auto once = submoments::subdivide_surface(scheme, m.vertices, m.faces);
        REQUIRE(once);
        CHECK(exact_moments(scheme, m.vertices, m.faces) == exact_moments(scheme, once->vertices, once->faces()));
    };
    check(submoments::catmull_clark, quads);
    check(submoments::doo_sabin, quads);
    check(submoments::loop, triangles);
}

namespace {

// Richardson extrapolation of the subdivided polyhedra's moments, level 0 .. levels: rows of
// the table eliminate h^2, h^4, h^6 (the error of the polyhedron of a step-k mesh is a series
// in 4^-k and, near extraordinary vertices, faster terms).
template <class Scheme>
void converges(Scheme s, const test_mesh<double>& m, int levels, double tolerance) {
    const auto target = submoments::surface_moments<2>(s, m.vertices, m.faces);
    REQUIRE(target);
    std::vector<moments10> unused;
    std::vector<std::array<double, 10>> raw;
    for (int k = 0; k <= levels; ++k) {
        const auto sub = submoments::subdivide_surface(s, m.vertices, m.faces, k);
        REQUIRE(sub);
        const auto p = submoments::polyhedron_moments<2>(sub->vertices, sub->faces());
        REQUIRE(p);
        std::array<double, 10> v;
        for (int a = 0; a <= 2; ++a)
            for (int b = 0; a + b <= 2; ++b)
                for (int c = 0; a + b + c <= 2; ++c) v[index_of(a, b, c)] = (*p)(a, b, c);
        raw.push_back(v);
    }
    const double size = (*target)(0, 0, 0);
    for (int mu = 0; mu < 10; ++mu) {
        std::vector<double> row;
        for (const auto& v : raw) row.push_back(v[mu]);
        // the raw error falls by 4 per step: second order
        const double e1 = row[levels - 1] - row[levels - 2], e2 = row[levels] - row[levels - 1];
        if (std::fabs(e1) > 1e-12 * size) CHECK(e2 / e1 == Approx(0.25).margin(0.01));
        for (int pass = 1; pass <= 3; ++pass) {
            const double f = std::pow(4.0, pass);
            for (std::size_t k = row.size() - 1; k >= 1; --k) row[k] = (f * row[k] - row[k - 1]) / (f - 1);
            row.erase(row.begin());
        }
        INFO("moment " << mu);
        double expected = 0;
        for (int a = 0; a <= 2; ++a)
            for (int b = 0; a + b <= 2; ++b)
                for (int c = 0; a + b + c <= 2; ++c)
                    if (index_of(a, b, c) == mu) expected = (*target)(a, b, c);
        INFO("relative error " << (row.back() - expected) / size);
        CHECK(std::fabs(row.back() - expected) <= tolerance * size);
    }
}

}  // namespace

TEST_CASE("surface: the subdivided polyhedra converge to the moments (Richardson extrapolation)") {
    const auto brick = surface_test::box<double>(1, 1.5, 0.75);
    SECTION("Catmull-Clark, a box: valence 3") { converges(submoments::catmull_clark, brick, 7, 1e-10); }
    SECTION("Doo-Sabin, a box: triangles") { converges(submoments::doo_sabin, brick, 8, 1e-9); }
    SECTION("Loop, a triangulated cube: valences 4 and 5") {
        converges(submoments::loop, surface_test::mapped(surface_test::triangulated_cube<double>(),
                                                         {{{1, 0, 0}, {0, 1.5, 0}, {0, 0, 0.75}}}, {0, 0, 0}),
                  6, 1e-10);
    }
    SECTION("Loop, an octahedron: valence 4") { converges(submoments::loop, surface_test::octahedron<double>(), 7, 1e-10); }
    SECTION("Catmull-Clark, a pyramid: a vertex of valence 4 among triangles") {
        test_mesh<double> pyramid;
        pyramid.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 1.5}};
        pyramid.faces = {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
        converges(submoments::catmull_clark, pyramid, 7, 1e-9);
        converges(submoments::doo_sabin, pyramid, 8, 2e-9);
    }
}

namespace {

// The moments of the image x -> A x + b (A a rotation or a reflection, |det A| = 1) from those
// of the body, exactly.
template <class T>
std::array<T, 10> moved(const std::array<T, 10>& m, const std::array<std::array<T, 3>, 3>& a, const std::array<T, 3>& b) {
    const auto first = [&](int i) {
        int e[3] = {0, 0, 0};
        ++e[i];
        return m[static_cast<std::size_t>(index_of(e[0], e[1], e[2]))];
    };
    const auto second = [&](int i, int j) {
        int e[3] = {0, 0, 0};
        ++e[i];
        ++e[j];
        return m[static_cast<std::size_t>(index_of(e[0], e[1], e[2]))];
    };
    std::array<T, 10> r;
    r[0] = m[0];
    T c[3];
    for (int i = 0; i < 3; ++i) {
        c[i] = b[i] * m[0];
        for (int k = 0; k < 3; ++k) c[i] += a[i][k] * first(k);
    }
    for (int i = 0; i < 3; ++i) {
        int e[3] = {0, 0, 0};
        ++e[i];
        r[static_cast<std::size_t>(index_of(e[0], e[1], e[2]))] = c[i];
    }
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) {
            T s = b[i] * b[j] * m[0];
            for (int k = 0; k < 3; ++k) s += (a[i][k] * b[j] + a[j][k] * b[i]) * first(k);
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) s += a[i][k] * a[j][l] * second(k, l);
            int e[3] = {0, 0, 0};
            ++e[i];
            ++e[j];
            r[static_cast<std::size_t>(index_of(e[0], e[1], e[2]))] = s;
        }
    return r;
}

template <class T>
using matrix3 = std::array<std::array<T, 3>, 3>;

template <class T>
std::vector<std::pair<matrix3<T>, bool>> rigid_motions() {
    // a rotation from the Pythagorean triple (3, 4, 5) about z, then one from (5, 12, 13) about x;
    // an axis permutation (a rotation); a reflection (det -1: the faces must be reversed)
    const T c1 = T(3) / 5, s1 = T(4) / 5, c2 = T(5) / 13, s2 = T(12) / 13;
    const matrix3<T> rz = {{{c1, -s1, T(0)}, {s1, c1, T(0)}, {T(0), T(0), T(1)}}};
    const matrix3<T> rx = {{{T(1), T(0), T(0)}, {T(0), c2, -s2}, {T(0), s2, c2}}};
    matrix3<T> both{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) both[i][j] += rx[i][k] * rz[k][j];
    const matrix3<T> cycle = {{{T(0), T(0), T(1)}, {T(1), T(0), T(0)}, {T(0), T(1), T(0)}}};
    const matrix3<T> mirror = {{{T(-1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}}};
    return {{both, false}, {cycle, false}, {mirror, true}};
}

}  // namespace

TEST_CASE("surface: rational rigid motions map the moments, exactly on regular tori") {
    const std::array<mpq_class, 3> shift = {mpq_class(1, 3), mpq_class(-2), mpq_class(5, 7)};
    const auto check = [&](auto scheme, const test_mesh<mpq_class>& m) {
        const moments10 before = exact_moments(scheme, m.vertices, m.faces);
        for (const auto& [a, reflection] : rigid_motions<mpq_class>()) {
            auto image = surface_test::mapped(m, a, shift);
            if (reflection) image = surface_test::reversed(image);
            CHECK(exact_moments(scheme, image.vertices, image.faces) == moved(before, a, shift));
        }
    };
    check(submoments::catmull_clark, surface_test::quad_torus<mpq_class>(6, 4));
    check(submoments::doo_sabin, surface_test::quad_torus<mpq_class>(6, 4));
    check(submoments::loop, surface_test::triangle_torus<mpq_class>(6, 4));
}

TEST_CASE("surface: rigid motions map the moments to 1e-14 around extraordinary vertices") {
    const std::array<double, 3> shift = {0.25, -2, 0.75};
    const auto check = [&](auto scheme, const test_mesh<double>& m) {
        const auto r = submoments::surface_moments<2>(scheme, m.vertices, m.faces);
        REQUIRE(r);
        std::array<double, 10> before;
        for (int p = 0; p <= 2; ++p)
            for (int q = 0; p + q <= 2; ++q)
                for (int t = 0; p + q + t <= 2; ++t) before[static_cast<std::size_t>(index_of(p, q, t))] = (*r)(p, q, t);
        for (const auto& [a, reflection] : rigid_motions<double>()) {
            auto image = surface_test::mapped(m, a, shift);
            if (reflection) image = surface_test::reversed(image);
            const auto after = submoments::surface_moments<2>(scheme, image.vertices, image.faces);
            REQUIRE(after);
            const auto expected = moved(before, a, shift);
            for (int p = 0; p <= 2; ++p)
                for (int q = 0; p + q <= 2; ++q)
                    for (int t = 0; p + q + t <= 2; ++t)
                        CHECK((*after)(p, q, t) == Approx(expected[static_cast<std::size_t>(index_of(p, q, t))]).epsilon(1e-14).margin(1e-14));
        }
    };
    check(submoments::catmull_clark, surface_test::box<double>(1, 1.5, 0.75));
    check(submoments::doo_sabin, surface_test::box<double>(1, 1.5, 0.75));
    check(submoments::loop, surface_test::octahedron<double>());
}

TEST_CASE("surface: far from the origin the moments about the centroid keep their accuracy") {
    const auto near = surface_test::box<double>(1, 1.5, 0.75);
    const auto far = surface_test::mapped(near, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {1e6, -1e6, 3e6});
    for (int scheme = 0; scheme < 2; ++scheme) {
        const auto a = scheme == 0 ? submoments::surface_mass_properties(submoments::catmull_clark, near.vertices, near.faces)
                                   : submoments::surface_mass_properties(submoments::doo_sabin, near.vertices, near.faces);
        const auto b = scheme == 0 ? submoments::surface_mass_properties(submoments::catmull_clark, far.vertices, far.faces)
                                   : submoments::surface_mass_properties(submoments::doo_sabin, far.vertices, far.faces);
        REQUIRE(a);
        REQUIRE(b);
        CHECK(b->mass == Approx(a->mass).epsilon(2e-14));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                CHECK(b->inertia[i][j] == Approx(a->inertia[i][j]).epsilon(2e-14).margin(2e-14 * a->inertia[0][0]));
        CHECK(b->center[0] - 1e6 == Approx(a->center[0]).epsilon(1e-9));
    }
}

TEST_CASE("surface: float coordinates are computed in double and rounded once") {
    const auto d = surface_test::box<double>(1, 1.5, 0.75);
    std::vector<std::array<float, 3>> f;
    for (const auto& v : d.vertices) f.push_back({static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])});
    const auto a = submoments::surface_moments<2>(submoments::catmull_clark, d.vertices, d.faces);
    const auto b = submoments::surface_moments<2>(submoments::catmull_clark, f, d.faces);
    REQUIRE(a);
    REQUIRE(b);
    static_assert(std::is_same_v<std::decay_t<decltype((*b)(0, 0, 0))>, float>, "float in, float out");
    CHECK((*b)(2, 0, 0) == static_cast<float>((*a)(2, 0, 0)));
}

TEST_CASE("surface: exact volumes around extraordinary vertices, invariant under subdivision exactly") {
    const auto check = [](auto scheme, const test_mesh<mpq_class>& m) {
        const auto exact = submoments::surface_moments<0>(scheme, m.vertices, m.faces);
        INFO(exact.message());
        REQUIRE(exact);
        const auto d = surface_test::converted<double>(m);
        const auto approx = submoments::surface_moments<0>(scheme, d.vertices, d.faces);
        REQUIRE(approx);
        CHECK((*exact)(0, 0, 0).get_d() == Approx((*approx)(0, 0, 0)).epsilon(1e-14));
        const auto once = submoments::subdivide_surface(scheme, m.vertices, m.faces);
        REQUIRE(once);
        const auto after = submoments::surface_moments<0>(scheme, once->vertices, once->faces());
        REQUIRE(after);
        CHECK((*after)(0, 0, 0) == (*exact)(0, 0, 0));
        // a rotation from the Pythagorean triple (3, 4, 5) and a shift: the same volume, exactly
        const auto moved_mesh = surface_test::mapped(
            m, {{{mpq_class(3, 5), mpq_class(-4, 5), 0}, {mpq_class(4, 5), mpq_class(3, 5), 0}, {0, 0, 1}}},
            {mpq_class(1, 3), 2, mpq_class(-5, 7)});
        CHECK((*submoments::surface_moments<0>(scheme, moved_mesh.vertices, moved_mesh.faces))(0, 0, 0) == (*exact)(0, 0, 0));
        return (*exact)(0, 0, 0);
    };
    const auto brick = surface_test::box<mpq_class>(1, mpq_class(3, 2), mpq_class(3, 4));
    check(submoments::catmull_clark, brick);                                           // valence 3
    CHECK(check(submoments::doo_sabin, surface_test::box<mpq_class>()) == mpq_class(6241, 9920));  // triangles
    check(submoments::loop, surface_test::octahedron<mpq_class>());                    // valence 4
    test_mesh<mpq_class> tetrahedron;
    tetrahedron.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tetrahedron.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    check(submoments::loop, tetrahedron);           // valence 3
    check(submoments::catmull_clark, tetrahedron);  // valence 3 and the triangles' points
    test_mesh<mpq_class> prism;                     // hexagonal caps: a Doo-Sabin face of 6
    const int corner[6][2] = {{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}};
    std::vector<int> bottom, top;
    for (int k = 0; k < 6; ++k) {
        prism.vertices.push_back({corner[k][0], corner[k][1], 0});
        prism.vertices.push_back({corner[k][0], corner[k][1], 1});
        bottom.insert(bottom.begin(), 2 * k);
        top.push_back(2 * k + 1);
        prism.faces.push_back({2 * k, 2 * ((k + 1) % 6), 2 * ((k + 1) % 6) + 1, 2 * k + 1});
    }
    prism.faces.push_back(bottom);
    prism.faces.push_back(top);
    check(submoments::doo_sabin, prism);
    check(submoments::catmull_clark, prism);  // valence 6 from the hexagons
    // beyond the tables, and the moments of higher degree: a status that says so
    const auto first = submoments::surface_moments<1>(submoments::catmull_clark, brick.vertices, brick.faces);
    CHECK(first.status() == submoments::status::unsupported_mesh);
    CHECK(std::string(first.message()) ==
          "exact first moments around an extraordinary vertex of valence 3 are not in the tables (Catmull-Clark has "
          "none; the volume is); use double");
    const auto second = submoments::surface_moments<2>(submoments::loop, tetrahedron.vertices, tetrahedron.faces);
    CHECK(second.status() == submoments::status::unsupported_mesh);
    CHECK(std::string(second.message()) ==
          "exact second moments around an extraordinary vertex of valence 3 are not available (the volume is, and the "
          "first moments for Loop's valences 3 and 4 and Doo-Sabin's triangles); use double");
}

TEST_CASE("surface: exact first moments around Loop's valences 3 and 4 and Doo-Sabin's triangles") {
    const auto check = [](auto scheme, const test_mesh<mpq_class>& m, const std::array<mpq_class, 3>& centroid) {
        const auto exact = submoments::surface_moments<1>(scheme, m.vertices, m.faces);
        INFO(exact.message());
        REQUIRE(exact);
        const mpq_class v = (*exact)(0, 0, 0);
        CHECK(mpq_class((*exact)(1, 0, 0) / v) == centroid[0]);  // the symmetry centre, exactly
        CHECK(mpq_class((*exact)(0, 1, 0) / v) == centroid[1]);
        CHECK(mpq_class((*exact)(0, 0, 1) / v) == centroid[2]);
        const auto d = surface_test::converted<double>(m);
        const auto approx = submoments::surface_moments<1>(scheme, d.vertices, d.faces);
        REQUIRE(approx);
        for (int i = 0; i < 3; ++i) {
            int e[3] = {0, 0, 0};
            ++e[i];
            CHECK((*exact)(e[0], e[1], e[2]).get_d() == Approx((*approx)(e[0], e[1], e[2])).epsilon(1e-14).margin(1e-15));
        }
        const auto once = submoments::subdivide_surface(scheme, m.vertices, m.faces);
        const auto after = submoments::surface_moments<1>(scheme, once->vertices, once->faces());
        REQUIRE(after);
        for (int i = 0; i < 3; ++i) {
            int e[3] = {0, 0, 0};
            ++e[i];
            CHECK((*after)(e[0], e[1], e[2]) == (*exact)(e[0], e[1], e[2]));  // invariant under a step, exactly
        }
        // a rigid motion: x -> R x + b maps the first moments to R M + b V, exactly
        const std::array<std::array<mpq_class, 3>, 3> r = {
            {{mpq_class(3, 5), mpq_class(-4, 5), 0}, {mpq_class(4, 5), mpq_class(3, 5), 0}, {0, 0, 1}}};
        const std::array<mpq_class, 3> b = {mpq_class(1, 3), 2, mpq_class(-5, 7)};
        const auto moved_mesh = surface_test::mapped(m, r, b);
        const auto image = submoments::surface_moments<1>(scheme, moved_mesh.vertices, moved_mesh.faces);
        REQUIRE(image);
        const mpq_class first[3] = {(*exact)(1, 0, 0), (*exact)(0, 1, 0), (*exact)(0, 0, 1)};
        for (int i = 0; i < 3; ++i) {
            int e[3] = {0, 0, 0};
            ++e[i];
            CHECK((*image)(e[0], e[1], e[2]) == r[i][0] * first[0] + r[i][1] * first[1] + r[i][2] * first[2] + b[i] * v);
        }
    };
    test_mesh<mpq_class> tetrahedron;
    tetrahedron.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tetrahedron.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    const mpq_class q(1, 4);
    check(submoments::loop, tetrahedron, {q, q, q});
    check(submoments::doo_sabin, tetrahedron, {q, q, q});
    check(submoments::loop,
          surface_test::mapped(surface_test::octahedron<mpq_class>(), {{{1, 0, 0}, {0, 2, 0}, {0, 0, mpq_class(1, 2)}}},
                               {mpq_class(1, 3), 0, 1}),
          {mpq_class(1, 3), 0, 1});
    check(submoments::doo_sabin, surface_test::box<mpq_class>(1, mpq_class(3, 2), mpq_class(3, 4)),
          {mpq_class(1, 2), mpq_class(3, 4), mpq_class(3, 8)});
}
