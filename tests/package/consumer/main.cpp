// SPDX-License-Identifier: MIT
// Mass properties of a rounded box for a physics body, as a game would ask for them.
#include <submoments/submoments.hpp>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <vector>

namespace {

struct vec2 {  // stands in for b2Vec2
    float x;
    float y;
};

int failures = 0;

void check(bool ok, const char* what) {
    if (!ok) {
        std::printf("FAILED: %s\n", what);
        ++failures;
    }
}

}  // namespace

int main() {
    const std::vector<vec2> box = {{-2, -1}, {2, -1}, {2, 1}, {-2, 1}};

    // The linear scheme is the polygon itself: a 4 x 2 rectangle.
    const auto polygon = submoments::mass_properties(submoments::linear, box, 0.5f);
    check(static_cast<bool>(polygon), "linear mass properties ok");
    check(std::fabs(polygon->mass - 4.0f) < 1e-5f, "mass = density * 8");
    check(std::fabs(polygon->center[0]) < 1e-6f && std::fabs(polygon->center[1]) < 1e-6f, "center at 0");
    check(std::fabs(polygon->rotational_inertia - 0.5f * 8.0f * (16.0f + 4.0f) / 12.0f) < 1e-4f, "inertia");

    // A smooth body from the same control points: smaller, same center.
    const auto rounded = submoments::mass_properties(submoments::cubic_bspline, box);
    check(static_cast<bool>(rounded) && rounded->mass > 0 && rounded->mass < 8, "rounded box area");

    const auto empty = submoments::area(submoments::chaikin, std::vector<vec2>{});
    check(empty.status() == submoments::status::no_points, "empty input reports no_points");
    check(!empty.message().empty() && submoments::describe(empty.status())[0] != '\0', "describe, message");

    int schemes = 0;
    submoments::for_each_scheme([&](const auto& scheme) {
        // degree 2, what mass properties need: every kernel at every degree would make this
        // one header-only unit take minutes (the library's tests cover them all)
        const auto m = submoments::moments<2>(scheme, box);
        check(static_cast<bool>(m) && (*m)(0, 0) > 0, "every scheme gives a positive area");
        ++schemes;
    });
    check(schemes == 7, "seven schemes");

    // Interleaved coordinates through interleaved(xy, n), with an int count and with a
    // std::size_t count, in strict ISO C++ too.
    std::vector<float> xy = {-2, -1, 2, -1, 2, 1, -2, 1};
    const int n = 4;
    const std::size_t size = xy.size() / 2;
    using submoments::linear;
    check((*submoments::moments<2>(linear, submoments::interleaved(xy.data(), n)))(0, 0) == 8.0f, "moments, interleaved (float*, int)");
    check((*submoments::moments<2>(linear, submoments::interleaved(xy.data(), size)))(0, 0) == 8.0f, "moments (float*, size_t)");
    check(*submoments::area(linear, submoments::interleaved(xy.data(), n)) == 8.0f, "area (float*, int)");
    check(*submoments::area(linear, submoments::interleaved(xy.data(), size)) == 8.0f, "area (float*, size_t)");
    check((*submoments::centroid(linear, submoments::interleaved(xy.data(), n)))[0] == 0.0f, "centroid (float*, int)");
    check((*submoments::centroid(linear, submoments::interleaved(xy.data(), size)))[0] == 0.0f, "centroid (float*, size_t)");
    check(submoments::mass_properties(linear, submoments::interleaved(xy.data(), n))->mass == 8.0f, "mass_properties (float*, int)");
    check(submoments::mass_properties(linear, submoments::interleaved(xy.data(), size))->mass == 8.0f, "mass_properties (float*, size_t)");
    check(submoments::mass_properties(linear, submoments::interleaved(xy.data(), n), 2.0f)->mass == 16.0f, "mass_properties (float*, int, density)");
    check(submoments::central_moments<2>(linear, submoments::interleaved(xy.data(), n))->area == 8.0f, "central_moments (float*, int)");
    check(submoments::central_moments<2>(linear, submoments::interleaved(xy.data(), size))->area == 8.0f, "central_moments (float*, size_t)");
    check(submoments::subdivide(linear, submoments::interleaved(xy.data(), n)).size() == 8, "subdivide (float*, int)");
    check(submoments::subdivide(linear, submoments::interleaved(xy.data(), size)).size() == 8, "subdivide (float*, size_t)");
    const float* cxy = xy.data();
    check(submoments::mass_properties(linear, submoments::interleaved(cxy, 4))->mass == 8.0f, "mass_properties (const float*, literal)");
    const std::vector<double> dxy = {-2, -1, 2, -1, 2, 1, -2, 1};
    check(submoments::mass_properties(linear, submoments::interleaved(dxy.data(), 4))->mass == 8.0, "mass_properties (const double*, literal)");
    check(submoments::mass_properties(linear, submoments::interleaved(dxy.data(), n), 0.5)->mass == 4.0, "mass_properties (const double*, int, density)");

    // A 3D body: the box extruded over [0, 3]; and OpenCV's shape moments of the smooth outline.
    const auto prism = submoments::extruded_mass_properties(linear, box, 0.0f, 3.0f, 0.5f);
    check(static_cast<bool>(prism) && std::fabs(prism->mass - 12.0f) < 1e-5f, "extruded mass = density * 8 * 3");
    check(std::fabs(prism->inertia[2][2] - 12.0f * 20.0f / 12.0f) < 1e-4f, "extruded inertia about z");
    check(submoments::extruded_mass_properties(linear, submoments::interleaved(xy.data(), n), 0.0f, 3.0f)->mass == 24.0f,
          "extruded_mass_properties (float*, int)");
    check(submoments::extruded_mass_properties(linear, box, 1.0f, 1.0f).status() == submoments::status::empty_extent,
          "an empty extent");
    const auto shape = submoments::shape_moments(submoments::cubic_bspline, box);
    check(static_cast<bool>(shape) && shape->m00 > 0 && shape->hu[0] > 0, "shape moments");
    check(submoments::shape_moments(linear, submoments::interleaved(xy.data(), size))->m00 == 8.0f, "shape_moments (float*, size_t)");

    if (failures == 0) std::printf("consumer: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
