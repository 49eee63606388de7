// SPDX-License-Identifier: MIT
#pragma once
// What the command reports for one scheme, built in or solved at run time: the library's raw
// and central moments at the degree asked for, kept both as exact text (in --exact mode) and
// as doubles, of the region bounded by one or several curves together.

#include "common/number.hpp"

#include <submoments/custom.hpp>
#include <submoments/rational.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace submoments_cli {

/// One reported value: `value` always, `exact` (e.g. "-21/110") in exact mode only.
struct quantity {
    double value = 0;
    std::string exact;
};

/// A moment under its OpenCV name: "m20" for the raw M_{2,0}, "mu20" for the central one.
struct named_quantity {
    std::string name;
    quantity value;
};

/// The prism region × [z0, z1] (--extrude), unit density: what 3D engines take.
struct extrusion_report {
    quantity mass;
    std::array<quantity, 3> center;
    std::array<std::array<quantity, 3>, 3> inertia;  ///< about the center, products negated
    std::array<quantity, 3> principal_moments;        ///< the largest first
};

/// OpenCV's normalised central moments and Hu's invariants (--degree 3 and up).
struct shape_report {
    std::vector<named_quantity> normalized;  ///< nu20, nu11, nu02, nu30, nu21, nu12, nu03
    std::array<quantity, 7> hu;
};

struct scheme_report {
    std::string scheme;                 ///< command-line name, or the --name of a mask
    std::string tension;                ///< "" when the scheme has none
    std::vector<std::string> mask;      ///< the weights of a --mask scheme, exact; else empty
    int support = 0;
    std::size_t n = 0;                  ///< control points, of all curves together
    std::size_t curves = 1;             ///< the curves that bound the region together
    bool exact = false;
    int degree = 0;                     ///< the moments have p + q <= degree
    bool overflow = false;              ///< a double result overflowed: nothing below is valid
    quantity area;                      ///< M_{0,0}, signed: negative for a clockwise curve
    bool has_centroid = false;          ///< false when the area is zero
    std::array<quantity, 2> centroid;
    std::vector<named_quantity> raw;      ///< m00, m10, m01, m20, ...: about the origin
    std::vector<named_quantity> central;  ///< mu20, mu11, mu02, ... (p + q >= 2); values
                                          ///< only when has_centroid
    bool has_shape = false;               ///< degree >= 3 and has_centroid
    shape_report shape;
    bool extruded = false;                ///< --extrude was given
    bool has_extrusion = false;           ///< and the region has area
    extrusion_report extrusion;
};

/// Closed curves, each its control points: the region they bound together, each counted with
/// its orientation, so that a clockwise curve inside a counter-clockwise one is a hole.
template <class T>
using curve_list = std::vector<std::vector<std::array<T, 2>>>;

/// All the control points of `curves`.
template <class T>
std::size_t point_count(const curve_list<T>& curves) {
    std::size_t n = 0;
    for (const auto& c : curves) n += c.size();
    return n;
}

/// The extent [z0, z1] of --extrude, in the points' arithmetic.
template <class T>
struct extent {
    T z0;
    T z1;
};

/// A scheme solved when the command runs (--tension, --mask), with the labels it gets.
struct run_time_scheme {
    submoments::custom_scheme scheme;  ///< solved at least to degree 1, for the centroid
    std::string tension;               ///< of a family, exact ("1/10"); "" for a mask
    std::vector<std::string> mask;     ///< of a --mask scheme, exact; empty for a family
};

/// The largest degree run-time schemes are solved to.
inline constexpr int run_time_max_degree = submoments::detail::runtime_max_degree;

inline quantity make_quantity(double v) { return {v, {}}; }
inline quantity make_quantity(const mpq_class& v) { return {to_double(v), v.get_str()}; }

namespace detail {

inline std::string moment_name(const char* prefix, int p, int q) {
    return prefix + std::to_string(p) + std::to_string(q);
}

// The centroid is reported at every degree, so the central moments go at least to 1.
constexpr int central_degree(int degree) { return degree > 1 ? degree : 1; }

// `r` with its labels, filled with the moments through degree D; `raw` and `central` are the
// library's results for the same curves.
template <int D, class Raw, class Central>
scheme_report filled(scheme_report r, const Raw& raw, const Central& central) {
    r.degree = D;
    // The points are non-empty and finite, and the tables reach D, so what remains to go
    // wrong is overflow.
    if (!raw || !(central || central.status() == submoments::status::zero_area)) {
        r.overflow = true;
        return r;
    }

    for (int d = 0; d <= D; ++d)
        for (int q = 0; q <= d; ++q)
            r.raw.push_back({moment_name("m", d - q, q), make_quantity((*raw)(d - q, q))});
    r.area = make_quantity((*raw)(0, 0));
    r.has_centroid = static_cast<bool>(central);
    if (r.has_centroid)
        r.centroid = {make_quantity(central->center[0]), make_quantity(central->center[1])};
    for (int d = 2; d <= D; ++d)
        for (int q = 0; q <= d; ++q)
            r.central.push_back({moment_name("mu", d - q, q),
                                 r.has_centroid ? make_quantity((*central)(d - q, q)) : quantity{}});
    return r;
}

// Adds the descriptors of a shape_moments result (nothing when there is no area).
template <class Shape>
void add_shape(scheme_report& r, const Shape& s) {
    if (!s) return;
    r.has_shape = true;
    const auto& v = *s;
    const std::pair<const char*, decltype(v.nu20)> nu[] = {{"nu20", v.nu20}, {"nu11", v.nu11}, {"nu02", v.nu02},
                                                           {"nu30", v.nu30}, {"nu21", v.nu21}, {"nu12", v.nu12},
                                                           {"nu03", v.nu03}};
    for (const auto& [name, value] : nu) r.shape.normalized.push_back({name, make_quantity(value)});
    for (std::size_t i = 0; i < 7; ++i) r.shape.hu[i] = make_quantity(v.hu[i]);
}

// Adds an extruded_mass_properties result: overflow when it could not be evaluated, nothing
// more when the region has no area.
template <class Extruded>
void add_extrusion(scheme_report& r, const Extruded& e) {
    r.extruded = true;
    if (!e) {
        if (e.status() != submoments::status::zero_area) r.overflow = true;
        return;
    }
    r.has_extrusion = true;
    r.extrusion.mass = make_quantity(e->mass);
    for (std::size_t i = 0; i < 3; ++i) {
        r.extrusion.center[i] = make_quantity(e->center[i]);
        r.extrusion.principal_moments[i] = make_quantity(e->principal_moments[i]);
        for (std::size_t j = 0; j < 3; ++j) r.extrusion.inertia[i][j] = make_quantity(e->inertia[i][j]);
    }
}

template <class T>
scheme_report labels(std::string scheme, std::string tension, int support, const curve_list<T>& curves) {
    scheme_report r;
    r.scheme = std::move(scheme);
    r.tension = std::move(tension);
    r.support = support;
    r.n = point_count(curves);
    r.curves = curves.size();
    r.exact = !std::is_floating_point_v<T>;
    return r;
}

// The library sums the moments of a range of curves with their winding (one curve gives what
// the curve alone gives).
template <class Scheme, int D, class T>
scheme_report analyse_at(const curve_list<T>& curves, const extent<T>* extrude) {
    scheme_report r = filled<D>(labels<T>(std::string(Scheme::name), std::string(Scheme::tension),
                                          Scheme::support, curves),
                                submoments::moments<D>(Scheme{}, curves),
                                submoments::central_moments<central_degree(D)>(Scheme{}, curves));
    if constexpr (D >= 3) add_shape(r, submoments::shape_moments(Scheme{}, curves));
    if (extrude) add_extrusion(r, submoments::extruded_mass_properties(Scheme{}, curves, extrude->z0, extrude->z1));
    return r;
}

template <int D, class T>
scheme_report analyse_run_time_at(const run_time_scheme& s, const curve_list<T>& curves, const extent<T>* extrude) {
    scheme_report r = labels<T>(s.scheme.name(), s.tension, s.scheme.support(), curves);
    r.mask = s.mask;
    r = filled<D>(std::move(r), submoments::moments<D>(s.scheme, curves),
                  submoments::central_moments<central_degree(D)>(s.scheme, curves));
    if constexpr (D >= 3) add_shape(r, submoments::shape_moments(s.scheme, curves));
    if (extrude) add_extrusion(r, submoments::extruded_mass_properties(s.scheme, curves, extrude->z0, extrude->z1));
    return r;
}

}  // namespace detail

/// Moments with p + q <= degree (0 <= degree <= Scheme::max_degree, or exact_max_degree for
/// mpq_class) of the region bounded by
/// the `Scheme` curves on the control points `curves` together (at least one curve, none
/// empty, all finite), T = double or mpq_class; at degree 3 also OpenCV's descriptors, and
/// with `extrude` the prism's mass properties. Only what is asked for is evaluated, so a
/// moment of a higher degree cannot overflow and spoil the others.
template <class Scheme, class T, int D = 0>
scheme_report analyse(const curve_list<T>& curves, int degree, const extent<T>* extrude = nullptr) {
    if constexpr (D < submoments::detail::max_degree_for<Scheme, T>) {
        if (degree > D) return analyse<Scheme, T, D + 1>(curves, degree, extrude);
    }
    return detail::analyse_at<Scheme, D>(curves, extrude);
}

/// The same for a scheme solved at run time, to at least max(degree, 1) (degree <= 3).
template <class T, int D = 0>
scheme_report analyse(const run_time_scheme& s, const curve_list<T>& curves, int degree,
                      const extent<T>* extrude = nullptr) {
    if constexpr (D < run_time_max_degree) {
        if (degree > D) return analyse<T, D + 1>(s, curves, degree, extrude);
    }
    return detail::analyse_run_time_at<D>(s, curves, extrude);
}

}  // namespace submoments_cli
