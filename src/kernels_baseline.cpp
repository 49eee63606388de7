// SPDX-License-Identifier: MIT
// The compiled mode's chunk kernels (moments, gradients, run-time schemes) for the baseline
// instruction set (detail/compiled/moment_kernels.hpp).
#define SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION template
#define SUBMOMENTS_DETAIL_KERNEL_ISA baseline
#include <submoments/detail/compiled/moment_kernels.hpp>
#include <submoments/detail/compiled/gradient_kernels.hpp>
#include <submoments/detail/compiled/runtime_kernels.hpp>
