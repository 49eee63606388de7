#pragma once
// The compiled mode (the CMake target submoments::compiled defines SUBMOMENTS_COMPILED): the
// chunk kernels of the built-in schemes (moments and gradients) and of run-time schemes are
// declared here, as explicit
// instantiations compiled once into the library, instead of being compiled in every
// translation unit that evaluates them. They are most of a unit's compile time (the unrolled
// kernels, for three instruction sets); the rest of the library stays in the headers. Schemes
// generated for your own project are not in the library: their kernels are compiled where they
// are used, as without the compiled mode.
//
// The library's sources define SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION as `template` and include
// this header per instruction set; everyone else gets `extern template`.

#include "../tables/builtin.hpp"
#include "contract.hpp"
#include "runtime_kernel.hpp"
#include "table_gradient.hpp"

#ifndef SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION
#define SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION extern template
#endif

// One kernel (the job may hold commas) for every instruction set the build dispatches to, or
// only for SUBMOMENTS_DETAIL_KERNEL_ISA in the library's sources (a unit per instruction set).
#define SUBMOMENTS_DETAIL_TAG_KERNEL_FOR(isa, tag, ...)                                  \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void job_##isa<::submoments::tag, __VA_ARGS__>( \
        const chunk_frame<::submoments::tag::support>&, int, chunk_result&);
#define SUBMOMENTS_DETAIL_GRADIENT_KERNEL_FOR(isa, tag, d)                                          \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void gradient_job_##isa<::submoments::tag, d>( \
        const chunk_frame<::submoments::tag::support>&, int, const gradient_target&);
#define SUBMOMENTS_DETAIL_RUNTIME_KERNEL_FOR(isa, ...)                        \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void runtime_job_##isa<__VA_ARGS__>( \
        const runtime_table&, const chunk_frame<runtime_table::support>&, int, chunk_result&);

#if defined(SUBMOMENTS_DETAIL_KERNEL_ISA)
#define SUBMOMENTS_DETAIL_FOR_ISAS(M, ...) SUBMOMENTS_DETAIL_FOR_ISA(M, SUBMOMENTS_DETAIL_KERNEL_ISA, __VA_ARGS__)
#define SUBMOMENTS_DETAIL_FOR_ISA(M, isa, ...) M(isa, __VA_ARGS__)
#elif SUBMOMENTS_X86_DISPATCH
#define SUBMOMENTS_DETAIL_FOR_ISAS(M, ...) M(baseline, __VA_ARGS__) M(avx2, __VA_ARGS__) M(avx512, __VA_ARGS__)
#else
#define SUBMOMENTS_DETAIL_FOR_ISAS(M, ...) M(baseline, __VA_ARGS__)
#endif
#define SUBMOMENTS_DETAIL_TAG_KERNEL(tag, ...) \
    SUBMOMENTS_DETAIL_FOR_ISAS(SUBMOMENTS_DETAIL_TAG_KERNEL_FOR, tag, __VA_ARGS__)
#define SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, d) \
    SUBMOMENTS_DETAIL_FOR_ISAS(SUBMOMENTS_DETAIL_GRADIENT_KERNEL_FOR, tag, d)
#define SUBMOMENTS_DETAIL_RUNTIME_KERNEL(...) SUBMOMENTS_DETAIL_FOR_ISAS(SUBMOMENTS_DETAIL_RUNTIME_KERNEL_FOR, __VA_ARGS__)

// A tag's jobs (contract.hpp, table_gradient.hpp): the table's moments of each degree
// 0 .. max_degree and their gradients, and for the B-spline schemes quadrature through each
// degree 1 .. max_degree.
#define SUBMOMENTS_DETAIL_DEGREE_JOBS(tag, d) \
    SUBMOMENTS_DETAIL_TAG_KERNEL(tag, table_degree<d>) SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, d)
#define SUBMOMENTS_DETAIL_TABLE_JOBS_0(tag) SUBMOMENTS_DETAIL_DEGREE_JOBS(tag, 0)
#define SUBMOMENTS_DETAIL_TABLE_JOBS_1(tag) SUBMOMENTS_DETAIL_TABLE_JOBS_0(tag) SUBMOMENTS_DETAIL_DEGREE_JOBS(tag, 1)
#define SUBMOMENTS_DETAIL_TABLE_JOBS_2(tag) SUBMOMENTS_DETAIL_TABLE_JOBS_1(tag) SUBMOMENTS_DETAIL_DEGREE_JOBS(tag, 2)
#define SUBMOMENTS_DETAIL_TABLE_JOBS_3(tag) SUBMOMENTS_DETAIL_TABLE_JOBS_2(tag) SUBMOMENTS_DETAIL_DEGREE_JOBS(tag, 3)
#define SUBMOMENTS_DETAIL_QUADRATURE_JOBS_0_0(tag)
#define SUBMOMENTS_DETAIL_QUADRATURE_JOBS_0_1(tag)
#define SUBMOMENTS_DETAIL_QUADRATURE_JOBS_0_2(tag)
#define SUBMOMENTS_DETAIL_QUADRATURE_JOBS_0_3(tag)
#define SUBMOMENTS_DETAIL_QUADRATURE_JOBS_1_0(tag)
#define SUBMOMENTS_DETAIL_QUADRATURE_JOBS_1_1(tag) SUBMOMENTS_DETAIL_TAG_KERNEL(tag, quadrature_to<1>)
#define SUBMOMENTS_DETAIL_QUADRATURE_JOBS_1_2(tag) \
    SUBMOMENTS_DETAIL_QUADRATURE_JOBS_1_1(tag) SUBMOMENTS_DETAIL_TAG_KERNEL(tag, quadrature_to<2>)
#define SUBMOMENTS_DETAIL_QUADRATURE_JOBS_1_3(tag) \
    SUBMOMENTS_DETAIL_QUADRATURE_JOBS_1_2(tag) SUBMOMENTS_DETAIL_TAG_KERNEL(tag, quadrature_to<3>)
#define SUBMOMENTS_DETAIL_SCHEME_JOBS(tag, quadrature, max_degree) \
    SUBMOMENTS_DETAIL_TABLE_JOBS_##max_degree(tag) SUBMOMENTS_DETAIL_QUADRATURE_JOBS_##quadrature##_##max_degree(tag)

// A run-time scheme's jobs (runtime_kernel.hpp): each degree 0 .. runtime_max_degree, and
// quadrature of each B-spline order 2 .. runtime_quadrature_orders through each degree.
#define SUBMOMENTS_DETAIL_RUNTIME_QUADRATURE(m)                \
    SUBMOMENTS_DETAIL_RUNTIME_KERNEL(bspline_quadrature<m, 1>) \
    SUBMOMENTS_DETAIL_RUNTIME_KERNEL(bspline_quadrature<m, 2>) \
    SUBMOMENTS_DETAIL_RUNTIME_KERNEL(bspline_quadrature<m, 3>)

namespace submoments::detail {

static_assert(runtime_max_degree == 3 && runtime_quadrature_orders == 6,
              "the run-time jobs below list degrees 0 .. 3 and B-spline orders 2 .. 6");

SUBMOMENTS_BUILTIN_SCHEMES(SUBMOMENTS_DETAIL_SCHEME_JOBS)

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
