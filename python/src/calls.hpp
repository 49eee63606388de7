// SPDX-License-Identifier: MIT
#pragma once
// The calls, for any coordinate type T: each visits the scheme, calls the library, raises its
// sentence when the status is not ok, and makes the Python value. Included by the units that
// instantiate them (calls_double.cpp, calls_float.cpp, calls_exact.cpp).

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "common.hpp"
#include "results.hpp"

namespace smpy {

template <class T>
nb::object calls<T>::area(const scheme_ref& s, curves c) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        const auto r = sm::area(scheme, c);
        check(r);
        return py_value(*r);
    });
}

template <class T>
nb::object calls<T>::centroid(const scheme_ref& s, curves c) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        const auto r = sm::centroid(scheme, c);
        check(r);
        return nb::make_tuple(py_value((*r)[0]), py_value((*r)[1]));
    });
}

template <class T>
nb::object calls<T>::moments(const scheme_ref& s, curves c, int degree) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        using S = std::decay_t<decltype(scheme)>;
        return with_degree(degree, [&](auto d) -> nb::object {
            constexpr int D = decltype(d)::value;
            if constexpr (!has_table<S, D, T>()) {
                fail_no_exact_table<S>(D);
            } else {
                const auto r = sm::moments<D>(scheme, c);
                check(r);
                T values[moment_count(D)];
                for (int e = 0; e <= D; ++e)
                    for (int q = 0; q <= e; ++q) values[moment_position(e - q, q)] = (*r)(e - q, q);
                py_moments m;
                m.degree = D;
                fill(m.v, values, moment_count(D));
                return nb::cast(std::move(m));
            }
        });
    });
}

template <class T>
nb::object calls<T>::central_moments(const scheme_ref& s, curves c, int degree) {
    if (degree == 0) fail("central_moments needs degree 1, 2 or 3 (the moments about the centroid start at degree 1)");
    return visit(s, [&](const auto& scheme) -> nb::object {
        using S = std::decay_t<decltype(scheme)>;
        return with_degree(degree, [&](auto d) -> nb::object {
            constexpr int D = decltype(d)::value;
            if constexpr (D == 0) {
                fail("central_moments needs degree 1, 2 or 3");
            } else if constexpr (!has_table<S, D, T>()) {
                fail_no_exact_table<S>(D);
            } else {
                const auto r = sm::central_moments<D>(scheme, c);
                check(r);
                T values[3 + moment_count(D)];
                values[0] = r->area;
                values[1] = r->center[0];
                values[2] = r->center[1];
                for (int e = 0; e <= D; ++e)
                    for (int q = 0; q <= e; ++q) values[3 + moment_position(e - q, q)] = (*r)(e - q, q);
                py_central_moments m;
                m.degree = D;
                fill(m.v, values, 3 + moment_count(D));
                return nb::cast(std::move(m));
            }
        });
    });
}

template <class T>
nb::object calls<T>::mass_properties(const scheme_ref& s, curves c, const T& density) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        const auto r = sm::mass_properties(scheme, c, density);
        check(r);
        return nb::cast(mass_record(*r));
    });
}

template <class T>
nb::object calls<T>::extruded_mass_properties(const scheme_ref& s, curves c, const T& z0, const T& z1,
                                              const T& density) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        const auto r = sm::extruded_mass_properties(scheme, c, z0, z1, density);
        check(r);
        T values[25];
        values[0] = r->mass;
        for (int i = 0; i < 3; ++i) {
            values[1 + i] = r->center[i];
            values[13 + i] = r->principal_moments[i];
            for (int j = 0; j < 3; ++j) {
                values[4 + 3 * i + j] = r->inertia[i][j];
                values[16 + 3 * i + j] = r->principal_axes[i][j];
            }
        }
        py_solid_mass_data m;
        fill(m.v, values, 25);
        return nb::cast(std::move(m));
    });
}

template <class T>
nb::object calls<T>::shape_moments(const scheme_ref& s, curves c) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        using S = std::decay_t<decltype(scheme)>;
        if constexpr (!has_table<S, 3, T>()) {
            fail_no_exact_table<S>(3);
        } else {
            const auto r = sm::shape_moments(scheme, c);
            check(r);
            return shape_moments_dict(*r);
        }
    });
}

template <class T>
nb::object calls<T>::hu_moments(const scheme_ref& s, curves c) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        using S = std::decay_t<decltype(scheme)>;
        if constexpr (!has_table<S, 3, T>()) {
            fail_no_exact_table<S>(3);
        } else {
            const auto r = sm::shape_moments(scheme, c);
            check(r);
            return values_array(r->hu.data(), {7}, /*as_double=*/true);
        }
    });
}

template <class T>
nb::object calls<T>::moment_gradient(const scheme_ref& s, curves c, int degree) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        using S = std::decay_t<decltype(scheme)>;
        return with_degree(degree, [&](auto d) -> nb::object {
            constexpr int D = decltype(d)::value;
            if constexpr (!has_table<S, D, T>()) {
                fail_no_exact_table<S>(D);
            } else {
                sm::result<sm::moment_gradients<T, D>> r;
                {
                    nb::gil_scoped_release unlocked;
                    r = sm::moment_gradient<D>(scheme, c);
                }
                check(r);
                constexpr int M = moment_count(D);
                const std::size_t n = r->size();
                std::vector<T> values(n * 2 * M);
                for (std::size_t k = 0; k < n; ++k)
                    for (int e = 0; e <= D; ++e)
                        for (int q = 0; q <= e; ++q) {
                            values[(2 * k) * M + moment_position(e - q, q)] = (*r)[k].x(e - q, q);
                            values[(2 * k + 1) * M + moment_position(e - q, q)] = (*r)[k].y(e - q, q);
                        }
                return values_array(values.data(), {n, 2, static_cast<std::size_t>(M)});
            }
        });
    });
}

template <class T>
nb::object calls<T>::subdivide(const scheme_ref& s, sm::interleaved_view<T> curve, int times) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        std::vector<std::array<T, 2>> finer;
        {
            nb::gil_scoped_release unlocked;
            finer = sm::subdivide(scheme, curve, times);
        }
        if constexpr (std::is_floating_point_v<T>) {
            for (const auto& p : finer)
                if (!std::isfinite(p[0]) || !std::isfinite(p[1])) fail(sm::describe(sm::status::non_finite_input));
        }
        return values_array(finer.empty() ? nullptr : finer[0].data(), {finer.size(), 2});
    });
}

template <class T>
nb::object float_calls<T>::mass_properties_batch(const scheme_ref& s, const T* xy, std::size_t count,
                                                 std::size_t n, curve_list<T> bodies, const T& density) {
    return visit(s, [&](const auto& scheme) -> nb::object {
        const std::size_t size = xy ? count : bodies.size();
        std::vector<sm::result<sm::mass_data<T>>> out(size);
        {
            nb::gil_scoped_release unlocked;
            if (xy)
                sm::mass_properties_batch(scheme, sm::interleaved_bodies(xy, count, n), out.data(), density);
            else
                sm::mass_properties_batch(scheme, bodies, out.data(), density);
        }
        T* table = nullptr;
        nb::object values = new_array<T>({size, 10}, table);
        std::uint8_t* status = nullptr;
        nb::object statuses = new_array<std::uint8_t>({size}, status);
        const T nan = std::numeric_limits<T>::quiet_NaN();
        for (std::size_t i = 0; i < size; ++i) {
            T* row = table + 10 * i;
            status[i] = static_cast<std::uint8_t>(out[i].status());
            if (!out[i]) {
                for (int j = 0; j < 10; ++j) row[j] = nan;
                continue;
            }
            const sm::mass_data<T>& m = *out[i];
            row[0] = m.mass;
            row[1] = m.center[0];
            row[2] = m.center[1];
            row[3] = m.rotational_inertia;
            row[4] = m.mu20;
            row[5] = m.mu11;
            row[6] = m.mu02;
            const auto axes = sm::principal_axes(m);
            row[7] = axes.moments[0];
            row[8] = axes.moments[1];
            row[9] = axes.angle;
        }
        return nb::make_tuple(values, statuses);
    });
}

template <class T>
nb::object float_calls<T>::preserve_moments(const scheme_ref& s, sm::interleaved_view<T> reference,
                                            sm::interleaved_view<T> edited, unsigned keep,
                                            const sm::preserve_options& options) {
    std::vector<std::array<T, 2>> moved(edited.size());
    for (std::size_t i = 0; i < edited.size(); ++i) moved[i] = {edited.x(i), edited.y(i)};
    return visit(s, [&](const auto& scheme) -> nb::object {
        sm::result<std::vector<std::array<T, 2>>> r;
        {
            nb::gil_scoped_release unlocked;
            r = sm::preserve_moments(scheme, reference, moved, static_cast<sm::keep>(keep), options);
        }
        check(r);
        return values_array(r->empty() ? nullptr : (*r)[0].data(), {r->size(), 2});
    });
}

/// Keeps the optimiser from dropping a result it cannot see used.
template <class V>
inline void keep_alive(const V& v) {
    asm volatile("" : : "g"(&v) : "memory");
}

template <class T>
double timing<T>::call(const scheme_ref& s, const char* what, curve_list<T> c, long repeat) {
    const std::string_view name(what);
    return visit(s, [&](const auto& scheme) -> double {
        using clock = std::chrono::steady_clock;
        const auto start = clock::now();
        if (name == "area") {
            for (long i = 0; i < repeat; ++i) keep_alive(sm::area(scheme, c));
        } else if (name == "centroid") {
            for (long i = 0; i < repeat; ++i) keep_alive(sm::centroid(scheme, c));
        } else if (name == "mass_properties") {
            for (long i = 0; i < repeat; ++i) keep_alive(sm::mass_properties(scheme, c));
        } else if (name == "shape_moments") {
            for (long i = 0; i < repeat; ++i) keep_alive(sm::shape_moments(scheme, c));
        } else if (name == "moments") {
            for (long i = 0; i < repeat; ++i) keep_alive(sm::moments<2>(scheme, c));
        } else {
            fail("unknown call to time: " + std::string(name));
        }
        return std::chrono::duration<double>(clock::now() - start).count() / static_cast<double>(repeat);
    });
}

template <class T>
double timing<T>::batch(const scheme_ref& s, const T* xy, std::size_t count, std::size_t n, long repeat) {
    return visit(s, [&](const auto& scheme) -> double {
        std::vector<sm::result<sm::mass_data<T>>> out(count);
        using clock = std::chrono::steady_clock;
        const auto start = clock::now();
        for (long i = 0; i < repeat; ++i) {
            sm::mass_properties_batch(scheme, sm::interleaved_bodies(xy, count, n), out.data());
            keep_alive(out[0]);
        }
        return std::chrono::duration<double>(clock::now() - start).count() / static_cast<double>(repeat);
    });
}

}  // namespace smpy
