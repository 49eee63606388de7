// SPDX-License-Identifier: MIT
#pragma once
// The values of the surface and polyhedron functions carry a sentence besides their status
// (status.hpp's carries_reason): the first offending face, edge or vertex of a bad mesh.

#include "../../solid.hpp"
#include "../../status.hpp"
#include "../reason.hpp"

namespace submoments {
template <class T>
struct polygon_mesh;
}  // namespace submoments

namespace submoments::detail {

template <class T, int D>
struct carries_reason<solid_moment_set<T, D>> : std::true_type {};
template <class T>
struct carries_reason<solid_mass_data<T>> : std::true_type {};
template <class T>
struct carries_reason<polygon_mesh<T>> : std::true_type {};

}  // namespace submoments::detail
