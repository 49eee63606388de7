# SPDX-License-Identifier: MIT
"""submoments: exact area, centroid and second moments of regions bounded by closed subdivision
curves, straight from the control points: no subdivision, no sampling, no quadrature.

    import submoments
    m = submoments.mass_properties("cubic-bspline", points)     # points: an (n, 2) array
    m.mass, m.center, m.rotational_inertia, m.principal_angle
    s = submoments.shape_moments("cubic-bspline", contour)      # the keys of cv2.moments
    submoments.area("cubic-bspline", [(0, 0), (2, 0), (2, 1), ("1/3", "1/4"), (0, 1)], exact=True)
    # Fraction(8, 9)

Every call takes the scheme first: a built-in name (submoments.schemes()) or a
submoments.Scheme (a family at another tension, any mask). Bad input raises submoments.Error, a
ValueError carrying the library's sentence. help() on each function says more.
"""

from ._core import (
    CentralMoments,
    Error,
    MassData,
    Moments,
    Scheme,
    SolidMassData,
    __version__,
    area,
    central_moments,
    centroid,
    exact_available,
    extruded_mass_properties,
    hu_moments,
    mass_properties,
    moment_gradient,
    moments,
    preserve_moments,
    schemes,
    shape_moments,
    subdivide,
)
from . import _core
from ._plot import plot

__all__ = [
    "CentralMoments",
    "Error",
    "MassData",
    "MassDataBatch",
    "Moments",
    "Scheme",
    "SolidMassData",
    "area",
    "central_moments",
    "centroid",
    "exact_available",
    "extruded_mass_properties",
    "hu_moments",
    "mass_properties",
    "mass_properties_batch",
    "moment_exponents",
    "moment_gradient",
    "moments",
    "plot",
    "preserve_moments",
    "schemes",
    "shape_moments",
    "subdivide",
]


def moment_exponents(degree=2):
    """The exponents (p, q) of the moments M_pq with p + q <= degree, in the order of the last axis
    of moment_gradient: [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2), ...] (by degree, then q)."""
    if not isinstance(degree, int) or isinstance(degree, bool) or not 0 <= degree <= 3:
        raise Error(f"degree must be 0, 1, 2 or 3, not {degree!r}")
    return [(d - q, q) for d in range(degree + 1) for q in range(d + 1)]


class MassDataBatch:
    """The mass properties of many bodies, as arrays over the bodies: mass, center (bodies, 2),
    rotational_inertia, mu20, mu11, mu02, principal_moments (bodies, 2), principal_angle, and ok
    (a bool array: whether that body's call succeeded; its row is NaN otherwise, message(i) says
    why). len() is the number of bodies; batch[i] is body i's MassData-like dict."""

    __slots__ = ("table", "status")

    _columns = ("mass", "cx", "cy", "rotational_inertia", "mu20", "mu11", "mu02", "pm0", "pm1", "principal_angle")

    def __init__(self, table, status):
        self.table = table  # (bodies, 10): mass, cx, cy, rotational_inertia, mu20, mu11, mu02, pm0, pm1, angle
        self.status = status  # (bodies,) the library's status codes, 0 for ok

    def __len__(self):
        return self.table.shape[0]

    @property
    def mass(self):
        return self.table[:, 0]

    @property
    def center(self):
        return self.table[:, 1:3]

    @property
    def rotational_inertia(self):
        return self.table[:, 3]

    @property
    def mu20(self):
        return self.table[:, 4]

    @property
    def mu11(self):
        return self.table[:, 5]

    @property
    def mu02(self):
        return self.table[:, 6]

    @property
    def principal_moments(self):
        return self.table[:, 7:9]

    @property
    def principal_angle(self):
        return self.table[:, 9]

    @property
    def ok(self):
        return self.status == 0

    def message(self, i):
        """The library's sentence for body i ("ok" when its call succeeded)."""
        return _core._status_sentence(int(self.status[i]))

    def __getitem__(self, i):
        row = self.table[i]
        return {
            "mass": float(row[0]),
            "center": (float(row[1]), float(row[2])),
            "rotational_inertia": float(row[3]),
            "mu20": float(row[4]),
            "mu11": float(row[5]),
            "mu02": float(row[6]),
            "principal_moments": (float(row[7]), float(row[8])),
            "principal_angle": float(row[9]),
        }

    def __repr__(self):
        return f"MassDataBatch({len(self)} bodies, {int(self.ok.sum())} ok)"


def mass_properties_batch(scheme, bodies, density=1.0, errors="raise"):
    """mass_properties of many bodies in one call of the library's batch (no Python per body):

        b = submoments.mass_properties_batch("linear", outlines)   # outlines: (bodies, n, 2)
        b.mass, b.center, b.rotational_inertia                     # arrays over the bodies

    scheme: a built-in scheme's name or a submoments.Scheme, as for mass_properties.
    bodies: an array of shape (bodies, n, 2), float64 or float32 (read without a copy when
        C-contiguous; anything else is converted once), or a list of (n_i, 2) arrays of any
        sizes. Each is one body (not the holes of one region).
    density: the same for every body.
    errors: "raise" (default) raises submoments.Error naming the first body whose call failed
        (zero area, NaN, no points); "nan" gives that body's row as NaN instead, with ok[i]
        False and message(i) the library's sentence.

    Returns a MassDataBatch: arrays mass (bodies,), center (bodies, 2), rotational_inertia,
    mu20, mu11, mu02, principal_moments (bodies, 2), principal_angle, ok; float64, or float32
    for float32 bodies. Every value equals the single call's for that body.
    """
    if errors not in ("raise", "nan"):
        raise Error(f'errors must be "raise" or "nan", not {errors!r}')
    table, status = _core._mass_properties_batch(scheme, bodies, density)
    batch = MassDataBatch(table, status)
    if errors == "raise" and status.size and status.any():
        i = int(status.nonzero()[0][0])
        raise Error(f"body {i}: {batch.message(i)}")
    return batch
