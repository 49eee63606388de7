// SPDX-License-Identifier: MIT
// submoments._core: the Python module. It reads the scheme and the points of a call (float64
// and float32 (n, 2) C-contiguous arrays directly, anything else through submoments._points),
// hands them to the calls of calls.hpp, and defines the classes of the results and Scheme.
// submoments/__init__.py re-exports what is public.

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"
#include "docs.hpp"
#include "results.hpp"

namespace smpy {
namespace {

using namespace nb::literals;

const char* const no_exact_sentence =
    "this submoments was built without GMP (gmpxx), so it has no exact=True and no schemes solved at run "
    "time (Scheme(mask=...), Scheme.family): install GMP's C++ headers (Debian: libgmp-dev) and reinstall";

// ---------------------------------------------------------------------------------------------
// Schemes

/// submoments.Scheme: a built-in scheme, or one solved at run time.
struct py_scheme : scheme_ref {
    std::string family;               ///< the family's name for Scheme.family, else ""
    nb::object tension = nb::none();  ///< Fraction or None
};

const scheme_ref& builtin_ref(int index) {
    static scheme_ref refs[builtin_count];
    static bool filled = false;
    if (!filled) {
        for (int i = 0; i < builtin_count; ++i) refs[i].builtin = i;
        filled = true;
    }
    return refs[index];
}

std::string builtin_names() {
    std::string names;
    for (int i = 0; i < builtin_count; ++i) names += std::string(i ? ", " : "") + builtin_name(i);
    return names;
}

std::string name_of_type(nb::handle h) { return nb::type_name(h.type()).c_str(); }

int builtin_index(nb::handle name) {
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(name.ptr(), &size);
    if (!text) throw nb::python_error();
    for (int i = 0; i < builtin_count; ++i) {
        const char* known = builtin_name(i);
        if (std::strlen(known) == static_cast<std::size_t>(size) && std::memcmp(known, text, size) == 0) return i;
    }
    fail("unknown scheme \"" + std::string(text, size) + "\" (the schemes are " + builtin_names() +
         "; others through submoments.Scheme.family or submoments.Scheme(mask=...))");
}

const scheme_ref& scheme_of(nb::handle h) {
    if (PyUnicode_Check(h.ptr())) return builtin_ref(builtin_index(h));
    py_scheme* s = nullptr;
    if (nb::try_cast<py_scheme*>(h, s, false) && s) return *s;
    fail("the scheme must be a name such as \"four-point\" (submoments.schemes() lists them) or a "
         "submoments.Scheme, not " +
         name_of_type(h));
}

// ---------------------------------------------------------------------------------------------
// Points

using array_d = nb::ndarray<const double, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;
using array_f = nb::ndarray<const float, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;
using bodies_d = nb::ndarray<const double, nb::shape<-1, -1, 2>, nb::c_contig, nb::device::cpu>;
using bodies_f = nb::ndarray<const float, nb::shape<-1, -1, 2>, nb::c_contig, nb::device::cpu>;

/// A C-contiguous float64 or float32 array of `rank` dimensions, the last of size 2, read where
/// it is: through the buffer protocol (numpy, about a third of the cost of the DLPack import),
/// else through nanobind's ndarray caster (objects that only export DLPack). Nothing copied.
struct held_array {
    Py_buffer buffer{};
    bool buffered = false;
    nb::ndarray<nb::c_contig, nb::device::cpu> dlpack;  ///< what the caster holds, when used
    char code = 0;                                      ///< 'd' float64, 'f' float32, 0 none
    const void* data = nullptr;
    std::size_t shape[3] = {0, 0, 0};

    held_array() = default;
    held_array(const held_array&) = delete;
    held_array& operator=(const held_array&) = delete;
    ~held_array() {
        if (buffered) PyBuffer_Release(&buffer);
    }

    template <class T>
    const T* as() const {
        return static_cast<const T*>(data);
    }

    bool read(nb::handle h, int rank) {
        if (PyObject_CheckBuffer(h.ptr()) &&
            PyObject_GetBuffer(h.ptr(), &buffer, PyBUF_ND | PyBUF_FORMAT | PyBUF_C_CONTIGUOUS) == 0) {
            buffered = true;
            const char* f = buffer.format ? buffer.format : "B";
            if (*f == '@' || *f == '=') ++f;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
            if (*f == '<') ++f;
#endif
            const bool f64 = f[0] == 'd' && f[1] == 0 && buffer.itemsize == 8;
            const bool f32 = f[0] == 'f' && f[1] == 0 && buffer.itemsize == 4;
            if ((f64 || f32) && buffer.ndim == rank && buffer.shape[rank - 1] == 2) {
                code = f64 ? 'd' : 'f';
                data = buffer.buf;
                for (int i = 0; i < rank; ++i) shape[i] = static_cast<std::size_t>(buffer.shape[i]);
                return true;
            }
            PyBuffer_Release(&buffer);
            buffered = false;
            return false;
        }
        PyErr_Clear();
        if (PyObject_CheckBuffer(h.ptr())) return false;  // a buffer, but not one of ours
        return rank == 2 ? from_dlpack<array_d, array_f>(h, rank) : from_dlpack<bodies_d, bodies_f>(h, rank);
    }

private:
    template <class D, class F>
    bool from_dlpack(nb::handle h, int rank) {
        D d;
        if (nb::try_cast(h, d, false)) return take(d, 'd', rank);
        F f;
        if (nb::try_cast(h, f, false)) return take(f, 'f', rank);
        return false;
    }
    template <class A>
    bool take(A& a, char c, int rank) {
        code = c;
        data = a.data();
        for (int i = 0; i < rank; ++i) shape[i] = a.shape(i);
        dlpack = nb::ndarray<nb::c_contig, nb::device::cpu>(a);
        return true;
    }
};

enum class kind { f64, f32, exact };

/// A function of submoments._points (the module imported when first needed, and kept).
nb::object helper(const char* name) {
    static nb::object* module = nullptr;
    if (!module) module = new nb::object(nb::module_::import_("submoments._points"));
    return module->attr(name);
}

/// Calls f(item) for every item of the iterable h; an object that is not iterable is an error
/// that says what it should be.
template <class F>
void for_each_item(nb::handle h, const char* what, F&& f) {
    nb::object it = nb::steal(PyObject_GetIter(h.ptr()));
    if (!it.is_valid()) {
        PyErr_Clear();
        fail(std::string(what) + ", not " + name_of_type(h));
    }
    while (true) {
        nb::object item = nb::steal(PyIter_Next(it.ptr()));
        if (!item.is_valid()) {
            if (PyErr_Occurred()) throw nb::python_error();
            return;
        }
        f(nb::handle(item));
    }
}

/// The points of one call: views of the caller's arrays (or of arrays the conversion made,
/// kept in `keep`), or exact values.
struct points_in {
    kind k = kind::f64;
    bool several = false;  ///< a list of curves, rather than one curve
    held_array held;       ///< the one array read where it is
    std::vector<std::unique_ptr<held_array>> converted;
    nb::object keep;
    sm::interleaved_view<double> one_d{nullptr, 0};
    sm::interleaved_view<float> one_f{nullptr, 0};
    std::vector<sm::interleaved_view<double>> many_d;
    std::vector<sm::interleaved_view<float>> many_f;
#ifdef SUBMOMENTS_PYTHON_EXACT
    std::vector<std::vector<exact_t>> values_q;
    std::vector<sm::interleaved_view<exact_t>> many_q;
#endif

    curve_list<double> doubles() const {
        if (many_d.empty()) return {&one_d, 1};
        return {many_d.data(), many_d.size()};
    }
    curve_list<float> floats() const {
        if (many_f.empty()) return {&one_f, 1};
        return {many_f.data(), many_f.size()};
    }
#ifdef SUBMOMENTS_PYTHON_EXACT
    curve_list<exact_t> exacts() const { return {many_q.data(), many_q.size()}; }
#endif
    std::size_t curve_count() const {
        switch (k) {
            case kind::f64: return doubles().size();
            case kind::f32: return floats().size();
            default: break;
        }
#ifdef SUBMOMENTS_PYTHON_EXACT
        return many_q.size();
#else
        return 0;
#endif
    }
};

#ifdef SUBMOMENTS_PYTHON_EXACT
/// An mpq_class from a (numerator, denominator) pair of Python ints.
exact_t exact_of(nb::handle num, nb::handle den) {
    exact_t q(mpz_of(num), mpz_of(den));
    q.canonicalize();
    return q;
}
/// A number read exactly (int, Fraction, decimal string, ...) through submoments._points.
exact_t exact_scalar(nb::handle value, const char* what) {
    nb::object pair = helper("exact_pair")(value, what);
    return exact_of(nb::handle(PyTuple_GET_ITEM(pair.ptr(), 0)), nb::handle(PyTuple_GET_ITEM(pair.ptr(), 1)));
}
#endif

void require_exact_support() {
#ifndef SUBMOMENTS_PYTHON_EXACT
    fail(no_exact_sentence);
#endif
}

/// Reads `points`: float64 and float32 (n, 2) C-contiguous arrays as they are; everything else
/// through submoments._points.curves, which converts once and raises the shape and type errors.
void read_points(nb::handle h, bool exact, points_in& p) {
    if (!exact) {
        if (p.held.read(h, 2)) {
            if (p.held.code == 'd') {
                p.k = kind::f64;
                p.one_d = sm::interleaved(p.held.as<double>(), p.held.shape[0]);
            } else {
                p.k = kind::f32;
                p.one_f = sm::interleaved(p.held.as<float>(), p.held.shape[0]);
            }
            return;
        }
    } else {
        require_exact_support();
    }
    nb::object r = helper("curves")(h, exact);
    // (code, several, curves): code "d", "f" or "q"; curves a list of arrays, or for "q" of flat
    // lists of ints (numerator, denominator for x0, y0, x1, ...).
    const char code = PyUnicode_AsUTF8(PyTuple_GET_ITEM(r.ptr(), 0))[0];
    p.several = PyObject_IsTrue(PyTuple_GET_ITEM(r.ptr(), 1)) == 1;
    nb::handle curves(PyTuple_GET_ITEM(r.ptr(), 2));
    const Py_ssize_t count = PyList_GET_SIZE(curves.ptr());
    p.keep = r;
    if (code == 'd' || code == 'f') {
        p.k = code == 'd' ? kind::f64 : kind::f32;
        for (Py_ssize_t i = 0; i < count; ++i) {
            auto a = std::make_unique<held_array>();
            if (!a->read(nb::handle(PyList_GET_ITEM(curves.ptr(), i)), 2) || a->code != code)
                fail("internal: a converted curve is not a C-contiguous array of the expected dtype");
            if (code == 'd')
                p.many_d.push_back(sm::interleaved(a->as<double>(), a->shape[0]));
            else
                p.many_f.push_back(sm::interleaved(a->as<float>(), a->shape[0]));
            p.converted.push_back(std::move(a));
        }
        if (p.many_d.empty()) p.one_d = sm::interleaved(static_cast<const double*>(nullptr), 0);
        if (p.many_f.empty()) p.one_f = sm::interleaved(static_cast<const float*>(nullptr), 0);
    } else {
#ifdef SUBMOMENTS_PYTHON_EXACT
        p.k = kind::exact;
        p.values_q.resize(count);
        for (Py_ssize_t i = 0; i < count; ++i) {
            nb::handle flat(PyList_GET_ITEM(curves.ptr(), i));
            const Py_ssize_t size = PyList_GET_SIZE(flat.ptr());
            auto& values = p.values_q[i];
            values.reserve(size / 2);
            for (Py_ssize_t j = 0; j + 1 < size; j += 2)
                values.push_back(exact_of(nb::handle(PyList_GET_ITEM(flat.ptr(), j)),
                                          nb::handle(PyList_GET_ITEM(flat.ptr(), j + 1))));
        }
        for (const auto& values : p.values_q) p.many_q.push_back(sm::interleaved(values.data(), values.size() / 2));
#endif
    }
}

/// A real number argument (density, z0, z1) of the floating-point path.
double real_of(nb::handle h, const char* what) {
    if (PyFloat_CheckExact(h.ptr())) return PyFloat_AS_DOUBLE(h.ptr());
    if (PyUnicode_Check(h.ptr()) || PyBytes_Check(h.ptr()))
        fail(std::string(what) + " must be a number, not a string (strings are read with exact=True)");
    const double v = PyFloat_AsDouble(h.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        fail(std::string(what) + " must be a real number, not " + name_of_type(h));
    }
    return v;
}

// ---------------------------------------------------------------------------------------------
// The calls

template <class Call>
nb::object dispatch(const points_in& p, Call&& call) {
    switch (p.k) {
        case kind::f64: return call(calls<double>{}, p.doubles());
        case kind::f32: return call(calls<float>{}, p.floats());
        case kind::exact: break;
    }
#ifdef SUBMOMENTS_PYTHON_EXACT
    return call(calls<exact_t>{}, p.exacts());
#else
    fail(no_exact_sentence);
#endif
}

/// The number argument `h` in the coordinate type of the calls `C`.
template <class C>
auto number_of(nb::handle h, const char* what) {
    using T = typename C::value_type;
    if constexpr (std::is_floating_point_v<T>) {
        return static_cast<T>(real_of(h, what));
    } else {
#ifdef SUBMOMENTS_PYTHON_EXACT
        return exact_scalar(h, what);
#endif
    }
}

nb::object f_area(nb::handle scheme, nb::handle points, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) { return c.area(s, curves); });
}

nb::object f_centroid(nb::handle scheme, nb::handle points, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) { return c.centroid(s, curves); });
}

nb::object f_moments(nb::handle scheme, nb::handle points, int degree, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    if (degree < 0 || degree > 3) fail("degree must be 0, 1, 2 or 3, not " + std::to_string(degree));
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) { return c.moments(s, curves, degree); });
}

nb::object f_central_moments(nb::handle scheme, nb::handle points, int degree, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    if (degree < 1 || degree > 3) fail("degree must be 1, 2 or 3, not " + std::to_string(degree));
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) { return c.central_moments(s, curves, degree); });
}

nb::object f_mass_properties(nb::handle scheme, nb::handle points, nb::handle density, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) {
        return c.mass_properties(s, curves, number_of<decltype(c)>(density, "density"));
    });
}

nb::object f_extruded_mass_properties(nb::handle scheme, nb::handle points, nb::handle z0, nb::handle z1,
                                      nb::handle density, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) {
        using C = decltype(c);
        return c.extruded_mass_properties(s, curves, number_of<C>(z0, "z0"), number_of<C>(z1, "z1"),
                                          number_of<C>(density, "density"));
    });
}

nb::object f_shape_moments(nb::handle scheme, nb::handle points, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) { return c.shape_moments(s, curves); });
}

nb::object f_hu_moments(nb::handle scheme, nb::handle points, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) { return c.hu_moments(s, curves); });
}

nb::object f_moment_gradient(nb::handle scheme, nb::handle points, int degree, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    if (degree < 0 || degree > 3) fail("degree must be 0, 1, 2 or 3, not " + std::to_string(degree));
    points_in p;
    read_points(points, exact, p);
    return dispatch(p, [&](auto c, auto curves) { return c.moment_gradient(s, curves, degree); });
}

int scheme_arity(const scheme_ref& s) {
    return visit(s, [](const auto& scheme) -> int {
        using S = std::decay_t<decltype(scheme)>;
        if constexpr (is_custom<S>) {
            return scheme.arity();
        } else {
            return S::arity;
        }
    });
}

nb::object f_subdivide(nb::handle scheme, nb::handle points, int times, bool exact) {
    const scheme_ref& s = scheme_of(scheme);
    if (times < 0) fail("times must be 0 or more, not " + std::to_string(times));
    points_in p;
    read_points(points, exact, p);
    // The size of the result, before making it: arity^times points per point.
    const double growth = std::pow(static_cast<double>(scheme_arity(s)), times);
    nb::list out;
    bool any = false;
    dispatch(p, [&](auto c, auto curves) -> nb::object {
        const std::size_t total = curves.total_points();
        if (static_cast<double>(total) * growth > 1e8)
            fail("times=" + std::to_string(times) + " would make " + std::to_string(static_cast<double>(total) * growth) +
                 " points (more than 10^8): subdivide fewer times");
        for (std::size_t i = 0; i < curves.size(); ++i) {
            any = any || curves.curves[i].size() > 0;
            out.append(c.subdivide(s, curves.curves[i], times));
        }
        return nb::none();
    });
    if (!any) fail(sm::describe(sm::status::no_points));
    if (!p.several) return out[0];
    return std::move(out);
}

unsigned keep_flags(nb::handle keep) {
    const auto flag = [](nb::handle word) -> unsigned {
        if (!PyUnicode_Check(word.ptr()))
            fail("keep holds names (\"area\", \"centroid\", \"second_moments\"), not " + name_of_type(word));
        const std::string w = nb::cast<std::string>(word);
        if (w == "area") return static_cast<unsigned>(sm::keep::area);
        if (w == "centroid") return static_cast<unsigned>(sm::keep::centroid);
        if (w == "second_moments" || w == "second-moments") return static_cast<unsigned>(sm::keep::second_moments);
        fail("unknown keep \"" + w + "\" (the names are area, centroid, second_moments)");
    };
    unsigned flags = 0;
    if (PyUnicode_Check(keep.ptr())) {
        flags = flag(keep);
    } else {
        for_each_item(keep, "keep must be a name or a sequence of names (area, centroid, second_moments)",
                      [&](nb::handle word) { flags |= flag(word); });
    }
    if (flags == 0) fail("keep names nothing to keep (the names are area, centroid, second_moments)");
    return flags;
}

nb::object f_preserve_moments(nb::handle scheme, nb::handle reference, nb::handle edited, nb::handle keep,
                              nb::handle pinned, nb::handle weights, int max_iterations) {
    const scheme_ref& s = scheme_of(scheme);
    const unsigned flags = keep_flags(keep);
    sm::preserve_options options;
    if (!pinned.is_none()) {
        for_each_item(pinned, "pinned must be a sequence of point indices", [&](nb::handle i) {
            if (!PyIndex_Check(i.ptr())) fail("pinned holds point indices (ints), not " + name_of_type(i));
            const long long v = PyLong_AsLongLong(nb::steal(PyNumber_Index(i.ptr())).ptr());
            if (v == -1 && PyErr_Occurred()) throw nb::python_error();
            if (v < 0) fail("pinned holds point indices from 0, not " + std::to_string(v));
            options.pinned.push_back(static_cast<std::size_t>(v));
        });
    }
    if (!weights.is_none())
        for_each_item(weights, "weights must be a sequence of numbers, one per control point",
                      [&](nb::handle w) { options.weights.push_back(real_of(w, "a weight")); });
    if (max_iterations < 1) fail("max_iterations must be at least 1");
    options.max_iterations = max_iterations;

    points_in r, e;
    read_points(reference, false, r);
    read_points(edited, false, e);
    if (r.curve_count() != 1 || e.curve_count() != 1 || r.several || e.several)
        fail("preserve_moments takes one curve as the reference and one as the edited curve, not a list of curves");
    if (r.k == kind::f32 && e.k == kind::f32)
        return float_calls<float>::preserve_moments(s, r.floats().curves[0], e.floats().curves[0], flags, options);
    if (r.k == kind::f64 && e.k == kind::f64)
        return float_calls<double>::preserve_moments(s, r.doubles().curves[0], e.doubles().curves[0], flags, options);
    // One of each: both in float64.
    points_in r64, e64;
    read_points(helper("as_float64")(reference), false, r64);
    read_points(helper("as_float64")(edited), false, e64);
    return float_calls<double>::preserve_moments(s, r64.doubles().curves[0], e64.doubles().curves[0], flags, options);
}

nb::object f_mass_properties_batch(nb::handle scheme, nb::handle bodies, nb::handle density) {
    const scheme_ref& s = scheme_of(scheme);
    const auto block = [&](const held_array& b) -> nb::object {
        if (b.code == 'd')
            return float_calls<double>::mass_properties_batch(s, b.as<double>(), b.shape[0], b.shape[1], {},
                                                              real_of(density, "density"));
        return float_calls<float>::mass_properties_batch(s, b.as<float>(), b.shape[0], b.shape[1], {},
                                                         static_cast<float>(real_of(density, "density")));
    };
    {
        held_array fast;
        if (fast.read(bodies, 3)) return block(fast);
    }
    // (code, array of shape (bodies, n, 2) or None, list of (n, 2) arrays)
    nb::object r = helper("bodies")(bodies);
    const char code = PyUnicode_AsUTF8(PyTuple_GET_ITEM(r.ptr(), 0))[0];
    nb::handle converted(PyTuple_GET_ITEM(r.ptr(), 1));
    nb::handle list(PyTuple_GET_ITEM(r.ptr(), 2));
    if (!converted.is_none()) {
        held_array b;
        if (!b.read(converted, 3) || b.code != code) fail("internal: the converted bodies are not an array");
        return block(b);
    }
    const auto run = [&](auto zero) -> nb::object {
        using T = decltype(zero);
        std::vector<std::unique_ptr<held_array>> held;
        std::vector<sm::interleaved_view<T>> views;
        for_each_item(list, "internal: the converted bodies are not a list", [&](nb::handle a) {
            auto c = std::make_unique<held_array>();
            if (!c->read(a, 2) || c->code != code) fail("internal: a converted body is not an array");
            views.push_back(sm::interleaved(c->as<T>(), c->shape[0]));
            held.push_back(std::move(c));
        });
        return float_calls<T>::mass_properties_batch(s, nullptr, 0, 0, {views.data(), views.size()},
                                                     static_cast<T>(real_of(density, "density")));
    };
    return code == 'f' ? run(0.0f) : run(0.0);
}

// The speed script's view of the library's own calls (float64 only).
double f_time_library(const char* call, nb::handle scheme, nb::handle points, long repeat) {
    const scheme_ref& s = scheme_of(scheme);
    points_in p;
    read_points(points, false, p);
    if (p.k != kind::f64) fail("the timing takes float64 points");
    return timing<double>::call(s, call, p.doubles(), repeat);
}

double f_time_library_batch(nb::handle scheme, nb::handle bodies, long repeat) {
    const scheme_ref& s = scheme_of(scheme);
    held_array b;
    if (!b.read(bodies, 3) || b.code != 'd') fail("the timing takes a float64 array of shape (bodies, n, 2)");
    return timing<double>::batch(s, b.as<double>(), b.shape[0], b.shape[1], repeat);
}

// ---------------------------------------------------------------------------------------------
// Scheme

nb::object fraction_of(std::string_view text) {
    static nb::object* fraction = nullptr;
    if (!fraction) fraction = new nb::object(nb::module_::import_("fractions").attr("Fraction"));
    return (*fraction)(nb::str(text.data(), text.size()));
}

#ifdef SUBMOMENTS_PYTHON_EXACT
/// Solves `mask` (with the GIL released: it takes milliseconds to minutes) into `self`.
void solve_into(py_scheme* self, const sm::result<std::vector<exact_t>>& mask, int degree, std::string name) {
    sm::result<sm::custom_scheme> solved;
    {
        nb::gil_scoped_release unlocked;
        solved = sm::solve_scheme(mask, degree, std::move(name));
    }
    if (!solved) fail(solved.message());
    self->custom = std::make_shared<const sm::custom_scheme>(std::move(solved).value());
}

sm::result<std::vector<exact_t>> mask_of(nb::handle mask) {
    if (PyUnicode_Check(mask.ptr())) return sm::parse_mask(nb::cast<std::string>(mask));
    nb::object pairs = helper("exact_pairs")(mask, "weight");
    std::vector<exact_t> weights;
    for_each_item(pairs, "internal: the weights are not a list", [&](nb::handle pair) {
        weights.push_back(exact_of(nb::handle(PyTuple_GET_ITEM(pair.ptr(), 0)), nb::handle(PyTuple_GET_ITEM(pair.ptr(), 1))));
    });
    return sm::result<std::vector<exact_t>>(std::move(weights));
}
#endif

void scheme_init(py_scheme* self, nb::handle name, nb::handle mask, int degree) {
    py_scheme made;
    if (mask.is_none()) {
        if (name.is_none()) fail("Scheme() needs a built-in name such as \"four-point\", or mask=[...]");
        if (!PyUnicode_Check(name.ptr())) fail("the scheme's name must be a str, not " + name_of_type(name));
        made.builtin = builtin_index(name);
        visit(made, [&](const auto& scheme) {
            using S = std::decay_t<decltype(scheme)>;
            if constexpr (!is_custom<S>) {
                if (!S::tension.empty()) made.tension = fraction_of(S::tension);
            }
            return 0;
        });
    } else {
#ifdef SUBMOMENTS_PYTHON_EXACT
        std::string label = "custom";
        if (!name.is_none()) {
            if (!PyUnicode_Check(name.ptr())) fail("the scheme's name must be a str, not " + name_of_type(name));
            label = nb::cast<std::string>(name);
        }
        solve_into(&made, mask_of(mask), degree, label);
#else
        (void)degree;
        fail(no_exact_sentence);
#endif
    }
    new (self) py_scheme(std::move(made));
}

py_scheme scheme_family(const std::string& family, nb::handle tension, int degree) {
#ifdef SUBMOMENTS_PYTHON_EXACT
    const sm::scheme_family* f = sm::find_family(family);
    if (!f) {
        const auto failed = sm::family_mask(family, exact_t(0));
        fail(failed.message());
    }
    const exact_t omega =
        tension.is_none() ? *sm::parse_rational(f->tension) : exact_scalar(tension, "the tension");
    py_scheme s;
    s.family = family;
    s.tension = py_value(omega);
    solve_into(&s, sm::family_mask(family, omega), degree, family);
    return s;
#else
    (void)family;
    (void)tension;
    (void)degree;
    fail(no_exact_sentence);
#endif
}

template <class F>
auto scheme_property(F&& f) {
    return [f](const py_scheme& s) -> nb::object {
        return visit(s, [&](const auto& scheme) -> nb::object {
            using S = std::decay_t<decltype(scheme)>;
            return f(scheme, std::integral_constant<bool, is_custom<S>>{});
        });
    };
}

nb::object scheme_mask(const py_scheme& s) {
    static nb::object* fraction = nullptr;
    if (!fraction) fraction = new nb::object(nb::module_::import_("fractions").attr("Fraction"));
    return visit(s, [&](const auto& scheme) -> nb::object {
        using S = std::decay_t<decltype(scheme)>;
        nb::list weights;
        if constexpr (is_custom<S>) {
            for (const auto& w : scheme.mask()) weights.append(py_value(w));
        } else {
            for (int j = 0; j < S::mask_size; ++j)
                weights.append((*fraction)(S::mask_numerators[j], S::mask_denominator));
        }
        return nb::tuple(weights);
    });
}

std::string scheme_repr(const py_scheme& s) {
    if (s.builtin >= 0) return std::string("Scheme('") + builtin_name(s.builtin) + "')";
    const std::string name = nb::cast<std::string>(scheme_property([](const auto& scheme, auto custom) -> nb::object {
        if constexpr (decltype(custom)::value) return nb::str(scheme.name().c_str());
        return nb::str("");
    })(s));
    const int degree = nb::cast<int>(scheme_property([](const auto& scheme, auto custom) -> nb::object {
        if constexpr (decltype(custom)::value) return nb::int_(scheme.max_degree());
        return nb::int_(0);
    })(s));
    if (!s.family.empty())
        return "Scheme.family('" + s.family + "', tension=" + nb::cast<std::string>(nb::repr(s.tension)) +
               ", degree=" + std::to_string(degree) + ")";
    return "Scheme(mask=" + nb::cast<std::string>(nb::repr(scheme_mask(s))) + ", degree=" + std::to_string(degree) +
           ", name='" + name + "')";
}

// ---------------------------------------------------------------------------------------------
// Result classes

nb::object moment_at(const py_moments& m, const record<13>* central, nb::handle key) {
    if (!PyTuple_Check(key.ptr()) || PyTuple_GET_SIZE(key.ptr()) != 2 || !PyIndex_Check(PyTuple_GET_ITEM(key.ptr(), 0)) ||
        !PyIndex_Check(PyTuple_GET_ITEM(key.ptr(), 1)))
        throw nb::type_error("a moment is read as m[p, q], with two ints");
    const long p = PyLong_AsLong(PyTuple_GET_ITEM(key.ptr(), 0));
    const long q = PyLong_AsLong(PyTuple_GET_ITEM(key.ptr(), 1));
    if (PyErr_Occurred()) throw nb::python_error();
    if (p < 0 || q < 0 || p + q > m.degree)
        throw nb::index_error(("m[p, q] needs p >= 0, q >= 0 and p + q <= " + std::to_string(m.degree) + ", not [" +
                               std::to_string(p) + ", " + std::to_string(q) + "]")
                                  .c_str());
    const int i = moment_position(static_cast<int>(p), static_cast<int>(q));
    return central ? central->get(3 + i) : m.v.get(i);
}

template <int N>
nb::object pair_of(const record<N>& r, int i) {
    return nb::make_tuple(r.get(i), r.get(i + 1));
}

template <int N>
nb::object matrix_of(const record<N>& r, int i) {
    if (r.is_exact()) {
        nb::list rows;
        for (int row = 0; row < 3; ++row) rows.append(nb::make_tuple(r.get(i + 3 * row), r.get(i + 3 * row + 1), r.get(i + 3 * row + 2)));
        return object_array(rows);
    }
    return values_array(r.f + i, {3, 3});
}

std::string repr_of(nb::handle value) { return nb::cast<std::string>(nb::repr(value)); }

nb::dict moments_dict(int degree, const char* prefix, const std::function<nb::object(int)>& at) {
    nb::dict d;
    for (int e = 0; e <= degree; ++e)
        for (int q = 0; q <= e; ++q)
            d[(std::string(prefix) + std::to_string(e - q) + std::to_string(q)).c_str()] = at(moment_position(e - q, q));
    return d;
}

std::string dict_repr(const char* type, nb::dict d, const std::string& lead = "") {
    std::string s = std::string(type) + "(" + lead;
    bool first = true;
    for (auto [k, v] : d) {
        s += (first ? "" : ", ") + nb::cast<std::string>(nb::str(k)) + "=" + repr_of(v);
        first = false;
    }
    return s + ")";
}

nb::dict mass_dict(const py_mass_data& m) {
    nb::dict d;
    d["mass"] = m.v.get(0);
    d["center"] = pair_of(m.v, 1);
    d["rotational_inertia"] = m.v.get(3);
    d["mu20"] = m.v.get(4);
    d["mu11"] = m.v.get(5);
    d["mu02"] = m.v.get(6);
    d["principal_moments"] = pair_of(m.v, 7);
    d["principal_angle"] = m.v.get(9);
    return d;
}

nb::object triple_of(const record<25>& r, int i) { return nb::make_tuple(r.get(i), r.get(i + 1), r.get(i + 2)); }

nb::dict solid_dict(const py_solid_mass_data& m) {
    nb::dict d;
    d["mass"] = m.v.get(0);
    d["center"] = triple_of(m.v, 1);
    d["inertia"] = matrix_of(m.v, 4);
    d["principal_moments"] = triple_of(m.v, 13);
    d["principal_axes"] = matrix_of(m.v, 16);
    return d;
}

}  // namespace
}  // namespace smpy

NB_MODULE(_core, m) {
    using namespace smpy;
    using namespace nb::literals;

    m.doc() = "The compiled part of submoments: use the package submoments, which re-exports it.";

    static nb::exception<smpy::error> error_type(m, "Error", PyExc_ValueError);
    error_type.attr("__doc__") = docs::error;
    error_type.attr("__module__") = "submoments";

    m.attr("exact_available") =
#ifdef SUBMOMENTS_PYTHON_EXACT
        true;
#else
        false;
#endif
    m.attr("__version__") = std::to_string(SUBMOMENTS_VERSION_MAJOR) + "." + std::to_string(SUBMOMENTS_VERSION_MINOR) +
                            "." + std::to_string(SUBMOMENTS_VERSION_PATCH);

    m.def(
        "schemes",
        []() {
            nb::list names;
            for (int i = 0; i < builtin_count; ++i) names.append(builtin_name(i));
            return names;
        },
        nb::sig("def schemes() -> list[str]"), docs::schemes);

    nb::class_<py_scheme>(m, "Scheme", docs::scheme)
        .def("__init__", &scheme_init, "name"_a.none() = nb::none(), nb::kw_only(), "mask"_a.none() = nb::none(), "degree"_a = 2,
             nb::sig("def __init__(self, name: str | None = None, *, mask: Sequence[int | Fraction | str] | str | None = None, "
                     "degree: int = 2) -> None"),
             docs::scheme_init)
        .def_static("family", &scheme_family, "name"_a, "tension"_a.none() = nb::none(), "degree"_a = 2,
                    nb::sig("def family(name: str, tension: int | Fraction | str | None = None, degree: int = 2) -> Scheme"),
                    docs::scheme_family)
        .def_prop_ro("name", scheme_property([](const auto& scheme, auto custom) -> nb::object {
                         if constexpr (decltype(custom)::value) {
                             return nb::str(scheme.name().c_str());
                         } else {
                             using S = std::decay_t<decltype(scheme)>;
                             return nb::str(S::name.data(), S::name.size());
                         }
                     }),
                     nb::sig("def name(self) -> str"), "The name: a built-in scheme's as on the command line, or the name given.")
        .def_prop_ro("support", scheme_property([](const auto& scheme, auto custom) -> nb::object {
                         if constexpr (decltype(custom)::value) {
                             return nb::int_(scheme.support());
                         } else {
                             return nb::int_(std::decay_t<decltype(scheme)>::support);
                         }
                     }),
                     nb::sig("def support(self) -> int"), "m, the number of control points that determine one facet.")
        .def_prop_ro("arity", scheme_property([](const auto& scheme, auto custom) -> nb::object {
                         if constexpr (decltype(custom)::value) {
                             return nb::int_(scheme.arity());
                         } else {
                             return nb::int_(std::decay_t<decltype(scheme)>::arity);
                         }
                     }),
                     nb::sig("def arity(self) -> int"), "2 for a binary scheme (every built-in one), 3 for a ternary one, ...")
        .def_prop_ro("max_degree", scheme_property([](const auto& scheme, auto custom) -> nb::object {
                         if constexpr (decltype(custom)::value) {
                             return nb::int_(scheme.max_degree());
                         } else {
                             return nb::int_(std::decay_t<decltype(scheme)>::max_degree);
                         }
                     }),
                     nb::sig("def max_degree(self) -> int"),
                     "The largest moment degree p + q of its floating-point tables (3 for the built-in schemes; a "
                     "solved scheme's degree).")
        .def_prop_ro("exact_max_degree", scheme_property([](const auto& scheme, auto custom) -> nb::object {
                         if constexpr (decltype(custom)::value) {
                             return nb::int_(scheme.max_degree());
                         } else {
                             return nb::int_(std::decay_t<decltype(scheme)>::exact_max_degree);
                         }
                     }),
                     nb::sig("def exact_max_degree(self) -> int"),
                     "The same for exact=True: max_degree, except six-point's, 2.")
        .def_prop_ro("bspline_order", scheme_property([](const auto& scheme, auto custom) -> nb::object {
                         if constexpr (decltype(custom)::value) {
                             return nb::int_(scheme.bspline_order());
                         } else {
                             return nb::int_(std::decay_t<decltype(scheme)>::bspline_order);
                         }
                     }),
                     nb::sig("def bspline_order(self) -> int"),
                     "m when the facets are uniform B-spline pieces of order m, else 0.")
        .def_prop_ro("mask", &scheme_mask, nb::sig("def mask(self) -> tuple[Fraction, ...]"),
                     "The subdivision mask a_0 .. a_m, exactly (zero end weights dropped).")
        .def_prop_ro(
            "tension", [](const py_scheme& s) { return s.tension; }, nb::sig("def tension(self) -> Fraction | None"),
            "The tension of a family's scheme (a built-in one at its default), else None.")
        .def_prop_ro(
            "builtin", [](const py_scheme& s) { return s.builtin >= 0; }, nb::sig("def builtin(self) -> bool"),
            "True for a built-in scheme (compiled tables), False for one solved at run time.")
        .def("__repr__", &scheme_repr);

    nb::class_<py_moments>(m, "Moments", docs::moments_class)
        .def(
            "__getitem__", [](const py_moments& s, nb::handle key) { return moment_at(s, nullptr, key); },
            nb::sig("def __getitem__(self, key: tuple[int, int], /) -> float | Fraction"))
        .def_ro("degree", &py_moments::degree, nb::sig("def degree(self) -> int"), "The largest degree p + q held.")
        .def(
            "as_dict",
            [](const py_moments& s) { return moments_dict(s.degree, "m", [&](int i) { return s.v.get(i); }); },
            nb::sig("def as_dict(self) -> dict[str, float | Fraction]"),
            "The moments as a dict: {'m00': ..., 'm10': ..., 'm01': ..., ...}.")
        .def("__repr__", [](const py_moments& s) {
            return dict_repr("Moments", moments_dict(s.degree, "m", [&](int i) { return s.v.get(i); }));
        });

    nb::class_<py_central_moments>(m, "CentralMoments", docs::central_class)
        .def(
            "__getitem__",
            [](const py_central_moments& s, nb::handle key) {
                py_moments shape;
                shape.degree = s.degree;
                return moment_at(shape, &s.v, key);
            },
            nb::sig("def __getitem__(self, key: tuple[int, int], /) -> float | Fraction"))
        .def_ro("degree", &py_central_moments::degree, nb::sig("def degree(self) -> int"), "The largest degree p + q held.")
        .def_prop_ro(
            "area", [](const py_central_moments& s) { return s.v.get(0); }, nb::sig("def area(self) -> float | Fraction"),
            "The signed area (mu00).")
        .def_prop_ro(
            "center", [](const py_central_moments& s) { return pair_of(s.v, 1); },
            nb::sig("def center(self) -> tuple[float | Fraction, float | Fraction]"), "The centroid (cx, cy).")
        .def(
            "as_dict",
            [](const py_central_moments& s) {
                return moments_dict(s.degree, "mu", [&](int i) { return s.v.get(3 + i); });
            },
            nb::sig("def as_dict(self) -> dict[str, float | Fraction]"),
            "The central moments as a dict: {'mu00': area, 'mu10': 0, 'mu01': 0, 'mu20': ..., ...}.")
        .def("__repr__", [](const py_central_moments& s) {
            return dict_repr("CentralMoments", moments_dict(s.degree, "mu", [&](int i) { return s.v.get(3 + i); }),
                             "center=" + repr_of(pair_of(s.v, 1)) + ", ");
        });

    nb::class_<py_mass_data>(m, "MassData", docs::mass_class)
        .def_prop_ro(
            "mass", [](const py_mass_data& s) { return s.v.get(0); }, nb::sig("def mass(self) -> float | Fraction"),
            "density * area (positive for a simple curve of either orientation).")
        .def_prop_ro(
            "center", [](const py_mass_data& s) { return pair_of(s.v, 1); },
            nb::sig("def center(self) -> tuple[float | Fraction, float | Fraction]"), "The centroid (cx, cy).")
        .def_prop_ro(
            "rotational_inertia", [](const py_mass_data& s) { return s.v.get(3); },
            nb::sig("def rotational_inertia(self) -> float | Fraction"),
            "density * (mu20 + mu02): the polar moment about the center of mass (Box2D v3's rotationalInertia).")
        .def_prop_ro(
            "mu20", [](const py_mass_data& s) { return s.v.get(4); }, nb::sig("def mu20(self) -> float | Fraction"),
            "The integral of (x - cx)^2 over the region (unit density).")
        .def_prop_ro(
            "mu11", [](const py_mass_data& s) { return s.v.get(5); }, nb::sig("def mu11(self) -> float | Fraction"),
            "The integral of (x - cx)(y - cy) (unit density).")
        .def_prop_ro(
            "mu02", [](const py_mass_data& s) { return s.v.get(6); }, nb::sig("def mu02(self) -> float | Fraction"),
            "The integral of (y - cy)^2 (unit density).")
        .def_prop_ro(
            "principal_moments", [](const py_mass_data& s) { return pair_of(s.v, 7); },
            nb::sig("def principal_moments(self) -> tuple[float | Fraction, float | Fraction]"),
            "The eigenvalues of [[mu20, mu11], [mu11, mu02]], the larger first (unit density).")
        .def_prop_ro(
            "principal_angle", [](const py_mass_data& s) { return s.v.get(9); },
            nb::sig("def principal_angle(self) -> float | Fraction"),
            "Radians in (-pi/2, pi/2], from the x axis to the axis of the larger principal moment.")
        .def("as_dict", &mass_dict, nb::sig("def as_dict(self) -> dict[str, object]"), "The attributes as a dict.")
        .def("__repr__", [](const py_mass_data& s) { return dict_repr("MassData", mass_dict(s)); });

    nb::class_<py_solid_mass_data>(m, "SolidMassData", docs::solid_class)
        .def_prop_ro(
            "mass", [](const py_solid_mass_data& s) { return s.v.get(0); }, nb::sig("def mass(self) -> float | Fraction"),
            "density * volume.")
        .def_prop_ro(
            "center", [](const py_solid_mass_data& s) { return triple_of(s.v, 1); },
            nb::sig("def center(self) -> tuple[float | Fraction, float | Fraction, float | Fraction]"),
            "The center of mass (cx, cy, (z0 + z1) / 2).")
        .def_prop_ro(
            "inertia", [](const py_solid_mass_data& s) { return matrix_of(s.v, 4); },
            nb::sig("def inertia(self) -> numpy.ndarray"),
            "The 3x3 inertia tensor about the center of mass, as PhysX and Jolt take it: I_xx = integral of "
            "density ((y - cy)^2 + (z - cz)^2) on the diagonal, the products of inertia negated off it.")
        .def_prop_ro(
            "principal_moments", [](const py_solid_mass_data& s) { return triple_of(s.v, 13); },
            nb::sig("def principal_moments(self) -> tuple[float | Fraction, float | Fraction, float | Fraction]"),
            "The eigenvalues of inertia, largest first.")
        .def_prop_ro(
            "principal_axes", [](const py_solid_mass_data& s) { return matrix_of(s.v, 16); },
            nb::sig("def principal_axes(self) -> numpy.ndarray"),
            "A rotation (3x3, determinant +1) whose column k is the axis of principal_moments[k].")
        .def("as_dict", &solid_dict, nb::sig("def as_dict(self) -> dict[str, object]"), "The attributes as a dict.")
        .def("__repr__", [](const py_solid_mass_data& s) { return dict_repr("SolidMassData", solid_dict(s)); });

    m.def("area", &f_area, "scheme"_a.none(), "points"_a.none(), "exact"_a = false,
          nb::sig("def area(scheme: str | Scheme, points: Points, exact: bool = False) -> float | Fraction"), docs::area);
    m.def("centroid", &f_centroid, "scheme"_a.none(), "points"_a.none(), "exact"_a = false,
          nb::sig("def centroid(scheme: str | Scheme, points: Points, exact: bool = False) -> "
                  "tuple[float | Fraction, float | Fraction]"),
          docs::centroid);
    m.def("moments", &f_moments, "scheme"_a.none(), "points"_a.none(), "degree"_a = 2, "exact"_a = false,
          nb::sig("def moments(scheme: str | Scheme, points: Points, degree: int = 2, exact: bool = False) -> Moments"),
          docs::moments);
    m.def("central_moments", &f_central_moments, "scheme"_a.none(), "points"_a.none(), "degree"_a = 2, "exact"_a = false,
          nb::sig("def central_moments(scheme: str | Scheme, points: Points, degree: int = 2, exact: bool = False) -> "
                  "CentralMoments"),
          docs::central_moments);
    m.def("mass_properties", &f_mass_properties, "scheme"_a.none(), "points"_a.none(), "density"_a.none() = 1.0, "exact"_a = false,
          nb::sig("def mass_properties(scheme: str | Scheme, points: Points, density: float | Fraction | str = 1.0, "
                  "exact: bool = False) -> MassData"),
          docs::mass_properties);
    m.def("extruded_mass_properties", &f_extruded_mass_properties, "scheme"_a.none(), "points"_a.none(), "z0"_a.none(), "z1"_a.none(),
          "density"_a.none() = 1.0, "exact"_a = false,
          nb::sig("def extruded_mass_properties(scheme: str | Scheme, points: Points, z0: float | Fraction | str, "
                  "z1: float | Fraction | str, density: float | Fraction | str = 1.0, exact: bool = False) -> SolidMassData"),
          docs::extruded_mass_properties);
    m.def("shape_moments", &f_shape_moments, "scheme"_a.none(), "points"_a.none(), "exact"_a = false,
          nb::sig("def shape_moments(scheme: str | Scheme, points: Points, exact: bool = False) -> "
                  "dict[str, float | Fraction]"),
          docs::shape_moments);
    m.def("hu_moments", &f_hu_moments, "scheme"_a.none(), "points"_a.none(), "exact"_a = false,
          nb::sig("def hu_moments(scheme: str | Scheme, points: Points, exact: bool = False) -> numpy.ndarray"),
          docs::hu_moments);
    m.def("moment_gradient", &f_moment_gradient, "scheme"_a.none(), "points"_a.none(), "degree"_a = 2, "exact"_a = false,
          nb::sig("def moment_gradient(scheme: str | Scheme, points: Points, degree: int = 2, exact: bool = False) -> "
                  "numpy.ndarray"),
          docs::moment_gradient);
    m.def("subdivide", &f_subdivide, "scheme"_a.none(), "points"_a.none(), "times"_a = 1, "exact"_a = false,
          nb::sig("def subdivide(scheme: str | Scheme, points: Points, times: int = 1, exact: bool = False) -> "
                  "numpy.ndarray | list[numpy.ndarray]"),
          docs::subdivide);
    m.def("preserve_moments", &f_preserve_moments, "scheme"_a.none(), "reference"_a.none(), "edited"_a.none(),
          "keep"_a.none() = nb::make_tuple("area", "centroid"), "pinned"_a.none() = nb::tuple(), "weights"_a.none() = nb::none(),
          "max_iterations"_a = 30,
          nb::sig("def preserve_moments(scheme: str | Scheme, reference: Points, edited: Points, "
                  "keep: str | Sequence[str] = ('area', 'centroid'), pinned: Sequence[int] = (), "
                  "weights: Sequence[float] | None = None, max_iterations: int = 30) -> numpy.ndarray"),
          docs::preserve_moments);
    // The classes read as submoments.Scheme, submoments.MassData, ... (where they are used from).
    for (const char* name : {"Scheme", "Moments", "CentralMoments", "MassData", "SolidMassData"})
        m.attr(name).attr("__module__") = "submoments";

    m.def("_mass_properties_batch", &f_mass_properties_batch, "scheme"_a.none(), "bodies"_a.none(), "density"_a.none() = 1.0);
    m.def("_status_sentence", [](int code) { return sm::describe(static_cast<sm::status>(code)); });
    m.def("_time_library", &f_time_library, "call"_a, "scheme"_a.none(), "points"_a.none(), "repeat"_a,
          "Seconds per call of the library's own call (C++, in a loop), for bench/python_speed.py.");
    m.def(
        "_time_shape_dict",
        [](long repeat) {
            sm::shape_moment_set<double> s;
            s.m00 = 1.5;
            s.mu20 = 0.25;
            using clock = std::chrono::steady_clock;
            const auto start = clock::now();
            for (long i = 0; i < repeat; ++i) nb::object d = shape_moments_dict(s);  // made and freed
            return std::chrono::duration<double>(clock::now() - start).count() / static_cast<double>(repeat);
        },
        "repeat"_a, "Seconds to make and free shape_moments' dict of 24 floats, for bench/python_speed.py.");
    m.def("_time_library_batch", &f_time_library_batch, "scheme"_a.none(), "bodies"_a.none(), "repeat"_a,
          "Seconds per call of the library's mass_properties_batch (C++, in a loop), for bench/python_speed.py.");
}
