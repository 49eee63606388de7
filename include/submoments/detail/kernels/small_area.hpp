// SPDX-License-Identifier: MIT
#pragma once
// The signed area of a small curve (n <= small_curve_max control points), what area() and
// moments<S, 0> cost at the sizes of a physics engine's shapes. The chunk kernels' frame, their
// calls and their lane sums cost several times the few multiply-adds of a small curve's area;
// this is one scalar loop instead.
//
// The area form of a table, sum_k sum_t c_t x[k + a_t] y[k + b_t], depends only on the lag
// b_t - a_t once k runs over every point (indices mod n), and it is antisymmetric (the area of
// the reversed roles of x and y is the negated area), so
//   M_{0,0} = sum_k x[k] sum_{j=1}^{m-1} w_j (y[k + j] - y[k - j]),
// w_j = (v_j - v_{-j}) / 2 with v_j the sum of the coefficients of lag j. The differences of y
// do not depend on where the origin is, so only x needs to be taken relative to a point near
// the curve: far from the origin nothing cancels.

#include <cstddef>

#include "../numeric/math.hpp"
#include "simd.hpp"

namespace submoments::detail {

/// The largest n of the small paths (above it the chunk kernels' fixed cost is paid back).
inline constexpr int small_curve_max = 64;

/// The lag weights w_1 .. w_{m-1} of a table's area form (w[0] unused).
template <class Table>
struct area_lags {
    static constexpr int m = Table::support;
    double w[m] = {};
    /// |v_0| and |v_j + v_{-j}| against the sum of |c_t|: zero for an area form, up to rounding.
    double asymmetry = 0;
    double size = 0;

    constexpr area_lags() {
        double v[2 * m - 1] = {};
        for (std::size_t t = Table::term_begin[0]; t < Table::term_begin[1]; ++t) {
            const int a = Table::term_offsets[t * Table::term_width];
            const int b = Table::term_offsets[t * Table::term_width + 1];
            v[b - a + m - 1] += Table::term_coefficients[t];
            size += Table::term_coefficients[t] < 0 ? -Table::term_coefficients[t] : Table::term_coefficients[t];
        }
        const auto magnitude = [](double x) { return x < 0 ? -x : x; };
        asymmetry = magnitude(v[m - 1]);
        for (int j = 1; j < m; ++j) {
            w[j] = (v[m - 1 + j] - v[m - 1 - j]) / 2;
            const double symmetric = magnitude(v[m - 1 + j] + v[m - 1 - j]);
            if (symmetric > asymmetry) asymmetry = symmetric;
        }
    }
};

template <class Table>
inline constexpr area_lags<Table> area_lags_of{};

/// M_{0,0} of n >= 1 points (indices wrap): x(i) relative to a point near the curve, y(i) as
/// they are (only their differences enter, taken in y's own type, then rounded to double). A NaN or infinite coordinate makes it NaN or
/// infinite (each one is multiplied by a nonzero weight).
///
/// The coordinates are read where they are, not copied into a frame: vector loads of a copy
/// just stored (which the compilers make of such loops) span several scalar stores, which the
/// processor cannot forward, and wait for them to reach the cache (the linear scheme's 8
/// points: 33 ns with a copy, 13 without). Lag by lag, when n > 2 h a lag j wraps at most once,
/// in the first j and the last j points: three loops with their indices written out, no
/// conditional index.
template <class Table, class X, class Y>
double small_area(const X& x, const Y& y, int n) {
    constexpr auto& lags = area_lags_of<Table>;
    static_assert(lags.asymmetry <= 0x1p-50 * lags.size, "the area form is antisymmetric");
    constexpr int h = Table::support - 1;
    if (n > 2 * h) {
        double total = 0;
        unrolled<h>([&](auto lag) SUBMOMENTS_INLINE_LAMBDA {
            constexpr int j = decltype(lag)::value + 1;
            double even = 0;  // two sums over alternate points: half the chain of additions
            double odd = 0;
            for (int k = 0; k < j; ++k) even += x(k) * double(y(k + j) - y(k - j + n));
            int k = j;
            for (; k + 2 <= n - j; k += 2) {
                even += x(k) * double(y(k + j) - y(k - j));
                odd += x(k + 1) * double(y(k + 1 + j) - y(k + 1 - j));
            }
            if (k < n - j) even += x(k) * double(y(k + j) - y(k - j));
            for (k = n - j; k < n; ++k) odd += x(k) * double(y(k + j - n) - y(k - j));
            total += lags.w[j] * (even + odd);
        });
        return total;
    }
    // n <= 2 h: the lags wrap, some more than once. A copy with the wrap-around on both sides,
    // read by scalar loads in one running sum (no vector loads of the copy for the compilers to
    // make, which would wait for its stores).
    double xs[2 * h];
    double ys[2 * h + 2 * h];  // ys[h + i] is point i mod n, for -h <= i < n + h
    for (int i = 0; i < n; ++i) {
        xs[i] = x(i);
        ys[h + i] = double(y(i) - y(0));  // the differences are those of y itself
    }
    for (int i = n; i < n + h; ++i) ys[h + i] = ys[h + i - n];  // ascending: i - n may itself wrap
    for (int i = -1; i >= -h; --i) ys[h + i] = ys[h + i + n];   // descending, the same
    double sum = 0;
    for (int k = 0; k < n; ++k) {
        const double* const at = ys + h + k;
        double s = lags.w[1] * (at[1] - at[-1]);
        for (int j = 2; j <= h; ++j) s += lags.w[j] * (at[j] - at[-j]);
        sum += xs[k] * s;
    }
    return sum;
}

}  // namespace submoments::detail
