// SPDX-License-Identifier: MIT
// The compiled mode's chunk kernels (moments, gradients, run-time schemes) for the avx2
// instruction set (detail/compiled/moment_kernels.hpp), on the builds that dispatch to it.
#include <submoments/detail/kernels/dispatch.hpp>

#if SUBMOMENTS_X86_DISPATCH
#define SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION template
#define SUBMOMENTS_DETAIL_KERNEL_ISA avx2
#include <submoments/detail/compiled/moment_kernels.hpp>
#include <submoments/detail/compiled/gradient_kernels.hpp>
#include <submoments/detail/compiled/runtime_kernels.hpp>
#endif
