// SPDX-License-Identifier: MIT
#pragma once
// Writing what the command made: a file (the --svg picture) or standard output.

#include <string>

namespace submoments_cli {

/// Writes `text` to the file `path`; on failure returns false and sets `error` to
/// `cannot write "path": reason`.
bool write_file(const std::string& path, const std::string& text, std::string& error);

/// Writes `text` to standard output and flushes it; on failure returns false and sets `error`.
bool write_standard_output(const std::string& text, std::string& error);

/// Writes `text` to standard output: exit_ok, or exit_output_failed with its message on
/// standard error.
int print_output(const std::string& text);

}  // namespace submoments_cli
