// SPDX-License-Identifier: MIT
#pragma once
// Sums the moments of regular patches, one net at a time: in double through the chunk kernels
// of patch_kernels.hpp (chunks summed with compensation), in exact arithmetic patch by patch
// (exact_patch.hpp). Both give M_{p,q,r}, p + q + r <= D, about the points' frame.

#include <array>
#include <cstddef>
#include <type_traits>

#include "../numeric/moment_index.hpp"
#include "exact_patch.hpp"
#include "patch_kernels.hpp"
#include "surface_number.hpp"

namespace submoments::detail {

/// Knuth's two-sum, as the curves' contraction sums its chunks.
struct surface_compensated_sum {
    double sum = 0;
    double compensation = 0;
    void add(double v) {
        const double s = sum + v;
        const double v_part = s - sum;
        compensation += (sum - (s - v_part)) + (v - v_part);
        sum = s;
    }
    double value() const { return sum + compensation; }
};

template <patch_shape S, int D, class C, class = void>
class patch_accumulator;

template <patch_shape S, int D>
class patch_accumulator<S, D, double> {
public:
    static constexpr int points = patch_points<S>;

    /// Adds the patch whose k-th control point is point(k) (a std::array<double, 3>).
    template <class Point>
    void add(const Point& point) {
        const int lane = chunk_.count++;
        for (int k = 0; k < points; ++k) {
            const std::array<double, 3>& p = point(k);
            chunk_.data[0][k][lane] = p[0];
            chunk_.data[1][k][lane] = p[1];
            chunk_.data[2][k][lane] = p[2];
        }
        ++patches_;
        if (chunk_.count == patch_chunk_capacity) flush();
    }

    std::size_t patches() const { return patches_; }

    /// The moments so far, in the order of solid_moment_index, and the volume's magnitude.
    void result(double (&m)[solid_moment_count(D)], double& magnitude) {
        flush();
        for (int p = 0; p <= D; ++p)
            for (int q = 0; p + q <= D; ++q)
                for (int r = 0; p + q + r <= D; ++r) {
                    const int mu = solid_moment_index(p, q, r);
                    m[mu] = total_[static_cast<std::size_t>(mu)].value() / (p + 1);
                }
        magnitude = magnitude_.value();
    }

private:
    void flush() {
        if (chunk_.count == 0) return;
        const int padded = (chunk_.count + 7) / 8 * 8;  // whole vectors of up to 8 lanes, zero
        for (int lane = chunk_.count; lane < padded; ++lane)
            for (int axis = 0; axis < 3; ++axis)
                for (int k = 0; k < points; ++k) chunk_.data[axis][k][lane] = 0;
        patch_chunk_result r;
        patch_chunk_moments<S, D>(chunk_, r);
        for (int mu = 0; mu < solid_moment_count(D); ++mu) total_[static_cast<std::size_t>(mu)].add(r.moment[mu]);
        magnitude_.add(r.magnitude);
        chunk_.count = 0;
    }

    patch_chunk<points> chunk_;
    std::array<surface_compensated_sum, solid_moment_count(2)> total_{};
    surface_compensated_sum magnitude_;
    std::size_t patches_ = 0;
};

template <patch_shape S, int D, class C>
class patch_accumulator<S, D, C, std::enable_if_t<surface_number<C>::exact>> {
public:
    static constexpr int points = patch_points<S>;

    template <class Point>
    void add(const Point& point) {
        std::array<std::array<C, 3>, points> net;
        for (int k = 0; k < points; ++k) net[static_cast<std::size_t>(k)] = point(k);
        if constexpr (S == patch_shape::loop_triangle) {
            add_exact_patch<D>(loop_coordinate<C>(net, 0), loop_coordinate<C>(net, 1), loop_coordinate<C>(net, 2), true,
                               sums_);
        } else {
            constexpr int order = S == patch_shape::bicubic ? 4 : 3;
            add_exact_patch<D>(tensor_coordinate<order, C>(net, 0), tensor_coordinate<order, C>(net, 1),
                               tensor_coordinate<order, C>(net, 2), false, sums_);
        }
        ++patches_;
    }

    std::size_t patches() const { return patches_; }

    /// Adds the volume of a piece that is not a patch (exact_volume_forms.hpp).
    void add_volume(const C& v) { sums_[0] += v; }
    /// Adds the first moments of such a piece.
    void add_first_moments(const std::array<C, 3>& m) {
        for (std::size_t i = 0; i < 3; ++i) sums_[1 + i] += m[i];
    }

    void result(C (&m)[solid_moment_count(D)], C& magnitude) {
        for (int mu = 0; mu < solid_moment_count(D); ++mu) m[mu] = sums_[mu];
        magnitude = 0;
    }

private:
    C sums_[solid_moment_count(2)] = {};
    std::size_t patches_ = 0;
};

}  // namespace submoments::detail
