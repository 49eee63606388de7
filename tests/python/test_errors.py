# SPDX-License-Identifier: MIT
"""Every bad input raises submoments.Error (a ValueError) with a sentence; nothing is printed,
nothing crashes."""

import math

import numpy as np
import pytest

import submoments as sm

SQUARE = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])
LINE = np.array([(0.0, 0.0), (1.0, 1.0), (2.0, 2.0)])  # collinear: zero area

CALLS = {
    "area": lambda p: sm.area("linear", p),
    "centroid": lambda p: sm.centroid("linear", p),
    "moments": lambda p: sm.moments("linear", p),
    "central_moments": lambda p: sm.central_moments("linear", p),
    "mass_properties": lambda p: sm.mass_properties("linear", p),
    "extruded_mass_properties": lambda p: sm.extruded_mass_properties("linear", p, 0, 1),
    "shape_moments": lambda p: sm.shape_moments("linear", p),
    "hu_moments": lambda p: sm.hu_moments("linear", p),
    "moment_gradient": lambda p: sm.moment_gradient("linear", p),
    "subdivide": lambda p: sm.subdivide("linear", p),
}
CENTROID_CALLS = ["centroid", "central_moments", "mass_properties", "extruded_mass_properties", "shape_moments",
                  "hu_moments"]


@pytest.fixture(autouse=True)
def nothing_printed(capfd):
    yield
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def test_error_is_a_value_error():
    assert issubclass(sm.Error, ValueError)


BAD_POINTS = {
    "three columns": np.zeros((4, 3)),
    "one dimension": np.zeros(8),
    "four dimensions": np.zeros((2, 2, 2, 2)),
    "ragged": [[0, 0], [1, 0, 2], [1]],
    "a string": "0,0 1,0 1,1",
    "strings": [["0", "0"], ["1", "0"], ["1", "1"]],
    "complex": np.zeros((4, 2), dtype=complex),
    "booleans": np.ones((4, 2), dtype=bool),
    "objects": [[object(), 1], [2, 3]],
    "None": None,
    "a number": 5,
}


@pytest.mark.parametrize("call", CALLS)
@pytest.mark.parametrize("what", BAD_POINTS)
def test_bad_shapes_and_types(call, what):
    with pytest.raises(sm.Error) as e:
        CALLS[call](BAD_POINTS[what])
    assert len(str(e.value)) > 10


@pytest.mark.parametrize("call", CALLS)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_not_finite(call, bad, dtype):
    p = SQUARE.astype(dtype)
    p[2, 1] = bad
    with pytest.raises(sm.Error, match="not finite"):
        CALLS[call](p)


@pytest.mark.parametrize("call", CALLS)
@pytest.mark.parametrize("empty", [[], np.zeros((0, 2)), np.zeros((0, 2), np.float32), [np.zeros((0, 2))]])
def test_empty(call, empty):
    with pytest.raises(sm.Error, match="no control points"):
        CALLS[call](empty)


@pytest.mark.parametrize("call", CENTROID_CALLS)
def test_zero_area_where_a_centroid_is_asked_for(call):
    with pytest.raises(sm.Error, match="zero area"):
        CALLS[call](LINE)


def test_zero_area_is_valid_where_no_centroid_is_needed():
    assert sm.area("linear", LINE) == 0
    assert sm.moments("linear", LINE)[0, 0] == 0


def test_unknown_scheme_lists_the_names():
    with pytest.raises(sm.Error) as e:
        sm.area("cubic", SQUARE)
    for name in sm.schemes():
        assert name in str(e.value)
    with pytest.raises(sm.Error, match="Scheme"):
        sm.area(3, SQUARE)
    with pytest.raises(sm.Error):
        sm.Scheme("no-such-scheme")
    with pytest.raises(sm.Error):
        sm.Scheme()


@pytest.mark.skipif(not sm.exact_available, reason="built without GMP")
def test_masks_that_make_no_scheme():
    with pytest.raises(sm.Error, match="symmetric|sum"):
        sm.Scheme(mask=[1, 2, 3])
    with pytest.raises(sm.Error, match="weight 2"):
        sm.Scheme(mask="1/4,x,3/4,1/4")
    with pytest.raises(sm.Error):
        sm.Scheme(mask=[])
    with pytest.raises(sm.Error, match="weight 2"):
        sm.Scheme(mask=["1/4", "abc"])
    with pytest.raises(sm.Error, match="four-point"):
        sm.Scheme.family("five-point")
    with pytest.raises(sm.Error):
        sm.Scheme.family("four-point", tension="a lot")
    with pytest.raises(sm.Error):
        sm.Scheme(mask="1/4,3/4,3/4,1/4", degree=7)


@pytest.mark.skipif(not sm.exact_available, reason="built without GMP")
def test_a_scheme_solved_below_the_degree_asked_for():
    s = sm.Scheme(mask="1/4,3/4,3/4,1/4", degree=1)
    assert sm.area(s, SQUARE) == pytest.approx(sm.area("chaikin", SQUARE), rel=1e-14)
    with pytest.raises(sm.Error, match="degree=3"):
        sm.shape_moments(s, SQUARE)
    with pytest.raises(sm.Error, match="no table"):
        sm.mass_properties(s, SQUARE)


@pytest.mark.skipif(not sm.exact_available, reason="built without GMP")
def test_bad_exact_input():
    with pytest.raises(sm.Error, match="not a number"):
        sm.area("linear", [(0, 0), ("one", 0), (1, 1)], exact=True)
    with pytest.raises(sm.Error, match="not finite"):
        sm.area("linear", [(0, 0), (math.nan, 0), (1, 1)], exact=True)
    with pytest.raises(sm.Error, match="not finite"):
        sm.area("linear", np.array([(0, 0), (math.inf, 0), (1, 1)]), exact=True)
    with pytest.raises(sm.Error):
        sm.area("linear", [(0, 0), (1, 0), (1, 1, 1)], exact=True)
    with pytest.raises(sm.Error, match="no exact table of degree 3"):
        sm.shape_moments("six-point", SQUARE, exact=True)
    with pytest.raises(sm.Error, match="no exact table of degree 3"):
        sm.moments("six-point", SQUARE, degree=3, exact=True)
    with pytest.raises(sm.Error):
        sm.mass_properties("linear", SQUARE, density="heavy", exact=True)


def test_bad_arguments():
    with pytest.raises(sm.Error, match="degree"):
        sm.moments("linear", SQUARE, degree=4)
    with pytest.raises(sm.Error, match="degree"):
        sm.moments("linear", SQUARE, degree=-1)
    with pytest.raises(sm.Error, match="degree"):
        sm.central_moments("linear", SQUARE, degree=0)
    with pytest.raises(sm.Error, match="degree"):
        sm.moment_gradient("linear", SQUARE, degree=5)
    with pytest.raises(sm.Error, match="extent"):
        sm.extruded_mass_properties("linear", SQUARE, 1, 1)
    with pytest.raises(sm.Error, match="not finite"):
        sm.mass_properties("linear", SQUARE, density=math.nan)
    with pytest.raises(sm.Error, match="string"):
        sm.mass_properties("linear", SQUARE, density="2")
    with pytest.raises(sm.Error, match="real number"):
        sm.mass_properties("linear", SQUARE, density=1j)
    with pytest.raises(sm.Error, match="times"):
        sm.subdivide("linear", SQUARE, times=-1)
    with pytest.raises(sm.Error, match="10\\^8"):
        sm.subdivide("linear", SQUARE, times=40)
    with pytest.raises(sm.Error, match="degree"):
        sm.moment_exponents(4)


def test_bad_preserve_arguments():
    edited = SQUARE.copy()
    edited[2] = (1.3, 1.2)
    with pytest.raises(sm.Error, match="unknown keep"):
        sm.preserve_moments("linear", SQUARE, edited, keep=("area", "volume"))
    with pytest.raises(sm.Error, match="keep"):
        sm.preserve_moments("linear", SQUARE, edited, keep=())
    with pytest.raises(sm.Error, match="keep"):
        sm.preserve_moments("linear", SQUARE, edited, keep=7)
    with pytest.raises(sm.Error, match="pinned"):
        sm.preserve_moments("linear", SQUARE, edited, pinned=[-1])
    with pytest.raises(sm.Error, match="pinned"):
        sm.preserve_moments("linear", SQUARE, edited, pinned=["a"])
    with pytest.raises(sm.Error, match="cannot be reached"):
        sm.preserve_moments("linear", SQUARE, edited, pinned=[0, 1, 2, 3])
    with pytest.raises(sm.Error, match="cannot be reached"):
        sm.preserve_moments("linear", SQUARE, edited, weights=[1, 1, -1, 1])
    with pytest.raises(sm.Error, match="zero area"):
        sm.preserve_moments("linear", LINE, LINE)
    with pytest.raises(sm.Error, match="one curve"):
        sm.preserve_moments("linear", [SQUARE, SQUARE], edited)
    with pytest.raises(sm.Error, match="max_iterations"):
        sm.preserve_moments("linear", SQUARE, edited, max_iterations=0)


def test_bad_batches():
    good = np.stack([SQUARE, SQUARE * 2])
    with pytest.raises(sm.Error, match="bodies"):
        sm.mass_properties_batch("linear", SQUARE)
    with pytest.raises(sm.Error, match="bodies"):
        sm.mass_properties_batch("linear", np.zeros((2, 4, 3)))
    with pytest.raises(sm.Error, match="errors"):
        sm.mass_properties_batch("linear", good, errors="ignore")
    bad = good.copy()
    bad[1, 0, 0] = math.nan
    with pytest.raises(sm.Error, match="body 1: a coordinate is not finite"):
        sm.mass_properties_batch("linear", bad)
    with pytest.raises(sm.Error, match="body 0: .*zero area"):
        sm.mass_properties_batch("linear", [LINE, SQUARE])
    b = sm.mass_properties_batch("linear", bad, errors="nan")
    assert list(b.ok) == [True, False] and math.isnan(b.mass[1]) and b.mass[0] == 1
    assert "not finite" in b.message(1) and b.message(0) == "ok"


def test_moments_index_errors():
    m = sm.moments("linear", SQUARE, degree=2)
    with pytest.raises(IndexError):
        m[3, 0]
    with pytest.raises(IndexError):
        m[-1, 0]
    with pytest.raises(TypeError):
        m[1]
    c = sm.central_moments("linear", SQUARE, degree=1)
    with pytest.raises(IndexError):
        c[2, 0]


@pytest.mark.skipif(sm.exact_available, reason="built with GMP")
def test_without_gmp_exact_calls_say_why():
    for call in (lambda: sm.area("linear", SQUARE, exact=True), lambda: sm.Scheme(mask="1/4,3/4,3/4,1/4"),
                 lambda: sm.Scheme.family("four-point"), lambda: sm.shape_moments("linear", SQUARE, exact=True)):
        with pytest.raises(sm.Error, match="without GMP"):
            call()
    assert sm.area("linear", SQUARE) == 1.0
