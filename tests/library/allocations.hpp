// SPDX-License-Identifier: MIT
#pragma once
// Counting heap allocations: moments.cpp replaces the global operator new to count them.

#include <array>
#include <cstddef>
#include <random>
#include <vector>

#include "curves.hpp"

namespace test {

/// The number of heap allocations the test program has made so far.
std::size_t allocation_count();

/// Calls f(points, float_points) on a curve far from the origin, in double and rounded to float,
/// and returns the number of heap allocations f made (the curves are made before counting).
template <class F>
std::size_t allocations_while(F&& f) {
    std::mt19937_64 rng(34);
    const auto p = translated(random_star(rng, 40), 1e3, -2e3);
    std::vector<std::array<float, 2>> q;
    for (const auto& v : p) q.push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
    const std::size_t before = allocation_count();
    f(p, q);
    return allocation_count() - before;
}

}  // namespace test
