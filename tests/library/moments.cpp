// SPDX-License-Identifier: MIT
#include <submoments/moments.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <vector>

#include "allocations.hpp"
#include "curves.hpp"
#include "support/fp_traps.hpp"

#if SUBMOMENTS_TEST_RATIONAL
#include <submoments/area.hpp>
#include <submoments/central_moments.hpp>
#include <submoments/centroid.hpp>
#include <submoments/mass_properties.hpp>
#include <submoments/rational.hpp>
#endif

namespace sm = submoments;

// Every allocation of the test program is counted, to show the evaluators make none. All the
// plain forms are replaced together, so that every new is paired with its own delete.
namespace {
std::size_t allocations = 0;
void* counted_allocation(std::size_t size) {
    ++allocations;
    return std::malloc(size == 0 ? 1 : size);
}
}  // namespace
void* operator new(std::size_t size) {
    if (void* p = counted_allocation(size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
    if (void* p = counted_allocation(size)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_allocation(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_allocation(size); }
// These replacements pair malloc with free; GCC 12 still sees "new then free" after inlining.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
std::size_t test::allocation_count() { return allocations; }

namespace {

struct vec2 {  // like b2Vec2
    float x;
    float y;
};
struct dvec2 {  // like a vector class with accessors
    double x_, y_;
    double x() const { return x_; }
    double y() const { return y_; }
};
template <class P>
struct span_like {  // a minimal view: data() and size()
    const P* p;
    std::size_t n;
    const P* data() const { return p; }
    std::size_t size() const { return n; }
};

template <class Scheme, int D, class T>
void check_same(const sm::result<sm::moment_set<T, D>>& a, const sm::result<sm::moment_set<T, D>>& b) {
    REQUIRE(a.status() == b.status());
    for (int d = 0; d <= D; ++d)
        for (int q = 0; q <= d; ++q) CHECK((*a)(d - q, q) == (*b)(d - q, q));
}

}  // namespace

TEST_CASE("moments: the linear scheme gives the polygon's moments (triangle fans)") {
    std::mt19937_64 rng(11);
    for (std::size_t n : {3u, 4u, 7u, 50u}) {
        const auto p = test::random_star(rng, n);
        const auto expected = test::polygon_moments(p);
        const auto m = sm::moments<2>(sm::linear, p);
        REQUIRE(m);
        const double size = std::fabs(expected[0]);
        CHECK((*m)(0, 0) == Approx(expected[0]).epsilon(1e-14));
        CHECK((*m)(1, 0) == Approx(expected[1]).margin(1e-14 * size));
        CHECK((*m)(0, 1) == Approx(expected[2]).margin(1e-14 * size));
        CHECK((*m)(2, 0) == Approx(expected[3]).margin(1e-14 * size));
        CHECK((*m)(1, 1) == Approx(expected[4]).margin(1e-14 * size));
        CHECK((*m)(0, 2) == Approx(expected[5]).margin(1e-14 * size));
    }
}

TEST_CASE("moments: every point form gives the same moments") {
    std::mt19937_64 rng(12);
    const auto p = test::random_star(rng, 9);
    const auto expected = sm::moments<3>(sm::four_point, p);
    REQUIRE(expected);

    std::vector<dvec2> accessors;
    std::vector<double> xy;
    for (const auto& v : p) {
        accessors.push_back({v[0], v[1]});
        xy.push_back(v[0]);
        xy.push_back(v[1]);
    }
    std::array<test::point, 9> fixed{};
    for (std::size_t i = 0; i < 9; ++i) fixed[i] = p[i];

    check_same<sm::four_point_scheme>(sm::moments<3>(sm::four_point, accessors), expected);
    check_same<sm::four_point_scheme>(sm::moments<3>(sm::four_point, sm::interleaved(xy.data(), p.size())), expected);
    check_same<sm::four_point_scheme>(sm::moments<3>(sm::four_point, fixed), expected);
    check_same<sm::four_point_scheme>(sm::moments<3>(sm::four_point, span_like<test::point>{p.data(), p.size()}), expected);

    // Float coordinates: computed from the same values, rounded once at the end.
    std::vector<vec2> f;
    std::vector<test::point> fd;
    for (const auto& v : p) {
        f.push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
        fd.push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
    }
    const sm::result<sm::moment_set<float, 3>> mf = sm::moments<3>(sm::four_point, f);
    const auto md = sm::moments<3>(sm::four_point, fd);
    REQUIRE(mf);
    for (int d = 0; d <= 3; ++d)
        for (int q = 0; q <= d; ++q) CHECK((*mf)(d - q, q) == static_cast<float>((*md)(d - q, q)));

    // long double: computed in long double from the same double tables.
    std::vector<std::array<long double, 2>> pl;
    for (const auto& v : p) pl.push_back({v[0], v[1]});
    const auto ml = sm::moments<3>(sm::four_point, pl);
    REQUIRE(ml);
    CHECK(static_cast<double>((*ml)(2, 1)) == Approx((*expected)(2, 1)).epsilon(1e-14));
}

TEST_CASE("moments: lower degrees are the leading moments of the higher ones") {
    std::mt19937_64 rng(13);
    const auto p = test::translated(test::random_star(rng, 12), 3, -2);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        const auto high = sm::moments<scheme::max_degree>(tag, p);
        const auto low = sm::moments<1>(tag, p);
        REQUIRE(high);
        REQUIRE(low);
        CHECK((*low)(0, 0) == (*high)(0, 0));
        CHECK((*low)(1, 0) == Approx((*high)(1, 0)).epsilon(1e-15));
        CHECK((*low)(0, 1) == Approx((*high)(0, 1)).epsilon(1e-15));
    });
}

TEST_CASE("moments: status of empty, non-finite and overflowing input") {
    const std::vector<test::point> none;
    sm::for_each_scheme([&](auto tag) {
        const auto m = sm::moments<2>(tag, none);
        CHECK(m.status() == sm::status::no_points);
        CHECK_FALSE(m);
        CHECK((*m)(0, 0) == 0);
    });
    const sm::moment_set<double, 2> zeros;  // what a result that is not ok holds
    CHECK(zeros(0, 0) == 0);
    CHECK(zeros(2, 0) == 0);
    CHECK(sm::moments<1>(sm::chaikin, sm::interleaved(static_cast<const double*>(nullptr), 0)).status() == sm::status::no_points);

    const submoments_test::fp_traps_off traps_off;
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double bad : {inf, -inf, nan}) {
        std::vector<test::point> p = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        p[2][1] = bad;
        sm::for_each_scheme([&](auto tag) {
            CHECK(sm::moments<2>(tag, p).status() == sm::status::non_finite_input);
        });
        std::vector<vec2> f = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        f[0].x = static_cast<float>(bad);
        CHECK(sm::moments<2>(sm::cubic_bspline, f).status() == sm::status::non_finite_input);
        // Many points: the reference point samples 64 of them, the check must see every one,
        // in every chunk, the last (partial) one included.
        std::mt19937_64 rng(7);
        const auto many = test::random_star(rng, 1000);
        for (std::size_t at : {std::size_t(1), std::size_t(300), std::size_t(999)}) {
            auto q = many;
            q[at][at % 2] = bad;
            sm::for_each_scheme([&](auto tag) {
                using scheme = decltype(tag);
                CAPTURE(scheme::name, at);
                CHECK(sm::moments<2>(tag, q).status() == sm::status::non_finite_input);
                CHECK(sm::mass_properties(tag, q).status() == sm::status::non_finite_input);
            });
        }
    }
    // Finite coordinates whose moments do not fit: in double, and in float only at the end.
    const std::vector<test::point> huge = {{0, 0}, {1e200, 0}, {1e200, 1e200}, {0, 1e200}};
    CHECK(sm::moments<2>(sm::linear, huge).status() == sm::status::non_finite_input);
    const std::vector<vec2> big = {{0, 0}, {1e20f, 0}, {1e20f, 1e20f}, {0, 1e20f}};
    CHECK(sm::moments<0>(sm::linear, big).status() == sm::status::non_finite_input);
    CHECK(sm::moments<0>(sm::linear, std::vector<vec2>{{0, 0}, {1e15f, 0}, {0, 1e15f}}).status() ==
          sm::status::ok);
}

TEST_CASE("moments: n = 1, n = 2 and n < m are closed curves too") {
    std::mt19937_64 rng(14);
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        // One point: the curve is that point.
        const std::vector<test::point> one = {{3.5, -1.25}};
        const auto m1 = sm::moments<2>(tag, one);
        REQUIRE(m1);
        for (int d = 0; d <= 2; ++d)
            for (int q = 0; q <= d; ++q) CHECK((*m1)(d - q, q) == 0);
        // Two points: there and back along a segment, so every moment is exactly 0 (the region
        // is empty); the computed ones are rounding noise of the size of the terms, at most
        // about eps * |coordinates|^(d + 2).
        const std::vector<test::point> two = {{1, 2}, {3, 5}};
        const auto m2 = sm::moments<scheme::max_degree>(tag, two);
        REQUIRE(m2);
        double scale = 25;  // 5^2
        for (int d = 0; d <= scheme::max_degree; ++d, scale *= 5) {
            for (int q = 0; q <= d; ++q) {
                CAPTURE(d, q);
                CHECK(std::fabs((*m2)(d - q, q)) <= 1e-14 * scale);
            }
        }
        const std::vector<std::array<float, 2>> two_f = {{1, 2}, {3, 5}};
        const auto f2 = sm::moments<2>(tag, two_f);
        REQUIRE(f2);
        CHECK(std::fabs((*f2)(2, 0)) <= 1e-14f * 625);
#if SUBMOMENTS_TEST_RATIONAL
        const auto e2 = sm::moments<scheme::exact_max_degree>(tag, test::to_rational(two));
        for (int d = 0; d <= scheme::exact_max_degree; ++d)
            for (int q = 0; q <= d; ++q) CHECK((*e2)(d - q, q) == 0);
#endif
        // n < m: the doubled sequence is the same curve run twice.
        for (std::size_t n : {3u, 4u}) {
            const auto p = test::random_star(rng, n);
            auto twice = p;
            twice.insert(twice.end(), p.begin(), p.end());
            const auto a = sm::moments<2>(tag, p);
            const auto b = sm::moments<2>(tag, twice);
            REQUIRE(a);
            REQUIRE(b);
            CHECK((*b)(0, 0) == Approx(2 * (*a)(0, 0)).epsilon(1e-13));
            CHECK((*b)(2, 0) == Approx(2 * (*a)(2, 0)).epsilon(1e-13));
            CHECK((*b)(1, 1) == Approx(2 * (*a)(1, 1)).margin(1e-13));
        }
    });
}

TEST_CASE("moments: repeated points are allowed") {
    // The linear scheme on a polygon with doubled vertices is still that polygon.
    const std::vector<test::point> square = {{0, 0}, {0, 0}, {1, 0}, {1, 1}, {1, 1}, {1, 1}, {0, 1}};
    const auto m = sm::moments<2>(sm::linear, square);
    REQUIRE(m);
    CHECK((*m)(0, 0) == Approx(1));
    CHECK((*m)(1, 0) == Approx(0.5));
    CHECK((*m)(2, 0) == Approx(1.0 / 3));
    CHECK((*m)(1, 1) == Approx(0.25));
}

// The B-spline schemes evaluate degrees >= 1 by Gauss quadrature per facet: it must agree with
// the table contraction (exact in exact arithmetic both) on random curves, all sizes and degrees.
template <class Scheme, int D>
void check_quadrature_against_table(const std::vector<test::point>& curve) {
    namespace dt = sm::detail;
    const auto local = [&](std::size_t i) { return curve[i]; };
    double table[dt::moment_count(D)] = {};
    double quadrature[dt::moment_count(D)] = {};
    double table_magnitude = 0;
    double quadrature_magnitude = 0;
    dt::contract_scheme<Scheme, D, dt::kernel::table>(local, curve.size(), table, table_magnitude);
    dt::contract_scheme<Scheme, D>(local, curve.size(), quadrature, quadrature_magnitude);
    CHECK(std::fabs(quadrature_magnitude - table_magnitude) <= 1e-14 * table_magnitude);
    double radius = 0;
    for (const auto& p : curve) radius = std::max({radius, std::fabs(p[0]), std::fabs(p[1])});
    for (int d = 0; d <= D; ++d)
        for (int q = 0; q <= d; ++q) {
            const int mu = dt::moment_index(d - q, q);
            const double scale = std::fabs(table[0]) * std::pow(radius, d);
            CAPTURE(Scheme::name, D, curve.size(), d - q, q, table[mu], quadrature[mu]);
            CHECK(std::fabs(quadrature[mu] - table[mu]) <= 1e-13 * scale);
        }
}

TEST_CASE("moments: the quadrature of the B-spline schemes equals the table contraction") {
    std::mt19937_64 rng(20261213);
    for (std::size_t n : {3, 4, 5, 7, 17, 255, 256, 257, 600, 1031}) {
        const auto curve = test::translated(test::random_star(rng, n), 0.3, -0.2);
        sm::for_each_scheme([&](auto scheme) {
            using S = decltype(scheme);
            if constexpr (S::bspline_order != 0) {
                check_quadrature_against_table<S, 0>(curve);
                check_quadrature_against_table<S, 1>(curve);
                check_quadrature_against_table<S, 2>(curve);
                check_quadrature_against_table<S, 3>(curve);
            }
        });
    }
}

// The kernels for each instruction set the CPU has (baseline, AVX2, AVX-512) agree: same
// lanes or not, fused multiply-adds or not, each within the rounding bound of the others.
template <class Scheme, int D>
void check_instruction_sets(const std::vector<test::point>& curve) {
    namespace dt = sm::detail;
    const auto local = [&](std::size_t i) { return curve[i]; };
    double base[dt::moment_count(D)] = {};
    double base_magnitude = 0;
    dt::contract_scheme<Scheme, D>(local, curve.size(), base, base_magnitude, dt::isa::baseline);
    double radius = 0;
    for (const auto& p : curve) radius = std::max({radius, std::fabs(p[0]), std::fabs(p[1])});
    for (dt::isa level : {dt::isa::avx2, dt::isa::avx512}) {
        if (level > dt::detected_isa()) continue;
        double wide[dt::moment_count(D)] = {};
        double wide_magnitude = 0;
        dt::contract_scheme<Scheme, D>(local, curve.size(), wide, wide_magnitude, level);
        CHECK(std::fabs(wide_magnitude - base_magnitude) <= 1e-14 * base_magnitude);
        for (int d = 0; d <= D; ++d)
            for (int q = 0; q <= d; ++q) {
                const int mu = dt::moment_index(d - q, q);
                const double scale = (std::fabs(base[0]) + base_magnitude) * std::pow(radius, d);
                CAPTURE(Scheme::name, D, curve.size(), static_cast<int>(level), d - q, q, base[mu], wide[mu]);
                CHECK(std::fabs(wide[mu] - base[mu]) <= 1e-13 * scale);
            }
    }
}

TEST_CASE("moments: the kernels of every instruction set agree") {
    INFO("this CPU's widest: " << static_cast<int>(sm::detail::detected_isa()) << " (0 baseline, 1 AVX2, 2 AVX-512)");
    std::mt19937_64 rng(20261214);
    for (std::size_t n : {1, 2, 3, 5, 7, 31, 255, 256, 257, 1031}) {
        const auto curve = test::translated(test::random_star(rng, n), 0.3, -0.2);
        sm::for_each_scheme([&](auto scheme) {
            using S = decltype(scheme);
            check_instruction_sets<S, 0>(curve);
            check_instruction_sets<S, 2>(curve);
            if constexpr (S::max_degree >= 3) check_instruction_sets<S, 3>(curve);
        });
    }
}

TEST_CASE("moments: no heap allocation for float and double") {
    std::mt19937_64 rng(15);
    const auto p = test::random_star(rng, 40);
    std::vector<vec2> f;
    for (const auto& v : p) f.push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
    double sink = 0;
    const std::size_t before = allocations;
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        sink += (*sm::moments<scheme::max_degree>(tag, p))(0, 0);
        sink += (*sm::moments<2>(tag, f))(0, 0);
    });
    const std::size_t after = allocations;
    CHECK(after == before);
    CHECK(sink > 0);
}

#if SUBMOMENTS_TEST_RATIONAL

namespace {

// Worst errors of one scheme and precision over all trials.
struct worst {
    double area = 0;      // relative, of moments(), area(), mass_properties(), central_moments()
    double centroid = 0;  // (|error| - |round_T(exact) - exact|) / diameter, of centroid(),
                          // mass_properties() and central_moments()
    double central = 0;   // max |error of mu20, mu11, mu02| / max(|mu20|, |mu02|), both functions
    double raw = 0;       // max |error of M_pq| / (|M_00| R^(p+q)), R = |centroid| + diameter
};

// A lower bound of the diameter for long curves (the largest extent along x or y), exact below.
double size_of(const std::vector<test::point>& curve) {
    if (curve.size() <= 1000) return test::diameter(curve);
    double lo[2] = {curve[0][0], curve[0][1]};
    double hi[2] = {lo[0], lo[1]};
    for (const auto& v : curve) {
        for (int i = 0; i < 2; ++i) {
            lo[i] = std::min(lo[i], v[static_cast<std::size_t>(i)]);
            hi[i] = std::max(hi[i], v[static_cast<std::size_t>(i)]);
        }
    }
    return std::max(hi[0] - lo[0], hi[1] - lo[1]);
}

template <class Scheme, class T>
void measure(const std::vector<test::point>& curve, double dx, double dy, worst& w) {
    std::vector<std::array<T, 2>> p(curve.size());
    std::vector<test::qpoint> q(curve.size());
    for (std::size_t i = 0; i < curve.size(); ++i) {
        p[i] = {static_cast<T>(curve[i][0] + dx), static_cast<T>(curve[i][1] + dy)};
        q[i] = {mpq_class(static_cast<double>(p[i][0])), mpq_class(static_cast<double>(p[i][1]))};
    }
    const auto e = sm::moments<2>(Scheme{}, q);
    const auto raw = sm::moments<2>(Scheme{}, p);
    const auto area = sm::area(Scheme{}, p);
    const auto centroid = sm::centroid(Scheme{}, p);
    const auto m = sm::mass_properties(Scheme{}, p);
    const auto c = sm::central_moments<2>(Scheme{}, p);
    REQUIRE(raw);
    REQUIRE(area);
    REQUIRE(centroid);
    REQUIRE(m);
    REQUIRE(c);
    const mpq_class a = (*e)(0, 0);
    const mpq_class exact_center[2] = {(*e)(1, 0) / a, (*e)(0, 1) / a};
    const mpq_class mu[3] = {(*e)(2, 0) - exact_center[0] * (*e)(1, 0), (*e)(1, 1) - exact_center[0] * (*e)(0, 1),
                             (*e)(0, 2) - exact_center[1] * (*e)(0, 1)};
    const double diameter = size_of(curve);

    const auto error = [](T got, const mpq_class& exact) {
        return std::fabs(mpq_class(mpq_class(static_cast<double>(got)) - exact).get_d());
    };
    const double abs_area = std::fabs(a.get_d());
    for (T got : {(*raw)(0, 0), *area, m->mass, c->area}) w.area = std::max(w.area, error(got, a) / abs_area);

    // The centroid may be off by the rounding of the exact centroid to T, plus the bound.
    for (int i = 0; i < 2; ++i) {
        const T rounded = static_cast<T>(exact_center[i].get_d());  // double first: exact enough
        const double own = error(rounded, exact_center[i]);
        const std::size_t k = static_cast<std::size_t>(i);
        for (T got : {(*centroid)[k], m->center[k], c->center[k]}) {
            w.centroid = std::max(w.centroid, std::max(0.0, error(got, exact_center[i]) - own) / diameter);
        }
    }
    const T got[2][3] = {{m->mu20, m->mu11, m->mu02}, {(*c)(2, 0), (*c)(1, 1), (*c)(0, 2)}};
    const double scale = std::max(std::fabs(mu[0].get_d()), std::fabs(mu[2].get_d()));
    for (const auto& g : got)
        for (int i = 0; i < 3; ++i) w.central = std::max(w.central, error(g[i], mu[i]) / scale);

    const double r = std::max(std::fabs(exact_center[0].get_d()), std::fabs(exact_center[1].get_d())) + diameter;
    double power = 1;
    for (int d = 0; d <= 2; ++d, power *= r) {
        for (int j = 0; j <= d; ++j) w.raw = std::max(w.raw, error((*raw)(d - j, j), (*e)(d - j, j)) / (abs_area * power));
    }
}

void print_row(const char* name, const worst& d, const worst& f) {
    std::printf("%-20s %-10.2e%-10.2e%-10.2e%-10.2e %-10.2e%-10.2e%-10.2e%-10.2e\n", name, d.area, d.centroid, d.central,
                d.raw, f.area, f.centroid, f.central, f.raw);
}

}  // namespace

TEST_CASE("moments: double and float match the exact moments on random and far-translated curves") {
    std::printf("Worst errors against the exact moments of the same inputs (random curves):\n"
                "%-20s %-40s %-40s\n%-20s %-10s%-10s%-10s%-10s %-10s%-10s%-10s%-10s\n",
                "", "double, offsets up to 1e8", "float, offsets up to 1e3 diameters", "scheme", "area",
                "centroid", "central", "raw", "area", "centroid", "central", "raw");
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        std::mt19937_64 rng(16);
        std::uniform_real_distribution<double> direction(0, 2 * std::acos(-1.0));
        worst wd;
        worst wf;
        for (std::size_t n : {6u, 23u, 100u}) {
            for (int trial = 0; trial < 2; ++trial) {
                const auto curve = test::random_star(rng, n);
                const double diameter = test::diameter(curve);
                const double angle = direction(rng);
                for (double offset : {0.0, 1e2, 1e4, 1e6, 1e8}) {
                    measure<scheme, double>(curve, offset * std::cos(angle), offset * std::sin(angle), wd);
                }
                for (double offset : {0.0, 10.0, 1e2, 1e3}) {
                    const double r = offset * diameter;
                    measure<scheme, float>(curve, r * std::cos(angle), r * std::sin(angle), wf);
                }
            }
        }
        print_row(std::string(scheme::name).c_str(), wd, wf);
        CHECK(wd.area <= 1e-12);
        CHECK(wd.centroid <= 1e-12);
        CHECK(wd.central <= 1e-12);
        CHECK(wd.raw <= 1e-12);
        CHECK(wf.area <= 1e-4);
        CHECK(wf.centroid <= 1e-4);
        CHECK(wf.central <= 1e-4);
        CHECK(wf.raw <= 1e-4);
    });
}

TEST_CASE("moments: double matches the exact moments for many points far from the origin") {
    std::printf("Many points, double, offset 1e8:\n");
    sm::for_each_scheme([&](auto tag) {
        using scheme = decltype(tag);
        std::mt19937_64 rng(17);
        worst w;
        for (std::size_t n : {4096u}) {
            const auto curve = test::random_star(rng, n);
            measure<scheme, double>(curve, 0.6e8, -0.8e8, w);
        }
        std::printf("%-20s %-10.2e%-10.2e%-10.2e%-10.2e\n", std::string(scheme::name).c_str(), w.area, w.centroid,
                    w.central, w.raw);
        CHECK(w.area <= 1e-12);
        CHECK(w.centroid <= 1e-12);
        CHECK(w.central <= 1e-12);
        CHECK(w.raw <= 1e-12);
    });
}

#endif
