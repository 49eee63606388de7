// SPDX-License-Identifier: MIT
#pragma once
// What the module's units share: the error that becomes submoments.Error, the scheme a call
// names, the curves it reads (views of the caller's arrays), and the calls for each coordinate
// type (calls.hpp), each compiled in its own unit.

#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <submoments/submoments.hpp>

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#ifdef SUBMOMENTS_PYTHON_EXACT
#include <submoments/custom.hpp>
#include <submoments/rational.hpp>
#endif

namespace smpy {

namespace nb = nanobind;
namespace sm = submoments;

/// Thrown by the calls; the module turns it into submoments.Error (a ValueError) whose text is
/// what() (the library's sentence, or the module's own for Python-side problems).
struct error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(std::string_view sentence) { throw error(std::string(sentence)); }

/// The sentence of a failed result; for a scheme solved below the degree asked for, with how to
/// solve it further.
template <class R>
void check(const R& r) {
    if (r) return;
    if (r.status() == sm::status::no_table)
        fail(std::string(r.message()) +
             ": solve the scheme to a higher degree, e.g. Scheme(mask=..., degree=3) or Scheme.family(..., degree=3)");
    fail(r.message());
}

/// The number of built-in schemes and their names, in the library's order.
inline constexpr int builtin_count = sm::builtin_scheme_count;
const char* builtin_name(int index);

/// A scheme as the calls take it: a built-in one by its index in for_each_scheme's order, or
/// one solved at run time.
struct scheme_ref {
    int builtin = -1;  ///< 0 .. builtin_count - 1, or -1 for `custom`
#ifdef SUBMOMENTS_PYTHON_EXACT
    std::shared_ptr<const sm::custom_scheme> custom;
#endif
};

/// Calls `f(scheme)` with the scheme value of `s`; every branch returns the same type.
template <class F>
decltype(auto) visit(const scheme_ref& s, F&& f) {
    switch (s.builtin) {
        case 0: return f(sm::linear);
        case 1: return f(sm::chaikin);
        case 2: return f(sm::cubic_bspline);
        case 3: return f(sm::dual_three_point);
        case 4: return f(sm::four_point);
        case 5: return f(sm::dual_c2_four_point);
        case 6: return f(sm::six_point);
        default: break;
    }
#ifdef SUBMOMENTS_PYTHON_EXACT
    if (s.custom) return f(*s.custom);
#endif
    fail("the scheme holds no scheme");
}

#ifdef SUBMOMENTS_PYTHON_EXACT
template <class S>
inline constexpr bool is_custom = std::is_same_v<S, sm::custom_scheme>;
using exact_t = mpq_class;
#else
template <class S>
inline constexpr bool is_custom = false;
#endif

/// Whether a built-in scheme has tables of degree D for coordinates T (a run-time scheme says
/// so itself, with the status no_table).
template <class S, int D, class T>
constexpr bool has_table() {
    if constexpr (is_custom<S>) {
        return true;
    } else if constexpr (std::is_floating_point_v<T>) {
        return D <= S::max_degree;
    } else {
        return D <= S::exact_max_degree;
    }
}

template <class S>
[[noreturn]] void fail_no_exact_table(int degree) {
    if constexpr (is_custom<S>) {
        fail("no table");
    } else {
        fail("the scheme " + std::string(S::name) + " has no exact table of degree " + std::to_string(degree) +
             " (its exact tables stop at degree " + std::to_string(S::exact_max_degree) + "): use exact=False");
    }
}

/// Calls `f(std::integral_constant<int, D>{})` for the run-time degree d, 0 .. 3.
template <class F>
decltype(auto) with_degree(int d, F&& f) {
    switch (d) {
        case 0: return f(std::integral_constant<int, 0>{});
        case 1: return f(std::integral_constant<int, 1>{});
        case 2: return f(std::integral_constant<int, 2>{});
        case 3: return f(std::integral_constant<int, 3>{});
        default: break;
    }
    fail("degree must be 0, 1, 2 or 3, not " + std::to_string(d));
}

/// The curves of one region (or the bodies of a list for a batch), as a contiguous range of
/// point ranges for the library: views of the caller's memory, nothing copied.
template <class T>
struct curve_list {
    const sm::interleaved_view<T>* curves = nullptr;
    std::size_t count = 0;
    const sm::interleaved_view<T>* data() const { return curves; }
    std::size_t size() const { return count; }
    std::size_t total_points() const {
        std::size_t n = 0;
        for (std::size_t i = 0; i < count; ++i) n += curves[i].size();
        return n;
    }
};

/// A Python value of a result: a float, or a fractions.Fraction for the exact path.
inline nb::object py_value(double v) { return nb::steal(PyFloat_FromDouble(v)); }
inline nb::object py_value(float v) { return nb::steal(PyFloat_FromDouble(static_cast<double>(v))); }
#ifdef SUBMOMENTS_PYTHON_EXACT
nb::object py_value(const mpq_class& v);
/// A Python int from a GMP integer, and back.
nb::object py_int(const mpz_class& v);
mpz_class mpz_of(nb::handle python_int);
#endif

/// Per call in seconds, for the speed script: what the library's own call takes in a loop.
template <class T>
struct timing {
    static double call(const scheme_ref& s, const char* what, curve_list<T> curves, long repeat);
    static double batch(const scheme_ref& s, const T* xy, std::size_t count, std::size_t n, long repeat);
};

/// The calls for coordinates of type T (double, float, mpq_class), defined in calls.hpp and
/// compiled in calls_double.cpp, calls_float.cpp and calls_exact.cpp.
template <class T>
struct calls {
    using curves = curve_list<T>;
    using value_type = T;
    static nb::object area(const scheme_ref& s, curves c);
    static nb::object centroid(const scheme_ref& s, curves c);
    static nb::object moments(const scheme_ref& s, curves c, int degree);
    static nb::object central_moments(const scheme_ref& s, curves c, int degree);
    static nb::object mass_properties(const scheme_ref& s, curves c, const T& density);
    static nb::object extruded_mass_properties(const scheme_ref& s, curves c, const T& z0, const T& z1,
                                               const T& density);
    static nb::object shape_moments(const scheme_ref& s, curves c);
    static nb::object hu_moments(const scheme_ref& s, curves c);
    static nb::object moment_gradient(const scheme_ref& s, curves c, int degree);
    /// One curve, `times` steps: an array of the finer control points.
    static nb::object subdivide(const scheme_ref& s, sm::interleaved_view<T> curve, int times);
};

/// The calls of floating-point coordinates only.
template <class T>
struct float_calls {
    /// (table of shape (count, 10), statuses of shape (count,)); every row's status in
    /// statuses, the failed rows NaN.
    static nb::object mass_properties_batch(const scheme_ref& s, const T* xy, std::size_t count, std::size_t n,
                                            curve_list<T> bodies, const T& density);
    static nb::object preserve_moments(const scheme_ref& s, sm::interleaved_view<T> reference,
                                       sm::interleaved_view<T> edited, unsigned keep,
                                       const sm::preserve_options& options);
};

}  // namespace smpy
