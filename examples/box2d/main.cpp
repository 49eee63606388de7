// SPDX-License-Identifier: MIT
// A Box2D 2.4 body whose outline is a closed cubic B-spline: its mass data from submoments (the
// exact mass of the smooth curve, not of a polygon near it), its collision shape a chain loop
// along the subdivided curve. The checks, each against something submoments did not compute:
//   1. the body reports the mass, center and inertia it was given;
//   2. dropped onto the ground, it comes to rest (falls asleep) on its outline, with its center of
//      mass over the contact points;
//   3. in zero gravity, a torque applied for one step gives the angular acceleration torque / I;
//   4. Box2D's own mass for the control polygon is submoments' for that polygon, and it differs
//      from the curve body's by exactly what the polygon differs from the curve;
//   5. Box2D's mass of the subdivided outline converges to the curve's.
// It prints what it measured and exits 0 only when every check passes.

#include <box2d/box2d.h>

#include <submoments/submoments.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// The control points of the outline in body coordinates, counter-clockwise (a chain loop
// collides on the right of its edges, the outside when counter-clockwise). Convex, so that check
// 4 can hand the control polygon to b2PolygonShape; the curve of a convex control polygon is
// convex too. The body origin is a control point, well away from the center of mass.
const std::vector<b2Vec2> outline = {{0.0f, 0.0f}, {0.9f, -0.1f}, {1.5f, 0.2f}, {1.7f, 0.7f},
                                     {1.3f, 1.1f}, {0.6f, 1.2f},  {0.1f, 0.9f}, {-0.2f, 0.4f}};
constexpr float density = 2.0f;

b2Body* add_body(b2World& world, b2Vec2 position, float angle) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = position;
    def.angle = angle;
    b2Body* body = world.CreateBody(&def);

    // --- The ten lines that matter ---------------------------------------------------------------
    auto curve = submoments::mass_properties(submoments::cubic_bspline, outline, density);
    if (!curve) { std::printf("no mass: %s\n", std::string(curve.message()).c_str()); return nullptr; }
    std::vector<b2Vec2> loop;  // the control polygon of the same curve, 2^4 times finer: 128 vertices
    for (auto p : submoments::subdivide(submoments::cubic_bspline, outline, 4)) loop.push_back({p[0], p[1]});
    b2ChainShape chain;
    chain.CreateLoop(loop.data(), static_cast<int32>(loop.size()));
    body->CreateFixture(&chain, 0.0f);  // density zero: the chain collides, the mass is ours
    b2MassData mass{curve->mass, {curve->center[0], curve->center[1]}, 0.0f};
    mass.I = curve->rotational_inertia + curve->mass * b2Dot(mass.center, mass.center);  // 2.4: about the origin
    body->SetMassData(&mass);  // after the fixtures: one with density > 0 would reset it
    // ---------------------------------------------------------------------------------------------

    return body;
}

int failures = 0;

void check(bool passed, const char* what) {
    std::printf("   %s: %s\n", passed ? "ok" : "FAILED", what);
    if (!passed) ++failures;
}

// Mass, center and rotational inertia about the center, in double for comparing.
struct mass_summary {
    double mass, x, y, inertia;
};

mass_summary summary(const submoments::mass_data<float>& m) {
    return {m.mass, m.center[0], m.center[1], m.rotational_inertia};
}

// What a Box2D body reports; GetInertia() is about the body origin in 2.4.
mass_summary summary(const b2Body& body) {
    const double m = body.GetMass(), x = body.GetLocalCenter().x, y = body.GetLocalCenter().y;
    return {m, x, y, body.GetInertia() - m * (x * x + y * y)};
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

// Box2D's own mass data (about the origin) of a convex outline of any size: b2PolygonShape holds
// at most b2_maxPolygonVertices, so add up the triangles from an interior point.
b2MassData box2d_mass_of_convex(const std::vector<b2Vec2>& convex, b2Vec2 inside, float rho) {
    b2MassData sum{0.0f, {0.0f, 0.0f}, 0.0f};
    for (std::size_t i = 0; i < convex.size(); ++i) {
        const b2Vec2 triangle[3] = {inside, convex[i], convex[(i + 1) % convex.size()]};
        b2PolygonShape piece;
        piece.Set(triangle, 3);
        b2MassData m;
        piece.ComputeMass(&m, rho);
        sum.mass += m.mass;
        sum.center += m.mass * m.center;
        sum.I += m.I;
    }
    sum.center *= 1.0f / sum.mass;
    return sum;
}

}  // namespace

int main() {
    std::printf("Box2D (b2_version %d.%d.%d): a dynamic body whose outline is a closed cubic B-spline of %zu "
                "control points\n",
                b2_version.major, b2_version.minor, b2_version.revision, outline.size());
    const auto curve_result = submoments::mass_properties(submoments::cubic_bspline, outline, density);
    const auto polygon_result = submoments::mass_properties(submoments::linear, outline, density);
    if (!curve_result || !polygon_result) {
        const auto& failed = curve_result ? polygon_result : curve_result;
        std::printf("submoments failed: %s\n", std::string(failed.message()).c_str());
        return 1;
    }
    const mass_summary curve = summary(*curve_result), polygon = summary(*polygon_result);
    const double eps = FLT_EPSILON;  // Box2D computes in float, and so does submoments here
    // How much of I_origin = I + m |c|^2 is the shift: SetMassData subtracts it again in float.
    const double shift = curve.mass * (curve.x * curve.x + curve.y * curve.y) / curve.inertia;
    std::printf("submoments, density %g: mass %.7g, center (%.7g, %.7g), I about the center %.7g\n", double(density),
                curve.mass, curve.x, curve.y, curve.inertia);

    // 1. What the body reports is what it was given.
    {
        b2World world(b2Vec2(0.0f, 0.0f));
        const b2Body* body = add_body(world, b2Vec2(0.0f, 0.0f), 0.0f);
        if (!body) return 1;
        const mass_summary got = summary(*body);
        const double tolerance = 4 * eps * (1 + shift);
        std::printf("1. mass data: GetMass %.7g, GetLocalCenter (%.7g, %.7g), GetInertia - m|c|^2 %.7g (relative "
                    "difference %.2g, bound %.2g)\n",
                    got.mass, got.x, got.y, got.inertia, relative(got.inertia, curve.inertia), tolerance);
        check(got.mass == curve.mass && got.x == curve.x && got.y == curve.y, "mass and center exactly as given");
        check(relative(got.inertia, curve.inertia) <= tolerance,
              "inertia about the center as given, to float rounding");
    }

    // 2. Dropped onto the ground, it comes to rest on its outline with its center of mass over the
    //    contact points (gravity and the contact forces balance; a wrong center would roll on).
    {
        b2World world(b2Vec2(0.0f, -10.0f));
        b2BodyDef ground_def;
        b2Body* ground = world.CreateBody(&ground_def);
        b2PolygonShape ground_box;  // a chain collides with polygons and circles, not with edges or chains
        ground_box.SetAsBox(20.0f, 0.5f, b2Vec2(0.0f, -0.5f), 0.0f);  // its top at y = 0
        ground->CreateFixture(&ground_box, 0.0f);
        b2Body* body = add_body(world, b2Vec2(0.0f, 1.5f), 0.4f);
        if (!body) return 1;
        const int max_steps = 600;  // 10 s at 60 Hz
        int steps = 0;
        for (; body->IsAwake() && steps < max_steps; ++steps) world.Step(1.0f / 60.0f, 8, 3);

        const auto* chain = static_cast<const b2ChainShape*>(body->GetFixtureList()->GetShape());
        float lowest = FLT_MAX;  // of the collision outline, in the world
        for (int32 i = 0; i < chain->m_count; ++i)
            lowest = std::min(lowest, body->GetWorldPoint(chain->m_vertices[i]).y);
        float left = FLT_MAX, right = -FLT_MAX;  // the contact points Box2D holds
        for (const b2ContactEdge* edge = body->GetContactList(); edge; edge = edge->next) {
            if (!edge->contact->IsTouching()) continue;
            b2WorldManifold manifold;
            edge->contact->GetWorldManifold(&manifold);
            for (int32 i = 0; i < edge->contact->GetManifold()->pointCount; ++i)
                left = std::min(left, manifold.points[i].x), right = std::max(right, manifold.points[i].x);
        }
        const float center = body->GetWorldCenter().x;
        // The chain and the box each have a skin of b2_polygonRadius; Box2D lets contacts overlap
        // by b2_linearSlop, and its position solver takes up to 3 b2_linearSlop as solved.
        const float gap_min = 2 * b2_polygonRadius - 3 * b2_linearSlop, gap_max = 2 * b2_polygonRadius;
        std::printf("2. drop from 1.5 m: %s after %d steps, at angle %.4f rad, moving at %.2g m/s and %.2g "
                    "rad/s; lowest point at height %.5f m (the ground's top at 0; within [%.3f, %.3f]: the skins "
                    "less the overlap); center of mass at x = %.5f, contact points at x in [%.5f, %.5f]\n",
                    body->IsAwake() ? "still awake" : "asleep", steps, double(body->GetAngle()),
                    double(body->GetLinearVelocity().Length()), double(body->GetAngularVelocity()), double(lowest),
                    double(gap_min), double(gap_max), double(center), double(left), double(right));
        check(!body->IsAwake(), "comes to rest (Box2D puts it to sleep) within 600 steps");
        check(lowest >= gap_min && lowest <= gap_max, "rests on its outline: the lowest point a contact skin up");
        check(left <= right && center >= left - b2_linearSlop && center <= right + b2_linearSlop,
              "the center of mass is over the contact points (to b2_linearSlop)");
    }

    // 3. A torque for one step, at rest in zero gravity: Box2D integrates w += h * invI * torque.
    {
        b2World world(b2Vec2(0.0f, 0.0f));
        b2Body* body = add_body(world, b2Vec2(0.0f, 0.0f), 0.0f);
        if (!body) return 1;
        const float torque = 3.0f, h = 1.0f / 60.0f;
        body->ApplyTorque(torque, true);
        world.Step(h, 8, 3);
        const double measured = double(body->GetAngularVelocity()) / double(h);
        const double expected = double(torque) / curve.inertia;
        // Rounding: I_origin back to I in float (the shift cancels), 1 / I, the two products, and
        // the division by h here.
        const double tolerance = eps * (4 + shift);
        std::printf("3. torque %g N m for one step of %.5f s: angular acceleration %.7g rad/s^2, torque / I %.7g "
                    "(relative difference %.2g, bound %.2g)\n",
                    double(torque), double(h), measured, expected, relative(measured, expected), tolerance);
        check(relative(measured, expected) <= tolerance, "angular acceleration = torque / I, to float rounding");
    }

    // 4. The control polygon as a Box2D polygon with Box2D's own mass, against the curve body.
    {
        b2World world(b2Vec2(0.0f, 0.0f));
        b2BodyDef def;
        def.type = b2_dynamicBody;
        b2Body* body = world.CreateBody(&def);
        b2PolygonShape shape;
        shape.Set(outline.data(), static_cast<int32>(outline.size()));  // at most b2_maxPolygonVertices
        body->CreateFixture(&shape, density);  // Box2D's mass, from the polygon
        const mass_summary box2d = summary(*body);
        // Both sum 8 terms in float; coordinates are of size 1 (so is the body: 2 m across).
        const double tolerance = 32 * eps;
        std::printf("4. control polygon: Box2D mass %.7g, center (%.7g, %.7g), I %.7g; submoments (linear) %.7g, "
                    "(%.7g, %.7g), %.7g\n",
                    box2d.mass, box2d.x, box2d.y, box2d.inertia, polygon.mass, polygon.x, polygon.y, polygon.inertia);
        check(relative(box2d.mass, polygon.mass) <= tolerance && std::abs(box2d.x - polygon.x) <= tolerance &&
                  std::abs(box2d.y - polygon.y) <= tolerance && relative(box2d.inertia, polygon.inertia) <= tolerance,
              "Box2D's mass of the polygon = submoments' of the polygon, to float rounding");

        // The polygon body minus the curve body, as Box2D has them, and the polygon minus the
        // curve as submoments gives them.
        const mass_summary engine{box2d.mass - curve.mass, box2d.x - curve.x, box2d.y - curve.y,
                                  box2d.inertia - curve.inertia};
        const mass_summary exact{polygon.mass - curve.mass, polygon.x - curve.x, polygon.y - curve.y,
                                 polygon.inertia - curve.inertia};
        std::printf("   polygon body minus curve body: mass %+.6g (%+.2f%%), center (%+.5g, %+.5g), I %+.6g (%+.2f%%); "
                    "polygon minus curve: %+.6g, (%+.5g, %+.5g), %+.6g\n",
                    engine.mass, 100 * engine.mass / curve.mass, engine.x, engine.y, engine.inertia,
                    100 * engine.inertia / curve.inertia, exact.mass, exact.x, exact.y, exact.inertia);
        check(std::abs(engine.mass - exact.mass) <= tolerance * polygon.mass &&
                  std::abs(engine.x - exact.x) <= tolerance && std::abs(engine.y - exact.y) <= tolerance &&
                  std::abs(engine.inertia - exact.inertia) <= tolerance * polygon.inertia,
              "the polygon body differs from the curve body by what the polygon differs from the curve");
        check(exact.mass > 1000 * tolerance * polygon.mass && exact.inertia > 1000 * tolerance * polygon.inertia,
              "and that is no rounding: the polygon body is heavier and harder to turn than the curve's");
    }

    // 5. Box2D's own mass of the subdivided outline converges to the curve's: each subdivision
    //    step cuts the difference by 4 (the control polygon nears a cubic B-spline quadratically).
    {
        std::printf("5. the subdivided outline's area by Box2D, against the curve's %.7f:\n", curve.mass / density);
        const b2Vec2 inside(curve_result->center[0], curve_result->center[1]);
        double previous = 0;
        bool converges = true;
        for (int k = 0; k <= 5; ++k) {
            std::vector<b2Vec2> finer;
            for (auto p : submoments::subdivide(submoments::cubic_bspline, outline, k)) finer.push_back({p[0], p[1]});
            const double difference = (box2d_mass_of_convex(finer, inside, density).mass - curve.mass) / density;
            std::printf("   %d steps, %3zu vertices: area %.7f, difference %.3e", k, finer.size(),
                        curve.mass / density + difference, difference);
            if (k > 0) std::printf(", previous / this %.3f", previous / difference);
            std::printf(k == 4 ? " (add_body's chain loop)\n" : "\n");
            if (difference <= 0 || (k > 1 && std::abs(previous / difference - 4) > 0.25)) converges = false;
            previous = difference;
        }
        check(converges, "the subdivided outline encloses more than the curve, a quarter as much more per step");
    }

    if (failures == 0) std::printf("all checks passed\n");
    else std::printf("%d checks FAILED\n", failures);
    return failures == 0 ? 0 : 1;
}
