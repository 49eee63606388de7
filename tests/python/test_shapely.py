# SPDX-License-Identifier: MIT
"""area and centroid against shapely's: polygons (linear scheme), regions with holes, and the
smooth schemes through their subdivided polygons, which converge to the limit curve."""

import numpy as np
import pytest

import submoments as sm

shapely = pytest.importorskip("shapely")
from shapely.geometry import Polygon  # noqa: E402


def random_polygon(rng, n, center, size):
    angles = np.sort(rng.uniform(0, 2 * np.pi, n))
    radii = size * rng.uniform(0.3, 1.0, n)
    return np.stack([center[0] + radii * np.cos(angles), center[1] + radii * np.sin(angles)], axis=1)


@pytest.mark.parametrize("seed", range(10))
def test_polygon_area_and_centroid(seed):
    rng = np.random.default_rng(seed)
    xy = random_polygon(rng, int(rng.integers(3, 300)), rng.uniform(-100, 100, 2), float(rng.uniform(0.1, 50)))
    p = Polygon(xy)
    assert sm.area("linear", xy) == pytest.approx(p.area, rel=1e-12)
    cx, cy = sm.centroid("linear", xy)
    size = float(np.abs(xy).max())
    assert abs(cx - p.centroid.x) <= 1e-12 * size and abs(cy - p.centroid.y) <= 1e-12 * size
    # Clockwise: the signed area is negated, the centroid is the same.
    assert sm.area("linear", xy[::-1]) == pytest.approx(-p.area, rel=1e-12)
    assert sm.centroid("linear", xy[::-1]) == pytest.approx((cx, cy), rel=1e-13)
    assert sm.mass_properties("linear", xy[::-1]).mass == pytest.approx(p.area, rel=1e-12)


def test_region_with_holes():
    rng = np.random.default_rng(42)
    outer = random_polygon(rng, 40, (0, 0), 10.0)
    hole1 = random_polygon(rng, 12, (1.0, 0.5), 1.5)[::-1]  # clockwise
    hole2 = random_polygon(rng, 9, (-2.0, -1.0), 1.0)[::-1]
    p = Polygon(outer, [hole1, hole2])
    assert p.is_valid
    assert sm.area("linear", [outer, hole1, hole2]) == pytest.approx(p.area, rel=1e-12)
    assert sm.centroid("linear", [outer, hole1, hole2]) == pytest.approx((p.centroid.x, p.centroid.y), rel=1e-12)
    m = sm.mass_properties("linear", [outer, hole1, hole2], density=2.5)
    assert m.mass == pytest.approx(2.5 * p.area, rel=1e-12)


@pytest.mark.parametrize("scheme", sm.schemes())
def test_limit_curve_through_subdivision(scheme):
    """A polygon subdivided k times has the limit curve's moments exactly (subdivision keeps
    them); shapely's area of it converges to the limit curve's as k grows."""
    t = np.linspace(0, 2 * np.pi, 9, endpoint=False)
    control = np.stack([3 + np.cos(t) * (1 + 0.4 * np.cos(3 * t)), -1 + np.sin(t)], axis=1)
    a = sm.area(scheme, control)
    c = sm.centroid(scheme, control)
    fine = sm.subdivide(scheme, control, times=8)
    p = Polygon(fine)
    assert p.area == pytest.approx(a, rel=1e-4)
    assert (p.centroid.x, p.centroid.y) == pytest.approx(c, rel=1e-4)
    # and the subdivided polygon under the scheme itself has the same moments, to rounding.
    assert sm.area(scheme, fine) == pytest.approx(a, rel=1e-11)
