# SPDX-License-Identifier: MIT
"""shape_moments and hu_moments against OpenCV's cv2.moments and cv2.HuMoments: with the linear
scheme the limit curve is the polygon, so they must agree to rounding (1e-12 relative)."""

import math

import numpy as np
import pytest

import submoments as sm

cv2 = pytest.importorskip("cv2")

KEYS = ["m00", "m10", "m01", "m20", "m11", "m02", "m30", "m21", "m12", "m03",
        "mu20", "mu11", "mu02", "mu30", "mu21", "mu12", "mu03",
        "nu20", "nu11", "nu02", "nu30", "nu21", "nu12", "nu03"]


def random_polygon(rng, n, center=(0.0, 0.0), size=1.0):
    """A simple (star-shaped) polygon of n points, counter-clockwise, as float32 values."""
    angles = np.sort(rng.uniform(0, 2 * np.pi, n))
    radii = size * rng.uniform(0.3, 1.0, n)
    xy = np.stack([center[0] + radii * np.cos(angles), center[1] + radii * np.sin(angles)], axis=1)
    return xy.astype(np.float32)


def order(key):
    return int(key[-2]) + int(key[-1])


def assert_moments_close(ours, theirs, size):
    """Each value within 1e-12 of OpenCV's, relative to its magnitude or to the scale of the
    moments of its order (a central moment that happens to be near zero is compared at that
    scale)."""
    assert list(ours) == KEYS  # the keys of cv2.moments, in its order
    m00 = abs(theirs["m00"])
    for k in KEYS:
        p = order(k)
        if k.startswith("nu"):
            scale = 1.0
        elif k.startswith("mu"):
            scale = m00 * size**p
        else:
            scale = m00 * size**p
        assert abs(ours[k] - theirs[k]) <= 1e-12 * max(abs(theirs[k]), scale), (k, ours[k], theirs[k])


@pytest.mark.parametrize("seed", range(12))
def test_shape_moments_equal_cv2_moments(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 200))
    center = rng.uniform(-5, 5, 2)
    size = float(rng.uniform(0.5, 20))
    contour = random_polygon(rng, n, center, size)
    theirs = cv2.moments(contour)
    extent = size + float(np.abs(center).max())
    # The same coordinates in float64 (the float32 path would round the results to float).
    assert_moments_close(sm.shape_moments("linear", contour.astype(np.float64)), theirs, extent)
    # Either orientation: OpenCV's contour moments have positive area, and so do these.
    assert_moments_close(sm.shape_moments("linear", contour[::-1].astype(np.float64)), theirs, extent)


@pytest.mark.parametrize("seed", range(12))
def test_hu_moments_equal_cv2_hu_moments(seed):
    rng = np.random.default_rng(100 + seed)
    contour = random_polygon(rng, int(rng.integers(3, 120)), rng.uniform(-3, 3, 2), float(rng.uniform(0.5, 10)))
    theirs = cv2.HuMoments(cv2.moments(contour)).ravel()
    ours = sm.hu_moments("linear", contour.astype(np.float64))
    assert ours.shape == (7,) and ours.dtype == np.float64
    # The scale of each invariant: hu[0] ~ nu2, hu[1] ~ nu2^2, hu[2], hu[3] ~ nu3^2, hu[4], hu[6]
    # ~ nu3^4, hu[5] ~ nu2 nu3^2.
    s = sm.shape_moments("linear", contour.astype(np.float64))
    nu2 = abs(s["nu20"]) + abs(s["nu02"]) + abs(s["nu11"])
    nu3 = abs(s["nu30"]) + abs(s["nu21"]) + abs(s["nu12"]) + abs(s["nu03"])
    scales = [nu2, nu2**2, nu3**2, nu3**2, nu3**4, nu2 * nu3**2, nu3**4]
    for i in range(7):
        assert abs(ours[i] - theirs[i]) <= 1e-12 * max(abs(theirs[i]), scales[i]), (i, ours[i], theirs[i])


def test_an_opencv_contour_as_findcontours_gives_it():
    """cv2.findContours gives int32 arrays of shape (n, 1, 2): taken as they are."""
    image = np.zeros((64, 64), np.uint8)
    cv2.circle(image, (30, 34), 20, 255, -1)
    cv2.rectangle(image, (20, 10), (50, 25), 255, -1)
    contours, _ = cv2.findContours(image, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    contour = max(contours, key=len)
    assert contour.dtype == np.int32 and contour.shape[1:] == (1, 2)
    theirs = cv2.moments(contour)
    assert_moments_close(sm.shape_moments("linear", contour), theirs, 64.0)
    hu = sm.hu_moments("linear", contour)
    assert np.allclose(hu, cv2.HuMoments(theirs).ravel(), rtol=1e-10, atol=0)


def test_float32_contours_are_the_float_path():
    """float32 points are computed in double and rounded to float once: within float's
    precision of OpenCV's values."""
    rng = np.random.default_rng(7)
    contour = random_polygon(rng, 50, (1.0, 2.0), 3.0)
    theirs = cv2.moments(contour)
    ours = sm.shape_moments("linear", contour)
    for k in KEYS:
        if k.startswith("m") and not k.startswith("mu"):
            assert ours[k] == pytest.approx(theirs[k], rel=1e-6)
    # The value is a float32 rounded: it is representable in float32.
    assert np.float32(ours["m00"]) == ours["m00"]


def test_smooth_scheme_differs_from_the_polygon():
    """For a smooth scheme, shape_moments are those of the limit curve: a finely subdivided
    polygon's cv2.moments converge to them."""
    t = np.linspace(0, 2 * math.pi, 12, endpoint=False)
    control = np.stack([np.cos(t) * (1 + 0.3 * np.sin(2 * t)), np.sin(t)], axis=1)
    exact = sm.shape_moments("cubic-bspline", control)
    fine = sm.subdivide("cubic-bspline", control, times=7).astype(np.float32)
    approx = cv2.moments(fine)
    for k in ("m00", "m10", "m20", "mu20", "nu02", "mu30"):
        assert approx[k] == pytest.approx(exact[k], rel=1e-3, abs=1e-6)
    assert abs(exact["m00"] - cv2.moments(control.astype(np.float32))["m00"]) > 1e-2


@pytest.mark.skipif(not sm.exact_available, reason="built without GMP")
def test_where_they_differ_opencv_is_the_one_off():
    """Central moments that are small by cancellation differ from OpenCV's by more than 1e-12 of
    their own size: against the exact rational value of the same polygon, ours are the nearer
    (OpenCV forms them from the raw moments about the origin; the library in the curve's frame)."""
    from fractions import Fraction

    ours_err = opencv_err = 0.0
    for seed in range(10):
        rng = np.random.default_rng(seed)
        contour = random_polygon(rng, int(rng.integers(3, 200)), rng.uniform(-5, 5, 2), float(rng.uniform(0.5, 20)))
        exact = sm.shape_moments("linear", contour.astype(np.float64), exact=True)
        ours = sm.shape_moments("linear", contour.astype(np.float64))
        theirs = cv2.moments(contour)
        for k in ("mu20", "mu11", "mu02", "mu30", "mu21", "mu12", "mu03"):
            if exact[k] != 0:
                ours_err = max(ours_err, float(abs(Fraction(ours[k]) - exact[k]) / abs(exact[k])))
                opencv_err = max(opencv_err, float(abs(Fraction(theirs[k]) - exact[k]) / abs(exact[k])))
    assert ours_err < 1e-11 and ours_err < opencv_err
