// SPDX-License-Identifier: MIT
#include "common/usage_text.hpp"

namespace submoments_cli {

std::string wrapped(const std::string& text, std::size_t indent, std::size_t width) {
    std::string out, line;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
            out += line + "\n" + std::string(indent, ' ');
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        start = end + 1;
    }
    return out + line + "\n";
}

std::string option_help(const std::string& option, const std::string& text) {
    constexpr std::size_t column = 17;
    std::string head = "  " + option;
    head += std::string(head.size() < column ? column - head.size() : 1, ' ');
    return head + wrapped(text, column);
}

}  // namespace submoments_cli
