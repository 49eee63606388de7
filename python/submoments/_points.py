# SPDX-License-Identifier: MIT
"""How the calls read what they are given, when it is not already what the library reads.

The compiled module takes float64 and float32 arrays of shape (n, 2) that are C-contiguous as
they are, without coming here. Everything else comes here once per call and is converted once:
lists, int arrays, strided views, other dtypes, lists of curves, and every exact=True input. The
shape and type errors are raised here, as submoments.Error.
"""

import decimal
import math
import numbers
from fractions import Fraction

import numpy as np

from ._core import Error

_SHAPE_HINT = "points must be an (n, 2) array of x, y (or a list of such arrays: the curves of one region)"


def _describe_shape(a):
    return "(" + ", ".join(str(e) for e in a.shape) + ("," if a.ndim == 1 else "") + ")"


def _as_array(points):
    """`points` as a numpy array, or Error when numpy cannot read it as numbers of one shape."""
    if isinstance(points, np.ndarray):
        return points
    if isinstance(points, (str, bytes)):
        raise Error(f"{_SHAPE_HINT}, not a string")
    try:
        return np.asarray(points)
    except (ValueError, TypeError) as e:
        raise Error(f"{_SHAPE_HINT}: numpy cannot read these points as one array ({e})") from None


def _float_array(a):
    """The array `a` as C-contiguous native float64 (float32 stays float32)."""
    kind = a.dtype.kind
    if kind == "f":
        if a.dtype.itemsize == 4:
            target = np.dtype(np.float32)
        else:
            target = np.dtype(np.float64)
    elif kind in "iu":
        target = np.dtype(np.float64)  # exact for |x| < 2^53
    elif kind == "O":
        try:
            a = a.astype(np.float64)
        except (TypeError, ValueError) as e:
            raise Error(f"the coordinates must be real numbers ({e})") from None
        target = np.dtype(np.float64)
    elif kind == "b":
        raise Error("the coordinates must be real numbers, not booleans")
    elif kind in "US":
        raise Error("the coordinates must be numbers, not strings (exact=True reads strings such as \"0.1\" exactly)")
    elif kind == "c":
        raise Error("the coordinates must be real numbers, not complex ones")
    else:
        raise Error(f"the coordinates must be real numbers, not {a.dtype}")
    return np.ascontiguousarray(a, dtype=target)


def _curve_shape(a):
    """Checks that `a` is one curve, (n, 2) or OpenCV's (n, 1, 2); returns it as (n, 2)."""
    if a.ndim == 3 and a.shape[1] == 1 and a.shape[2] == 2:
        return a.reshape(a.shape[0], 2)
    if a.ndim == 1 and a.shape[0] == 0:
        return a.reshape(0, 2)
    if a.ndim != 2 or a.shape[1] != 2:
        raise Error(f"{_SHAPE_HINT}, not an array of shape {_describe_shape(a)}")
    return a


def _is_curve_list(points):
    """Whether `points` is a list or tuple of curves (each a 2-D thing) rather than of points."""
    if not isinstance(points, (list, tuple)) or len(points) == 0:
        return False
    first = points[0]
    if isinstance(first, np.ndarray):
        return first.ndim >= 2
    if isinstance(first, (list, tuple)) and len(first) > 0:
        return isinstance(first[0], (list, tuple, np.ndarray))
    return False


def _split_curves(points):
    """(several, list of arrays): the curves of `points`, each an array as numpy reads it."""
    if _is_curve_list(points):
        return True, [_curve_shape(_as_array(c)) for c in points]
    a = _as_array(points)
    if a.ndim == 3 and not (a.shape[1] == 1 and a.shape[2] == 2):
        if a.shape[2] != 2:
            raise Error(f"{_SHAPE_HINT}, not an array of shape {_describe_shape(a)}")
        return True, list(a)
    return False, [_curve_shape(a)]


def curves(points, exact):
    """(code, several, curves) for the compiled module: code "d" (float64 arrays), "f" (float32
    arrays) or "q" (exact: flat lists of ints, numerator and denominator of x0, y0, x1, ...)."""
    if exact:
        several, parts = _split_curves(_exact_input(points))
        return "q", several, [_exact_flat(c) for c in parts]
    several, parts = _split_curves(points)
    arrays = [_float_array(c) for c in parts]
    if all(a.dtype == np.float32 for a in arrays):
        return "f", several, arrays
    return "d", several, [np.ascontiguousarray(a, dtype=np.float64) for a in arrays]


def as_float64(points):
    """One curve as a C-contiguous float64 (n, 2) array."""
    several, parts = _split_curves(points)
    if several:
        raise Error("this call takes one curve, not a list of curves")
    return np.ascontiguousarray(_float_array(parts[0]), dtype=np.float64)


def bodies(b):
    """(code, array of shape (bodies, n, 2) or None, list of (n, 2) arrays) for a batch."""
    if isinstance(b, (list, tuple)) and len(b) > 0 and _is_curve_list(b):
        arrays = [_float_array(_curve_shape(_as_array(c))) for c in b]
        if all(a.dtype == np.float32 for a in arrays):
            return "f", None, arrays
        return "d", None, [np.ascontiguousarray(a, dtype=np.float64) for a in arrays]
    a = _as_array(b)
    if a.ndim == 1 and a.shape[0] == 0:
        a = a.reshape(0, 0, 2)
    if a.ndim != 3 or a.shape[2] != 2:
        raise Error(
            "bodies must be an array of shape (bodies, n, 2) (or a list of (n, 2) arrays, one per body), "
            f"not an array of shape {_describe_shape(a)}"
        )
    a = _float_array(a)
    return ("f" if a.dtype == np.float32 else "d"), a, []


# Exact input -----------------------------------------------------------------------------------


def exact_number(v, what="a coordinate"):
    """`v` read exactly as a Fraction: an int, a Fraction (any numbers.Rational), a string such as
    "0.1", "-3/16" or "1e-3" (exactly 1/10, -3/16, 1/1000), a Decimal, or a float (its binary
    value: 0.1 is then 3602879701896397/36028797018963968)."""
    if isinstance(v, (bool, np.bool_)):
        raise Error(f"{what} must be a number, not a boolean")
    if isinstance(v, Fraction):
        return v
    if isinstance(v, numbers.Rational):
        return Fraction(int(v.numerator), int(v.denominator))
    if isinstance(v, str):
        try:
            return Fraction(v.strip())
        except (ValueError, ZeroDivisionError):
            raise Error(f'{what} "{v}" is not a number such as 3, -0.25, 1/3 or 1e-3') from None
    if isinstance(v, (float, np.floating)):
        if not math.isfinite(v):
            raise Error(f"{what} is not finite ({v})")
        return Fraction(float(v))
    if isinstance(v, decimal.Decimal):
        if not v.is_finite():
            raise Error(f"{what} is not finite ({v})")
        return Fraction(v)
    raise Error(f"{what} must be an int, a Fraction or a decimal string such as \"0.1\", not {type(v).__name__}")


def exact_pair(v, what="a number"):
    """(numerator, denominator) of `v` read exactly."""
    f = exact_number(v, what)
    return f.numerator, f.denominator


def exact_pairs(values, what="a value"):
    """[(numerator, denominator), ...] of a sequence read exactly."""
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise Error(f"expected a sequence of numbers, not {type(values).__name__}")
    return [exact_pair(v, f"{what} {i + 1}") for i, v in enumerate(values)]


def _exact_input(points):
    """`points` for the exact path: numpy arrays as arrays of Python numbers (dtype object),
    lists as they are."""
    if isinstance(points, np.ndarray):
        if points.dtype.kind == "f" and not np.all(np.isfinite(points)):
            raise Error("a coordinate is not finite (NaN or infinite)")
        return points.astype(object)
    return points


def _exact_flat(curve):
    """A curve (n, 2) as the flat list numerator, denominator of x0, y0, x1, y1, ..."""
    flat = []
    for v in curve.reshape(-1):
        f = exact_number(v)
        flat.append(f.numerator)
        flat.append(f.denominator)
    return flat
