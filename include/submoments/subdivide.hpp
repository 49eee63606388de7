#pragma once
/// @file
/// One step of a subdivision scheme: the control polygon of the same limit curve, twice as fine.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "detail/evaluation/evaluate.hpp"
#include "detail/points/point_access.hpp"
#include "schemes.hpp"

namespace submoments {

namespace detail {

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

}  // namespace detail

/// One subdivision step of `Scheme` on the closed control polygon `points` (as for moments()):
/// k n points (k the arity: 2 for every built-in scheme) whose limit curve is the same as that
/// of `points`, so every moment is unchanged
/// (exactly, for mpq_class). An empty input gives an empty result; non-finite coordinates
/// propagate, there is no status here. Allocates the returned vector. For a range of curves,
/// one step of each: a std::vector of them.
///
/// Convention, with the mask a_0 .. a_m, h = ceil(m / 2) and indices taken mod n:
///   Q[i] = sum over j = 0 .. m with h + i - j a multiple of k of a_j * P[(h + i - j) / k].
/// For the interpolatory schemes (linear, four_point, six_point) this keeps Q[2k] = P[k] and puts
/// the new point of edge (P[k], P[k+1]) at Q[2k+1]; for Chaikin, dual_three_point and
/// dual_c2_four_point Q[2k] and Q[2k+1] are the two new points between P[k] and P[k+1] (nearer
/// to P[k] first); for the cubic B-spline Q[2k] is the new vertex point of P[k] and Q[2k+1] the
/// midpoint of edge (P[k], P[k+1]).
template <class Scheme, class Points, class = detail::enable_if_range<Points>>
auto subdivide(const Points& points) {
    detail::check_scheme<Scheme>();
    return detail::subdivide_with(Scheme::mask_numerators, Scheme::mask_denominator, Scheme::mask_size,
                                  Scheme::arity, points);
}

/// The same for n points stored interleaved as x0, y0, x1, y1, ...
template <class Scheme, class T>
std::vector<std::array<T, 2>> subdivide(const T* xy, std::size_t n) {
    return subdivide<Scheme>(detail::interleaved_points<T>(xy, n));
}

}  // namespace submoments
