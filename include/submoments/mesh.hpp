// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The meshes that the surface functions (surface.hpp, polyhedron.hpp) take: vertices and faces,
/// and two views for faces stored flat, as OBJ loaders give them.
///
/// **Vertices**: a contiguous range (std::vector, std::array, a span) of std::array<T, 3>, of a
/// struct with members x, y, z, or of a type with accessors x(), y(), z() (Eigen::Vector3d,
/// glm::dvec3, ...). T is float, double, or mpq_class with <submoments/rational.hpp>.
///
/// **Faces**: a contiguous range whose elements are contiguous ranges of integer vertex indices
/// (std::vector<std::vector<int>>, std::vector<std::array<std::uint32_t, 3>>, ...), or one of
/// the views below. Any integer type; indices count from 0. A face lists its corners in
/// counter-clockwise order seen from outside the body (the right-hand rule gives the outward
/// normal); a body whose faces all run the other way has negative volume.
///
/// **What a valid mesh is**: closed, oriented and manifold. Every face has at least three
/// corners, each a distinct index below the number of vertices; every edge belongs to exactly
/// two faces, which run along it in opposite directions; the faces around every vertex form one
/// fan. Vertices that no face uses are ignored (their coordinates too). Several closed pieces
/// are summed (a piece inside another and oriented the other way is a cavity). Self-
/// intersections are not looked for.
///
/// **How a bad mesh is reported**: as a status of the result, never an exception, with
/// message() a sentence naming the first offending face, edge or vertex. The checks run in this
/// order, and the first failure found is the one reported:
/// 1. no faces: status::no_points;
/// 2. each face in order: fewer than three corners, an index that is negative or not below the
///    number of vertices, an index repeated within the face: status::invalid_mesh ("face 4 has
///    2 corners; a face needs at least 3", "face 4, corner 2: index 9 is out of range: there are
///    8 vertices", "face 4 repeats vertex 7");
/// 3. the scheme's limits on faces (Loop takes triangles only; face sizes up to
///    max_surface_valence): status::unsupported_mesh;
/// 4. each edge, in the order of its first appearance (face by face, corner by corner): one on
///    the boundary ("edge (3, 7) is on the boundary: it belongs to face 2 only"), one of more
///    than two faces ("edge (3, 7) belongs to 3 faces: 2, 5 and 9"), or two faces that run along
///    it the same way ("faces 2 and 5 both run along edge (3, 7) from 3 to 7: their orientations
///    disagree"): status::invalid_mesh;
/// 5. each used vertex in index order: faces that form more than one fan around it ("vertex 4
///    is not manifold: its faces form 2 separate fans"): status::invalid_mesh; a valence (the
///    number of edges at it) below 3 or above max_surface_valence: status::unsupported_mesh;
/// 6. a coordinate of a used vertex that is NaN or infinite: status::non_finite_input ("vertex
///    5 has a coordinate that is not finite").

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "detail/reason.hpp"
#include "status.hpp"

namespace submoments {

/// The largest vertex valence and face size the surface functions take (in double; the exact
/// arithmetic has its own limits, see surface.hpp). Larger ones are status::unsupported_mesh.
inline constexpr int max_surface_valence = 32;

/// Faces stored flat: the corners of all faces one after another in `indices`, and the number
/// of corners of face f in sizes[f], as OBJ loaders (tinyobjloader's num_face_vertices, for
/// instance) give them. A view: the arrays must outlive it.
template <class Index, class Size = Index>
class face_list {
public:
    face_list(const Index* indices, const Size* sizes, std::size_t face_count)
        : indices_(indices), sizes_(sizes), count_(face_count) {}

    std::size_t size() const { return count_; }
    const Index* indices() const { return indices_; }
    const Size* sizes() const { return sizes_; }

private:
    const Index* indices_;
    const Size* sizes_;
    std::size_t count_;
};

/// Faces of one size stored flat: face f is indices[f * corners .. (f + 1) * corners), e.g. a
/// triangle mesh's index buffer with corners = 3. A view: the array must outlive it.
template <class Index>
class uniform_face_list {
public:
    uniform_face_list(const Index* indices, std::size_t corners, std::size_t face_count)
        : indices_(indices), corners_(corners), count_(face_count) {}

    std::size_t size() const { return count_; }
    std::size_t corners() const { return corners_; }
    const Index* indices() const { return indices_; }

private:
    const Index* indices_;
    std::size_t corners_;
    std::size_t count_;
};

/// A mesh the library makes (subdivide_surface): its vertices, and its faces stored flat.
template <class T>
struct polygon_mesh {
    std::vector<std::array<T, 3>> vertices;
    std::vector<std::uint32_t> indices;  ///< the corners of all faces, one face after another
    std::vector<std::uint32_t> sizes;    ///< the number of corners of each face
    /// The faces as a view, for the functions that take faces.
    face_list<std::uint32_t> faces() const { return {indices.data(), sizes.data(), sizes.size()}; }
};

namespace detail {
/// A subdivided mesh's result says what was wrong with the input in a sentence.
template <class T>
struct carries_reason<polygon_mesh<T>> : std::true_type {};
}  // namespace detail

}  // namespace submoments
