// SPDX-License-Identifier: MIT
// Python values of results: numbers (Fractions for the exact path), arrays, the shape dict.

#include "results.hpp"

#include <nanobind/ndarray.h>

#include <cstdint>
#include <cstring>
#include <string>

namespace smpy {

const char* builtin_name(int index) {
    static const char* names[builtin_count] = {};
    if (!names[0]) {
        int i = 0;
        sm::for_each_scheme([&](const auto& scheme) { names[i++] = std::decay_t<decltype(scheme)>::name.data(); });
    }
    return index >= 0 && index < builtin_count ? names[index] : "";
}

template <class T>
nb::object new_array(std::initializer_list<std::size_t> shape, T*& data) {
    std::size_t n = 1;
    for (std::size_t e : shape) n *= e;
    T* buffer = new T[n == 0 ? 1 : n];
    nb::capsule owner(buffer, [](void* p) noexcept { delete[] static_cast<T*>(p); });
    data = buffer;
    return nb::cast(nb::ndarray<nb::numpy, T>(buffer, shape.size(), shape.begin(), owner));
}
template nb::object new_array<double>(std::initializer_list<std::size_t>, double*&);
template nb::object new_array<float>(std::initializer_list<std::size_t>, float*&);
template nb::object new_array<std::uint8_t>(std::initializer_list<std::size_t>, std::uint8_t*&);

nb::object object_array(nb::handle nested_list) {
    static nb::object* array = nullptr;  // numpy.array, kept for the life of the process
    static nb::object* object_dtype = nullptr;
    if (!array) {
        nb::module_ numpy = nb::module_::import_("numpy");
        array = new nb::object(numpy.attr("array"));
        object_dtype = new nb::object(numpy.attr("dtype")("O"));
    }
    return (*array)(nested_list, nb::arg("dtype") = *object_dtype);
}

nb::object shape_dict(PyObject* const (&values)[24]) {
    static PyObject* keys[24] = {};
    if (!keys[0]) {
        static const char* names[24] = {"m00",  "m10",  "m01",  "m20",  "m11",  "m02",  "m30",  "m21",
                                        "m12",  "m03",  "mu20", "mu11", "mu02", "mu30", "mu21", "mu12",
                                        "mu03", "nu20", "nu11", "nu02", "nu30", "nu21", "nu12", "nu03"};
        for (int i = 0; i < 24; ++i) keys[i] = PyUnicode_InternFromString(names[i]);
    }
#if PY_VERSION_HEX < 0x030D0000
    PyObject* d = _PyDict_NewPresized(24);
#else
    PyObject* d = PyDict_New();
#endif
    nb::object dict = nb::steal(d);
    bool ok = d != nullptr;
    for (int i = 0; i < 24; ++i) {
        if (ok && values[i] && PyDict_SetItem(d, keys[i], values[i]) != 0) ok = false;
        Py_XDECREF(values[i]);
    }
    if (!ok) throw nb::python_error();
    return dict;
}

#ifdef SUBMOMENTS_PYTHON_EXACT

nb::object py_int(const mpz_class& v) {
    if (mpz_fits_slong_p(v.get_mpz_t())) return nb::steal(PyLong_FromLong(mpz_get_si(v.get_mpz_t())));
    std::string digits(mpz_sizeinbase(v.get_mpz_t(), 16) + 2, '\0');
    mpz_get_str(digits.data(), 16, v.get_mpz_t());
    PyObject* r = PyLong_FromString(digits.c_str(), nullptr, 16);
    if (!r) throw nb::python_error();
    return nb::steal(r);
}

mpz_class mpz_of(nb::handle python_int) {
    int overflow = 0;
    const long v = PyLong_AsLongAndOverflow(python_int.ptr(), &overflow);
    if (v == -1 && PyErr_Occurred()) throw nb::python_error();
    if (!overflow) return mpz_class(v);
    // Through hexadecimal text ("0x1f", "-0x1f"): exact for any size.
    nb::object text = nb::steal(PyNumber_ToBase(python_int.ptr(), 16));
    if (!text.is_valid()) throw nb::python_error();
    const char* s = PyUnicode_AsUTF8(text.ptr());
    if (!s) throw nb::python_error();
    const bool negative = s[0] == '-';
    mpz_class z(s + (negative ? 3 : 2), 16);
    return negative ? mpz_class(-z) : z;
}

nb::object py_value(const mpq_class& v) {
    static nb::object* fraction = nullptr;  // fractions.Fraction, kept for the life of the process
    if (!fraction) fraction = new nb::object(nb::module_::import_("fractions").attr("Fraction"));
    return (*fraction)(py_int(v.get_num()), py_int(v.get_den()));
}

#endif

}  // namespace smpy
