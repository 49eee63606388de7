// SPDX-License-Identifier: MIT
#include "trace/trace.hpp"

#include "moments/svg.hpp"

#include <submoments/custom.hpp>
#include <submoments/rational.hpp>

#include <algorithm>
#include <atomic>
#include <system_error>
#include <thread>

namespace submoments_cli {
namespace {

void evaluate(const trace_request& request, const std::vector<std::array<mpq_class, 2>>& exact_points,
              const std::vector<std::array<double, 2>>& double_points, traced_tension& t) {
    const auto solved = submoments::solve_scheme(submoments::family_mask(request.family, t.tension), 1, request.family);
    if (!solved) {
        t.no_scheme = std::string(solved.message());
        return;
    }
    const submoments::custom_scheme& s = *solved;
    if (request.exact && t.exhibit) {
        // Exact arithmetic cannot overflow, and the points are not empty.
        const auto area = submoments::area(s, exact_points);
        const auto centroid = submoments::centroid(s, exact_points);
        t.area = make_quantity(*area);
        t.has_centroid = static_cast<bool>(centroid);
        if (t.has_centroid) t.centroid = {make_quantity((*centroid)[0]), make_quantity((*centroid)[1])};
    } else {
        const auto area = submoments::area(s, double_points);
        const auto centroid = submoments::centroid(s, double_points);
        t.overflow = !area || !(centroid || centroid.status() == submoments::status::zero_area);
        if (t.overflow) return;
        t.area = make_quantity(*area);
        t.has_centroid = static_cast<bool>(centroid);
        if (t.has_centroid) t.centroid = {make_quantity((*centroid)[0]), make_quantity((*centroid)[1])};
    }
    if (request.exhibit_curves && t.exhibit)
        t.curve = limit_curve(double_points, [&s](const auto& points) { return submoments::subdivide(s, points); });
}

}  // namespace

void trace(const trace_request& request, const std::vector<std::array<mpq_class, 2>>& exact_points,
           const std::vector<std::array<double, 2>>& double_points, std::vector<traced_tension>& tensions) {
    // Each worker takes the next tension not yet taken; each entry is written by one worker.
    std::atomic<std::size_t> next{0};
    const auto work = [&]() {
        for (std::size_t i = next++; i < tensions.size(); i = next++)
            evaluate(request, exact_points, double_points, tensions[i]);
    };
    const std::size_t workers =
        std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), tensions.size());
    std::vector<std::thread> threads;
    try {
        for (std::size_t k = 1; k < workers; ++k) threads.emplace_back(work);
    } catch (const std::system_error&) {
        // fewer threads: the ones there are, and this one, take every tension anyway
    }
    work();
    for (auto& thread : threads) thread.join();
}

}  // namespace submoments_cli
