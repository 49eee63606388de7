// SPDX-License-Identifier: MIT
#pragma once
// Smooth random test curves: an ellipse with a random Fourier perturbation of its radius,
// sampled at n equally spaced angles, counter-clockwise. Deterministic: the same n gives the
// same points on every machine (no std:: distributions, whose algorithms are unspecified).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

namespace submoments_bench {

template <class T>
using point = std::array<T, 2>;

/// SplitMix64: a tiny generator with a fixed, documented output sequence.
class splitmix64 {
public:
    explicit splitmix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) {
        return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
    }

private:
    std::uint64_t state_;
};

/// The curve of size n, in double. One shape for all n (the seed is fixed), so the moments of
/// the different sizes are close to each other.
inline std::vector<point<double>> make_smooth_curve(std::size_t n) {
    splitmix64 random(20140521);
    constexpr int harmonics = 6;
    double cosine[harmonics + 1] = {}, sine[harmonics + 1] = {};
    for (int j = 2; j <= harmonics; ++j) {
        cosine[j] = random.uniform(-0.15, 0.15) / (j * j);
        sine[j] = random.uniform(-0.15, 0.15) / (j * j);
    }
    const double a = 1.0, b = random.uniform(0.5, 0.9), tilt = random.uniform(0.0, 3.14159);
    // A body-frame shape: near the origin but not centred on it.
    const double cx = random.uniform(-0.3, 0.3), cy = random.uniform(-0.3, 0.3);
    const double two_pi = 6.283185307179586476925;
    std::vector<point<double>> points(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = two_pi * static_cast<double>(i) / static_cast<double>(n);
        double r = 1.0;
        for (int j = 2; j <= harmonics; ++j) r += cosine[j] * std::cos(j * t) + sine[j] * std::sin(j * t);
        const double u = a * r * std::cos(t), v = b * r * std::sin(t);
        points[i] = {cx + std::cos(tilt) * u - std::sin(tilt) * v, cy + std::sin(tilt) * u + std::cos(tilt) * v};
    }
    return points;
}

/// The same curve rounded to T, made once per (T, n) and kept for the whole run.
template <class T>
const std::vector<point<T>>& smooth_curve(std::size_t n) {
    static std::map<std::size_t, std::vector<point<T>>> cache;
    auto found = cache.find(n);
    if (found == cache.end()) {
        std::vector<point<T>> points;
        for (const auto& p : make_smooth_curve(n)) points.push_back({static_cast<T>(p[0]), static_cast<T>(p[1])});
        found = cache.emplace(n, std::move(points)).first;
    }
    return found->second;
}

/// The sizes every contender runs at.
inline constexpr std::size_t curve_sizes[] = {8, 64, 4096, std::size_t{1} << 20};
/// The further small sizes of small_curves.cpp (a physics engine's shapes: 4 to 64 points).
inline constexpr std::size_t small_curve_sizes[] = {4, 16};

}  // namespace submoments_bench
