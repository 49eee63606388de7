// SPDX-License-Identifier: MIT
#pragma once
// One subdivision step of a closed curve, or of each curve of a range, for subdivide
// (subdivide.hpp); and the mask of the scheme passed to it (a generated tag's here, custom.hpp
// specialises scheme_mask for schemes solved at run time).

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "../evaluation/evaluate.hpp"
#include "../points/point_access.hpp"

namespace submoments::detail {


/// One subdivision step of one curve (see subdivide_with).
template <class Points>
auto subdivide_curve(const std::int64_t* mask_numerators, std::int64_t mask_denominator, int mask_size, int k,
                     const Points& points) {
    using access = point_access<Points>;
    using T = typename access::value_type;
    check_coordinate<T>();
    const int m = mask_size - 1;
    const int h = (m + 1) / 2;
    const access p(points);
    const std::size_t n = p.size();
    const auto arity = static_cast<std::size_t>(k);
    std::vector<std::array<T, 2>> q(arity * n);
    for (std::size_t i = 0; i < arity * n; ++i) {
        T x(0);
        T y(0);
        // h + i - j = k * (base + r) with base = i / k and r = (h + i % k - j) / k.
        const std::size_t base = i / arity;
        const int phase = static_cast<int>(i % arity);
        for (int j = (h + phase) % k; j <= m; j += k) {
            if (mask_numerators[j] == 0) continue;
            const int r = (h + phase - j) / k;  // in [-m/k, m/k]
            // (base + r) mod n without negative intermediates.
            const std::size_t shift = static_cast<std::size_t>(r + m) % n;
            const std::size_t at = (base % n + shift + n - static_cast<std::size_t>(m) % n) % n;
            // Weight 1 stays exactly 1, so interpolatory schemes keep their old points exactly.
            const T weight = static_cast<T>(mask_numerators[j]) / static_cast<T>(mask_denominator);
            x += weight * p.x(at);
            y += weight * p.y(at);
        }
        q[i] = {x, y};
    }
    return q;
}

/// One subdivision step with the mask a_j = mask_numerators[j] / mask_denominator, j = 0 .. m;
/// of each curve, for a range of curves.
template <class Points>
auto subdivide_with(const std::int64_t* mask_numerators, std::int64_t mask_denominator, int mask_size, int k,
                    const Points& points) {
    check_point_range<Points>();
    if constexpr (is_curve_range<Points>) {
        using curve = typename range_element<Points>::type;
        std::vector<std::vector<std::array<coordinate_t<Points>, 2>>> finer;
        const curve* curves = std::data(points);
        for (std::size_t i = 0; i < std::size(points); ++i)
            finer.push_back(subdivide_with(mask_numerators, mask_denominator, mask_size, k, curves[i]));
        return finer;
    } else {
        return subdivide_curve(mask_numerators, mask_denominator, mask_size, k, points);
    }
}

/// The points of one curve, or of each curve of a range, copied into the type subdivide_with
/// returns (no step).
template <class Points>
auto copied_curves(const Points& points) {
    check_point_range<Points>();
    if constexpr (is_curve_range<Points>) {
        using curve = typename range_element<Points>::type;
        std::vector<std::vector<std::array<coordinate_t<Points>, 2>>> copy;
        const curve* curves = std::data(points);
        for (std::size_t i = 0; i < std::size(points); ++i) copy.push_back(copied_curves(curves[i]));
        return copy;
    } else {
        using access = point_access<Points>;
        using T = typename access::value_type;
        check_coordinate<T>();
        const access p(points);
        std::vector<std::array<T, 2>> copy(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) copy[i] = {T(p.x(i)), T(p.y(i))};
        return copy;
    }
}

/// The subdivision mask a_j = numerators[j] / denominator, j < size, and the arity of a scheme.
template <class Scheme, class = void>
struct scheme_mask {
    static constexpr bool is_scheme = false;
};

template <class Scheme>
struct scheme_mask<Scheme, std::void_t<decltype(Scheme::generated_for_version)>> {
    static constexpr bool is_scheme = true;
    static const std::int64_t* numerators(const Scheme&) { return Scheme::mask_numerators; }
    static std::int64_t denominator(const Scheme&) { return Scheme::mask_denominator; }
    static int size(const Scheme&) { return Scheme::mask_size; }
    static int arity(const Scheme&) { return Scheme::arity; }
};

}  // namespace submoments::detail
