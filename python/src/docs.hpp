// SPDX-License-Identifier: MIT
#pragma once
// The docstrings of the module: what help(submoments.mass_properties) and the others show.

namespace smpy::docs {

#define SUBMOMENTS_DOC_POINTS                                                                         \
    "points: the control points of the closed curve, in order: anything numpy reads as an (n, 2)\n"  \
    "    array (OpenCV's contours of shape (n, 1, 2) too). float64 and float32 arrays that are\n"    \
    "    C-contiguous are read where they are, without a copy; anything else (lists, int arrays,\n"  \
    "    strided views, other dtypes) is converted once to float64. float32 is computed in the\n"    \
    "    library's float path (in double, rounded to float once). A list of such arrays is the\n"    \
    "    curves of one region (outer curve counter-clockwise, holes clockwise); so is an array of\n" \
    "    shape (curves, n, 2).\n"

#define SUBMOMENTS_DOC_SCHEME                                                                   \
    "scheme: a built-in scheme's name as on the command line (\"linear\", \"chaikin\",\n"      \
    "    \"cubic-bspline\", \"dual-three-point\", \"four-point\", \"dual-c2-four-point\",\n"     \
    "    \"six-point\"; submoments.schemes() lists them) or a submoments.Scheme (a family at\n" \
    "    another tension, or any mask, solved once).\n"

#define SUBMOMENTS_DOC_EXACT                                                                       \
    "exact: read every coordinate exactly as a rational (int, fractions.Fraction, a decimal or\n" \
    "    fraction string such as \"0.1\" or \"1/3\", which is 1/10 or 1/3 exactly; a float is its\n" \
    "    binary value) and compute in exact rational arithmetic (GMP): every result is then a\n"  \
    "    fractions.Fraction.\n"

#define SUBMOMENTS_DOC_ERRORS                                                                          \
    "Raises submoments.Error (a ValueError) with the library's sentence: no points, a coordinate\n"  \
    "that is NaN or infinite (or a result that overflows), a wrong shape or dtype, an unknown\n"     \
    "scheme"

inline const char* const error =
    "The error of every submoments call (a ValueError): bad points (wrong shape or dtype, NaN,\n"
    "empty), an unknown scheme, a mask that makes no scheme, zero area where a centroid is needed,\n"
    "... Its text is the library's sentence, e.g. 'the region encloses zero area (or volume), so it\n"
    "has no centroid'.";

inline const char* const schemes =
    "The names of the built-in schemes, in the library's order:\n"
    "['linear', 'chaikin', 'cubic-bspline', 'dual-three-point', 'four-point',\n"
    " 'dual-c2-four-point', 'six-point']. Each is accepted wherever a scheme is.";

inline const char* const scheme =
    "A subdivision scheme, for every call's first argument.\n\n"
    "    Scheme(\"four-point\")                          # a built-in scheme (its compiled tables)\n"
    "    Scheme.family(\"four-point\", tension=Fraction(1, 10))   # a family at another tension\n"
    "    Scheme(mask=[\"1/4\", \"3/4\", \"3/4\", \"1/4\"], name=\"chaikin-again\")   # any mask\n\n"
    "A family or a mask is solved once, exactly, when the Scheme is made (milliseconds; seconds for\n"
    "the six-point family), to the moments of degree 0 .. degree, and reused by every call. Solving\n"
    "needs GMP (submoments.exact_available).";

inline const char* const scheme_init =
    "Scheme(name) is the built-in scheme of that name; Scheme(mask=..., degree=2, name=\"custom\")\n"
    "solves the scheme of the subdivision mask a_0 .. a_m: a sequence of ints, Fractions or strings\n"
    "(\"3/16\", \"0.25\"), or one string \"1/4,3/4,3/4,1/4\". degree (0 .. 3) is the largest moment\n"
    "degree it can give: 2 for mass properties, 3 for shape_moments and hu_moments. Raises\n"
    "submoments.Error with the solver's sentence when the mask is no scheme it handles (not\n"
    "symmetric, weights that do not sum to 1 on each residue class, ...).";

inline const char* const scheme_family =
    "The scheme of a family at a tension, solved once: name one of \"dual-three-point\",\n"
    "\"four-point\", \"dual-c2-four-point\", \"six-point\"; tension an int, Fraction or string (\"1/10\",\n"
    "\"0.1\"), read exactly, by default the family's usual tension; degree as for Scheme(mask=...).\n\n"
    "    s = submoments.Scheme.family(\"four-point\", tension=Fraction(1, 10))\n"
    "    submoments.area(s, points)";

inline const char* const moments_class =
    "The raw moments M_pq = integral of x^p y^q over the region, p + q <= degree: m[p, q]. Signed and\n"
    "weighted by the winding number (a clockwise curve negates them). as_dict() gives\n"
    "{'m00': ..., 'm10': ..., ...}.";

inline const char* const central_class =
    "The central moments mu_pq about the centroid, p + q <= degree: c[p, q], with c.area (signed)\n"
    "and c.center. mu00 is the area, mu10 = mu01 = 0.";

inline const char* const mass_class =
    "What a rigid-body simulation needs, as the C++ mass_data (Box2D v3's b2MassData plus the\n"
    "central second moments and the principal axes): mass, center, rotational_inertia (about the\n"
    "center of mass), mu20, mu11, mu02, principal_moments (larger first), principal_angle.";

inline const char* const solid_class =
    "The mass properties of the prism region x [z0, z1], as PhysX's PxMassProperties and Jolt's\n"
    "MassProperties take them: mass, center (3), inertia (3x3 about the center of mass, products of\n"
    "inertia negated), principal_moments (largest first), principal_axes (a rotation, column k\n"
    "the axis of principal_moments[k]).";

inline const char* const area =
    "The signed area enclosed by the limit curve of `scheme` on the closed control polygon\n"
    "`points`: positive counter-clockwise, weighted by the winding number.\n\n"
    SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS SUBMOMENTS_DOC_EXACT "\n"
    "Returns a float (a Fraction with exact=True). A zero area is a valid result.\n" SUBMOMENTS_DOC_ERRORS ".\n\n"
    "    >>> submoments.area(\"cubic-bspline\", [(0, 0), (2, 0), (2, 1), (\"1/3\", \"1/4\"), (0, 1)], exact=True)\n"
    "    Fraction(8, 9)";

inline const char* const centroid =
    "The centroid (cx, cy) of the region enclosed by the limit curve, the same for either\n"
    "orientation.\n\n" SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS SUBMOMENTS_DOC_EXACT "\n"
    "Returns a tuple of two floats (Fractions with exact=True).\n" SUBMOMENTS_DOC_ERRORS
    ", or a region of zero area (it has no centroid).";

inline const char* const moments =
    "The raw moments M_pq = integral of x^p y^q dx dy over the region enclosed by the limit curve,\n"
    "for p + q <= degree (0 .. 3), read as m[p, q]:\n\n"
    "    m = submoments.moments(\"four-point\", points, degree=2)\n"
    "    m[0, 0], m[1, 0], m[2, 0]      # area, first and second moments\n\n"
    SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS
    "degree: the largest p + q, 0 .. 3 (six-point with exact=True: 0 .. 2).\n" SUBMOMENTS_DOC_EXACT "\n"
    "Returns a Moments. Signed: a clockwise curve negates every moment.\n" SUBMOMENTS_DOC_ERRORS ".";

inline const char* const central_moments =
    "The central moments mu_pq = integral of (x - cx)^p (y - cy)^q over the region, about its\n"
    "centroid, p + q <= degree (1 .. 3), computed in the curve's own frame (accurate far from the\n"
    "origin), with the signed area and the centroid: c[p, q], c.area, c.center.\n\n"
    SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS SUBMOMENTS_DOC_EXACT "\n"
    "Returns a CentralMoments.\n" SUBMOMENTS_DOC_ERRORS ", or a region of zero area.";

inline const char* const mass_properties =
    "Mass, center, rotational inertia about the center, central second moments and principal\n"
    "axes of the region enclosed by the limit curve of `scheme` on the closed control polygon\n"
    "`points`, filled with `density`:\n\n"
    "    m = submoments.mass_properties(\"cubic-bspline\", outline, density=2.0)\n"
    "    m.mass, m.center, m.rotational_inertia      # as Box2D v3's b2MassData\n"
    "    m.mu20, m.mu11, m.mu02, m.principal_moments, m.principal_angle   # unit density\n\n"
    SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS
    "density: any finite number (negative gives negative mass: a hole to subtract); with\n"
    "    exact=True read exactly like the coordinates.\n" SUBMOMENTS_DOC_EXACT
    "    principal_moments and principal_angle need a square root and an angle: they are\n"
    "    computed in double and given as the Fraction of that double.\n\n"
    "Orientation does not matter: a clockwise curve gives the same (positive) mass as its reversal.\n"
    "Returns a MassData.\n" SUBMOMENTS_DOC_ERRORS ", or a region of zero area (no centroid).";

inline const char* const extruded_mass_properties =
    "The mass properties of the prism (the region enclosed by the limit curve) x [z0, z1], filled\n"
    "with `density`, for a 3D engine: mass, center (cx, cy, (z0 + z1) / 2), the 3x3 inertia tensor\n"
    "about the center of mass in PhysX's and Jolt's convention (products of inertia negated),\n"
    "principal_moments (largest first) and principal_axes (a rotation, column k the axis of\n"
    "principal_moments[k]).\n\n" SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS
    "z0, z1: the extent along z; z1 must exceed z0.\n"
    "density: as for mass_properties.\n" SUBMOMENTS_DOC_EXACT "\n"
    "Returns a SolidMassData.\n" SUBMOMENTS_DOC_ERRORS ", z1 <= z0, or a region of zero area.";

inline const char* const shape_moments =
    "OpenCV's moments of the region enclosed by the limit curve: a dict with exactly the keys of\n"
    "cv2.moments (m00 m10 m01 m20 m11 m02 m30 m21 m12 m03, mu20 mu11 mu02 mu30 mu21 mu12 mu03,\n"
    "nu20 nu11 nu02 nu30 nu21 nu12 nu03), so that code written for cv2.moments(contour) takes it\n"
    "unchanged; for the smooth limit curve instead of the polygon. As OpenCV's contour moments,\n"
    "the area m00 is positive for either orientation.\n\n"
    "    s = submoments.shape_moments(\"cubic-bspline\", contour)\n"
    "    cx, cy = s[\"m10\"] / s[\"m00\"], s[\"m01\"] / s[\"m00\"]\n\n"
    SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS SUBMOMENTS_DOC_EXACT
    "    (nu30, nu21, nu12, nu03 divide by m00^(5/2): computed in double unless m00 is a square)\n\n"
    "With the linear scheme these are cv2.moments of the polygon (to rounding). Needs the\n"
    "scheme's tables of degree 3 (six-point has no exact one; a Scheme solved with degree=3).\n"
    SUBMOMENTS_DOC_ERRORS ", or a region of zero area (where OpenCV gives zeros).";

inline const char* const hu_moments =
    "Hu's seven invariants of the region enclosed by the limit curve, numbered as cv2.HuMoments\n"
    "numbers them (hu[0] = nu20 + nu02, ..., hu[6] the skew invariant): a numpy array of shape\n"
    "(7,) (cv2.HuMoments gives shape (7, 1): .reshape(7, 1) for that), float64, or dtype object\n"
    "of Fractions with exact=True.\n\n" SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS SUBMOMENTS_DOC_EXACT "\n"
    SUBMOMENTS_DOC_ERRORS ", or a region of zero area.";

inline const char* const moment_gradient =
    "The derivatives of the raw moments M_pq, p + q <= degree, in every control point's\n"
    "coordinates: an array g of shape (n, 2, number of moments) with g[k, 0, i] = dM/dx_k and\n"
    "g[k, 1, i] = dM/dy_k for the i-th moment in the order of submoments.moment_exponents(degree)\n"
    "((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2), ...). Exact (a moment is a multilinear form\n"
    "in the control points), no finite differences. For a list of curves, n counts the points\n"
    "of every curve in order.\n\n" SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS
    "degree: 0 .. 3.\n" SUBMOMENTS_DOC_EXACT "\n"
    "Returns float64 (float32 for float32 points; dtype object of Fractions with exact=True).\n"
    SUBMOMENTS_DOC_ERRORS ".";

inline const char* const subdivide =
    "`times` subdivision steps of `scheme` on the closed control polygon `points`: an array of the\n"
    "arity^times * n control points of the same limit curve (so every moment is unchanged;\n"
    "exactly, with exact=True). For a list of curves, a list of arrays. Subdividing five or six\n"
    "times gives a polygon that draws the limit curve.\n\n" SUBMOMENTS_DOC_SCHEME SUBMOMENTS_DOC_POINTS
    "times: 0 or more (0 gives the points themselves); at most 10^8 points are made.\n"
    SUBMOMENTS_DOC_EXACT "\n"
    "Returns float64 (float32 for float32 points; dtype object of Fractions with exact=True).\n"
    SUBMOMENTS_DOC_ERRORS ".";

inline const char* const preserve_moments =
    "Control points near `edited` (same number of points) whose kept moments equal those of\n"
    "`reference`: after a user drags control points, the others move as little as possible\n"
    "(weighted least squares, Gauss-Newton from the exact gradients) so that the area, the\n"
    "centroid and, if asked, the central second moments are the reference's again.\n\n"
    "    after = submoments.preserve_moments(\"cubic-bspline\", before, dragged, pinned=[3])\n\n"
    SUBMOMENTS_DOC_SCHEME
    "reference, edited: one curve each, as `points` elsewhere (float64 or float32).\n"
    "keep: the names of the kept quantities, any of \"area\", \"centroid\", \"second_moments\".\n"
    "pinned: indices of control points that do not move (the dragged one, say).\n"
    "weights: one weight > 0 per control point of `edited` (larger moves less), or None for all 1.\n"
    "max_iterations: the Gauss-Newton steps at most.\n\n"
    "Returns an array like `edited` (float64, or float32 for float32 points).\n"
    SUBMOMENTS_DOC_ERRORS
    ", a reference of zero area, kept moments the free points cannot change (all pinned, a bad\n"
    "index or weight, a degenerate curve) or cannot reach by small moves (not converged).";

}  // namespace smpy::docs
