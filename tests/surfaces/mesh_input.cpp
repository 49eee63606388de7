// SPDX-License-Identifier: MIT
// mesh.hpp: the vertex and face forms accepted, and every bad mesh reported as a status with
// the sentence that names the first offending face, edge or vertex.
#include <submoments/rational.hpp>
#include <submoments/surface.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "meshes.hpp"
#include "support/fp_traps.hpp"

using submoments::status;
using surface_test::box;

namespace {

struct xyz {
    double x, y, z;
};
class accessors {
public:
    accessors(double x, double y, double z) : p_{x, y, z} {}
    double x() const { return p_[0]; }
    double y() const { return p_[1]; }
    double z() const { return p_[2]; }

private:
    double p_[3];
};

template <class Faces>
std::string problem_of(const std::vector<std::array<double, 3>>& v, const Faces& f, status expected,
                       const submoments::catmull_clark_scheme& s = submoments::catmull_clark) {
    const auto r = submoments::surface_moments<0>(s, v, f);
    CHECK(r.status() == expected);
    return std::string(r.message());
}

}  // namespace

TEST_CASE("surface: every vertex and face form gives the same moments") {
    const auto cube = box<double>();
    const auto reference = submoments::surface_moments<2>(submoments::catmull_clark, cube.vertices, cube.faces);
    REQUIRE(reference);
    std::vector<xyz> structs;
    std::vector<accessors> objects;
    for (const auto& p : cube.vertices) {
        structs.push_back({p[0], p[1], p[2]});
        objects.emplace_back(p[0], p[1], p[2]);
    }
    std::vector<std::array<std::uint32_t, 4>> quads;
    std::vector<std::int64_t> flat;
    std::vector<short> sizes;
    for (const auto& f : cube.faces) {
        quads.push_back({static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[1]),
                         static_cast<std::uint32_t>(f[2]), static_cast<std::uint32_t>(f[3])});
        for (int i : f) flat.push_back(i);
        sizes.push_back(4);
    }
    const auto same = [&](const auto& r) {
        REQUIRE(r);
        for (int p = 0; p <= 2; ++p)
            for (int q = 0; p + q <= 2; ++q)
                for (int s = 0; p + q + s <= 2; ++s) CHECK((*r)(p, q, s) == (*reference)(p, q, s));
    };
    same(submoments::surface_moments<2>(submoments::catmull_clark, structs, cube.faces));
    same(submoments::surface_moments<2>(submoments::catmull_clark, objects, quads));
    same(submoments::surface_moments<2>(submoments::catmull_clark, cube.vertices,
                                        submoments::face_list<std::int64_t, short>(flat.data(), sizes.data(), 6)));
    same(submoments::surface_moments<2>(submoments::catmull_clark, cube.vertices,
                                        submoments::uniform_face_list<std::int64_t>(flat.data(), 4, 6)));
}

TEST_CASE("surface: each bad mesh is a status with a sentence naming the first offender") {
    const auto cube = box<double>();
    const auto& v = cube.vertices;
    auto f = cube.faces;
    CHECK(problem_of(v, std::vector<std::vector<int>>{}, status::no_points) == "the mesh has no faces");
    f[2] = {0, 1};
    CHECK(problem_of(v, f, status::invalid_mesh) == "face 2 has 2 corners; a face needs at least 3");
    f = cube.faces;
    f[3][2] = 8;
    CHECK(problem_of(v, f, status::invalid_mesh) == "face 3, corner 2: index 8 is out of range: there are 8 vertices");
    f[3][2] = -1;
    CHECK(problem_of(v, f, status::invalid_mesh) == "face 3, corner 2: index -1 is out of range: there are 8 vertices");
    f = cube.faces;
    f[1] = {4, 5, 4, 7};
    CHECK(problem_of(v, f, status::invalid_mesh) == "face 1 repeats vertex 4");
    f = cube.faces;
    f.pop_back();
    CHECK(problem_of(v, f, status::invalid_mesh) == "edge (0, 3) is on the boundary: it belongs to face 0 only");
    f = cube.faces;
    f[5] = {7, 4, 0, 3};  // the last face reversed
    CHECK(problem_of(v, f, status::invalid_mesh) ==
          "faces 0 and 5 both run along edge (0, 3) from 0 to 3: their orientations disagree");
    // a fin: a third face on the edge (0, 1)
    auto fin = v;
    fin.push_back({0.5, -1, 0});
    f = cube.faces;
    f.push_back({0, 1, 8});
    f.push_back({1, 0, 8});
    CHECK(problem_of(fin, f, status::invalid_mesh) == "edge (1, 0) belongs to 4 faces: 0, 2, 6 and 7; an edge of a "
                                                     "closed surface belongs to two");
    // two cubes touching at one vertex
    auto two = v;
    for (const auto& p : v) two.push_back({p[0] + 1, p[1] + 1, p[2] + 1});
    std::vector<std::vector<int>> both = cube.faces;
    for (auto q : cube.faces) {
        for (int& i : q) i = i == 0 ? 6 : i + 8;  // its corner 0 is the first cube's vertex 6
        both.push_back(q);
    }
    CHECK(problem_of(two, both, status::invalid_mesh) == "vertex 6 is not manifold: its faces form 2 separate fans");
    // a pillow: two triangles, every vertex of valence 2
    const std::vector<std::array<double, 3>> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    CHECK(problem_of(tri, std::vector<std::vector<int>>{{0, 1, 2}, {0, 2, 1}}, status::unsupported_mesh) ==
          "vertex 0 has valence 2; Catmull-Clark takes valences 3 to 32");
    CHECK(std::string(submoments::surface_moments<0>(submoments::loop, v, cube.faces).message()) ==
          "face 0 has 4 corners; Loop takes triangles only");
    // a prism over a 33-gon
    std::vector<std::array<double, 3>> prism;
    std::vector<std::vector<int>> sides;
    std::vector<int> bottom, top;
    for (int k = 0; k < 33; ++k) {
        prism.push_back({static_cast<double>(k), static_cast<double>(k * k), 0});
        prism.push_back({static_cast<double>(k), static_cast<double>(k * k), 1});
        bottom.insert(bottom.begin(), 2 * k);
        top.push_back(2 * k + 1);
        sides.push_back({2 * k, 2 * ((k + 1) % 33), 2 * ((k + 1) % 33) + 1, 2 * k + 1});
    }
    sides.push_back(bottom);
    sides.push_back(top);
    CHECK(problem_of(prism, sides, status::unsupported_mesh) == "face 33 has 33 corners; Catmull-Clark takes faces of up to 32");
    {
        submoments_test::fp_traps_off quiet;
        auto bad = v;
        bad[5][1] = std::numeric_limits<double>::quiet_NaN();
        CHECK(problem_of(bad, cube.faces, status::non_finite_input) == "vertex 5 has a coordinate that is not finite");
        bad[5][1] = 0;
        bad.push_back({std::numeric_limits<double>::infinity(), 0, 0});  // unused: ignored
        CHECK(submoments::surface_moments<0>(submoments::catmull_clark, bad, cube.faces));
    }
    const std::vector<int> flat = {0, 3, 2, 1};
    const std::vector<int> negative = {-4};
    CHECK(problem_of(v, submoments::face_list<int>(flat.data(), negative.data(), 1), status::invalid_mesh) ==
          "face 0 has a negative number of corners; a face needs at least 3");
}

TEST_CASE("surface: exact calls whose weights are irrational say which vertex or face") {
    const auto cube = box<mpq_class>();
    const auto ds = submoments::surface_moments<0>(submoments::doo_sabin, cube.vertices, cube.faces);
    CHECK(ds.status() != status::irrational_weights);  // valence 3, quads: rational
    std::vector<std::array<mpq_class, 3>> pyramid = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 1}};
    const std::vector<std::vector<int>> sides = {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    const auto tip = submoments::surface_moments<0>(submoments::doo_sabin, pyramid, sides);
    CHECK(tip.status() != status::irrational_weights);  // valences 3 and 4, faces 3 and 4
    // a pentagonal prism's caps
    std::vector<std::array<mpq_class, 3>> prism;
    std::vector<std::vector<int>> faces;
    std::vector<int> bottom, top;
    const int corner[5][2] = {{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {0, -2}};
    for (int k = 0; k < 5; ++k) {
        prism.push_back({corner[k][0], corner[k][1], 0});
        prism.push_back({corner[k][0], corner[k][1], 1});
        bottom.insert(bottom.begin(), 2 * k);
        top.push_back(2 * k + 1);
        faces.push_back({2 * k, 2 * ((k + 1) % 5), 2 * ((k + 1) % 5) + 1, 2 * k + 1});
    }
    faces.push_back(bottom);
    faces.push_back(top);
    const auto five = submoments::surface_moments<0>(submoments::doo_sabin, prism, faces);
    CHECK(five.status() == status::irrational_weights);
    CHECK(std::string(five.message()) == "face 5 has 5 corners: Doo-Sabin's weights for it involve cos(2 pi / 5), "
                                         "which is irrational, so there is no exact rational answer (use double)");
    const auto t = surface_test::triangulated_cube<mpq_class>();
    const auto loop = submoments::surface_moments<0>(submoments::loop, t.vertices, t.faces);
    CHECK(loop.status() == status::irrational_weights);
    CHECK(std::string(loop.message()) == "vertex 0 has valence 5: Loop's weight beta(5) involves cos(2 pi / 5), which "
                                         "is irrational, so there is no exact rational answer (use double)");
}
