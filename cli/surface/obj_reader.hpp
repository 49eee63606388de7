// SPDX-License-Identifier: MIT
#pragma once
// Reading a Wavefront OBJ mesh for `submoments surface`: its `v` and `f` lines, every other
// line skipped. Coordinates are read exactly (decimals like 0.1 are 1/10), as point files are.

#include <gmpxx.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace submoments_cli {

struct obj_mesh {
    std::vector<std::array<mpq_class, 3>> vertices;  ///< exact, in the order of the file
    std::vector<std::vector<int>> faces;             ///< 0-based vertex indices, in the file's order
    std::vector<long> vertex_lines;                  ///< 1-based line of each vertex
    std::vector<long> face_lines;                    ///< 1-based line of each face
};

/// Parses the text of an OBJ file. `v x y z` takes three numbers, or four (a homogeneous w,
/// nonzero: the point is (x, y, z) / w), or six (x y z followed by a colour, ignored). `f`
/// takes three or more corners, each `v`, `v/vt`, `v/vt/vn` or `v//vn`, where only v is used:
/// 1 for the first vertex of the file, -1 for the last one defined so far. Other lines (`vt`,
/// `vn`, `g`, `o`, `s`, `usemtl`, `#` comments, ...) are skipped. On failure returns false and
/// sets `error` to one line starting with "line N: ".
bool parse_obj(std::string_view text, obj_mesh& out, std::string& error);

/// Reads and parses the OBJ file `path` ("-" is standard input); on failure `error` starts with
/// "PATH, " when the problem is in the file's text.
bool read_obj(const std::string& path, obj_mesh& out, std::string& error);

}  // namespace submoments_cli
