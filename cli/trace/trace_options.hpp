// SPDX-License-Identifier: MIT
#pragma once
// The options of `submoments trace`: which family, which tensions (a range sampled strictly
// inside, exhibits), which of them count as valid, and what to print or draw. A family's
// defaults are the paper's figure (scheme_family in masks.hpp).

#include <gmpxx.h>

#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

/// An interval of tensions with exact ends, each included or not.
struct tension_range {
    mpq_class low, high;
    bool low_included = false, high_included = false;

    bool contains(const mpq_class& w) const {
        return (low_included ? w >= low : w > low) && (high_included ? w <= high : w < high);
    }
    /// "-5/8 < w < 19/40", "0 <= w <= 1/48".
    std::string text(std::string_view variable = "w") const;
};

struct trace_options {
    std::string family;              ///< --scheme, a family's name
    tension_range range;             ///< --range: sampled strictly inside; its ends are never included
    tension_range valid;             ///< --valid: drawn thick, "valid" in the JSON
    std::vector<mpq_class> exhibits; ///< --exhibits, increasing; may be empty
    int samples = 200;               ///< --samples
    bool exact = false, json = false, symbolic = false, help = false;
    std::string svg;                 ///< --svg FILE; "" for none
    std::string file;                ///< the point file; "" for the paper's whale, "-" for standard input
};

/// The largest --samples accepted.
inline constexpr int most_samples = 100000;

/// Reads the arguments after "trace" (argv[0] is "trace"). Unset ranges and exhibits are the
/// family's. On failure returns false and sets `error` to a one-line message.
bool parse_trace_options(int argc, char** argv, trace_options& o, std::string& error);

/// The usage text of `submoments trace`, with the families and their defaults.
std::string trace_usage();

}  // namespace submoments_cli
