// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What can go wrong, and the one result type that carries it. Nothing in submoments throws
/// (but std::bad_alloc from the calls that allocate: solving, meshes, gradients' vectors).

#include <string_view>
#include <type_traits>
#include <utility>

#include "detail/reason_storage.hpp"

namespace submoments {

/// The outcome of a call.
enum class status {
    ok,                ///< The value is valid.
    no_points,         ///< The point range is empty (n == 0), or a mesh has no faces.
    /// A coordinate is NaN or infinite (or a density or an extrusion bound is), or a result
    /// does not fit the coordinate type: a moment or derived value overflowed to infinity
    /// although every input was finite (e.g. float coordinates of size 1e20, whose area exceeds
    /// the range of float, or double coordinates of size 1e80, whose second moments do).
    /// Either way the input cannot be evaluated in T; convert to double or mpq_class.
    non_finite_input,
    /// There is no area (for surfaces: no volume) to divide by, so no centroid: asked of
    /// centroid, central_moments, mass_properties, shape_moments, extruded_mass_properties, the
    /// design functions, preserve_moments (its reference) and surface_mass_properties. No
    /// division by zero (nor by rounding noise) happens. For mpq_class the area is exactly
    /// zero; for float and double, |area| is at or below the rounding bound of its own
    /// computation (a small multiple of eps times the sum of the magnitudes of the terms that
    /// make it up; collinear or coincident control points, for instance), or so small that the
    /// centroid overflows. area() and moments() report a zero area as a valid value.
    zero_area,
    /// The scheme holds no table for this call: a scheme solved at run time (custom.hpp) was
    /// solved to a lower degree than asked for, or holds no scheme at all.
    no_table,
    /// extruded_mass_properties: the extent [z0, z1] holds no volume (z1 <= z0). A reversed
    /// extent is not taken for its reversal: it is more likely a mistake than a wish.
    empty_extent,
    /// The target cannot be reached. preserve_moments: the free control points cannot change
    /// the kept moments independently (every point pinned, a pinned index or a weight that is
    /// invalid, or a degenerate curve). scaled_to_area: the target area has the other sign or is
    /// zero, or (mpq_class) the scale it needs is irrational.
    unreachable,
    /// preserve_moments: the iterations stopped short of the tolerance; the kept moments are
    /// too far from the reference's to be reached by moving these points a little.
    /// moments_in_tension: no rational function of the tension fits within its bound.
    not_converged,
    /// solve_scheme, moments_in_tension: the mask (or the family at this tension) is no scheme
    /// the solver handles; message() says why (not symmetric, weights that do not sum to 1 on
    /// each residue class, a nullspace of E - I of another dimension, an unknown family, ...).
    no_scheme,
    /// parse_mask, parse_rational: the text is not a list of rationals; message() names the
    /// item.
    malformed_text,
    /// Surfaces: the mesh is not closed, oriented and manifold (a boundary edge, an edge of
    /// more than two faces, faces of opposite orientation across an edge, a vertex whose faces
    /// do not form one fan, a face with fewer than three corners, a repeated or out-of-range
    /// index); message() names the first offending face, edge or vertex.
    invalid_mesh,
    /// Surfaces: a vertex valence or a face size beyond the tables, or (Loop) a face that is
    /// not a triangle; message() names it.
    unsupported_mesh,
    /// Surfaces, mpq_class: the scheme's weights at some vertex or face are irrational (Loop's
    /// and Doo-Sabin's involve cos(2 pi / n), rational only for n = 3, 4, 6), so no exact
    /// answer exists in the rationals; message() names the vertex or face. Use double.
    irrational_weights,
};

/// A short English sentence that says what `s` means.
constexpr const char* describe(status s) {
    switch (s) {
        case status::ok: return "ok";
        case status::no_points: return "there are no control points (or no faces), or nothing was computed yet";
        case status::non_finite_input: return "a coordinate is not finite, or a moment overflows";
        case status::zero_area: return "the region encloses zero area (or volume), so it has no centroid";
        case status::no_table: return "the scheme has no table for this degree (it was solved to a lower degree, or not at all)";
        case status::empty_extent: return "the extrusion extent is empty: z1 must exceed z0";
        case status::unreachable: return "the target cannot be reached: the free control points cannot change the kept moments (all pinned, an invalid pin or weight, a degenerate curve), or no scale of the right kind gives the area";
        case status::not_converged: return "the iteration did not reach its tolerance";
        case status::no_scheme: return "the mask is not a subdivision scheme the solver handles";
        case status::malformed_text: return "the text is not a list of rational numbers";
        case status::invalid_mesh: return "the mesh is not a closed, oriented, manifold surface";
        case status::unsupported_mesh: return "a vertex valence or face size is beyond the scheme's tables";
        case status::irrational_weights: return "the scheme's weights are irrational here, so there is no exact rational answer";
    }
    return "unknown status";
}

/// A value together with the status of the call that made it, like std::optional but saying
/// why. Every call of submoments that can fail returns one.
///
///     auto m = submoments::mass_properties(submoments::cubic_bspline, points);
///     if (m) use(m->mass);                        // status() == status::ok
///     else   log(m.message());                    // one sentence
///
/// The value is always initialised (default-constructed, so zeros, when the status is not ok),
/// so reading it is never undefined behaviour; it is meaningful only when `status() ==
/// status::ok`. A default-constructed result is not ok (no_points), so that an array of them
/// reads as "not computed" until it is filled.
template <class V>
class result : private detail::reason_storage<detail::carries_reason<V>::value> {
    using reason_base = detail::reason_storage<detail::carries_reason<V>::value>;

public:
    result() = default;
    explicit result(V value) : value_(std::move(value)), status_(status::ok) {}
    explicit result(submoments::status s) : status_(s) {}
    /// A failure with its own sentence (values that carry one: see carries_reason).
    template <class Reason, class = std::enable_if_t<detail::carries_reason<V>::value && sizeof(Reason) != 0>>
    result(submoments::status s, Reason&& reason) : reason_base{std::forward<Reason>(reason)}, status_(s) {}

    /// True when the status is ok.
    explicit operator bool() const { return status_ == status::ok; }
    submoments::status status() const { return status_; }
    /// One sentence: the call's own reason when it gave one, else describe(status()).
    std::string_view message() const {
        const std::string_view own = reason_base::reason();
        return own.empty() ? std::string_view(describe(status_)) : own;
    }

    const V& value() const& { return value_; }
    /// By value from a temporary, so that `for (auto c : *centroid(s, p))` does not dangle.
    V value() && { return std::move(value_); }
    const V& operator*() const& { return value_; }
    /// By value from a temporary, as value() &&.
    V operator*() && { return std::move(value_); }
    const V* operator->() const { return &value_; }

private:
    V value_{};
    submoments::status status_ = status::no_points;
};

}  // namespace submoments
