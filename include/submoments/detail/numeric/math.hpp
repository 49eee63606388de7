// SPDX-License-Identifier: MIT
#pragma once
// The few functions of <cmath> the library calls, for float, double and long double.
//
// With GCC and Clang they are the compilers' builtins, which is what <cmath> calls too (the
// same results, the same library calls where a builtin is not inlined), without parsing
// <cmath>: with its special functions that header is a fifth of the parse time of a unit that
// evaluates moments. Elsewhere they are <cmath>'s.

#if !defined(__GNUC__) && !defined(__clang__)
#include <cmath>
#endif

namespace submoments::detail::math {

#if defined(__GNUC__) || defined(__clang__)

#define SUBMOMENTS_DETAIL_MATH_1(name, builtin)                               \
    inline float name(float v) { return __builtin_##builtin##f(v); }          \
    inline double name(double v) { return __builtin_##builtin(v); }           \
    inline long double name(long double v) { return __builtin_##builtin##l(v); }
#define SUBMOMENTS_DETAIL_MATH_2(name, builtin)                                                   \
    inline float name(float a, float b) { return __builtin_##builtin##f(a, b); }                  \
    inline double name(double a, double b) { return __builtin_##builtin(a, b); }                  \
    inline long double name(long double a, long double b) { return __builtin_##builtin##l(a, b); }

SUBMOMENTS_DETAIL_MATH_1(fabs, fabs)
SUBMOMENTS_DETAIL_MATH_1(sqrt, sqrt)
SUBMOMENTS_DETAIL_MATH_1(cos, cos)
SUBMOMENTS_DETAIL_MATH_1(sin, sin)
SUBMOMENTS_DETAIL_MATH_1(acos, acos)
SUBMOMENTS_DETAIL_MATH_2(atan2, atan2)
SUBMOMENTS_DETAIL_MATH_2(hypot, hypot)
SUBMOMENTS_DETAIL_MATH_2(fmax, fmax)

#undef SUBMOMENTS_DETAIL_MATH_1
#undef SUBMOMENTS_DETAIL_MATH_2

inline bool isfinite(float v) { return __builtin_isfinite(v); }
inline bool isfinite(double v) { return __builtin_isfinite(v); }
inline bool isfinite(long double v) { return __builtin_isfinite(v); }

#else

using std::acos;
using std::atan2;
using std::cos;
using std::fabs;
using std::fmax;
using std::hypot;
using std::isfinite;
using std::sin;
using std::sqrt;

#endif

}  // namespace submoments::detail::math
