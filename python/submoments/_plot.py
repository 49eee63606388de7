# SPDX-License-Identifier: MIT
"""submoments.plot: what the command's SVG shows, drawn with matplotlib (an optional
dependency, imported only when plot is called)."""

import math

import numpy as np

from . import _core

# How much longer than the ellipse of equal inertia the principal axes are drawn (as the command).
_AXIS_OVERSHOOT = 1.3


def plot(scheme, points, ax=None, subdivisions=6):
    """Draws the region of `scheme` on `points` with matplotlib, as the command's SVG does: the
    control polygon (dashed, with its points), the limit curve (the polygon subdivided
    `subdivisions` times) filled, the centroid, the principal axes and the ellipse of equal
    inertia (the uniform ellipse with the same area, centroid and second moments: semi-axes
    2 sqrt(lambda / area) along the principal axes).

    scheme, points: as for mass_properties (a list of curves draws each, holes too).
    ax: the matplotlib Axes to draw in; a new figure's when None.

    Returns the Axes. Needs matplotlib (pip install matplotlib); raises ImportError with that
    sentence without it. A curve without area is drawn without centroid, axes and ellipse.
    """
    try:
        import matplotlib.pyplot as plt
        from matplotlib.patches import Ellipse, PathPatch
        from matplotlib.path import Path
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("submoments.plot needs matplotlib: pip install matplotlib") from e

    if ax is None:
        _, ax = plt.subplots(figsize=(5, 4))

    several, curves = _core_curves(points)
    limits = _core.subdivide(scheme, curves if several else curves[0], subdivisions)
    if not several:
        limits = [limits]

    # The region: one path with a subpath per limit curve, filled by the nonzero rule (a
    # clockwise curve inside a counter-clockwise one shows as a hole).
    vertices, codes = [], []
    for lim in limits:
        if len(lim) == 0:
            continue
        lim = np.asarray(lim, dtype=float)
        vertices.extend(lim.tolist() + [lim[0].tolist()])
        codes.extend([Path.MOVETO] + [Path.LINETO] * (len(lim) - 1) + [Path.CLOSEPOLY])
    if vertices:
        ax.add_patch(
            PathPatch(Path(vertices, codes), facecolor="#9ecae1", edgecolor="#08519c", linewidth=1.6, alpha=0.8,
                      label="limit curve")
        )
    for k, c in enumerate(curves):
        c = np.asarray(c, dtype=float)
        if len(c) == 0:
            continue
        closed = np.vstack([c, c[:1]])
        ax.plot(closed[:, 0], closed[:, 1], linestyle="--", color="#636363", linewidth=1, marker="o",
                markersize=4, label="control polygon" if k == 0 else None)

    try:
        m = _core.mass_properties(scheme, curves if several else curves[0])
    except _core.Error:
        m = None
    if m is not None:
        cx, cy = (float(v) for v in m.center)
        area = float(m.mass)
        angle = float(m.principal_angle)
        major, minor = (float(v) for v in m.principal_moments)
        ax.plot([cx], [cy], marker="+", color="#a50f15", markersize=12, markeredgewidth=2, linestyle="none",
                label="centroid")
        if area > 0 and major > 0:
            a = 2 * math.sqrt(major / area)
            b = 2 * math.sqrt(max(minor, 0.0) / area)
            ax.add_patch(Ellipse((cx, cy), 2 * a, 2 * b, angle=math.degrees(angle), fill=False, edgecolor="#a50f15",
                                 linewidth=1.2, label="ellipse of equal inertia"))
            for length, theta in ((a, angle), (b, angle + math.pi / 2)):
                dx = _AXIS_OVERSHOOT * length * math.cos(theta)
                dy = _AXIS_OVERSHOOT * length * math.sin(theta)
                ax.plot([cx - dx, cx + dx], [cy - dy, cy + dy], color="#a50f15", linewidth=0.8,
                        linestyle="-.", label="principal axes" if theta == angle else None)

    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax


def _core_curves(points):
    """(several, curves) of `points` as float64 arrays (a drawing needs no exact values; strings
    such as "1/3" are read as exact=True reads them, then rounded)."""
    from ._points import _float_array, _split_curves, exact_number

    several, parts = _split_curves(points)
    curves = []
    for p in parts:
        if p.dtype.kind in "USO":
            p = np.array([float(exact_number(v)) for v in p.reshape(-1)], dtype=np.float64).reshape(-1, 2)
        curves.append(np.ascontiguousarray(_float_array(p), dtype=np.float64))
    return several, curves
