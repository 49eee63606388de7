// SPDX-License-Identifier: MIT
#pragma once
// Vectors of W doubles for the kernels, and which instruction set the running CPU offers.
//
// With GCC or Clang the kernels use the compilers' vector extension (no intrinsics, so the
// same code serves SSE2, AVX2, AVX-512 and NEON); elsewhere a "vector" of one lane is a plain
// double and the same kernels run scalar. On x86-64 the kernels are compiled three times,
// for the baseline and inside functions with the AVX2+FMA and AVX-512 targets, and the fastest
// one the CPU supports is chosen once, at run time (dispatch.hpp); compiler flags are not needed.
// Define SUBMOMENTS_NO_DISPATCH to always take the baseline: then results are bit-identical
// across x86-64 CPUs (the wider kernels sum in other lanes and fuse multiply-adds).

#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#include "../numeric/math.hpp"

namespace submoments::detail {

#if defined(__GNUC__) || defined(__clang__)
#define SUBMOMENTS_VECTOR_EXTENSION 1
#else
#define SUBMOMENTS_VECTOR_EXTENSION 0
#endif

#if SUBMOMENTS_VECTOR_EXTENSION
// Loads and stores go through memcpy, so any double's address is valid (unaligned).
typedef double vec2d __attribute__((vector_size(16)));
typedef double vec4d __attribute__((vector_size(32)));
typedef double vec8d __attribute__((vector_size(64)));
#endif

// The kernels' helpers take and return vectors wider than the baseline's registers; GCC warns
// that their calling convention would differ between instruction sets. They are always
// inlined, so no such call exists: each kernel header opens and closes this.
#if defined(__GNUC__) && !defined(__clang__)
#define SUBMOMENTS_VECTOR_CODE_BEGIN _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wpsabi\"")
#define SUBMOMENTS_VECTOR_CODE_END _Pragma("GCC diagnostic pop")
#else
#define SUBMOMENTS_VECTOR_CODE_BEGIN
#define SUBMOMENTS_VECTOR_CODE_END
#endif

SUBMOMENTS_VECTOR_CODE_BEGIN

/// On the kernels' functions and lambdas: inlined even into a caller compiled for another
/// instruction set (the compilers would otherwise call them, compiled for the baseline).
/// Without optimisation (debug and sanitizer builds) they are plain functions: forced inlining
/// there multiplies the code, and with it the compile time, several times over.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__OPTIMIZE__)
#define SUBMOMENTS_KERNEL_INLINE [[gnu::always_inline]] inline
#define SUBMOMENTS_INLINE_LAMBDA __attribute__((always_inline))
#else
#define SUBMOMENTS_KERNEL_INLINE inline
#define SUBMOMENTS_INLINE_LAMBDA
#endif

template <class F, int... k>
SUBMOMENTS_KERNEL_INLINE void unrolled_sequence(F& f, std::integer_sequence<int, k...>) {
    (f(std::integral_constant<int, k>{}), ...);
}

/// f(std::integral_constant<int, k>{}) for k = 0 .. N-1: a loop unrolled before the compilers
/// see it, so that the arrays of vectors it indexes (decltype(k)::value) stay in registers; the
/// compilers unroll loops only after they have decided which arrays live in memory.
template <int N, class F>
SUBMOMENTS_KERNEL_INLINE void unrolled(F&& f) {
    unrolled_sequence(f, std::make_integer_sequence<int, N>{});
}

/// Lanes of a vector type: a double is a vector of one lane.
template <class V>
inline constexpr int lanes_of = sizeof(V) / sizeof(double);

// Vectors are passed by reference only: a vector argument or return value by value would
// have a calling convention that depends on the instruction set.

/// v = the W consecutive doubles at p (any alignment).
template <class V>
SUBMOMENTS_KERNEL_INLINE void load(V& v, const double* p) {
    std::memcpy(&v, p, sizeof(V));
}

/// The W lanes of v into out[0 .. W).
template <class V>
SUBMOMENTS_KERNEL_INLINE void store(const V& v, double* out) {
    std::memcpy(out, &v, sizeof(V));
}

/// out = |v| lane by lane, without branches: the sign bits cleared.
template <class V>
SUBMOMENTS_KERNEL_INLINE void absolute(V& out, const V& v) {
    if constexpr (lanes_of<V> == 1) {
        out = math::fabs(v);
    } else {
        using bits = decltype(v < v);  // the extension's signed 64-bit integer vector
        bits b;
        std::memcpy(&b, &v, sizeof(V));
        b &= ~(bits{} + std::numeric_limits<long long>::min());  // all but the sign bit
        std::memcpy(&out, &b, sizeof(V));
    }
}

SUBMOMENTS_VECTOR_CODE_END

}  // namespace submoments::detail
