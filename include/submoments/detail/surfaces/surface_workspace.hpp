// SPDX-License-Identifier: MIT
#pragma once
// The arrays a call works in: one set per thread for floating point, kept between calls, so
// that a program that evaluates many meshes allocates (and faults in) them once; a fresh set
// for exact types, whose numbers would otherwise live as long as the thread.

#include "mesh_input.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

template <class C, class F>
auto with_workspace(F&& f) {
    if constexpr (surface_number<C>::exact) {
        surface_workspace<C> fresh;
        return f(fresh);
    } else {
        thread_local surface_workspace<C> kept;
        return f(kept);
    }
}

}  // namespace submoments::detail
