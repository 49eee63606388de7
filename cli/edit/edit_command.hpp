// SPDX-License-Identifier: MIT
#pragma once
// `submoments edit`: a moment-preserving edit. Control points are dragged to new places, and
// preserve_moments (preserve.hpp) moves the others as little as possible so that the area, the
// centroid and the central second moments of the curve (those kept) are again what they were.
// Prints the edited control points as a point file, or JSON; --svg draws before and after.

#include <gmpxx.h>

#include <cstddef>
#include <string>
#include <vector>

namespace submoments_cli {

/// One --drag K:X,Y: control point `index` (0-based) goes to (x, y).
struct drag {
    std::size_t index = 0;
    mpq_class x, y;      ///< as written, exactly
    std::string text;    ///< the option's value, for messages
};

struct edit_options {
    std::vector<drag> drags;            ///< in the order given; no index twice
    bool keep_area = true, keep_centroid = true, keep_second_moments = true;  ///< --keep
    std::string scheme = "cubic-bspline";  ///< --scheme, a built-in scheme
    bool json = false, help = false;
    std::string svg;                    ///< --svg FILE; "" for none
    std::string file;                   ///< the point file; "" for the paper's whale, "-" for standard input
};

/// Reads the arguments after "edit" (argv[0] is "edit"). An index is checked against the
/// number of points later, when they are read. On failure returns false and sets `error` to a
/// one-line message.
bool parse_edit_options(int argc, char** argv, edit_options& o, std::string& error);

/// The usage text of `submoments edit`.
std::string edit_usage();

/// Runs the subcommand; argv[0] is "edit". Returns the exit status.
int edit_command(int argc, char** argv);

}  // namespace submoments_cli
