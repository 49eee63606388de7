#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The Python package's speed, the figures of issue 20 (a benchmark, not a test: it asserts
nothing). With the package installed (pip install .) and, for the first table, OpenCV:

    python bench/python_speed.py            # about a minute
    python bench/python_speed.py --quick    # a few seconds, rougher

1. shape_moments("linear", contour) against cv2.moments(contour) on the same contour (cv2 takes
   float32 or int32 contours; shape_moments is timed on the same points as float64 and as
   float32), n = 8, 64, 4096; hu_moments against cv2.HuMoments(cv2.moments(contour)).
2. The call overhead: a Python call on a float64 (n, 2) array minus the library's own call on
   the same array, timed in C++ in a loop inside the module (submoments._core._time_library:
   the same compiled kernels, no Python per call); and what making shape_moments' dict takes
   (submoments._core._time_shape_dict).
3. The batch: mass_properties_batch on 10 000 bodies x 8 points against the library's
   mass_properties_batch on the same array, timed in C++ (submoments._core._time_library_batch).

Every figure is the best of several rounds, the contenders of a table interleaved round by
round, so that a machine shared with other work disturbs them alike.
"""

import argparse
import os
import platform
import sys
import timeit

import numpy as np

import submoments
from submoments import _core

try:
    import cv2
except ImportError:  # the first table needs it
    cv2 = None


def contour(n, seed=0):
    """A star-shaped closed contour of n points around (3, 2), float64, counter-clockwise."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = 1 + 0.25 * np.sin(3 * t) + 0.05 * rng.standard_normal(n)
    return np.ascontiguousarray(np.stack([3 + r * np.cos(t), 2 + r * np.sin(t)], axis=1))


def per_call(f, target_seconds):
    """How many calls of f fill about target_seconds."""
    number = 1
    while True:
        elapsed = timeit.timeit(f, number=number)
        if elapsed >= target_seconds / 4 or number >= 1 << 24:
            return max(1, int(number * target_seconds / max(elapsed, 1e-9)))
        number *= 4


def interleaved(contenders, rounds, target):
    """The best seconds per call of each contender (a dict name -> function returning seconds
    per call for one round)."""
    best = {name: float("inf") for name in contenders}
    for _ in range(rounds):
        for name, one_round in contenders.items():
            best[name] = min(best[name], one_round())
    return best


def python_timer(f, target):
    number = per_call(f, target)
    return lambda: timeit.timeit(f, number=number) / number


def library_timer(call, scheme, points, target):
    repeat = max(1, int(target / max(_core._time_library(call, scheme, points, 1000), 1e-9) / 1000) * 1000)
    return lambda: _core._time_library(call, scheme, points, repeat)


def us(seconds):
    return f"{seconds * 1e6:9.3f} us"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer, shorter rounds")
    args = parser.parse_args()
    rounds, target = (3, 0.05) if args.quick else (9, 0.2)

    print(f"submoments {submoments.__version__}, Python {platform.python_version()}, numpy {np.__version__}"
          + (f", OpenCV {cv2.__version__}" if cv2 else ", no OpenCV") + f"; {os.cpu_count()} cores, load "
          + " ".join(f"{x:.1f}" for x in os.getloadavg()))

    # 1. shape_moments against cv2.moments.
    if cv2 is not None:
        print("\n1. Per call, linear scheme, the same contour (best of %d rounds)" % rounds)
        print(f"{'n':>6} {'cv2.moments f32':>16} {'shape_moments f64':>18} {'shape_moments f32':>18} {'ratio f64':>10}"
              f" {'cv2.HuMoments':>14} {'hu_moments f64':>15}")
        for n in (8, 64, 4096):
            c64 = contour(n)
            c32 = c64.astype(np.float32)
            t = interleaved({
                "cv2": python_timer(lambda: cv2.moments(c32), target),
                "f64": python_timer(lambda: submoments.shape_moments("linear", c64), target),
                "f32": python_timer(lambda: submoments.shape_moments("linear", c32), target),
                "cv2hu": python_timer(lambda: cv2.HuMoments(cv2.moments(c32)), target),
                "hu": python_timer(lambda: submoments.hu_moments("linear", c64), target),
            }, rounds, target)
            print(f"{n:>6} {us(t['cv2']):>16} {us(t['f64']):>18} {us(t['f32']):>18} {t['f64'] / t['cv2']:>10.2f}"
                  f" {us(t['cv2hu']):>14} {us(t['hu']):>15}")
    else:
        print("\n1. (skipped: pip install opencv-python-headless for the comparison with cv2.moments)")

    # 2. Call overhead over the library's own call.
    print("\n2. Call overhead: the Python call minus the library's call in C++ on the same float64 array")
    print(f"{'call':>28} {'n':>5} {'Python':>12} {'C++':>12} {'overhead':>12}")
    for scheme, call, python_call in (
        ("linear", "area", lambda s, p: submoments.area(s, p)),
        ("linear", "mass_properties", lambda s, p: submoments.mass_properties(s, p)),
        ("linear", "shape_moments", lambda s, p: submoments.shape_moments(s, p)),
        ("cubic-bspline", "mass_properties", lambda s, p: submoments.mass_properties(s, p)),
    ):
        for n in (8, 64):
            p = contour(n)
            t = interleaved({
                "python": python_timer(lambda: python_call(scheme, p), target),
                "library": library_timer(call, scheme, p, target),
            }, rounds, target)
            print(f"{scheme + ' ' + call:>28} {n:>5} {us(t['python']):>12} {us(t['library']):>12}"
                  f" {us(t['python'] - t['library']):>12}")
    dict_seconds = min(_core._time_shape_dict(200_000) for _ in range(rounds))
    print(f"  of shape_moments' overhead, making and freeing its dict of 24 floats (the keys of cv2.moments,"
          f" which cv2.moments makes too) takes {us(dict_seconds).strip()} (timed in C++)")

    # 3. The batch.
    print("\n3. mass_properties_batch, 10 000 bodies x 8 points, float64 (bodies, 8, 2)")
    print(f"{'scheme':>16} {'Python':>12} {'C++ batch':>12} {'ratio':>7} {'per body':>12}")
    rng = np.random.default_rng(1)
    angles = np.sort(rng.uniform(0, 2 * np.pi, (10_000, 8)), axis=1)
    radii = rng.uniform(0.5, 1.0, (10_000, 8))
    bodies = np.ascontiguousarray(np.stack([radii * np.cos(angles), radii * np.sin(angles)], axis=2)
                                  + rng.uniform(-100, 100, (10_000, 1, 2)))
    for scheme in ("linear", "cubic-bspline", "four-point"):
        repeat = max(1, int(target / max(_core._time_library_batch(scheme, bodies, 1), 1e-9)))
        t = interleaved({
            "python": python_timer(lambda: submoments.mass_properties_batch(scheme, bodies, errors="nan"), target),
            "library": lambda: _core._time_library_batch(scheme, bodies, repeat),
        }, rounds, target)
        print(f"{scheme:>16} {t['python'] * 1e3:>9.3f} ms {t['library'] * 1e3:>9.3f} ms {t['python'] / t['library']:>7.2f}"
              f" {us(t['python'] / 10_000):>12}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
