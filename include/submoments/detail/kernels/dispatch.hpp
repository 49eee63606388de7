// SPDX-License-Identifier: MIT
#pragma once
// Which vector instructions the running CPU offers, asked once. Only x86-64 with GCC or Clang
// dispatches (target attributes and __builtin_cpu_supports); everything else, and any build
// with SUBMOMENTS_NO_DISPATCH defined, takes the baseline kernels.

namespace submoments::detail {

#if !defined(SUBMOMENTS_NO_DISPATCH) && (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define SUBMOMENTS_X86_DISPATCH 1
#else
#define SUBMOMENTS_X86_DISPATCH 0
#endif

/// Instruction sets the kernels are compiled for, in increasing order.
enum class isa { baseline, avx2, avx512 };

/// The widest of them the CPU supports (baseline where there is no dispatch).
inline isa detected_isa() {
#if SUBMOMENTS_X86_DISPATCH
    static const isa level = [] {
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) return isa::avx512;
        if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return isa::avx2;
        return isa::baseline;
    }();
    return level;
#else
    return isa::baseline;
#endif
}

}  // namespace submoments::detail
