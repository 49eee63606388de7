// SPDX-License-Identifier: MIT
#pragma once
// From local moments (about a reference point, in the arithmetic C) to what moments(),
// centroid() and central_moments() return, rounded once to the coordinate type T. The result
// types are the public headers'; they come in as template arguments (filled through
// moment_values), so that nothing here includes a public header.

#include <array>
#include <cstddef>
#include <utility>

#include "../../status.hpp"
#include "../numeric/moment_index.hpp"
#include "../numeric/moment_shift.hpp"
#include "../numeric/moment_values.hpp"
#include "evaluate.hpp"
#include "local_centroid.hpp"

namespace submoments::detail {

/// The raw moments about the origin: the local moments shifted back from the reference point,
/// rounded to T. `Set` is moment_set<T, D>.
template <class Set, class T, class C, int D>
result<Set> moments_result(const local_moments<C, D>& local) {
    using R = result<Set>;
    if (local.state != status::ok) return R(local.state);
    C raw[moment_count(D)];
    shift_moments<D>(local.m, local.ref_x, local.ref_y, raw);
    Set set;
    auto& values = moment_values::of(set);
    for (int mu = 0; mu < moment_count(D); ++mu) {
        if (!evaluator<T>::finite(raw[mu]) || !evaluator<T>::narrow(raw[mu], values[mu])) {
            return R(status::non_finite_input);
        }
    }
    return R(std::move(set));
}

/// The area alone, M_{0,0} (a zero area is a valid value).
template <class T, class C, int D>
result<T> area_result(const local_moments<C, D>& local) {
    if (local.state != status::ok) return result<T>(local.state);
    T a;
    if (!evaluator<T>::finite(local.m[0]) || !evaluator<T>::narrow(local.m[0], a))
        return result<T>(status::non_finite_input);
    return result<T>(a);
}

template <class T, class C, int D>
result<std::array<T, 2>> centroid_result(const local_moments<C, D>& local) {
    const auto c = local_centroid<T>(local);
    return c.state == status::ok ? result<std::array<T, 2>>(c.center) : result<std::array<T, 2>>(c.state);
}

/// mu_{p,q} from the moments about the reference point r: with the centroid c' = c - r in that
/// frame, x - cx = (x - r_x) - c'_x, so the binomial shift by -c' gives them directly; no raw
/// moment about the origin (and no cancellation against it) is ever formed. `Set` is
/// central_moment_set<T, D> (fields area and center).
template <class Set, class T, class C, int D>
result<Set> central_result(const local_moments<C, D>& local) {
    static_assert(D >= 1, "submoments: central moments need D >= 1 (the centroid)");
    using R = result<Set>;
    const auto c = local_centroid<T>(local);
    if (c.state != status::ok) return R(c.state);
    C mu[moment_count(D)];
    shift_moments<D>(local.m, C(-c.x), C(-c.y), mu);
    mu[moment_index(0, 0)] = local(0, 0);
    mu[moment_index(1, 0)] = 0;
    mu[moment_index(0, 1)] = 0;
    Set set;
    set.center = c.center;
    auto& values = moment_values::of(set);
    for (int i = 0; i < moment_count(D); ++i) {
        if (!evaluator<T>::finite(mu[i]) || !evaluator<T>::narrow(mu[i], values[i])) return R(status::non_finite_input);
    }
    set.area = values[0];
    return R(std::move(set));
}

}  // namespace submoments::detail
