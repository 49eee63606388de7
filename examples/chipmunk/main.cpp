// SPDX-License-Identifier: MIT
// A Chipmunk2D 7 body whose outline is a closed cubic B-spline: its mass, moment and center of
// gravity from submoments (the exact mass of the smooth curve, not of a polygon near it), its
// collision shape the subdivided curve as one convex polygon shape. The checks, each against
// something submoments did not compute:
//   1. the body reports the mass, moment and center of gravity it was given;
//   2. dropped onto the ground, it comes to rest (falls asleep) on its outline, with its center of
//      gravity over the contact points;
//   3. in zero gravity, a torque applied for one step gives the angular acceleration torque / I;
//   4. Chipmunk's own mass for the control polygon (cpAreaForPoly, cpCentroidForPoly,
//      cpMomentForPoly) is submoments' for that polygon, and it differs from the curve body's by
//      exactly what the polygon differs from the curve;
//   5. Chipmunk's area and moment of the subdivided outline converge to the curve's.
// It prints what it measured and exits 0 only when every check passes.

#include <chipmunk/chipmunk.h>

#include <submoments/submoments.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// The control points of the outline in body coordinates, counter-clockwise. Convex, so that one
// polygon shape (cpPolyShapeNew takes the convex hull) holds the subdivided curve: the curve of a
// convex control polygon is convex too. (For an outline that is not, make the collision shape a loop of
// cpSegmentShapes along the subdivided curve instead.) The body origin is a control point, well
// away from the center of gravity.
const std::vector<cpVect> outline = {{0.0, 0.0}, {0.9, -0.1}, {1.5, 0.2}, {1.7, 0.7},
                                     {1.3, 1.1}, {0.6, 1.2},  {0.1, 0.9}, {-0.2, 0.4}};
constexpr cpFloat density = 2.0;  // Debian's Chipmunk computes in double (cpFloat), so does this

cpBody* add_body(cpSpace* space, cpVect position) {
    // --- The ten lines that matter ---------------------------------------------------------------
    auto curve = submoments::mass_properties(submoments::cubic_bspline, outline, density);
    if (!curve) { std::printf("no mass: %s\n", std::string(curve.message()).c_str()); return nullptr; }
    std::vector<cpVect> fine;  // the control polygon of the same curve, 2^4 times finer: 128 vertices
    for (auto p : submoments::subdivide(submoments::cubic_bspline, outline, 4)) fine.push_back(cpv(p[0], p[1]));
    cpBody* body = cpSpaceAddBody(space, cpBodyNew(0.0, 0.0));
    cpShape* shape = cpSpaceAddShape(space, cpPolyShapeNew(body, int(fine.size()), fine.data(), cpTransformIdentity, 0.0));
    cpBodySetMass(body, curve->mass);  // the shape has no mass or density of its own: it adds none
    cpBodySetMoment(body, curve->rotational_inertia);  // about the center of gravity, as Chipmunk wants it
    cpBodySetCenterOfGravity(body, cpv(curve->center[0], curve->center[1]));
    cpBodySetPosition(body, position);  // last: setting the center of gravity after it would move the body
    // ---------------------------------------------------------------------------------------------

    cpShapeSetFriction(shape, 0.6);
    return body;
}

// cpSpaceFree frees neither the bodies nor the shapes: this does, with the space.
struct space_holder {
    cpSpace* space = cpSpaceNew();
    space_holder(const space_holder&) = delete;
    space_holder& operator=(const space_holder&) = delete;
    explicit space_holder(cpVect gravity) { cpSpaceSetGravity(space, gravity); }
    ~space_holder() {
        std::vector<cpShape*> shapes;
        std::vector<cpBody*> bodies;
        cpSpaceEachShape(space, [](cpShape* s, void* all) { static_cast<std::vector<cpShape*>*>(all)->push_back(s); },
                         &shapes);
        cpSpaceEachBody(space, [](cpBody* b, void* all) { static_cast<std::vector<cpBody*>*>(all)->push_back(b); },
                        &bodies);
        for (cpShape* s : shapes) {
            cpSpaceRemoveShape(space, s);
            cpShapeFree(s);
        }
        for (cpBody* b : bodies) {
            cpSpaceRemoveBody(space, b);
            cpBodyFree(b);
        }
        cpSpaceFree(space);
    }
};

int failures = 0;

void check(bool passed, const char* what) {
    std::printf("   %s: %s\n", passed ? "ok" : "FAILED", what);
    if (!passed) ++failures;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

// Mass, center and moment about the center.
struct mass_summary {
    double mass, x, y, moment;
};

// Chipmunk's own mass of a polygon: area (positive for counter-clockwise, whatever chipmunk.h's
// comment says), centroid, and the moment about the centroid (the offset minus the centroid;
// cpvzero would give the moment about the origin instead).
mass_summary chipmunk_mass_of_polygon(const std::vector<cpVect>& polygon, cpFloat rho) {
    const int n = int(polygon.size());
    const cpFloat mass = rho * cpAreaForPoly(n, polygon.data(), 0.0);
    const cpVect centroid = cpCentroidForPoly(n, polygon.data());
    return {mass, centroid.x, centroid.y, cpMomentForPoly(mass, n, polygon.data(), cpvneg(centroid), 0.0)};
}

}  // namespace

int main() {
    std::printf("Chipmunk %s: a dynamic body whose outline is a closed cubic B-spline of %zu control points\n",
                cpVersionString, outline.size());
    const auto curve_result = submoments::mass_properties(submoments::cubic_bspline, outline, density);
    const auto polygon_result = submoments::mass_properties(submoments::linear, outline, density);
    if (!curve_result || !polygon_result) {
        const auto& failed = curve_result ? polygon_result : curve_result;
        std::printf("submoments failed: %s\n", std::string(failed.message()).c_str());
        return 1;
    }
    const auto& curve = *curve_result;
    const double eps = DBL_EPSILON;
    std::printf("submoments, density %g: mass %.15g, center (%.15g, %.15g), I about the center %.15g\n", density,
                curve.mass, curve.center[0], curve.center[1], curve.rotational_inertia);

    // 1. What the body reports is what it was given (Chipmunk stores the values as they are).
    {
        space_holder world(cpvzero);
        cpBody* body = add_body(world.space, cpv(0.0, 0.0));
        if (!body) return 1;
        const cpVect cog = cpBodyGetCenterOfGravity(body);
        std::printf("1. cpBodyGetMass %.15g, cpBodyGetMoment %.15g, cpBodyGetCenterOfGravity (%.15g, %.15g)\n",
                    cpBodyGetMass(body), cpBodyGetMoment(body), cog.x, cog.y);
        check(cpBodyGetMass(body) == curve.mass && cpBodyGetMoment(body) == curve.rotational_inertia &&
                  cog.x == curve.center[0] && cog.y == curve.center[1],
              "mass, moment and center of gravity exactly as given");
    }

    // 2. Dropped onto the ground, it comes to rest on its outline with its center of gravity over
    //    the contact points (gravity and the contact forces balance; a wrong center would roll on).
    {
        space_holder world(cpv(0.0, -10.0));
        const cpFloat slop = 0.005;  // the default, 0.1, is for pixels; this is in meters
        cpSpaceSetCollisionSlop(world.space, slop);
        cpSpaceSetSleepTimeThreshold(world.space, 0.5);   // sleeping is off by default
        cpSpaceSetIdleSpeedThreshold(world.space, 0.01);  // 1 cm/s, as Box2D
        // A smooth convex body rocks on Chipmunk's contacts for a long time (little is lost as it
        // rolls from facet to facet): air damping, 30% of the velocity kept per second, stops it.
        cpSpaceSetDamping(world.space, 0.3);
        cpShape* ground = cpSpaceAddShape(
            world.space, cpSegmentShapeNew(cpSpaceGetStaticBody(world.space), cpv(-20.0, 0.0), cpv(20.0, 0.0), 0.0));
        cpShapeSetFriction(ground, 0.6);
        cpBody* body = add_body(world.space, cpv(0.0, 1.5));
        if (!body) return 1;
        cpBodySetAngle(body, 0.4);  // about its center of gravity
        const int max_steps = 600;  // 10 s at 60 Hz
        int steps = 0;
        for (; !cpBodyIsSleeping(body) && steps < max_steps; ++steps) cpSpaceStep(world.space, 1.0 / 60.0);

        double lowest = INFINITY;  // of the collision outline Chipmunk holds, in the world
        cpBodyEachShape(
            body,
            [](cpBody* b, cpShape* shape, void* data) {
                for (int i = 0; i < cpPolyShapeGetCount(shape); ++i)
                    *static_cast<double*>(data) =
                        std::min(*static_cast<double*>(data), cpBodyLocalToWorld(b, cpPolyShapeGetVert(shape, i)).y);
            },
            &lowest);
        struct range {
            double left = INFINITY, right = -INFINITY;
        } contacts;  // the contact points Chipmunk holds
        cpBodyEachArbiter(
            body,
            [](cpBody*, cpArbiter* arbiter, void* data) {
                auto& r = *static_cast<range*>(data);
                const cpContactPointSet set = cpArbiterGetContactPointSet(arbiter);
                for (int i = 0; i < set.count; ++i) {
                    const double x = 0.5 * (set.points[i].pointA.x + set.points[i].pointB.x);
                    r.left = std::min(r.left, x), r.right = std::max(r.right, x);
                }
            },
            &contacts);
        const double center = cpBodyLocalToWorld(body, cpBodyGetCenterOfGravity(body)).x;
        // Chipmunk lets contacts overlap by the collision slop; allow twice that.
        const double gap_min = -2 * slop, gap_max = 0.0;
        std::printf("2. drop from 1.5 m: %s after %d steps, at angle %.4f rad, moving at %.2g m/s and %.2g rad/s; "
                    "lowest point at height %.5f m (the ground at 0; within [%.3f, %.3f]: the overlap); center of "
                    "gravity at x = %.5f, contact points at x in [%.5f, %.5f]\n",
                    cpBodyIsSleeping(body) ? "asleep" : "still awake", steps, cpBodyGetAngle(body),
                    cpvlength(cpBodyGetVelocity(body)), cpBodyGetAngularVelocity(body), lowest, gap_min, gap_max,
                    center, contacts.left, contacts.right);
        check(cpBodyIsSleeping(body), "comes to rest (Chipmunk puts it to sleep) within 600 steps");
        check(lowest >= gap_min && lowest <= gap_max, "rests on its outline: the lowest point on the ground");
        check(contacts.left <= contacts.right && center >= contacts.left - slop && center <= contacts.right + slop,
              "the center of gravity is over the contact points (to the collision slop)");
    }

    // 3. A torque for one step, at rest in zero gravity: Chipmunk integrates w += t * (1 / I) * dt
    //    (times the space's damping, 1 by default: none).
    {
        space_holder world(cpvzero);
        cpBody* body = add_body(world.space, cpv(0.0, 0.0));
        if (!body) return 1;
        const cpFloat torque = 3.0, h = 1.0 / 60.0;
        cpBodySetTorque(body, torque);
        cpSpaceStep(world.space, h);
        const double measured = cpBodyGetAngularVelocity(body) / h;
        const double expected = torque / curve.rotational_inertia;
        const double tolerance = 4 * eps;  // 1 / I, the two products, the division by h here
        std::printf("3. torque %g N m for one step of %.5f s: angular acceleration %.15g rad/s^2, torque / I %.15g "
                    "(relative difference %.2g, bound %.2g)\n",
                    torque, h, measured, expected, relative(measured, expected), tolerance);
        check(relative(measured, expected) <= tolerance, "angular acceleration = torque / I, to double rounding");
    }

    // 4. The control polygon with Chipmunk's own mass, as a body, against the curve body.
    const mass_summary polygon{polygon_result->mass, polygon_result->center[0], polygon_result->center[1],
                               polygon_result->rotational_inertia};
    {
        space_holder world(cpvzero);
        const mass_summary own = chipmunk_mass_of_polygon(outline, density);
        cpBody* body = cpSpaceAddBody(world.space, cpBodyNew(own.mass, own.moment));
        cpBodySetCenterOfGravity(body, cpv(own.x, own.y));
        const int n = int(outline.size());
        cpSpaceAddShape(world.space, cpPolyShapeNew(body, n, outline.data(), cpTransformIdentity, 0.0));
        const cpVect cog = cpBodyGetCenterOfGravity(body);
        const mass_summary chipmunk{cpBodyGetMass(body), cog.x, cog.y, cpBodyGetMoment(body)};
        // Both sum 8 terms in double; coordinates are of size 1 (so is the body: 2 m across).
        const double tolerance = 32 * eps;
        std::printf("4. control polygon: Chipmunk mass %.15g, center (%.15g, %.15g), I %.15g; submoments (linear) "
                    "%.15g, (%.15g, %.15g), %.15g\n",
                    chipmunk.mass, chipmunk.x, chipmunk.y, chipmunk.moment, polygon.mass, polygon.x, polygon.y,
                    polygon.moment);
        check(relative(chipmunk.mass, polygon.mass) <= tolerance && std::abs(chipmunk.x - polygon.x) <= tolerance &&
                  std::abs(chipmunk.y - polygon.y) <= tolerance &&
                  relative(chipmunk.moment, polygon.moment) <= tolerance,
              "Chipmunk's mass of the polygon = submoments' of the polygon, to double rounding");

        // The polygon body minus the curve body, as Chipmunk has them, and the polygon minus the
        // curve as submoments gives them.
        const mass_summary engine{chipmunk.mass - curve.mass, chipmunk.x - curve.center[0],
                                  chipmunk.y - curve.center[1], chipmunk.moment - curve.rotational_inertia};
        const mass_summary exact{polygon.mass - curve.mass, polygon.x - curve.center[0], polygon.y - curve.center[1],
                                 polygon.moment - curve.rotational_inertia};
        std::printf("   polygon body minus curve body: mass %+.10g (%+.2f%%), center (%+.10g, %+.10g), I %+.10g "
                    "(%+.2f%%); polygon minus curve: %+.10g, (%+.10g, %+.10g), %+.10g\n",
                    engine.mass, 100 * engine.mass / curve.mass, engine.x, engine.y, engine.moment,
                    100 * engine.moment / curve.rotational_inertia, exact.mass, exact.x, exact.y, exact.moment);
        check(std::abs(engine.mass - exact.mass) <= tolerance * polygon.mass &&
                  std::abs(engine.x - exact.x) <= tolerance && std::abs(engine.y - exact.y) <= tolerance &&
                  std::abs(engine.moment - exact.moment) <= tolerance * polygon.moment,
              "the polygon body differs from the curve body by what the polygon differs from the curve");
        check(exact.mass > 1000 * tolerance * polygon.mass && exact.moment > 1000 * tolerance * polygon.moment,
              "and that is no rounding: the polygon body is heavier and harder to turn than the curve's");
    }

    // 5. Chipmunk's area and moment of the subdivided outline converge to the curve's: each
    //    subdivision step cuts the difference by 4 (the control polygon nears a cubic B-spline
    //    quadratically).
    {
        std::printf("5. the subdivided outline by Chipmunk, against the curve's area %.12f and I %.12f:\n",
                    curve.mass / density, curve.rotational_inertia);
        double previous_area = 0, previous_moment = 0;  // the differences one step coarser
        bool converges = true;
        for (int k = 0; k <= 6; ++k) {
            std::vector<cpVect> finer;
            for (auto p : submoments::subdivide(submoments::cubic_bspline, outline, k))
                finer.push_back(cpv(p[0], p[1]));
            const mass_summary m = chipmunk_mass_of_polygon(finer, density);
            const double area = (m.mass - curve.mass) / density, moment = m.moment - curve.rotational_inertia;
            std::printf("   %d steps, %3zu vertices: area %.12f (difference %.3e), I %.12f (difference %.3e)", k,
                        finer.size(), m.mass / density, area, m.moment, moment);
            if (k > 0) std::printf(", previous / this %.3f and %.3f", previous_area / area, previous_moment / moment);
            std::printf(k == 4 ? " (add_body's shape)\n" : "\n");
            if (area <= 0 || moment <= 0) converges = false;
            if (k > 1 && (std::abs(previous_area / area - 4) > 0.25 || std::abs(previous_moment / moment - 4) > 0.25))
                converges = false;
            previous_area = area, previous_moment = moment;
        }
        check(converges, "the subdivided outline is heavier than the curve, a quarter as much more per step");
    }

    if (failures == 0) std::printf("all checks passed\n");
    else std::printf("%d checks FAILED\n", failures);
    return failures == 0 ? 0 : 1;
}
