# SPDX-License-Identifier: MIT
"""exact=True against values that do not come from the code under test: the paper's (as
confirmed in the project's reading notes), the unit-square areas as functions of the tension,
and closed forms (the shoelace formula and its derivative, Chaikin's corner cutting)."""

from fractions import Fraction as F

import numpy as np
import pytest

import submoments as sm

pytestmark = pytest.mark.skipif(not sm.exact_available, reason="built without GMP")

# The whale W = ((0,0), (2,0), (2,1), (1/3,1/4), (0,1)), counter-clockwise.
WHALE = [(0, 0), (2, 0), (2, 1), ("1/3", "1/4"), (0, 1)]
WHALE_F = [(F(0), F(0)), (F(2), F(0)), (F(2), F(1)), (F(1, 3), F(1, 4)), (F(0), F(1))]
SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]


def test_linear_whale():
    assert sm.area("linear", WHALE, exact=True) == F(5, 4)
    assert sm.centroid("linear", WHALE, exact=True) == (F(17, 15), F(7, 20))
    c = sm.central_moments("linear", WHALE, exact=True)
    assert (c[2, 0], c[1, 1], c[0, 2]) == (F(167, 360), F(11, 240), F(131, 1920))
    assert c.area == F(5, 4) and c.center == (F(17, 15), F(7, 20))
    assert c[0, 0] == F(5, 4) and c[1, 0] == 0 and c[0, 1] == 0


def test_cubic_bspline_whale():
    assert sm.area("cubic-bspline", WHALE, exact=True) == F(8, 9)
    assert sm.centroid("cubic-bspline", WHALE, exact=True) == (F(125639, 120960), F(59257, 161280))
    m = sm.moments("cubic-bspline", WHALE, degree=2, exact=True)
    assert m[0, 0] == F(8, 9) and m[1, 0] == F(125639, 136080) and m[2, 0] == F(725609, 612360)
    mass = sm.mass_properties("cubic-bspline", WHALE, exact=True)
    assert mass.mass == F(8, 9)
    assert mass.center == (F(125639, 120960), F(59257, 161280))
    assert (mass.mu20, mass.mu11, mass.mu02) == (
        F(3719211599, 16460236800),
        F(2119004507, 241416806400),
        F(7388274661, 321889075200),
    )
    assert mass.rotational_inertia == mass.mu20 + mass.mu02
    assert all(isinstance(v, F) for v in (mass.mass, mass.mu20, mass.principal_angle, *mass.principal_moments))


def test_chaikin():
    assert sm.area("chaikin", WHALE, exact=True) == F(17, 16)
    p = [(0, -1), (0, -1), (1, 0), ("1/2", "1/2"), (0, 0), (0, 0), ("-1/2", "1/2"), (-1, 0)]
    assert sm.area("chaikin", p, exact=True) == F(11, 8)
    assert sm.centroid("chaikin", p, exact=True) == (0, F(-21, 110))
    m = sm.moments("chaikin", p, exact=True)
    assert (m[2, 0], m[1, 1], m[0, 2]) == (F(2161, 8960), 0, F(1607, 8960))
    c = sm.central_moments("chaikin", p, exact=True)
    assert (c[2, 0], c[1, 1], c[0, 2]) == (F(118855, 492800), 0, F(63689, 492800))


@pytest.mark.parametrize(
    "scheme, area, centroid",
    [
        (
            "dual-three-point",
            F(1456445, 850944),
            (F(44666484485295089, 36926311571244900), F(33257983105353359, 98470164189986400)),
        ),
        (
            "four-point",
            F(446389, 266112),
            (F(7692606932638356977, 6491763064547046864), F(5697393899777829797, 17311368172125458304)),
        ),
        (
            "dual-c2-four-point",
            F(1039624553635, 653968982016),
            (None, F(2706172510094823837432727436746091081555329, 8312373926312458983933376110384234940496640)),
        ),
        ("six-point", F(9289987092625307, 5099514025231584), (None, None)),
    ],
)
def test_tension_schemes_whale(scheme, area, centroid):
    assert sm.area(scheme, WHALE, exact=True) == area
    c = sm.centroid(scheme, WHALE, exact=True)
    for got, want in zip(c, centroid):
        if want is not None:
            assert got == want
    # The float path agrees with the exact value.
    assert sm.area(scheme, np.array(WHALE_F, dtype=float)) == pytest.approx(float(area), rel=1e-14)


def test_six_point_centroid_digits():
    cx, cy = sm.centroid("six-point", WHALE, exact=True)
    assert float(cx) == pytest.approx(1.1968140670298726921163719109, rel=1e-15)
    assert float(cy) == pytest.approx(0.3204095150018018167480889714, rel=1e-15)


def four_point_square_area(w):
    return (3 + 7 * w + 11 * w**2 + 16 * w**3) / (3 - 9 * w + 27 * w**2 - 24 * w**3 + 48 * w**4)


def dual_three_point_square_area(w):
    return (50 + 1003 * w + 8568 * w**2 + 42048 * w**3 + 96768 * w**4) / (60 + 90 * w + 2160 * w**2)


def test_families_at_other_tensions():
    w = F(1, 10)
    s = sm.Scheme.family("four-point", tension=w, degree=0)
    assert s.tension == w and not s.builtin and s.max_degree == 0
    assert sm.area(s, SQUARE, exact=True) == four_point_square_area(w)
    s = sm.Scheme.family("dual-three-point", tension="1/20", degree=0)
    assert sm.area(s, SQUARE, exact=True) == dual_three_point_square_area(F(1, 20))
    # The float path of a solved scheme too.
    assert sm.area(s, np.array(SQUARE, dtype=float)) == pytest.approx(float(dual_three_point_square_area(F(1, 20))),
                                                                      rel=1e-14)
    # Default tensions, solved again, give the built-in values.
    assert sm.area(sm.Scheme.family("dual-c2-four-point", degree=0), SQUARE, exact=True) == F(133808579579,
                                                                                              102182653440)
    assert sm.area(sm.Scheme.family("six-point", tension=0, degree=0), SQUARE, exact=True) == F(14272, 10395)
    # The special tensions: dual three-point at 0 is Chaikin.
    assert sm.area(sm.Scheme.family("dual-three-point", tension=0, degree=0), WHALE, exact=True) == F(17, 16)


def test_scheme_from_mask():
    s = sm.Scheme(mask=["1/4", "3/4", "3/4", "1/4"], degree=2, name="quadratic")
    assert s.name == "quadratic" and s.support == 3 and s.arity == 2 and s.mask == (F(1, 4), F(3, 4), F(3, 4), F(1, 4))
    assert sm.area(s, WHALE, exact=True) == F(17, 16)
    assert sm.area(sm.Scheme(mask="1/8,1/2,3/4,1/2,1/8"), WHALE, exact=True) == F(8, 9)
    assert sm.area(sm.Scheme(mask=[F(1, 2), 1, F(1, 2)], degree=0), WHALE, exact=True) == F(5, 4)


def test_decimal_strings_are_exact():
    tenth = [(0, 0), ("0.1", 0), ("0.1", "0.1"), (0, "0.1")]
    assert sm.area("linear", tenth, exact=True) == F(1, 100)
    assert sm.centroid("linear", tenth, exact=True) == (F(1, 20), F(1, 20))
    assert sm.area("linear", [(0, 0), ("1e-3", 0), (0, " 2/7 ")], exact=True) == F(1, 7000)
    # Floats are read as their binary value, not as the decimal they print as.
    assert sm.area("linear", [(0, 0), (0.1, 0), (0.1, 0.1), (0, 0.1)], exact=True) == F(0.1) ** 2
    # Integer arrays and huge ints.
    big = 10**40
    assert sm.area("linear", np.array(SQUARE) * 3, exact=True) == 9
    assert sm.area("linear", [(0, 0), (big, 0), (big, big), (0, big)], exact=True) == big**2


def test_exact_results_are_fractions():
    s = sm.shape_moments("linear", WHALE, exact=True)
    assert s["m00"] == F(5, 4) and s["mu20"] == F(167, 360) and all(isinstance(v, F) for v in s.values())
    assert s["nu20"] == F(167, 360) / F(5, 4) ** 2
    hu = sm.hu_moments("linear", WHALE, exact=True)
    assert hu.dtype == object and hu.shape == (7,) and hu[0] == s["nu20"] + s["nu02"]
    e = sm.extruded_mass_properties("linear", WHALE, 0, "1/2", density=3, exact=True)
    assert e.mass == F(15, 8) and e.center == (F(17, 15), F(7, 20), F(1, 4))
    assert e.inertia.dtype == object and e.inertia[2, 2] == 3 * F(1, 2) * (F(167, 360) + F(131, 1920))
    assert e.inertia[0, 1] == -3 * F(1, 2) * F(11, 240)
    m = sm.moments("linear", WHALE, degree=3, exact=True)
    assert m.as_dict()["m00"] == F(5, 4) and len(m.as_dict()) == 10


def test_exact_gradient_is_the_shoelace_derivative():
    g = sm.moment_gradient("linear", WHALE, degree=1, exact=True)
    assert g.shape == (5, 2, 3) and g.dtype == object
    n = len(WHALE_F)
    for k in range(n):
        prev, nxt = WHALE_F[k - 1], WHALE_F[(k + 1) % n]
        assert g[k, 0, 0] == (nxt[1] - prev[1]) / 2  # dA/dx_k
        assert g[k, 1, 0] == (prev[0] - nxt[0]) / 2  # dA/dy_k


def test_exact_subdivision_is_corner_cutting():
    q = sm.subdivide("chaikin", WHALE, exact=True)
    n = len(WHALE_F)
    want = []
    for k in range(n):
        p, r = WHALE_F[k], WHALE_F[(k + 1) % n]
        want.append((F(3, 4) * p[0] + F(1, 4) * r[0], F(3, 4) * p[1] + F(1, 4) * r[1]))
        want.append((F(1, 4) * p[0] + F(3, 4) * r[0], F(1, 4) * p[1] + F(3, 4) * r[1]))
    assert [tuple(row) for row in q] == want
    # The limit curve, and so every moment, is the same.
    assert sm.area("chaikin", q, exact=True) == F(17, 16)


def test_region_with_a_hole_exact():
    outer = [(0, 0), (3, 0), (3, 3), (0, 3)]
    hole = [(1, 1), (1, 2), (2, 2), (2, 1)]  # clockwise
    assert sm.area("linear", [outer, hole], exact=True) == 8
    assert sm.centroid("linear", [outer, hole], exact=True) == (F(3, 2), F(3, 2))
