#pragma once
// The compiled mode's gradient kernels of the built-in schemes (table_gradient.hpp), declared as
// compiled.hpp declares their moments' kernels: one per degree 0 .. max_degree.

#include "compiled.hpp"
#include "table_gradient.hpp"

#define SUBMOMENTS_DETAIL_GRADIENT_KERNEL_FOR(isa, tag, d)                                   \
    SUBMOMENTS_DETAIL_KERNEL_INSTANTIATION void gradient_job_##isa<::submoments::tag, d>( \
        const chunk_frame<::submoments::tag::support>&, int, const gradient_target&);
#define SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, d) \
    SUBMOMENTS_DETAIL_FOR_ISAS(SUBMOMENTS_DETAIL_GRADIENT_KERNEL_FOR, tag, d)
#define SUBMOMENTS_DETAIL_GRADIENT_JOBS_0(tag) SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, 0)
#define SUBMOMENTS_DETAIL_GRADIENT_JOBS_1(tag) \
    SUBMOMENTS_DETAIL_GRADIENT_JOBS_0(tag) SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, 1)
#define SUBMOMENTS_DETAIL_GRADIENT_JOBS_2(tag) \
    SUBMOMENTS_DETAIL_GRADIENT_JOBS_1(tag) SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, 2)
#define SUBMOMENTS_DETAIL_GRADIENT_JOBS_3(tag) \
    SUBMOMENTS_DETAIL_GRADIENT_JOBS_2(tag) SUBMOMENTS_DETAIL_GRADIENT_KERNEL(tag, 3)
#define SUBMOMENTS_DETAIL_SCHEME_GRADIENT_JOBS(tag, quadrature, max_degree) \
    SUBMOMENTS_DETAIL_GRADIENT_JOBS_##max_degree(tag)

namespace submoments::detail {

SUBMOMENTS_BUILTIN_SCHEMES(SUBMOMENTS_DETAIL_SCHEME_GRADIENT_JOBS)

}  // namespace submoments::detail
