// SPDX-License-Identifier: MIT
#pragma once
// Values given on the command line: numbers (--tension W, --mask a0,..,am), written as in the
// point files, with one-line messages that name the option; the names of the schemes and
// families that --scheme takes.

#include <gmpxx.h>

#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

/// Reads `text`, the value of `option`, as one number (integer, decimal read exactly, or
/// fraction). On failure returns false and sets `error` to "OPTION: " and the problem.
bool parse_option_number(std::string_view option, std::string_view text, mpq_class& value, std::string& error);

/// Reads `text`, the value of `option`, as numbers separated by commas; blanks around each
/// number are ignored. On failure returns false and sets `error` as parse_option_number does.
bool parse_option_numbers(std::string_view option, std::string_view text, std::vector<mpq_class>& values,
                          std::string& error);

/// The names of the built-in schemes, in the registry's order, separated by ", ".
std::string builtin_scheme_names();

/// Whether `name` is that of a built-in scheme.
bool is_builtin_scheme(std::string_view name);

/// The names of the families of schemes with a tension, separated by ", ".
std::string family_names();

}  // namespace submoments_cli
