#pragma once
/// @file
/// What can go wrong, and the optional-like result that carries it. Nothing in submoments throws.

#include <utility>

namespace submoments {

/// The outcome of an evaluation.
enum class status {
    ok,                ///< The value is valid.
    no_points,         ///< The point range is empty (n == 0).
    /// A coordinate is NaN or infinite (or a density or an extrusion bound is), or a result
    /// does not fit the coordinate type: a moment or derived value overflowed to infinity
    /// although every input was finite (e.g. float coordinates of size 1e20, whose area exceeds
    /// the range of float, or double coordinates of size 1e80, whose second moments do).
    /// Either way the input cannot be evaluated in T; convert to double or mpq_class.
    non_finite_input,
    /// centroid, central_moments, mass_properties, shape_moments or extruded_mass_properties:
    /// there is no area to divide by, so no division by zero (nor by rounding noise) happens.
    /// For mpq_class the area is exactly zero; for float and double, |area| is at or below the
    /// rounding bound of its own computation (a small multiple of eps times the sum of the
    /// magnitudes of the terms that make it up; collinear or coincident control points, for
    /// instance), or so small that the centroid overflows. The value is never a centroid made
    /// of rounding noise. area() and moments() report a zero area as a valid value, never as
    /// this status.
    zero_area,
    /// A scheme solved at run time (custom.hpp) holds no table for this call: solving it failed
    /// (custom_scheme::error() says why), or it was solved to a lower degree than asked for.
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
    not_converged,
};

/// A short English sentence that says what `s` means.
constexpr const char* describe(status s) {
    switch (s) {
        case status::ok: return "ok";
        case status::no_points: return "the curve has no control points";
        case status::non_finite_input: return "a coordinate is not finite, or a moment overflows";
        case status::zero_area: return "the curve encloses zero area, so it has no centroid";
        case status::no_table: return "the scheme has no table for this degree (it failed to solve, or was solved to a lower degree)";
        case status::empty_extent: return "the extrusion extent is empty: z1 must exceed z0";
        case status::unreachable: return "the target cannot be reached: the free control points cannot change the kept moments (all pinned, an invalid pin or weight, a degenerate curve), or no scale of the right kind gives the area";
        case status::not_converged: return "the kept moments could not be reached by small moves of the free control points";
    }
    return "unknown status";
}

/// A value together with the status of its evaluation, like std::optional but saying why.
/// The value is always initialised (to zeros when the status is not ok), so reading it is never
/// undefined behaviour; it is meaningful only when `status() == status::ok`.
template <class V>
class result {
public:
    explicit result(V value) : value_(std::move(value)) {}
    explicit result(submoments::status s) : status_(s) {}

    /// True when the status is ok.
    explicit operator bool() const { return status_ == status::ok; }
    submoments::status status() const { return status_; }

    const V& value() const& { return value_; }
    /// By value from a temporary, so that `for (auto c : *centroid(p))` does not dangle.
    V value() && { return std::move(value_); }
    const V& operator*() const& { return value_; }
    /// By value from a temporary, as value() &&.
    V operator*() && { return std::move(value_); }
    const V* operator->() const { return &value_; }

private:
    V value_{};
    submoments::status status_ = status::ok;
};

}  // namespace submoments
