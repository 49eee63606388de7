# SPDX-License-Identifier: MIT
"""The calls' shapes and conventions: inputs read without copies, float32, lists of curves, the
batch equal to the single calls, closed forms for the unit square and box, gradients, editing,
the Scheme class, help and stubs."""

import math
import pathlib
import tracemalloc

import numpy as np
import pytest

import submoments as sm

SQUARE = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])


def flower(n=16, center=(0.0, 0.0), scale=1.0):
    """A smooth-ish star-shaped control polygon without symmetries."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = scale * (1 + 0.3 * np.cos(3 * t) + 0.15 * np.sin(2 * t))
    return np.stack([center[0] + 1.3 * r * np.cos(t), center[1] + r * np.sin(t)], axis=1)


def flat(d):
    """A dict of numbers and tuples of numbers as one flat dict, for pytest.approx."""
    out = {}
    for k, v in d.items():
        if isinstance(v, tuple):
            out.update({f"{k}[{i}]": x for i, x in enumerate(v)})
        else:
            out[k] = v
    return out


def test_schemes_and_version():
    assert sm.schemes() == ["linear", "chaikin", "cubic-bspline", "dual-three-point", "four-point",
                            "dual-c2-four-point", "six-point"]
    assert sm.__version__.count(".") == 2
    for name in sm.schemes():
        s = sm.Scheme(name)
        assert s.name == name and s.builtin and s.arity == 2 and s.max_degree == 3
        assert sum(s.mask) == 2 and len(s.mask) == s.support + 1
        assert repr(s) == f"Scheme('{name}')"
    assert sm.Scheme("four-point").tension == sm.Scheme("four-point").mask[0] * -1
    assert sm.Scheme("linear").tension is None
    assert sm.Scheme("six-point").exact_max_degree == 2


def test_unit_square_closed_forms():
    m = sm.mass_properties("linear", SQUARE, density=3.0)
    assert m.mass == pytest.approx(3.0)
    assert m.center == pytest.approx((0.5, 0.5))
    assert (m.mu20, m.mu11, m.mu02) == pytest.approx((1 / 12, 0.0, 1 / 12), abs=1e-15)
    assert m.rotational_inertia == pytest.approx(3.0 / 6)
    assert m.principal_moments == pytest.approx((1 / 12, 1 / 12))
    d = m.as_dict()
    assert set(d) == {"mass", "center", "rotational_inertia", "mu20", "mu11", "mu02", "principal_moments",
                      "principal_angle"}
    # A box [0,1]^2 x [0,h] of mass M: I_xx = M (1 + h^2) / 12, I_zz = M / 6.
    h, rho = 0.5, 2.0
    e = sm.extruded_mass_properties("linear", SQUARE, 0.0, h, density=rho)
    M = rho * h
    assert e.mass == pytest.approx(M) and e.center == pytest.approx((0.5, 0.5, h / 2))
    assert e.inertia == pytest.approx(np.diag([M * (1 + h * h) / 12, M * (1 + h * h) / 12, M / 6]))
    assert e.principal_moments == pytest.approx(sorted(np.diag(e.inertia), reverse=True))
    assert abs(np.linalg.det(e.principal_axes) - 1) < 1e-12
    axes = e.principal_axes
    assert axes @ np.diag(e.principal_moments) @ axes.T == pytest.approx(e.inertia)


def test_rectangle_principal_angle():
    # A rectangle 4 x 1 rotated by 30 degrees: the principal axis is at 30 degrees, moments
    # A a^2 / 12 and A b^2 / 12.
    a = math.radians(30)
    rect = np.array([(-2, -0.5), (2, -0.5), (2, 0.5), (-2, 0.5)]) @ np.array([[math.cos(a), math.sin(a)],
                                                                               [-math.sin(a), math.cos(a)]])
    m = sm.mass_properties("linear", rect)
    assert m.principal_angle == pytest.approx(a)
    assert m.principal_moments == pytest.approx((4 * 16 / 12, 4 * 1 / 12))


def test_moments_object():
    m = sm.moments("linear", SQUARE, degree=3)
    assert m.degree == 3
    assert m[0, 0] == pytest.approx(1) and m[1, 0] == pytest.approx(0.5) and m[2, 1] == pytest.approx(1 / 6)
    assert list(m.as_dict()) == ["m00", "m10", "m01", "m20", "m11", "m02", "m30", "m21", "m12", "m03"]
    assert "Moments(" in repr(m)
    c = sm.central_moments("linear", SQUARE + 5, degree=2)
    assert c.area == pytest.approx(1) and c.center == pytest.approx((5.5, 5.5))
    assert c[2, 0] == pytest.approx(1 / 12) and c[1, 0] == 0
    assert sm.moment_exponents(2) == [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)]


def test_inputs_are_read_without_a_copy():
    big = np.random.default_rng(0).random((1_000_000, 2))
    big32 = big.astype(np.float32)
    tracemalloc.start()
    try:
        for p in (big, big32):
            tracemalloc.reset_peak()
            sm.area("linear", p)
            sm.mass_properties("cubic-bspline", p)
            assert tracemalloc.get_traced_memory()[1] < 100_000  # the array is 16 MB
        # A strided view is converted, once.
        tracemalloc.reset_peak()
        sm.area("linear", big[::2])
        assert tracemalloc.get_traced_memory()[1] >= 8_000_000
    finally:
        tracemalloc.stop()


def test_other_inputs_are_converted():
    want = flat(sm.mass_properties("four-point", flower()).as_dict())
    for p in (flower().tolist(), [tuple(r) for r in flower()], np.asfortranarray(flower()), flower()[::-1][::-1],
              np.ascontiguousarray(flower().astype(">f8")), flower().astype(np.longdouble)):
        assert flat(sm.mass_properties("four-point", p).as_dict()) == pytest.approx(want, rel=1e-13)
    ints = np.array([(0, 0), (4, 0), (4, 3), (0, 3)], dtype=np.int64)
    assert sm.area("linear", ints) == 12.0
    assert sm.area("linear", ints.reshape(4, 1, 2)) == 12.0  # OpenCV's contour layout


def test_float32_is_the_float_path():
    p = flower(40, (1.0, 2.0))
    a64 = sm.mass_properties("cubic-bspline", p)
    a32 = sm.mass_properties("cubic-bspline", p.astype(np.float32))
    assert a32.mass == pytest.approx(a64.mass, rel=1e-6)
    assert np.float32(a32.mass) == a32.mass  # a float rounded once
    assert sm.subdivide("chaikin", p.astype(np.float32)).dtype == np.float32
    assert sm.moment_gradient("chaikin", p.astype(np.float32)).dtype == np.float32


def test_list_of_curves_is_one_region():
    outer = flower(30, scale=3.0)
    hole = flower(20, (0.2, 0.1), 0.8)[::-1]
    region = sm.moments("cubic-bspline", [outer, hole])
    a, b = sm.moments("cubic-bspline", outer), sm.moments("cubic-bspline", hole)
    for k in region.as_dict():
        assert region.as_dict()[k] == pytest.approx(a.as_dict()[k] + b.as_dict()[k], rel=1e-12, abs=1e-12)
    # An array of shape (curves, n, 2) is the same.
    two = np.stack([flower(10, scale=2.0), flower(10, scale=1.0)[::-1]])
    assert sm.area("linear", two) == pytest.approx(sm.area("linear", list(two)))
    subdivided = sm.subdivide("chaikin", [outer, hole])
    assert isinstance(subdivided, list) and [len(c) for c in subdivided] == [60, 40]


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("scheme", ["linear", "cubic-bspline", "six-point"])
def test_batch_equals_single_calls(scheme, dtype):
    rng = np.random.default_rng(3)
    bodies = (rng.random((50, 8, 2)) + np.linspace(0, 10, 50)[:, None, None]).astype(dtype)
    bodies[:, :, 1] += np.sin(np.arange(8))  # keep them away from degenerate
    b = sm.mass_properties_batch(scheme, bodies, density=2.0, errors="nan")
    assert len(b) == 50 and b.mass.dtype == dtype
    for i in range(50):
        try:
            m = sm.mass_properties(scheme, bodies[i], density=2.0)
        except sm.Error as e:
            assert not b.ok[i] and b.message(i) == str(e)
            continue
        assert b.ok[i]
        assert b.mass[i] == np.asarray(m.mass, dtype) and tuple(b.center[i]) == tuple(np.asarray(m.center, dtype))
        assert b.rotational_inertia[i] == np.asarray(m.rotational_inertia, dtype)
        assert (b.mu20[i], b.mu11[i], b.mu02[i]) == tuple(np.asarray((m.mu20, m.mu11, m.mu02), dtype))
        assert tuple(b.principal_moments[i]) == tuple(np.asarray(m.principal_moments, dtype))
        assert b.principal_angle[i] == np.asarray(m.principal_angle, dtype)
        assert b[i]["mass"] == b.mass[i]
    # Bodies of different sizes as a list.
    ragged = [flower(n) for n in (5, 9, 30)]
    r = sm.mass_properties_batch(scheme, ragged)
    assert list(r.mass) == [sm.mass_properties(scheme, p).mass for p in ragged]
    assert len(sm.mass_properties_batch(scheme, np.zeros((0, 8, 2)))) == 0


def test_linear_gradient_is_the_shoelace_derivative():
    p = flower(12, (3.0, -2.0))
    g = sm.moment_gradient("linear", p, degree=2)
    assert g.shape == (12, 2, 6)
    for k in range(12):
        assert g[k, 0, 0] == pytest.approx((p[(k + 1) % 12, 1] - p[k - 1, 1]) / 2, abs=1e-13)
        assert g[k, 1, 0] == pytest.approx((p[k - 1, 0] - p[(k + 1) % 12, 0]) / 2, abs=1e-13)


@pytest.mark.parametrize("scheme", sm.schemes())
def test_gradient_euler_identity(scheme):
    """M_pq is homogeneous of degree p + q + 2 in the control points."""
    p = flower(10, (0.5, 0.2))
    g = sm.moment_gradient(scheme, p, degree=3)
    m = sm.moments(scheme, p, degree=3)
    for i, (a, b) in enumerate(sm.moment_exponents(3)):
        euler = float(np.sum(p[:, 0] * g[:, 0, i] + p[:, 1] * g[:, 1, i]))
        assert euler == pytest.approx((a + b + 2) * m[a, b], rel=1e-12, abs=1e-12)


def test_subdivision():
    # Linear: midpoints inserted.
    q = sm.subdivide("linear", SQUARE)
    assert q.tolist() == [[0, 0], [0.5, 0], [1, 0], [1, 0.5], [1, 1], [0.5, 1], [0, 1], [0, 0.5]]
    assert sm.subdivide("linear", SQUARE, times=0).tolist() == SQUARE.tolist()
    assert len(sm.subdivide("four-point", SQUARE, times=3)) == 32
    for scheme in sm.schemes():
        assert sm.area(scheme, sm.subdivide(scheme, flower(), times=2)) == pytest.approx(sm.area(scheme, flower()),
                                                                                        rel=1e-12)


def test_preserve_moments_keeps_what_is_asked():
    before = flower(12, (1.0, 1.0))
    after = before.copy()
    after[3] += (0.4, 0.3)  # the user drags point 3
    fixed = sm.preserve_moments("cubic-bspline", before, after, pinned=[3])
    assert fixed.shape == after.shape and fixed[3].tolist() == after[3].tolist()
    assert sm.area("cubic-bspline", fixed) == pytest.approx(sm.area("cubic-bspline", before), rel=1e-11)
    assert sm.centroid("cubic-bspline", fixed) == pytest.approx(sm.centroid("cubic-bspline", before), rel=1e-11)
    third = sm.preserve_moments("cubic-bspline", before, after, keep=("area", "centroid", "second_moments"),
                                pinned=[3])
    want = sm.central_moments("cubic-bspline", before)
    got = sm.central_moments("cubic-bspline", third)
    assert (got[2, 0], got[1, 1], got[0, 2]) == pytest.approx((want[2, 0], want[1, 1], want[0, 2]), rel=1e-9)
    only_area = sm.preserve_moments("linear", before, after, keep="area")
    assert sm.area("linear", only_area) == pytest.approx(sm.area("linear", before), rel=1e-12)
    f32 = sm.preserve_moments("linear", before.astype(np.float32), after.astype(np.float32))
    assert f32.dtype == np.float32
    mixed = sm.preserve_moments("linear", before, after.astype(np.float32))
    assert mixed.dtype == np.float64


def test_custom_scheme_float_path():
    if not sm.exact_available:
        pytest.skip("built without GMP")
    s = sm.Scheme.family("four-point", degree=3)
    p = flower(14)
    assert flat(sm.mass_properties(s, p).as_dict()) == pytest.approx(
        flat(sm.mass_properties("four-point", p).as_dict()), rel=1e-12, abs=1e-14)
    assert sm.shape_moments(s, p) == pytest.approx(sm.shape_moments("four-point", p), rel=1e-11, abs=1e-14)
    assert repr(s).startswith("Scheme.family('four-point', tension=Fraction(1, 16), degree=3")
    assert sm.subdivide(s, p).tolist() == sm.subdivide("four-point", p).tolist()


def test_help_and_stubs():
    for f in (sm.area, sm.centroid, sm.moments, sm.central_moments, sm.mass_properties, sm.extruded_mass_properties,
              sm.shape_moments, sm.hu_moments, sm.subdivide, sm.moment_gradient, sm.preserve_moments,
              sm.mass_properties_batch, sm.plot, sm.Scheme, sm.Scheme.family):
        assert f.__doc__ and len(f.__doc__) > 100, f
    doc = sm.mass_properties.__doc__
    assert "mass_properties(scheme" in doc and "density" in doc and "Error" in doc
    stubs = pathlib.Path(sm.__file__).with_name("__init__.pyi")
    assert stubs.exists() and pathlib.Path(sm.__file__).with_name("py.typed").exists()
    text = stubs.read_text()
    for name in sm.__all__:
        assert name in text, name
