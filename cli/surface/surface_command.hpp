// SPDX-License-Identifier: MIT
#pragma once
// `submoments surface`: volume, centroid, inertia tensor and principal axes of the body
// enclosed by the Catmull-Clark, Loop or Doo-Sabin limit surface of a Wavefront OBJ mesh, as a
// table or JSON, and optionally drawn as SVG.

#include <string>
#include <vector>

namespace submoments_cli {

/// Runs the subcommand; argv[0] is "surface". Returns the exit status.
int surface_command(int argc, char** argv);

/// A library sentence about the mesh in the file's terms: faces and vertices counted from 1
/// as in OBJ, each with its line ("face 3" -> "face 4 (line 17)", "edge (2, 6)" -> "edge (3, 7)").
std::string in_file_terms(const std::string& sentence, const std::vector<long>& vertex_lines,
                          const std::vector<long>& face_lines);

}  // namespace submoments_cli
