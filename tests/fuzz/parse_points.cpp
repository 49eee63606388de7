// SPDX-License-Identifier: MIT
// Fuzz target: the command's reader of control points, on any bytes. Invariants: no crash or
// undefined behaviour (ASan, UBSan); a successful parse has points, one line number each, in
// increasing order, and curves of at least one point each that hold them all; a failure has a
// one-line message.
#include "common/points.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    submoments_cli::point_list list;
    std::string error;
    if (submoments_cli::parse_points(text, list, error)) {
        if (list.points.empty() || list.points.size() != list.lines.size()) std::abort();
        for (std::size_t i = 1; i < list.lines.size(); ++i)
            if (list.lines[i] <= list.lines[i - 1]) std::abort();
        if (list.curve_sizes.empty()) std::abort();
        std::size_t total = 0;
        for (const std::size_t size : list.curve_sizes) {
            if (size == 0) std::abort();
            total += size;
        }
        if (total != list.points.size()) std::abort();
        for (const auto& p : list.points) (void)submoments_cli::to_double(p[0]), (void)submoments_cli::to_double(p[1]);
    } else if (error.empty() || error.find('\n') != std::string::npos) {
        std::abort();
    }
    return 0;
}
