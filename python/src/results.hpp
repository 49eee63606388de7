// SPDX-License-Identifier: MIT
#pragma once
// The Python values of results: the classes Moments, CentralMoments, MassData and
// SolidMassData, which keep the library's numbers as doubles (or, for the exact path, a tuple
// of Fractions) and make Python objects only when an attribute is read; the dict of
// shape_moments; numpy arrays.

#include <cstddef>
#include <initializer_list>
#include <type_traits>

#include "common.hpp"

namespace smpy {

/// N numbers of a result: doubles, or (exact) a tuple of N Fractions.
template <int N>
struct record {
    double f[N] = {};
    nb::object exact;  ///< a tuple, or not valid

    nb::object get(int i) const {
        if (exact.is_valid()) return nb::borrow(PyTuple_GET_ITEM(exact.ptr(), i));
        return py_value(f[i]);
    }
    bool is_exact() const { return exact.is_valid(); }
};

/// Stores values[0 .. n) of any coordinate type into r.
template <int N, class T>
void fill(record<N>& r, const T* values, int n) {
    if constexpr (std::is_floating_point_v<T>) {
        for (int i = 0; i < n; ++i) r.f[i] = static_cast<double>(values[i]);
    } else {
        nb::object t = nb::steal(PyTuple_New(n));
        for (int i = 0; i < n; ++i) PyTuple_SET_ITEM(t.ptr(), i, py_value(values[i]).release().ptr());
        r.exact = std::move(t);
    }
}

/// The number of moments of degree <= d, and the position of M_pq among them (by degree, then q).
constexpr int moment_count(int d) { return (d + 1) * (d + 2) / 2; }
constexpr int moment_position(int p, int q) { return (p + q) * (p + q + 1) / 2 + q; }

/// submoments.Moments: the raw moments M_pq, p + q <= degree, read as m[p, q].
struct py_moments {
    int degree = 0;
    record<10> v;  ///< by moment_position
};

/// submoments.CentralMoments: mu_pq about the centroid, with the area and the centroid.
struct py_central_moments {
    int degree = 0;
    record<13> v;  ///< area, cx, cy, then the mu_pq by moment_position
};

/// submoments.MassData.
struct py_mass_data {
    /// mass, cx, cy, rotational_inertia, mu20, mu11, mu02, principal_moments[0], [1], principal_angle
    record<10> v;
};

/// submoments.SolidMassData.
struct py_solid_mass_data {
    /// mass, center[3], inertia[3][3] by rows, principal_moments[3], principal_axes[3][3] by rows
    record<25> v;
};

template <class T>
py_mass_data mass_record(const sm::mass_data<T>& m) {
    const auto axes = sm::principal_axes(m);  // on request in C++; Python has them as attributes
    const T values[10] = {m.mass,
                          m.center[0],
                          m.center[1],
                          m.rotational_inertia,
                          m.mu20,
                          m.mu11,
                          m.mu02,
                          axes.moments[0],
                          axes.moments[1],
                          axes.angle};
    py_mass_data r;
    fill(r.v, values, 10);
    return r;
}

/// A new numpy array of T (double or float) of the given shape; `data` receives its buffer.
template <class T>
nb::object new_array(std::initializer_list<std::size_t> shape, T*& data);
/// A numpy array of dtype object from a nested list.
nb::object object_array(nb::handle nested_list);

/// The dict of shape_moments, cv2.moments' keys in its order, values m00 .. m03, mu20 .. mu03,
/// nu20 .. nu03 as Python objects (stolen).
nb::object shape_dict(PyObject* const (&values)[24]);

template <class T>
nb::object shape_moments_dict(const sm::shape_moment_set<T>& s) {
    PyObject* const values[24] = {
        py_value(s.m00).release().ptr(),  py_value(s.m10).release().ptr(),  py_value(s.m01).release().ptr(),
        py_value(s.m20).release().ptr(),  py_value(s.m11).release().ptr(),  py_value(s.m02).release().ptr(),
        py_value(s.m30).release().ptr(),  py_value(s.m21).release().ptr(),  py_value(s.m12).release().ptr(),
        py_value(s.m03).release().ptr(),  py_value(s.mu20).release().ptr(), py_value(s.mu11).release().ptr(),
        py_value(s.mu02).release().ptr(), py_value(s.mu30).release().ptr(), py_value(s.mu21).release().ptr(),
        py_value(s.mu12).release().ptr(), py_value(s.mu03).release().ptr(), py_value(s.nu20).release().ptr(),
        py_value(s.nu11).release().ptr(), py_value(s.nu02).release().ptr(), py_value(s.nu30).release().ptr(),
        py_value(s.nu21).release().ptr(), py_value(s.nu12).release().ptr(), py_value(s.nu03).release().ptr(),
    };
    return shape_dict(values);
}

/// A numpy array of the values (n of them, T floating point: float64 for double, float32 for
/// float unless `as_double`), or of dtype object (Fractions) for the exact path, of the shape.
template <class T>
nb::object values_array(const T* values, std::initializer_list<std::size_t> shape, bool as_double = false) {
    std::size_t n = 1;
    for (std::size_t e : shape) n *= e;
    if constexpr (std::is_floating_point_v<T>) {
        if (as_double) {
            double* out = nullptr;
            nb::object a = new_array<double>(shape, out);
            for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<double>(values[i]);
            return a;
        } else {
            T* out = nullptr;
            nb::object a = new_array<T>(shape, out);
            for (std::size_t i = 0; i < n; ++i) out[i] = values[i];
            return a;
        }
    } else {
        // Nested lists of the shape, then numpy.array(..., dtype=object).
        std::size_t index = 0;
        const std::size_t* dims = shape.begin();
        const std::size_t rank = shape.size();
        struct builder {
            const T* values;
            const std::size_t* dims;
            std::size_t rank;
            std::size_t& index;
            nb::object level(std::size_t r) const {
                nb::object list = nb::steal(PyList_New(static_cast<Py_ssize_t>(dims[r])));
                for (std::size_t i = 0; i < dims[r]; ++i) {
                    nb::object item = r + 1 == rank ? py_value(values[index++]) : level(r + 1);
                    PyList_SET_ITEM(list.ptr(), static_cast<Py_ssize_t>(i), item.release().ptr());
                }
                return list;
            }
        };
        return object_array(builder{values, dims, rank, index}.level(0));
    }
}

}  // namespace smpy
