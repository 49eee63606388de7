// SPDX-License-Identifier: MIT
#include "surface/obj_reader.hpp"

#include "common/number.hpp"
#include "common/points.hpp"

#include <cstddef>
#include <limits>
#include <string>

namespace submoments_cli {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

std::vector<std::string_view> words_of(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        const std::size_t begin = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (i > begin) words.push_back(line.substr(begin, i - begin));
    }
    return words;
}

// A whole number of at most 18 digits with an optional sign.
bool parse_index(std::string_view text, long long& value) {
    std::size_t i = 0;
    const bool negative = !text.empty() && text[0] == '-';
    if (!text.empty() && (text[0] == '-' || text[0] == '+')) i = 1;
    if (i == text.size() || text.size() - i > 18) return false;
    value = 0;
    for (; i < text.size(); ++i) {
        if (text[i] < '0' || text[i] > '9') return false;
        value = value * 10 + (text[i] - '0');
    }
    if (negative) value = -value;
    return true;
}

}  // namespace

bool parse_obj(std::string_view text, obj_mesh& out, std::string& error) {
    out = obj_mesh{};
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::vector<long long> pending;  // positive indices, checked once every vertex is known
    std::vector<long> pending_line;
    long line = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view content = text.substr(start, end - start);
        ++line;
        start = end + 1;
        const std::string at = "line " + std::to_string(line) + ": ";
        const auto words = words_of(content);
        if (words.empty() || words[0][0] == '#') {
            if (end == text.size()) break;
            continue;
        }
        if (words[0] == "v") {
            const std::size_t n = words.size() - 1;
            if (n != 3 && n != 4 && n != 6) {
                error = at + "a vertex takes 3 coordinates (or x y z w, or x y z and a colour), got " +
                        std::to_string(n) + ": " + quoted(content);
                return false;
            }
            mpq_class c[4];
            for (std::size_t k = 0; k < (n == 4 ? 4 : 3); ++k) {
                const parsed_number p = parse_number(words[k + 1]);
                if (p.error != number_error::none) {
                    error = at + number_problem(p.error, words[k + 1]);
                    return false;
                }
                c[k] = p.value;
            }
            if (n == 4) {
                if (c[3] == 0) {
                    error = at + "the vertex's w is 0: it is a point at infinity";
                    return false;
                }
                for (int k = 0; k < 3; ++k) c[k] /= c[3];
            }
            out.vertices.push_back({c[0], c[1], c[2]});
            out.vertex_lines.push_back(line);
        } else if (words[0] == "f") {
            if (words.size() < 4) {
                error = at + "a face needs at least 3 corners, got " + std::to_string(words.size() - 1);
                return false;
            }
            std::vector<int> face;
            for (std::size_t k = 1; k < words.size(); ++k) {
                const std::string_view corner = words[k];
                const std::string_view v = corner.substr(0, corner.find('/'));
                long long index = 0;
                if (!parse_index(v, index) || index == 0) {
                    error = at + "corner " + quoted(corner) +
                            (v.empty() || !parse_index(v, index) ? " does not start with a vertex number"
                                                                 : ": vertex numbers start at 1 (0 is none)");
                    return false;
                }
                const long long defined = static_cast<long long>(out.vertices.size());
                if (index < 0) {
                    if (-index > defined) {
                        error = at + "corner " + quoted(corner) + " counts back past the first vertex: " +
                                std::to_string(defined) + (defined == 1 ? " vertex is" : " vertices are") +
                                " defined before it";
                        return false;
                    }
                    index = defined + index + 1;
                } else {
                    pending.push_back(index);
                    pending_line.push_back(line);
                }
                if (index > std::numeric_limits<int>::max()) {
                    error = at + "corner " + quoted(corner) + " is beyond the vertices a mesh can have";
                    return false;
                }
                face.push_back(static_cast<int>(index - 1));
            }
            out.faces.push_back(face);
            out.face_lines.push_back(line);
        }
        if (end == text.size()) break;
    }
    for (std::size_t k = 0; k < pending.size(); ++k)
        if (pending[k] > static_cast<long long>(out.vertices.size())) {
            error = "line " + std::to_string(pending_line[k]) + ": vertex " + std::to_string(pending[k]) +
                    " does not exist: the file has " + std::to_string(out.vertices.size()) +
                    (out.vertices.size() == 1 ? " vertex" : " vertices");
            return false;
        }
    if (out.faces.empty()) {
        error = out.vertices.empty() ? "no mesh: the file has no v and no f lines" : "no faces: the file has no f lines";
        return false;
    }
    return true;
}

bool read_obj(const std::string& path, obj_mesh& out, std::string& error) {
    std::string text;
    if (!read_text(path, text, error)) return false;
    if (!parse_obj(text, out, error)) {
        if (path != "-") error = path + ", " + error;
        return false;
    }
    return true;
}

}  // namespace submoments_cli
