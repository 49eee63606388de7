// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Many bodies in one call: the area, moments or mass properties of each of a range of curves,
/// each curve its own body (not the holes of one region, which a range of curves means to the
/// single calls), into the caller's array of results. For physics and game engines that update
/// many outlines per frame:
///
///     std::vector<std::vector<b2Vec2>> outlines = ...;          // one per body
///     std::vector<submoments::result<submoments::mass_data<float>>> mass(outlines.size());
///     submoments::mass_properties_batch(submoments::cubic_bspline, outlines, mass.data(), 2.0f);
///
/// No allocation and no threads of their own: an engine's job system can pass any sub-range on
/// its own (a span of the bodies and the matching part of the results). Every result equals the
/// single call's for that body (the same status, the same value bit for bit).

#include <cstddef>

#include "area.hpp"
#include "detail/points/body_access.hpp"
#include "mass_properties.hpp"
#include "moments.hpp"
#include "points.hpp"
#include "status.hpp"

namespace submoments {

/// A view of `count` bodies of `n` points each, stored back to back as interleaved coordinates
/// (x0, y0, x1, y1, ... of body 0, then of body 1, ...: the layout of an array of shape
/// (count, n, 2)); the bodies of a batch call.
template <class T>
using interleaved_body_view = detail::interleaved_body_list<T>;

/// The bodies at xy[0 .. 2 n count), n points each.
template <class T>
interleaved_body_view<T> interleaved_bodies(const T* xy, std::size_t count, std::size_t n) {
    return interleaved_body_view<T>(xy, count, n);
}

/// mass_properties(scheme, bodies[i], density) into out[i] for every body i: `bodies` a
/// contiguous range of point ranges (std::vector<std::vector<b2Vec2>>, an array of spans) or
/// interleaved_bodies(xy, count, n); `out` the caller's array of as many results. Returns the
/// number of results that are ok.
template <class Scheme, class Bodies, class T = typename detail::body_coordinate<Bodies>::type>
std::size_t mass_properties_batch(const Scheme& scheme, const Bodies& bodies, result<mass_data<T>>* out,
                                  const T& density = T(1)) {
    detail::check_bodies<Bodies>();
    const detail::body_access<Bodies> b(bodies);
    std::size_t ok = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
        out[i] = mass_properties(scheme, b.body(i), density);
        ok += out[i].status() == status::ok;
    }
    return ok;
}

/// area(scheme, bodies[i]) into out[i] for every body i (bodies as for mass_properties_batch).
/// Returns the number of results that are ok.
template <class Scheme, class Bodies, class T = typename detail::body_coordinate<Bodies>::type>
std::size_t area_batch(const Scheme& scheme, const Bodies& bodies, result<T>* out) {
    detail::check_bodies<Bodies>();
    const detail::body_access<Bodies> b(bodies);
    std::size_t ok = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
        out[i] = area(scheme, b.body(i));
        ok += out[i].status() == status::ok;
    }
    return ok;
}

/// moments<D>(scheme, bodies[i]) into out[i] for every body i (bodies as for
/// mass_properties_batch). Returns the number of results that are ok.
template <int D, class Scheme, class Bodies, class T = typename detail::body_coordinate<Bodies>::type>
std::size_t moments_batch(const Scheme& scheme, const Bodies& bodies, result<moment_set<T, D>>* out) {
    detail::check_bodies<Bodies>();
    const detail::body_access<Bodies> b(bodies);
    std::size_t ok = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
        out[i] = moments<D>(scheme, b.body(i));
        ok += out[i].status() == status::ok;
    }
    return ok;
}

}  // namespace submoments
