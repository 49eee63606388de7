// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The moments and mass properties of a solid body: the prism of extruded_mass_properties
/// (extrusion.hpp) and the body enclosed by a subdivision surface (surface.hpp) return these.

#include <array>
#include <cassert>
#include <type_traits>

#include "detail/numeric/moment_index.hpp"
#include "detail/reason.hpp"
#include "status.hpp"

namespace submoments {

namespace detail {
struct moment_values;  // fills the values of the moment sets (detail code only)
}  // namespace detail

/// The raw moments M_{p,q,r} = ∫ x^p y^q z^r dV of a solid, p + q + r <= D (unit density).
/// A default-constructed set reads 0 everywhere.
template <class T, int D>
class solid_moment_set {
public:
    static constexpr int degree = D;

    /// M_{p,q,r}; requires p, q, r >= 0 and p + q + r <= D (checked by assert; otherwise 0).
    T operator()(int p, int q, int r) const {
        assert(p >= 0 && q >= 0 && r >= 0 && p + q + r <= D);
        if (p < 0 || q < 0 || r < 0 || p + q + r > D) return T(0);
        return values_[detail::solid_moment_index(p, q, r)];
    }

private:
    friend struct detail::moment_values;
    T values_[detail::solid_moment_count(D)] = {};
};

/// What a 3D rigid-body engine takes (PhysX's PxMassProperties, Jolt's MassProperties), for a
/// constant density.
template <class T>
struct solid_mass_data {
    T mass{};                   ///< density * volume
    std::array<T, 3> center{};  ///< the center of mass (the centroid of the volume)
    /// The inertia tensor about the center of mass, as PhysX and Jolt take it: I_xx =
    /// ∫ρ((y - cy)² + (z - cz)²) on the diagonal, the products of inertia negated off it,
    /// I_xy = -∫ρ(x - cx)(y - cy). Symmetric.
    std::array<std::array<T, 3>, 3> inertia{};
    /// The eigenvalues of `inertia`, largest first.
    std::array<T, 3> principal_moments{};
    /// A rotation (determinant +1) whose column k is the axis of principal_moments[k]:
    /// inertia = principal_axes * diag(principal_moments) * principal_axesᵀ.
    std::array<std::array<T, 3>, 3> principal_axes{};
};

namespace detail {
/// A body's results carry a sentence besides their status: the surfaces' first offending face,
/// edge or vertex of a bad mesh (here, with the types, so that every unit sees one layout).
template <class T, int D>
struct carries_reason<solid_moment_set<T, D>> : std::true_type {};
template <class T>
struct carries_reason<solid_mass_data<T>> : std::true_type {};
}  // namespace detail

}  // namespace submoments
