// SPDX-License-Identifier: MIT
// Fuzz target: the library's entry points on any coordinates. The first byte picks the scheme,
// the point type (float or double) and the call; the rest are the coordinates' bytes, so every
// double or float is reachable: subnormals, ±0, NaN, infinities, 1e300. Invariants (abort on
// failure): no crash or undefined behaviour; a result that is ok is finite; mass, area of the
// descriptors and extruded mass are never negative; the design functions' points are finite when
// ok; for double points of moderate size, the area is within its rounding bound of the exact area
// of the same points.
#include <submoments/design.hpp>
#include <submoments/rational.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace {

void require(bool ok) {
    if (!ok) std::abort();
}

template <class T>
bool finite(const T& v) {
    return std::isfinite(static_cast<double>(v));
}

/// A generous bound on the rounding error of the double area: (terms + 8) eps times the sum of
/// |c| |x| |y| over facets and terms, with coordinates bounded by twice their largest magnitude
/// (the library works about a reference point among them).
template <class Scheme>
double area_error_bound(const std::vector<std::array<double, 2>>& p) {
    double largest_x = 0;
    double largest_y = 0;
    for (const auto& v : p) {
        largest_x = std::fmax(largest_x, std::fabs(v[0]));
        largest_y = std::fmax(largest_y, std::fabs(v[1]));
    }
    double coefficients = 0;
    for (std::size_t t = Scheme::term_begin[0]; t < Scheme::term_begin[1]; ++t) coefficients += std::fabs(Scheme::term_coefficients[t]);
    const double terms = Scheme::term_begin[1] - Scheme::term_begin[0];
    return (terms + 8) * std::numeric_limits<double>::epsilon() * static_cast<double>(p.size()) * coefficients * 4 *
           largest_x * largest_y;
}

template <class Scheme, class T>
void exercise(const std::vector<std::array<T, 2>>& p, int call) {
    constexpr int D = Scheme::max_degree;
    switch (call) {
        case 0: {
            const auto m = submoments::moments<D>(Scheme{}, p);
            if (m)
                for (int d = 0; d <= D; ++d)
                    for (int q = 0; q <= d; ++q) require(finite((*m)(d - q, q)));
            if (m && std::is_same_v<T, double> && p.size() <= 24) {
                bool moderate = true;
                for (const auto& v : p)
                    for (T c : v) moderate = moderate && (c == 0 || (std::fabs(c) > 1e-100 && std::fabs(c) < 1e100));
                if (moderate) {
                    std::vector<std::array<mpq_class, 2>> exact;
                    for (const auto& v : p) exact.push_back({mpq_class(static_cast<double>(v[0])), mpq_class(static_cast<double>(v[1]))});
                    const auto a = submoments::area(Scheme{}, exact);
                    require(static_cast<bool>(a));
                    std::vector<std::array<double, 2>> q;
                    for (const auto& v : p) q.push_back({static_cast<double>(v[0]), static_cast<double>(v[1])});
                    require(std::fabs(static_cast<double>((*m)(0, 0)) - a->get_d()) <= area_error_bound<Scheme>(q));
                }
            }
            break;
        }
        case 1: {
            const auto r = submoments::mass_properties(Scheme{}, p);
            if (r) {
                require(finite(r->mass) && r->mass >= 0 && finite(r->center[0]) && finite(r->center[1]));
                require(finite(r->rotational_inertia) && finite(submoments::principal_axes(*r).angle));
            }
            break;
        }
        case 2: {
            if constexpr (D >= 3) {
                const auto s = submoments::shape_moments(Scheme{}, p);
                if (s) {
                    require(finite(s->m00) && s->m00 >= 0);
                    for (const auto& h : s->hu) require(finite(h));
                }
            }
            const auto e = submoments::extruded_mass_properties(Scheme{}, p, T(-1), T(2));
            if (e) {
                require(finite(e->mass) && e->mass >= 0);
                for (const auto& row : e->inertia)
                    for (const auto& v : row) require(finite(v));
            }
            break;
        }
        case 3: {
            const auto g = submoments::moment_gradient<2>(Scheme{}, p);
            if (g) {
                require(g->size() == p.size());
                for (const auto& k : *g)
                    for (int mu = 0; mu < 6; ++mu) require(finite(k.dx[mu]) && finite(k.dy[mu]));
            }
            break;
        }
        case 4: {
            const auto require_finite_points = [&](const auto& r) {
                if (!r) return;
                require(r->size() == p.size());
                for (const auto& v : *r) require(finite(v[0]) && finite(v[1]));
            };
            require_finite_points(submoments::translated_to_centroid(Scheme{}, p, {T(1), T(-2)}));
            require_finite_points(submoments::scaled_to_area(Scheme{}, p, T(2)));
            require_finite_points(submoments::shaped_to_second_moments(Scheme{}, p, {T(2), T(0.5), T(1)}));
            break;
        }
        default: {
            if (p.size() < 4 || p.size() > 64) break;
            auto edited = p;
            edited[0][0] = static_cast<T>(edited[0][0] * T(1.01) + T(0.01));
            submoments::preserve_options o;
            o.pinned = {0};
            o.max_iterations = 8;
            const auto r = submoments::preserve_moments(Scheme{}, p, edited, submoments::keep::area | submoments::keep::centroid, o);
            if (r) {
                require(r->size() == p.size());
                for (const auto& v : *r) require(finite(v[0]) && finite(v[1]));
            }
            break;
        }
    }
    // Subdivision of a small curve: finite in, no crash out.
    if (p.size() <= 16) (void)submoments::subdivide(Scheme{}, p);
}

template <class T>
void run(int scheme, int call, const std::uint8_t* data, std::size_t size) {
    std::vector<std::array<T, 2>> p(size / (2 * sizeof(T)));
    if (!p.empty()) std::memcpy(p.data(), data, p.size() * 2 * sizeof(T));
    int i = 0;
    submoments::for_each_scheme([&](auto tag) {
        if (i++ == scheme) exercise<decltype(tag)>(p, call);
    });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const int selector = data[0];
    const int scheme = selector % submoments::builtin_scheme_count;
    constexpr int calls = 6;
    const int call = (selector / submoments::builtin_scheme_count) % calls;
    const bool single = (selector / (calls * submoments::builtin_scheme_count)) % 2 == 1;
    if (single) {
        run<float>(scheme, call, data + 1, size - 1);
    } else {
        run<double>(scheme, call, data + 1, size - 1);
    }
    return 0;
}
