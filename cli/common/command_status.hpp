// SPDX-License-Identifier: MIT
#pragma once
// What every part of the command reports on: the exit statuses, and the one-line message on
// standard error that comes with status 2.

#include <cstdio>
#include <string>

namespace submoments_cli {

constexpr int exit_ok = 0, exit_output_failed = 1, exit_bad_input = 2;

inline void complain(const std::string& message) { std::fprintf(stderr, "submoments: %s\n", message.c_str()); }

}  // namespace submoments_cli
