// SPDX-License-Identifier: MIT
#pragma once
// `submoments [options] [FILE]`: the moments of a curve (moments_command.cpp).

namespace submoments_cli {

/// Runs the command on its arguments (argv[0] the program); returns the exit status.
int moments_command(int argc, char** argv);

}  // namespace submoments_cli
