// SPDX-License-Identifier: MIT
#pragma once
// The compiled mode's kernels of schemes solved at run time (runtime_kernel.hpp), declared as
// moment_kernels.hpp declares the built-in schemes': each degree 0 .. runtime_max_degree, and
// quadrature of each B-spline order 2 .. runtime_quadrature_orders through each degree.

#include "moment_kernels.hpp"
#include "../kernels/runtime_kernel.hpp"

#define SUBMOMENTS_DETAIL_RUNTIME_KERNEL_FOR(isa, ...)                        \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void runtime_job_##isa<__VA_ARGS__>( \
        const runtime_table&, const chunk_frame<runtime_table::support>&, int, chunk_result&);
#define SUBMOMENTS_DETAIL_RUNTIME_KERNEL(...) SUBMOMENTS_DETAIL_FOR_ISAS(SUBMOMENTS_DETAIL_RUNTIME_KERNEL_FOR, __VA_ARGS__)
#define SUBMOMENTS_DETAIL_RUNTIME_QUADRATURE(m)                \
    SUBMOMENTS_DETAIL_RUNTIME_KERNEL(bspline_quadrature<m, 1>) \
    SUBMOMENTS_DETAIL_RUNTIME_KERNEL(bspline_quadrature<m, 2>) \
    SUBMOMENTS_DETAIL_RUNTIME_KERNEL(bspline_quadrature<m, 3>)

namespace submoments::detail {

static_assert(runtime_max_degree == 3 && runtime_quadrature_orders == 6,
              "the run-time jobs below list degrees 0 .. 3 and B-spline orders 2 .. 6");

SUBMOMENTS_DETAIL_RUNTIME_KERNEL(table_degree<0>)
SUBMOMENTS_DETAIL_RUNTIME_KERNEL(table_degree<1>)
SUBMOMENTS_DETAIL_RUNTIME_KERNEL(table_degree<2>)
SUBMOMENTS_DETAIL_RUNTIME_KERNEL(table_degree<3>)
SUBMOMENTS_DETAIL_RUNTIME_QUADRATURE(2)
SUBMOMENTS_DETAIL_RUNTIME_QUADRATURE(3)
SUBMOMENTS_DETAIL_RUNTIME_QUADRATURE(4)
SUBMOMENTS_DETAIL_RUNTIME_QUADRATURE(5)
SUBMOMENTS_DETAIL_RUNTIME_QUADRATURE(6)

}  // namespace submoments::detail
