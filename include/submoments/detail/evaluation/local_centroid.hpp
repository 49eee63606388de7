// SPDX-License-Identifier: MIT
#pragma once
// What centroid, central_moments and mass_properties all need first: the status of the
// evaluation and the centroid, both in the local frame and rounded to T.

#include <array>
#include <cstddef>

#include "../../status.hpp"
#include "evaluate.hpp"

namespace submoments::detail {

/// The centroid of local moments; valid only when `state` is ok.
template <class T, class C>
struct local_centroid_result {
    submoments::status state = status::ok;
    C x = 0;                    ///< M'_{1,0} / M'_{0,0}: relative to the reference point
    C y = 0;                    ///< M'_{0,1} / M'_{0,0}
    std::array<T, 2> center{};  ///< (ref_x + x, ref_y + y), rounded to T
};

/// The status is that of the evaluation when it is not ok, and zero_area when the local area
/// is degenerate or the center does not fit T (see status::zero_area); otherwise ok.
template <class T, class C, int D>
local_centroid_result<T, C> local_centroid(const local_moments<C, D>& local) {
    static_assert(D >= 1, "submoments: the centroid needs the moments of degree 1");
    local_centroid_result<T, C> r;
    if (local.state != status::ok) {
        r.state = local.state;
        return r;
    }
    if (local.degenerate()) {
        r.state = status::zero_area;
        return r;
    }
    r.x = local(1, 0) / local(0, 0);
    r.y = local(0, 1) / local(0, 0);
    const C center[2] = {local.ref_x + r.x, local.ref_y + r.y};
    for (int i = 0; i < 2; ++i) {
        if (!evaluator<T>::finite(center[i]) || !evaluator<T>::narrow(center[i], r.center[static_cast<std::size_t>(i)])) {
            r.state = status::zero_area;  // the area is so small that the center overflows
            return r;
        }
    }
    return r;
}

}  // namespace submoments::detail
