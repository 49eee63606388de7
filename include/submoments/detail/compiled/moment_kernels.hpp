// SPDX-License-Identifier: MIT
#pragma once
// The compiled mode (the CMake target submoments::compiled defines SUBMOMENTS_COMPILED): the
// chunk kernels of the built-in schemes are declared here (their gradients' kernels in
// compiled_gradients.hpp, run-time schemes' in compiled_runtime.hpp, each included by the header
// that uses them, so that a unit parses only what it calls), as explicit
// instantiations compiled once into the library, instead of being compiled in every
// translation unit that evaluates them. They are most of a unit's compile time (the unrolled
// kernels, for three instruction sets); the rest of the library stays in the headers. Schemes
// generated for your own project are not in the library: their kernels are compiled where they
// are used, as without the compiled mode.
//
// The library's sources define SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION as `template` and include
// this header per instruction set; everyone else gets `extern template`.

#include "../../tables/builtin.hpp"
#include "../kernels/contract.hpp"

#ifndef SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION
#define SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION extern template
#endif

// One kernel (the job may hold commas) for every instruction set the build dispatches to, or
// only for SUBMOMENTS_DETAIL_KERNEL_ISA in the library's sources (a unit per instruction set).
#define SUBMOMENTS_DETAIL_TAG_KERNEL_FOR(isa, tag, ...)                                  \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void job_##isa<::submoments::tag, __VA_ARGS__>( \
        const chunk_frame<::submoments::tag::support>&, int, chunk_result&);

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

// A tag's jobs (contract.hpp): the table's moments of each degree 0 .. max_degree, and for the
// B-spline schemes quadrature through each degree 1 .. max_degree.
#define SUBMOMENTS_DETAIL_TABLE_JOBS_0(tag) SUBMOMENTS_DETAIL_TAG_KERNEL(tag, table_degree<0>)
#define SUBMOMENTS_DETAIL_TABLE_JOBS_1(tag) \
    SUBMOMENTS_DETAIL_TABLE_JOBS_0(tag) SUBMOMENTS_DETAIL_TAG_KERNEL(tag, table_degree<1>)
#define SUBMOMENTS_DETAIL_TABLE_JOBS_2(tag) \
    SUBMOMENTS_DETAIL_TABLE_JOBS_1(tag) SUBMOMENTS_DETAIL_TAG_KERNEL(tag, table_degree<2>)
#define SUBMOMENTS_DETAIL_TABLE_JOBS_3(tag) \
    SUBMOMENTS_DETAIL_TABLE_JOBS_2(tag) SUBMOMENTS_DETAIL_TAG_KERNEL(tag, table_degree<3>)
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

namespace submoments::detail {

SUBMOMENTS_BUILTIN_SCHEMES(SUBMOMENTS_DETAIL_SCHEME_JOBS)
}  // namespace submoments::detail
