// SPDX-License-Identifier: MIT
#pragma once
// The arithmetic of the surface functions for coordinates of type T: float is computed in
// double and rounded once; double in double; an exact rational type (mpq_class, recognised by
// its get_d(), with <submoments/rational.hpp> or <gmpxx.h> included) in itself.

#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "../numeric/math.hpp"

namespace submoments::detail {

template <class T, class = void>
struct has_get_d : std::false_type {};
template <class T>
struct has_get_d<T, std::void_t<decltype(std::declval<const T&>().get_d())>> : std::true_type {};

template <class T, class = void>
struct surface_number {
    static constexpr bool supported = false;
};

template <class T>
struct surface_number<T, std::enable_if_t<std::is_same_v<T, float> || std::is_same_v<T, double>>> {
    static constexpr bool supported = true;
    static constexpr bool exact = false;
    using compute = double;

    static bool finite(double v) { return math::isfinite(v); }
    static double to_double(double v) { return v; }
    /// cos(2 pi k / n); always representable (rounded).
    static bool cosine_of_turn(long k, long n, double& out) {
        out = math::cos(6.283185307179586476925286766559 * static_cast<double>(k % n) / static_cast<double>(n));
        return true;
    }
    /// Converts a finite result to T; false when it does not fit (float).
    static bool narrow(double v, T& out) {
        if (!math::isfinite(v)) return false;
        if constexpr (std::is_same_v<T, float>) {
            if (!(math::fabs(v) <= static_cast<double>(std::numeric_limits<float>::max()))) return false;
        }
        out = static_cast<T>(v);
        return true;
    }
};

template <class T>
struct surface_number<T, std::enable_if_t<!std::is_floating_point_v<T> && has_get_d<T>::value>> {
    static constexpr bool supported = true;
    static constexpr bool exact = true;
    using compute = T;

    static bool finite(const T&) { return true; }
    static double to_double(const T& v) { return v.get_d(); }
    /// cos(2 pi k / n) when it is rational: k / n a multiple of 1/4 or 1/6 of a turn.
    static bool cosine_of_turn(long k, long n, T& out) {
        long r = ((k % n) + n) % n;
        // r / n in twelfths of a turn, when it is a whole number of them
        if ((12 * r) % n != 0) return false;
        switch ((12 * r) / n) {
            case 0: out = 1; return true;
            case 2: case 10: out = T(1) / 2; return true;
            case 3: case 9: out = 0; return true;
            case 4: case 8: out = T(-1) / 2; return true;
            case 6: out = -1; return true;
            default: return false;  // 1/12, 5/12, ...: cos = +-sqrt(3)/2
        }
    }
    static bool narrow(const T& v, T& out) {
        out = v;
        return true;
    }
};

template <class T>
using surface_compute_t = typename surface_number<T>::compute;

template <class T>
constexpr void check_surface_coordinate() {
    static_assert(surface_number<T>::supported,
                  "submoments: surface coordinates must be float or double, or mpq_class (include "
                  "<submoments/rational.hpp>)");
}

}  // namespace submoments::detail
