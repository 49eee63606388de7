// SPDX-License-Identifier: MIT
#pragma once
// The compiled mode's gradient kernels of the built-in schemes, declared as moment_kernels.hpp declares
// their moments' kernels, one per degree 0 .. max_degree: the table run backwards
// (table_gradient.hpp), or for the B-spline schemes their quadrature (quadrature_gradient.hpp),
// which has no AVX-512 kernel (AVX2 serves there).

#include "moment_kernels.hpp"
#include "../gradients/quadrature_gradient.hpp"
#include "../gradients/table_gradient.hpp"

#define SUBMOMENTS_DETAIL_GRADIENT_KERNEL_FOR(isa, tag, d)                                   \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void gradient_job_##isa<::submoments::tag, d>( \
        const chunk_frame<::submoments::tag::support>&, int, const gradient_target&);
#define SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, d) \
    SUBMOMENTS_DETAIL_FOR_ISAS(SUBMOMENTS_DETAIL_GRADIENT_KERNEL_FOR, tag, d)
#define SUBMOMENTS_DETAIL_QUADRATURE_GRADIENT_baseline(tag, d)                                                 \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void quadrature_gradient_baseline<::submoments::tag::support, d>( \
        const chunk_frame<::submoments::tag::support>&, int, double*, double*);
#define SUBMOMENTS_DETAIL_QUADRATURE_GRADIENT_avx2(tag, d)                                                 \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void quadrature_gradient_avx2<::submoments::tag::support, d>( \
        const chunk_frame<::submoments::tag::support>&, int, double*, double*);
#define SUBMOMENTS_DETAIL_QUADRATURE_GRADIENT_avx512(tag, d)
#define SUBMOMENTS_DETAIL_QUADRATURE_GRADIENT_FOR(isa, tag, d) SUBMOMENTS_DETAIL_QUADRATURE_GRADIENT_##isa(tag, d)

// kind: 0 the table's kernel, 1 quadrature (the registry's quadrature flag).
#define SUBMOMENTS_DETAIL_GRADIENT_KERNEL_0(tag, d) SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, d)
#define SUBMOMENTS_DETAIL_GRADIENT_KERNEL_1(tag, d) \
    SUBMOMENTS_DETAIL_FOR_ISAS(SUBMOMENTS_DETAIL_QUADRATURE_GRADIENT_FOR, tag, d)
#define SUBMOMENTS_DETAIL_GRADIENT_JOBS_0(kind, tag) SUBMOMENTS_DETAIL_GRADIENT_KERNEL_##kind(tag, 0)
#define SUBMOMENTS_DETAIL_GRADIENT_JOBS_1(kind, tag) \
    SUBMOMENTS_DETAIL_GRADIENT_JOBS_0(kind, tag) SUBMOMENTS_DETAIL_GRADIENT_KERNEL_##kind(tag, 1)
#define SUBMOMENTS_DETAIL_GRADIENT_JOBS_2(kind, tag) \
    SUBMOMENTS_DETAIL_GRADIENT_JOBS_1(kind, tag) SUBMOMENTS_DETAIL_GRADIENT_KERNEL_##kind(tag, 2)
#define SUBMOMENTS_DETAIL_GRADIENT_JOBS_3(kind, tag) \
    SUBMOMENTS_DETAIL_GRADIENT_JOBS_2(kind, tag) SUBMOMENTS_DETAIL_GRADIENT_KERNEL_##kind(tag, 3)
#define SUBMOMENTS_DETAIL_SCHEME_GRADIENT_JOBS(tag, quadrature, max_degree) \
    SUBMOMENTS_DETAIL_GRADIENT_JOBS_##max_degree(quadrature, tag)

namespace submoments::detail {

SUBMOMENTS_BUILTIN_SCHEMES(SUBMOMENTS_DETAIL_SCHEME_GRADIENT_JOBS)

}  // namespace submoments::detail
