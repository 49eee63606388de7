// The compiled mode's chunk kernels (moments, gradients, run-time schemes) for the baseline
// instruction set (detail/compiled.hpp).
#define SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION template
#define SUBMOMENTS_DETAIL_KERNEL_ISA baseline
#include <submoments/detail/compiled.hpp>
#include <submoments/detail/compiled_gradients.hpp>
#include <submoments/detail/compiled_runtime.hpp>
