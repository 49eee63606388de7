// SPDX-License-Identifier: MIT
#pragma once
// The layout of the usage texts: options in a column of their own, descriptions wrapped.

#include <cstddef>
#include <string>

namespace submoments_cli {

/// `text` broken at spaces into lines of at most `width` characters, all but the first
/// indented by `indent` spaces (the first is already as far in).
std::string wrapped(const std::string& text, std::size_t indent, std::size_t width = 86);

/// One option of a usage text: its name in a column of its own, then what it does.
std::string option_help(const std::string& option, const std::string& text);

}  // namespace submoments_cli
