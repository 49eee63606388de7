#pragma once
/// @file
/// What can go wrong, and the optional-like result that carries it. Nothing in submoments throws.

#include <utility>

namespace submoments {

/// The outcome of an evaluation.
enum class status {
    ok,                ///< The value is valid.
    no_points,         ///< The point range is empty (n == 0).
    non_finite_input,  ///< A coordinate is NaN or infinite, or a moment overflowed the coordinate type.
    zero_area,         ///< centroid or mass_properties: the signed area is exactly zero (or so small
                       ///< that the centroid overflows), so there is no center to report.
};

/// A short English sentence that says what `s` means.
constexpr const char* describe(status s) {
    switch (s) {
        case status::ok: return "ok";
        case status::no_points: return "the curve has no control points";
        case status::non_finite_input: return "a coordinate is not finite, or a moment overflows";
        case status::zero_area: return "the curve encloses zero area, so it has no centroid";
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
    V&& value() && { return std::move(value_); }
    const V& operator*() const& { return value_; }
    V&& operator*() && { return std::move(value_); }
    const V* operator->() const { return &value_; }

private:
    V value_{};
    submoments::status status_ = status::ok;
};

}  // namespace submoments
