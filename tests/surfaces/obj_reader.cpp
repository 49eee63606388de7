// SPDX-License-Identifier: MIT
// The command's OBJ reader (cli/obj_reader.hpp) and its one-line messages, and the command's
// translation of the library's sentences into the file's numbering.
#include "surface/obj_reader.hpp"
#include "surface/surface_command.hpp"

#include <catch2/catch.hpp>

#include <string>

using submoments_cli::obj_mesh;
using submoments_cli::parse_obj;

namespace {

std::string error_for(const std::string& text) {
    obj_mesh mesh;
    std::string error;
    INFO(text);
    CHECK_FALSE(parse_obj(text, mesh, error));
    return error;
}

}  // namespace

TEST_CASE("surface: the OBJ reader takes v and f lines in every corner form and skips the rest") {
    const std::string text =
        "# a tetrahedron\r\nmtllib x.mtl\no body\nv 0 0 0\nv 1 0 0 1\nvt 0 0\nvn 0 0 1\nv 0 2 0 2\n"
        "v 0.1 1/3 1e-1 0.5 0.5 0.5\ns off\ng sides\nf 1 3 2\nf 1/1 2/1 4/1\nf 2/1/1 3/1/1 4/1/1\nusemtl red\nf -4//1 -1//1 -2//1\n\n";
    obj_mesh m;
    std::string error;
    REQUIRE(parse_obj(text, m, error));
    REQUIRE(m.vertices.size() == 4);
    CHECK(m.vertices[2] == std::array<mpq_class, 3>{0, 1, 0});  // divided by w = 2
    CHECK(m.vertices[3] == std::array<mpq_class, 3>{mpq_class(1, 10), mpq_class(1, 3), mpq_class(1, 10)});
    CHECK(m.vertex_lines == std::vector<long>{4, 5, 8, 9});
    REQUIRE(m.faces.size() == 4);
    CHECK(m.faces[0] == std::vector<int>{0, 2, 1});
    CHECK(m.faces[1] == std::vector<int>{0, 1, 3});
    CHECK(m.faces[2] == std::vector<int>{1, 2, 3});
    CHECK(m.faces[3] == std::vector<int>{0, 3, 2});  // -4, -1, -2 after the fourth vertex
    CHECK(m.face_lines == std::vector<long>{12, 13, 14, 16});
}

TEST_CASE("surface: the OBJ reader names the line and the problem") {
    CHECK(error_for("v 0 0\n") == "line 1: a vertex takes 3 coordinates (or x y z w, or x y z and a colour), got 2: \"v 0 0\"");
    CHECK(error_for("v 0 0 0\nv 1 x 0\n") == "line 2: \"x\" is not a number");
    CHECK(error_for("v 0 0 0 0\n") == "line 1: the vertex's w is 0: it is a point at infinity");
    CHECK(error_for("v 0 0 0\nv 1 0 0\nf 1 2\n") == "line 3: a face needs at least 3 corners, got 2");
    CHECK(error_for("v 0 0 0\nf 1 0 1\n") == "line 2: corner \"0\": vertex numbers start at 1 (0 is none)");
    CHECK(error_for("v 0 0 0\nf 1 /2 1\n") == "line 2: corner \"/2\" does not start with a vertex number");
    CHECK(error_for("v 0 0 0\nf 1 -2 1\n") == "line 2: corner \"-2\" counts back past the first vertex: 1 vertex is defined before it");
    CHECK(error_for("v 0 0 0\nf 1 2 3\nv 1 1 1\n") == "line 2: vertex 3 does not exist: the file has 2 vertices");
    CHECK(error_for("# nothing\n") == "no mesh: the file has no v and no f lines");
    CHECK(error_for("v 1 2 3\n") == "no faces: the file has no f lines");
    CHECK(error_for("v 1 2 nan\n") == "line 1: non-finite value \"nan\"");
}

TEST_CASE("surface: the command names faces, vertices and edges as the file counts them") {
    const std::vector<long> vertex_lines = {3, 4, 5, 6, 7}, face_lines = {10, 11, 12, 13};
    using submoments_cli::in_file_terms;
    CHECK(in_file_terms("edge (1, 2) is on the boundary: it belongs to face 3 only", vertex_lines, face_lines) ==
          "edge (2, 3) is on the boundary: it belongs to face 4 (line 13) only");
    CHECK(in_file_terms("faces 0 and 2 both run along edge (0, 3) from 0 to 3: their orientations disagree", vertex_lines,
                        face_lines) ==
          "faces 1 (line 10) and 3 (line 12) both run along edge (1, 4) from 1 to 4: their orientations disagree");
    CHECK(in_file_terms("edge (1, 0) belongs to 3 faces: 0, 1 and 3; an edge of a closed surface belongs to two",
                        vertex_lines, face_lines) ==
          "edge (2, 1) belongs to 3 faces: 1 (line 10), 2 (line 11) and 4 (line 13); an edge of a closed surface belongs to two");
    CHECK(in_file_terms("vertex 4 is not manifold: its faces form 2 separate fans", vertex_lines, face_lines) ==
          "vertex 5 (line 7) is not manifold: its faces form 2 separate fans");
    CHECK(in_file_terms("vertex 0 has valence 5: Loop's weight beta(5) involves cos(2 pi / 5)", vertex_lines, face_lines) ==
          "vertex 1 (line 3) has valence 5: Loop's weight beta(5) involves cos(2 pi / 5)");
}
