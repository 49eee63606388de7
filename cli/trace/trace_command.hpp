// SPDX-License-Identifier: MIT
#pragma once
// `submoments trace`: how the area and the centroid of a curve move with the tension of a
// family of schemes (a table, JSON lines, the paper's figure as SVG), or the moments as exact
// rational functions of the tension (--symbolic).

namespace submoments_cli {

/// Runs the subcommand; argv[0] is "trace". Returns the exit status.
int trace_command(int argc, char** argv);

}  // namespace submoments_cli
