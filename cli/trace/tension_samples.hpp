// SPDX-License-Identifier: MIT
#pragma once
// The tensions at which a trace samples its range: one near each of n equally spaced points
// strictly inside it, the fraction with the smallest denominator within half a step. Small
// denominators keep the masks' denominators small, and the solver is fastest with those.

#include <gmpxx.h>

#include <vector>

namespace submoments_cli {

/// The fraction with the smallest denominator strictly between low and high (low < high),
/// and of those the one nearest to 0.
mpq_class simplest_between(const mpq_class& low, const mpq_class& high);

/// n increasing tensions strictly inside (low, high): the simplest fraction within half a step
/// of low + k (high - low) / (n + 1), k = 1 .. n.
std::vector<mpq_class> sample_tensions(const mpq_class& low, const mpq_class& high, int n);

}  // namespace submoments_cli
