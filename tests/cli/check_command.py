#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs the submoments command and checks what it prints (Python 3, standard library only).

usage: check_command.py CHECK COMMAND EXAMPLES_DIR WORK_DIR
CHECK is one of paper_values, json, exact_and_double, bad_input, svg, overflow, run_time, trace,
shape_and_extrusion, holes, edit.
"""
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from fractions import Fraction as F

SCHEMES = ["linear", "chaikin", "cubic-bspline", "dual-three-point", "four-point",
           "dual-c2-four-point", "six-point"]
# The built-in tensions of the families, which the JSON output carries as "tension".
TENSIONS = {"dual-three-point": "1/32", "four-point": "1/16", "dual-c2-four-point": "1/128",
            "six-point": "1/96"}

WHALE = "0 0\n2 0\n2 1\n1/3 1/4\n0 1\n"
SQUARE = "0 0\n1 0\n1 1\n0 1\n"
CHAIKIN_EXAMPLE = "0 -1\n0 -1\n1 0\n1/2 1/2\n0 0\n0 0\n-1/2 1/2\n-1 0\n"

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def run(args, stdin=""):
    r = subprocess.run([COMMAND] + args, input=stdin, capture_output=True, text=True, timeout=60)
    return r.returncode, r.stdout, r.stderr


def run_json(args, stdin=""):
    code, out, err = run(args + ["--json"], stdin)
    check(code == 0, f"{args}: exit status {code}, stderr {err!r}")
    return [json.loads(line) for line in out.splitlines()]


def one(args, stdin):
    objects = run_json(args, stdin)
    check(len(objects) == 1, f"{args}: expected one JSON object, got {len(objects)}")
    return objects[0]


def exact(obj, key):
    return F(obj[key])


# ---------------------------------------------------------------------------
def check_paper_values():
    """The paper's exact values (reading notes, 'Example curves')."""
    def expect(scheme, points, key, value):
        obj = one(["--exact", "--scheme", scheme], points)
        if key == "centroid":
            got = tuple(F(c) for c in obj["centroid"])
            check(got == tuple(value), f"{scheme} centroid: {got} != {value}")
        elif key == "centroid_x" or key == "centroid_y":
            got = F(obj["centroid"][0 if key == "centroid_x" else 1])
            check(got == value, f"{scheme} {key}: {got} != {value}")
        else:
            check(exact(obj, key) == value, f"{scheme} {key}: {obj[key]} != {value}")

    expect("linear", WHALE, "area", F(5, 4))
    expect("linear", WHALE, "centroid", (F(17, 15), F(7, 20)))
    for key, value in [("mu20", F(167, 360)), ("mu11", F(11, 240)), ("mu02", F(131, 1920))]:
        expect("linear", WHALE, key, value)

    expect("chaikin", CHAIKIN_EXAMPLE, "area", F(11, 8))
    expect("chaikin", CHAIKIN_EXAMPLE, "centroid", (F(0), F(-21, 110)))
    for key, value in [("m20", F(2161, 8960)), ("m11", F(0)), ("m02", F(1607, 8960)),
                       ("mu20", F(118855, 492800)), ("mu11", F(0)), ("mu02", F(63689, 492800))]:
        expect("chaikin", CHAIKIN_EXAMPLE, key, value)
    expect("chaikin", WHALE, "area", F(17, 16))

    expect("cubic-bspline", WHALE, "area", F(8, 9))
    expect("cubic-bspline", WHALE, "centroid", (F(125639, 120960), F(59257, 161280)))
    for key, value in [("mu20", F(3719211599, 16460236800)), ("mu11", F(2119004507, 241416806400)),
                       ("mu02", F(7388274661, 321889075200))]:
        expect("cubic-bspline", WHALE, key, value)

    expect("dual-three-point", WHALE, "area", F(1456445, 850944))
    expect("dual-three-point", WHALE, "centroid",
           (F(44666484485295089, 36926311571244900), F(33257983105353359, 98470164189986400)))
    expect("four-point", WHALE, "area", F(446389, 266112))
    expect("four-point", WHALE, "centroid",
           (F(7692606932638356977, 6491763064547046864), F(5697393899777829797, 17311368172125458304)))
    expect("dual-c2-four-point", WHALE, "area", F(1039624553635, 653968982016))
    expect("dual-c2-four-point", WHALE, "centroid_y",
           F(2706172510094823837432727436746091081555329, 8312373926312458983933376110384234940496640))
    expect("six-point", WHALE, "area", F(9289987092625307, 5099514025231584))
    obj = one(["--exact", "--scheme", "six-point"], WHALE)
    cx, cy = (F(c) for c in obj["centroid"])
    check(abs(cx - F("1.1968140670298726921163719109")) < F(1, 10**27), f"six-point centroid x {float(cx)}")
    check(abs(cy - F("0.3204095150018018167480889714")) < F(1, 10**27), f"six-point centroid y {float(cy)}")

    # The unit square as a function of the tension (reading notes).
    w = F(1, 32)
    expect("dual-three-point", SQUARE, "area",
           (50 + 1003 * w + 8568 * w**2 + 42048 * w**3 + 96768 * w**4) / (60 + 90 * w + 2160 * w**2))
    w = F(1, 16)
    expect("four-point", SQUARE, "area",
           (3 + 7 * w + 11 * w**2 + 16 * w**3) / (3 - 9 * w + 27 * w**2 - 24 * w**3 + 48 * w**4))
    expect("dual-c2-four-point", SQUARE, "area", F(133808579579, 102182653440))
    expect("linear", SQUARE, "centroid", (F(1, 2), F(1, 2)))
    for key, value in [("mu20", F(1, 12)), ("mu11", F(0)), ("mu02", F(1, 12))]:
        expect("linear", SQUARE, key, value)

    # The same values in the text table, and from the example file.
    code, out, err = run(["--exact", "--scheme", "linear", os.path.join(EXAMPLES, "whale.txt")])
    check(code == 0 and err == "", f"whale.txt: exit {code}, stderr {err!r}")
    for text in ["5/4", "17/15, 7/20", "167/360", "11/240", "131/1920"]:
        check(re.search(r"\s" + re.escape(text) + r"\n", out) is not None, f"text output lacks {text}:\n{out}")
    code, out, err = run(["--exact", "--scheme", "chaikin", os.path.join(EXAMPLES, "chaikin-example.txt")])
    # the notes write the central moments over 492800, unreduced: 118855/492800 is 2161/8960
    for text in ["11/8", "0, -21/110", str(F(118855, 492800)), str(F(63689, 492800))]:
        check(re.search(r"\s" + re.escape(text) + r"\n", out) is not None, f"text output lacks {text}:\n{out}")

    # Orientation: clockwise negates every moment.
    reverse = "".join(reversed(WHALE.splitlines(keepends=True)))
    for scheme in SCHEMES:
        a = one(["--exact", "--scheme", scheme], WHALE)
        b = one(["--exact", "--scheme", scheme], reverse)
        check(exact(b, "area") == -exact(a, "area"), f"{scheme}: reversal does not negate the area")
        check(b["centroid"] == a["centroid"], f"{scheme}: reversal moves the centroid")
        check(exact(b, "mu20") == -exact(a, "mu20"), f"{scheme}: reversal does not negate mu20")

    # Decimals are read exactly in --exact mode.
    a = one(["--exact", "--scheme", "linear"], "0 0\n0.1 0\n0.1 0.1\n0 0.1\n")
    check(exact(a, "area") == F(1, 100), f"0.1 square: area {a['area']}")


# ---------------------------------------------------------------------------
FRACTION = re.compile(r"-?\d+(/\d+)?")


NU_KEYS = ["nu20", "nu11", "nu02", "nu30", "nu21", "nu12", "nu03"]


def moment_keys(degree):
    raw = [f"m{d - q}{q}" for d in range(degree + 1) for q in range(d + 1)]
    central = [f"mu{d - q}{q}" for d in range(2, degree + 1) for q in range(d + 1)]
    return raw, central


def check_json():
    for degree in (0, 1, 2, 3):
        for mode in (["--exact"], []):
            # the six-point scheme's exact table stops at degree 2, its double table does not
            for scheme in [s for s in SCHEMES if not (degree == 3 and mode and s == "six-point")]:
                args = mode + ["--scheme", scheme, "--degree", str(degree)]
                code, out, err = run(args + ["--json"], WHALE)
                check(code == 0, f"{args}: exit {code}: {err}")
                lines = out.splitlines()
                check(len(lines) == 1, f"{args}: {len(lines)} lines")
                obj = json.loads(lines[0])
                raw, central = moment_keys(degree)
                tension = ["tension"] if scheme in TENSIONS else []
                shape = NU_KEYS + ["hu"] if degree >= 3 else []
                keys = ["scheme"] + tension + ["n", "curves", "exact", "degree", "area", "centroid"] + raw + central + shape
                check(list(obj) == keys, f"{args}: keys {list(obj)} != {keys}")
                check(obj["scheme"] == scheme and obj["n"] == 5 and obj["curves"] == 1 and obj["degree"] == degree
                      and obj["exact"] == bool(mode) and obj.get("tension") == TENSIONS.get(scheme),
                      f"{args}: header {obj}")
                values = [obj["area"]] + obj["centroid"] + [obj[k] for k in raw + central]
                if degree >= 3:
                    check(isinstance(obj["hu"], list) and len(obj["hu"]) == 7, f"{args}: hu {obj['hu']}")
                    values += [obj[k] for k in NU_KEYS] + obj["hu"]
                if mode:
                    check(all(isinstance(v, str) and FRACTION.fullmatch(v) for v in values),
                          f"{args}: exact values must be strings of fractions: {values}")
                else:
                    check(all(isinstance(v, float) or isinstance(v, int) for v in values),
                          f"{args}: double values must be numbers")
                    # 17 significant digits, as printf("%.17g") writes them
                    tokens = []
                    json.loads(lines[0], parse_float=tokens.append, parse_int=tokens.append)
                    for token in tokens:
                        check(token == "%.17g" % float(token), f"{args}: {token} is not %.17g")
        # all schemes, one object per line, in order
        objs = run_json(["--degree", str(degree)], WHALE)
        check([o["scheme"] for o in objs] == SCHEMES, f"--scheme all: {[o['scheme'] for o in objs]}")

    # Zero area: centroid and central moments are null, and the object says why.
    for mode in (["--exact"], []):
        for scheme in SCHEMES:
            obj = one(mode + ["--scheme", scheme], "0 0\n1 0\n3 0\n")
            check(obj["area"] in ("0", 0), f"{scheme}: flat curve area {obj['area']}")
            check(obj["centroid"] is None and obj["mu20"] is None and obj["mu11"] is None
                  and obj["mu02"] is None, f"{scheme}: flat curve {obj}")
            check(isinstance(obj.get("reason"), str) and "zero" in obj["reason"], f"{scheme}: no reason in {obj}")


# ---------------------------------------------------------------------------
def check_exact_and_double():
    """Exact and double agree to double precision, also far from the origin."""
    # Far from the origin; written as the exact fractions of the doubles, so that both
    # modes read the same points.
    far = "".join(f"{F(1e6 + float(F(x)))} {F(-2e6 + float(F(y)))}\n"
                  for x, y in (line.split() for line in WHALE.splitlines()))
    star = open(os.path.join(EXAMPLES, "star.txt")).read()
    for name, points in [("whale", WHALE), ("square", SQUARE), ("chaikin example", CHAIKIN_EXAMPLE),
                         ("star", star), ("far whale", far)]:
        for degree in (2, 3):
            schemes = [s for s in SCHEMES if degree == 2 or s != "six-point"]
            for scheme in schemes:
                e = one(["--exact", "--scheme", scheme, "--degree", str(degree)], points)
                d = one(["--scheme", scheme, "--degree", str(degree)], points)
                raw, central = moment_keys(degree)
                diameter = 2.5  # of every test curve
                center = max(abs(float(F(c))) for c in e["centroid"])

                def close(key, got, want, scale):
                    ok = abs(got - float(want)) <= 1e-12 * scale
                    check(ok, f"{name}, {scheme}, {key}: double {got!r} vs exact {float(want)!r}")

                close("area", d["area"], F(e["area"]), abs(float(F(e["area"]))))
                for i in range(2):
                    close("centroid", d["centroid"][i], F(e["centroid"][i]), diameter + center * 1e-4)
                for key in central:
                    k = int(key[2]) + int(key[3])
                    close(key, d[key], F(e[key]), abs(float(F(e["area"]))) * diameter ** k)
                if name != "far whale":  # raw moments of a far curve are ill-conditioned in double
                    for key in raw:
                        k = int(key[1]) + int(key[2])
                        close(key, d[key], F(e[key]), abs(float(F(e["area"]))) * 3 ** k)


# ---------------------------------------------------------------------------
def check_bad_input():
    os.makedirs(WORK, exist_ok=True)
    svg = os.path.join(WORK, "bad.svg")
    LONG_MISSING = os.path.join(WORK, "a-directory-name-long-enough-to-pass-any-cut", "no-such-file.txt")
    cases = [
        # (arguments, standard input, expected part of the message)
        ([], "0 0\n1 0\n1.5 x\n", 'line 3: expected two numbers, got "1.5 x" ("x" is not a number)'),
        ([], "# c\n\n0 0\n1.2.3 0\n", 'line 4: expected two numbers, got "1.2.3 0" ("1.2.3" is not a number)'),
        ([], "0 0\n5\n", 'line 2: expected two numbers, got one: "5"'),
        ([], "0 0\n1 2 3\n", 'line 2: expected two numbers, got three: "1 2 3"'),
        ([], "0 0\n1,,2\n", 'line 2: expected two numbers, got "1,,2"'),
        ([], "", "no points: the input is empty"),
        ([], "# only a comment\n\n", "no points: all 2 lines are blank or comments"),
        ([], "0 0\ninf 1\n", 'line 2: non-finite value "inf"'),
        (["--exact"], "0 NaN\n", 'line 1: non-finite value "NaN"'),
        ([], "0 0\n1/0 1\n", 'line 2: "1/0" divides by zero'),
        ([], "0 0\n1e400 1\n", "line 2: a coordinate is too large for double precision; try --exact"),
        ([], "1e99999 0\n", 'line 1: "1e99999" has an exponent beyond +-10000'),
        (["--scheme", "loop"], WHALE, 'unknown scheme "loop"; the schemes are linear, chaikin,'),
        (["--scheme"], WHALE, "--scheme needs a value"),
        (["--degree", "9"], WHALE, "--degree 9 is beyond the tables of linear, which go up to degree 3"),
        (["--exact", "--scheme", "six-point", "--degree", "3"], WHALE,
         "--degree 3 is beyond the exact tables of six-point, which go up to degree 2 (without --exact: 3)"),
        (["--exact", "--degree", "3"], WHALE,
         "--degree 3 is beyond the exact tables of six-point, which go up to degree 2 (without --exact: 3); "
         "choose a --scheme that has them"),
        (["--degree", "two"], WHALE, '--degree expects a whole number, got "two"'),
        (["--frobnicate"], WHALE, 'unknown option "--frobnicate"'),
        # the whole name, however long: a shortened name would not say which file
        ([LONG_MISSING], "", f'cannot read "{LONG_MISSING}": No such file or directory'),
        ([WORK], "", "Is a directory"),
        (["a.txt", "b.txt"], "", 'more than one input file: "a.txt" and "b.txt"'),
        ([""], "", "an empty FILE argument: give a point file, or - for standard input"),
        (["--svg", os.path.join(WORK, "no-such-dir", "x.svg")], WHALE, 'cannot write "'),
        # a byte-order mark is skipped only at the very start
        ([], "0 0\n\ufeff1 0\n1 1\n", "line 2: expected two numbers, got"),
        # schemes solved at run time: bad numbers, options that do not fit, masks and
        # tensions that give no scheme
        (["--scheme", "four-point", "--tension", "1/0"], WHALE, '--tension: "1/0" divides by zero'),
        (["--scheme", "four-point", "--tension", "abc"], WHALE, '--tension: "abc" is not a number'),
        (["--scheme", "four-point", "--tension"], WHALE, "--tension needs a value"),
        (["--tension", "1/10"], WHALE, "--tension needs --scheme FAMILY; the families are dual-three-point,"),
        (["--scheme", "all", "--tension", "1/10"], WHALE, "--tension with --scheme all: only the families"),
        (["--scheme", "linear", "--tension", "1/10"], WHALE, "--tension with --scheme linear: only the families"),
        (["--mask", "1/4,3/4,3/4,1/4", "--tension", "1/10"], WHALE, "--tension goes with --scheme FAMILY"),
        (["--scheme", "four-point", "--tension", "1/2"], WHALE,
         "--tension 1/2 for four-point: degree 0: the nullspace of E - I"),
        (["--mask", "1,0,0,1"], WHALE, "--mask 1,0,0,1: degree 0: the nullspace of E - I"),
        (["--mask", "1/4,3/4,3/4,1/8"], WHALE, "--mask 1/4,3/4,3/4,1/8: not a binary scheme the solver "
                                               "handles: the weights sum to 15/8, not 2"),
        (["--mask", "1/4,3/4,,1/4"], WHALE, '--mask: expected numbers separated by commas, got "1/4,3/4,,1/4"'),
        (["--mask", "1/4,x,3/4,1/4"], WHALE, '--mask: "x" is not a number'),
        (["--mask", "1/4,3/4,3/4,1/4", "--scheme", "chaikin"], WHALE, "give --scheme or --mask, not both"),
        (["--name", "mine"], WHALE, "--name names a --mask scheme, and there is no --mask"),
        (["--mask", "1/4,3/4,3/4,1/4", "--degree", "4"], WHALE,
         "--degree 4 is beyond what schemes solved at run time (--mask) reach: they go up to degree 3"),
        (["--scheme", "four-point", "--tension", "1/10", "--degree", "4"], WHALE,
         "--degree 4 is beyond what schemes solved at run time (--tension) reach: they go up to degree 3"),
    ]
    for args, stdin, message in cases:
        if os.path.exists(svg):
            os.remove(svg)
        code, out, err = run(["--svg", svg] + args if "--svg" not in args else args, stdin)
        check(code == 2, f"{args} {stdin!r}: exit status {code}, want 2")
        check(out == "", f"{args} {stdin!r}: stdout not empty: {out!r}")
        check(err.count("\n") == 1 and err.startswith("submoments: ") and message in err,
              f"{args} {stdin!r}: message {err!r} lacks {message!r}")
        check(not os.path.exists(svg), f"{args}: an SVG was written despite the error")

    # A file name is part of the message.
    bad = os.path.join(WORK, "bad.txt")
    with open(bad, "w") as f:
        f.write("0 0\n1 x\n")
    code, out, err = run([bad])
    check(code == 2 and err.startswith(f"submoments: {bad}, line 2: "), f"file message: {err!r}")

    # What is accepted: CRLF, commas, comments, stdin as "-", --exact with 1e400, --help.
    for args, stdin in [([], "0 0\r\n1 0\r\n1 1\r\n"), ([], "# c\n0,0\n1 ,0\n 1, 1 \n"),
                        (["-"], SQUARE), (["--exact"], "0 0\n1e400 0\n0 1\n")]:
        code, out, err = run(args, stdin)
        check(code == 0 and err == "" and out, f"{args} {stdin!r}: exit {code}, {err!r}")
    # A UTF-8 byte-order mark at the start is no part of the first line.
    for stdin in ["\ufeff" + WHALE, "\ufeff# a comment\n" + WHALE]:
        code, out, err = run(["--exact"], stdin)
        check(code == 0 and err == "" and out == run(["--exact"], WHALE)[1],
              f"byte-order mark {stdin!r}: exit {code}, {err!r}")
    code, out, err = run(["--help"])
    check(code == 0 and out.startswith("usage: submoments"), "--help")
    words = " ".join(out.split())  # the usage text is wrapped
    for word in SCHEMES + list(TENSIONS.values()) + ["--tension W", "--mask LIST", "--name NAME"]:
        check(word in words, f"--help does not mention {word}")


# ---------------------------------------------------------------------------
SVG_NS = "{http://www.w3.org/2000/svg}"


def points_of(element):
    return [tuple(map(float, p.split(","))) for p in element.get("points").split()]


def subpaths_of(element):
    """The closed subpaths "M x,y L x,y x,y ... Z" of a path, each as its points."""
    d = element.get("d") or ""
    parts = [part for part in d.split("Z") if part.strip()]
    check(d.count("M") == d.count("Z") == len(parts), f"path data not of closed subpaths: {d[:80]!r}")
    return [[tuple(map(float, t.split(","))) for t in part.replace("M", " ").replace("L", " ").split()]
            for part in parts]


def check_svg_file(path, schemes, curves, exact_objs):
    """The picture of `schemes` for the region of `curves` (each a list of control points)."""
    control = curves[0]
    root = ET.parse(path).getroot()  # well-formed XML
    check(root.tag == SVG_NS + "svg", f"root element {root.tag}")
    panels = [g for g in root.iter(SVG_NS + "g") if g.get("class") == "panel"]
    check([p.get("data-scheme") for p in panels] == schemes, f"panels {[p.get('data-scheme') for p in panels]}")
    for panel, obj in zip(panels, exact_objs):
        name = panel.get("data-scheme")
        by_class = {}
        for e in panel.iter():
            for c in (e.get("class") or "").split():
                by_class.setdefault(c, []).append(e)
        curve = by_class.get("limit-curve", [])
        polygon = by_class.get("control-polygon", [])
        # One path for the region, one subpath per curve, filled by the winding.
        check(len(curve) == 1 and curve[0].tag == SVG_NS + "path" and curve[0].get("fill-rule") == "nonzero",
              f"{name}: limit curve")
        subpaths = subpaths_of(curve[0]) if curve else []
        check(len(subpaths) == len(curves) and all(len(p) >= 200 for p in subpaths),
              f"{name}: {len(subpaths)} subpaths of {[len(p) for p in subpaths]} points for {len(curves)} curves")
        check([len(points_of(p)) for p in polygon] == [len(c) for c in curves], f"{name}: control polygons")
        check(len(by_class.get("centroid", [])) == 1, f"{name}: centroid")
        check(len(by_class.get("principal-axis", [])) == 2, f"{name}: principal axes")
        check(len(by_class.get("inertia-ellipse", [])) == 1, f"{name}: ellipse")
        captions = " ".join(t.text for t in by_class.get("caption", []))
        check(name in captions and "area" in captions, f"{name}: caption {captions!r}")
        if not polygon or not by_class.get("centroid") or len(by_class.get("principal-axis", [])) != 2:
            continue
        # The screen map from the first two control points, then the centroid and the major axis.
        (x0, y0), (x1, y1) = points_of(polygon[0])[:2]
        (u0, v0), (u1, v1) = control[:2]
        scale = math.hypot(x1 - x0, y1 - y0) / math.hypot(u1 - u0, v1 - v0)
        cx, cy = (float(F(c)) for c in obj["centroid"])
        dot = by_class["centroid"][0]
        px, py = x0 + (cx - u0) * scale, y0 - (cy - v0) * scale
        check(abs(float(dot.get("cx")) - px) < 0.05 and abs(float(dot.get("cy")) - py) < 0.05,
              f"{name}: centroid drawn at ({dot.get('cx')}, {dot.get('cy')}), want ({px:.2f}, {py:.2f})")
        mu20, mu11, mu02 = (float(F(obj[k])) for k in ("mu20", "mu11", "mu02"))
        angle = 0.5 * math.atan2(2 * mu11, mu20 - mu02)
        major = by_class["principal-axis"][0]
        check("major" in major.get("class"), f"{name}: the first axis is the major one")
        dx = float(major.get("x2")) - float(major.get("x1"))
        dy = -(float(major.get("y2")) - float(major.get("y1")))
        drawn = math.atan2(dy, dx)
        check(abs(math.sin(drawn - angle)) < 0.02, f"{name}: major axis at {drawn}, want {angle}")
        area = float(F(obj["area"]))
        lam1 = (mu20 + mu02) / 2 + math.hypot((mu20 - mu02) / 2, mu11)
        rx = float(by_class["inertia-ellipse"][0].get("rx"))
        check(abs(rx - 2 * math.sqrt(lam1 / area) * scale) < 0.05, f"{name}: ellipse semi-axis {rx}")


def check_svg():
    os.makedirs(WORK, exist_ok=True)
    control = [(float(F(x)), float(F(y))) for x, y in (l.split() for l in WHALE.splitlines())]
    exact_objs = run_json(["--exact"], WHALE)
    path = os.path.join(WORK, "whale-all.svg")
    code, out, err = run(["--exact", "--svg", path], WHALE)
    check(code == 0 and err == "", f"--svg: exit {code}, {err!r}")
    check("area" in out, "--svg still prints the table")
    check_svg_file(path, SCHEMES, [control], exact_objs)
    for scheme in ("cubic-bspline", "six-point"):
        path = os.path.join(WORK, f"whale-{scheme}.svg")
        code, out, err = run(["--scheme", scheme, "--json", "--svg", path], WHALE)
        check(code == 0, f"--svg {scheme}: exit {code}")
        check_svg_file(path, [scheme], [control], [o for o in exact_objs if o["scheme"] == scheme])
    # A zero-area curve still gives a well-formed picture, without centroid.
    path = os.path.join(WORK, "flat.svg")
    code, out, err = run(["--svg", path], "0 0\n1 0\n3 0\n")
    root = ET.parse(path).getroot()
    check(not [e for e in root.iter() if e.get("class") == "centroid"], "flat curve: no centroid drawn")
    # Either orientation gives the same axes and ellipse, also at a degree without them.
    def drawn(path, stdin, args):
        code, out, err = run(args + ["--svg", path], stdin)
        check(code == 0 and err == "", f"--svg {args}: exit {code}, {err!r}")
        root = ET.parse(path).getroot()
        return [e.attrib for e in root.iter() if e.get("class") in
                ("inertia-ellipse", "principal-axis major", "principal-axis minor", "centroid")]
    reverse = "".join(reversed(WHALE.splitlines(keepends=True)))
    ccw = drawn(os.path.join(WORK, "ccw.svg"), WHALE, ["--scheme", "four-point"])
    cw = drawn(os.path.join(WORK, "cw.svg"), reverse, ["--scheme", "four-point", "--degree", "0"])
    check(len(ccw) == 4 and cw == ccw, f"clockwise whale drawn as {cw}, counter-clockwise as {ccw}")
    # Second moments beyond double: the picture of --degree 1 has the centroid, but no axes.
    kinds = [e.get("class") for e in drawn(os.path.join(WORK, "large.svg"), "0 0\n1e100 0\n0 1e100\n",
                                            ["--scheme", "linear", "--degree", "1"])]
    check(kinds == ["centroid"], f"1e100 triangle: drawn {kinds}")

# ---------------------------------------------------------------------------
def square(side):
    return f"0 0\n{side} 0\n{side} {side}\n0 {side}\n"


def check_overflow():
    """Large coordinates: the moments asked for are right when they fit in double, and an
    overflow is an error (exit 2), never a wrong answer."""
    os.makedirs(WORK, exist_ok=True)
    big = square("1e70")

    def near(got, want):
        return isinstance(got, (int, float)) and abs(got - want) <= 1e-14 * abs(want)

    # Degree 1 needs products of three coordinates (1e210): fine in double.
    obj = one(["--scheme", "linear", "--degree", "1"], big)
    check(near(obj["area"], 1e140) and near(obj["m10"], 5e209) and near(obj["m01"], 5e209),
          f"1e70 square, degree 1: {obj}")
    check(obj["centroid"] is not None and all(near(c, 5e69) for c in obj["centroid"])
          and "reason" not in obj, f"1e70 square, degree 1: centroid {obj}")
    # Degree 2 (1e280) still fits, for every scheme: the unit square's moments scaled.
    unit = {o["scheme"]: o for o in run_json(["--exact"], SQUARE)}
    for o in run_json([], big):
        u = unit[o["scheme"]]
        for key, power in [("area", 2), ("m10", 3), ("m20", 4), ("m11", 4), ("mu20", 4), ("mu02", 4)]:
            check(near(o[key], float(F(u[key])) * 10.0 ** (70 * power)),
                  f"1e70 square, {o['scheme']}: {key} {o[key]} vs {float(F(u[key]))}e{70 * power}")
        check(o["centroid"] is not None
              and all(near(c, float(F(uc)) * 1e70) for c, uc in zip(o["centroid"], u["centroid"])),
              f"1e70 square, {o['scheme']}: centroid {o['centroid']}")

    # Overflow: degree 3 of the same square (1e350), any degree of a 1e200 square.
    svg = os.path.join(WORK, "overflow.svg")
    message = "overflow double precision; try --exact"
    for args, points in [(["--scheme", "linear", "--degree", "3"], big), (["--degree", "0"], square("1e200")),
                         ([], square("1e200")), (["--json", "--scheme", "six-point"], square("1e200")),
                         (["--degree", "1", "--svg", svg], square("-1e200"))]:
        if os.path.exists(svg):
            os.remove(svg)
        code, out, err = run(args, points)
        check(code == 2 and out == "" and err.count("\n") == 1 and err.startswith("submoments: ")
              and message in err, f"{args} {points!r}: exit {code}, stdout {out!r}, stderr {err!r}")
        check(not os.path.exists(svg), f"{args}: an SVG was written despite the overflow")
    # ... which --exact computes.
    obj = one(["--exact", "--scheme", "linear"], square("1e200"))
    check(obj["area"] == str(10**400) and obj["centroid"] == [str(5 * 10**199)] * 2, f"--exact 1e200: {obj}")

    # A flat curve written in decimals is flat only up to rounding in double: it has no
    # centroid there either, rather than one made of rounding errors.
    for points in ["0 0\n1 0.1\n3 0.3\n", "0.1 0.7\n0.3 2.1\n0.7 4.9\n"]:
        for mode in (["--exact"], []):
            obj = one(mode + ["--scheme", "linear"], points)
            check(obj["centroid"] is None and obj["mu20"] is None and "zero" in obj.get("reason", ""),
                  f"{mode} {points!r}: {obj}")

# ---------------------------------------------------------------------------
LABELS = ("scheme", "tension", "mask")


def values(obj):
    return {k: v for k, v in obj.items() if k not in LABELS}


def check_close(name, got, want):
    """Double results of two evaluations of the same scheme: equal up to rounding. The run-time
    kernel adds the same terms in another order, so the last bits may differ."""
    check(list(got) == list(want), f"{name}: keys {list(got)} != {list(want)}")
    area = abs(want["area"])
    for key in want:
        if key in LABELS or key in ("n", "curves", "exact", "degree"):
            check(got[key] == want[key], f"{name}: {key} {got[key]!r} != {want[key]!r}")
            continue
        pairs = zip(got[key], want[key]) if isinstance(want[key], list) else [(got[key], want[key])]
        k = sum(int(c) for c in key if c.isdigit()) if key.startswith("m") else 1
        for a, b in pairs:
            check(abs(a - b) <= 1e-14 * area * 3 ** k, f"{name}: {key} {a!r} vs {b!r}")


def check_run_time():
    """Schemes solved when the command runs: --scheme FAMILY --tension W, and --mask."""
    inputs = [("whale", WHALE), ("square", SQUARE), ("chaikin example", CHAIKIN_EXAMPLE)]
    # A family at its built-in tension is the built-in scheme: exactly, labels included, and
    # the tension can be written as a decimal.
    for name, points in inputs:
        for degree in ("0", "1", "2", "3"):
            args = ["--scheme", "four-point", "--degree", degree]
            built_in = one(["--exact"] + args, points)
            for tension in ("1/16", "0.0625"):
                solved = one(["--exact", "--tension", tension] + args, points)
                check(solved == built_in, f"{name}, --tension {tension}, degree {degree}: {solved} != {built_in}")
            check_close(f"{name}, --tension 1/16, double, degree {degree}",
                        one(["--tension", "1/16"] + args, points), one(args, points))
        code, solved_text, err = run(["--exact", "--scheme", "four-point", "--tension", "1/16"], points)
        code, built_in_text, err = run(["--exact", "--scheme", "four-point"], points)
        check(solved_text == built_in_text, f"{name}: the table of --tension 1/16 differs from four-point's")

    # The four-point scheme at tension 0 is linear interpolation.
    for name, points in inputs:
        solved = one(["--exact", "--scheme", "four-point", "--tension", "0", "--degree", "3"], points)
        linear = one(["--exact", "--scheme", "linear", "--degree", "3"], points)
        check(solved["scheme"] == "four-point" and solved["tension"] == "0", f"four-point at 0: {solved}")
        check(values(solved) == values(linear), f"{name}: four-point at 0 {solved} != linear {linear}")
        check_close(f"{name}, four-point at 0, double",
                    values(one(["--scheme", "four-point", "--tension", "0"], points)),
                    values(one(["--scheme", "linear"], points)))

    # The unit square under the dual three-point scheme, as a function of the tension (notes).
    w = F(-1, 48)
    want = (50 + 1003 * w + 8568 * w**2 + 42048 * w**3 + 96768 * w**4) / (60 + 90 * w + 2160 * w**2)
    obj = one(["--exact", "--scheme", "dual-three-point", "--tension", "-1/48"], SQUARE)
    check(exact(obj, "area") == want and obj["tension"] == "-1/48", f"dual-three-point at -1/48: {obj}")

    # A mask of your own: Chaikin's, under another name, written as fractions or decimals.
    for name, points in inputs:
        chaikin = one(["--exact", "--scheme", "chaikin", "--degree", "3"], points)
        for mask in ("1/4,3/4,3/4,1/4", "0.25, 0.75, 0.75, 0.25"):
            mine = one(["--exact", "--mask", mask, "--name", "mine", "--degree", "3"], points)
            check(mine["scheme"] == "mine" and mine["mask"] == ["1/4", "3/4", "3/4", "1/4"],
                  f"--mask {mask}: labels {mine}")
            check(values(mine) == values(chaikin), f"{name}, --mask {mask}: {mine} != chaikin {chaikin}")
        check_close(f"{name}, Chaikin's mask, double",
                    values(one(["--mask", "1/4,3/4,3/4,1/4"], points)), values(one(["--scheme", "chaikin"], points)))
        # The ternary quadratic B-spline (1 + z + z^2)^3 / 9 has Chaikin's limit curve.
        ternary = one(["--exact", "--mask", "1/9,1/3,2/3,7/9,2/3,1/3,1/9", "--degree", "3"], points)
        check(values(ternary) == values(chaikin), f"{name}, ternary quadratic B-spline: {ternary} != chaikin")
    check(one(["--mask", "1/4,3/4,3/4,1/4"], WHALE)["scheme"] == "custom", "the default name of a mask")
    obj = one(["--mask", "1/4,3/4,3/4,1/4", "--name", 'say "hi"\\'], WHALE)
    check(obj["scheme"] == 'say "hi"\\', f"a name with quotes: {obj['scheme']!r}")

    # The table names the tension or the mask.
    code, out, err = run(["--scheme", "four-point", "--tension", "1/10"], WHALE)
    check(code == 0 and out.startswith("four-point (tension 1/10): 5 control points"), f"table: {out!r}")
    code, out, err = run(["--mask", "1/4,3/4,3/4,1/4", "--name", "mine"], WHALE)
    check(code == 0 and out.startswith("mine (mask 1/4, 3/4, 3/4, 1/4): 5 control points"), f"table: {out!r}")

    # Pictures: a family at another tension and a mask, with axes also at degree 0.
    os.makedirs(WORK, exist_ok=True)
    control = [(float(F(x)), float(F(y))) for x, y in (l.split() for l in WHALE.splitlines())]
    for args, label in [(["--scheme", "four-point", "--tension", "1/10"], "\u03c9 = 1/10"),
                        (["--mask", "1/4,3/4,3/4,1/4", "--name", "mine"], "mine")]:
        path = os.path.join(WORK, "run-time.svg")
        if os.path.exists(path):
            os.remove(path)
        objs = run_json(["--exact"] + args, WHALE)
        code, out, err = run(args + ["--degree", "0", "--svg", path], WHALE)
        check(code == 0 and err == "", f"--svg {args}: exit {code}, {err!r}")
        check_svg_file(path, [objs[0]["scheme"]], [control], objs)
        text = open(path, encoding="utf-8").read()
        check(label in text, f"--svg {args}: no {label!r} in the picture")
    check("<title>mine: mask 1/4, 3/4, 3/4, 1/4</title>" in text, "the picture names the mask")


# ---------------------------------------------------------------------------
FOUR_POINT_EXHIBITS = [F(-1, 6), F(1, 32), F(1, 8), F(1, 3)]


def trace_lines(args, stdin=""):
    """The JSON lines of `submoments trace ARGS --json`, and its standard error."""
    code, out, err = run(["trace"] + args + ["--json"], stdin)
    check(code == 0, f"trace {args}: exit status {code}, stderr {err!r}")
    return [json.loads(line) for line in out.splitlines()], err


def check_trace():
    """submoments trace: the centroid as the tension varies, and the moments as functions of it."""
    # Every tension has a scheme here: one line per sample and exhibit, in order of tension.
    objs, err = trace_lines(["--scheme", "four-point", "--range", "0,1/4", "--samples", "10"])
    check(err == "", f"trace 0,1/4: stderr {err!r}")
    check(len(objs) == 10 + 4, f"trace 0,1/4: {len(objs)} lines, want 14")
    check(all(list(o) == ["scheme", "tension", "exhibit", "valid", "area", "centroid"] for o in objs),
          f"trace keys: {objs[0]}")
    tensions = [F(o["tension"]) for o in objs]
    check(tensions == sorted(tensions), f"trace: tensions not in order: {tensions}")
    check(sorted(F(o["tension"]) for o in objs if o["exhibit"]) == FOUR_POINT_EXHIBITS, "trace: the exhibits")
    check(all(0 < F(o["tension"]) < F(1, 4) for o in objs if not o["exhibit"]),
          "trace: samples lie strictly inside the range")
    w_star = F(30139, 156380)  # the family's stand-in for the end of the valid range
    check(all(o["valid"] == (0 <= F(o["tension"]) < w_star) for o in objs), "trace: valid flags")
    check(all(isinstance(o["area"], float) and all(isinstance(c, float) for c in o["centroid"]) for o in objs),
          "trace without --exact: numbers")

    # The defaults: the paper's whale and its figure's tensions; w = -1/2 has no scheme.
    objs, err = trace_lines(["--scheme", "four-point", "--exact"])
    samples = [o for o in objs if not o["exhibit"]]
    exhibits = [o for o in objs if o["exhibit"]]
    check(len(samples) + 1 == 200 and len(exhibits) == 4, f"trace defaults: {len(samples)} samples, {len(exhibits)} exhibits")
    check(err.count("\n") == 1 and err.startswith("submoments: trace: skipped 1 of 204 tensions")
          and "w = -1/2 (" in err, f"trace defaults: stderr {err!r}")
    check(all(isinstance(o["area"], str) and FRACTION.fullmatch(o["area"])
              and all(isinstance(c, str) and FRACTION.fullmatch(c) for c in o["centroid"]) for o in exhibits),
          "trace --exact: the exhibits are exact fractions")
    check(all(isinstance(o["area"], float) for o in samples), "trace --exact: the samples stay double")
    # The exhibit 1/32 is what the command gives at that tension.
    at = one(["--scheme", "four-point", "--tension", "1/32", "--exact"], WHALE)
    exhibit = next(o for o in exhibits if o["tension"] == "1/32")
    check(exhibit["area"] == at["area"] and exhibit["centroid"] == at["centroid"],
          f"trace exhibit 1/32 {exhibit} != submoments --tension 1/32 {at}")
    sample = min(samples, key=lambda o: abs(F(o["tension"]) - F(1, 16)))
    direct = one(["--scheme", "four-point", "--tension", sample["tension"]], WHALE)
    check(abs(sample["area"] - direct["area"]) <= 1e-14 * abs(direct["area"]), f"trace sample {sample} vs {direct}")
    # The whale by default, or from a file: the same.
    code, from_file, err = run(["trace", "--scheme", "dual-three-point", "--samples", "5", "--exact",
                                os.path.join(EXAMPLES, "whale.txt")])
    code, default, err = run(["trace", "--scheme", "dual-three-point", "--samples", "5", "--exact"])
    check(code == 0 and from_file == default and "exhibits, exact:" in default, f"trace table:\n{default}")

    # Nothing to trace, or no tension with a scheme: exit 2, one line, nothing written.
    os.makedirs(WORK, exist_ok=True)
    svg = os.path.join(WORK, "trace-bad.svg")
    for args, message in [
        (["--range", "49/100,51/100", "--samples", "1", "--exhibits", "none"],
         "trace: the algebra gives no scheme of four-point at any of the 1 tensions (at 1/2: "),
        (["--range", "1/4,1/8"], "--range expects two numbers LO,HI with LO < HI, got \"1/4,1/8\""),
        (["--range", "1/4,1/4"], "--range expects two numbers LO,HI with LO < HI"),
        (["--samples", "0", "--exhibits", "none"], "nothing to trace"),
        (["--symbolic", "--samples", "3"], "--symbolic gives the moments as functions of the tension"),
    ]:
        if os.path.exists(svg):
            os.remove(svg)
        code, out, err = run(["trace", "--scheme", "four-point", "--svg", svg] + args)
        check(code == 2 and out == "" and err.count("\n") == 1 and err.startswith("submoments: ") and message in err,
              f"trace {args}: exit {code}, stdout {out!r}, stderr {err!r}")
        check(not os.path.exists(svg), f"trace {args}: an SVG was written despite the error")
    code, out, err = run(["trace", "--range", "0,1"])
    check(code == 2 and "trace needs --scheme FAMILY" in err, f"trace without a family: {err!r}")
    code, out, err = run(["trace", "--help"])
    check(code == 0 and out.startswith("usage: submoments trace") and "19/40" in out, "trace --help")

    # --symbolic: the notes' four-point formula for the unit square, as text and as JSON.
    code, out, err = run(["trace", "--scheme", "four-point", "--symbolic", "-"], SQUARE)
    lines = dict(line.split(" = ", 1) for line in out.splitlines()[1:])
    check(code == 0 and lines.get("area(w)") == "(3 + 7 w + 11 w^2 + 16 w^3) / (3 - 9 w + 27 w^2 - 24 w^3 + 48 w^4)",
          f"trace --symbolic: {out!r} {err!r}")
    obj = one(["trace", "--scheme", "four-point", "--symbolic", "-"], SQUARE)

    def value(function, w):
        return (sum(F(c) * w**i for i, c in enumerate(function["numerator"]))
                / sum(F(c) * w**i for i, c in enumerate(function["denominator"])))
    for w in (F(1, 16), F(-1, 6), F(3, 7)):
        notes = (3 + 7 * w + 11 * w**2 + 16 * w**3) / (3 - 9 * w + 27 * w**2 - 24 * w**3 + 48 * w**4)
        check(value(obj["area"], w) == notes, f"trace --symbolic --json: area at {w}")
        check(value(obj["m10"], w) == notes / 2 and value(obj["m01"], w) == notes / 2,
              f"trace --symbolic --json: the square's first moments at {w}")

    # The picture: well-formed, the path thin and thick, each exhibit marked and drawn.
    path = os.path.join(WORK, "trace-four-point.svg")
    if os.path.exists(path):
        os.remove(path)
    code, out, err = run(["trace", "--scheme", "four-point", "--samples", "60", "--svg", path])
    check(code == 0 and out, f"trace --svg: exit {code}, {err!r}")
    root = ET.parse(path).getroot()  # well-formed XML
    check(root.tag == SVG_NS + "svg", f"trace --svg: root {root.tag}")
    classes = [e.get("class") or "" for e in root.iter()]
    check("trace-path" in classes and "trace-path valid" in classes, "trace --svg: the path, thin and thick")
    marks = sorted(F(e.get("data-tension")) for e in root.iter() if e.get("class") == "exhibit-mark")
    check(marks == FOUR_POINT_EXHIBITS, f"trace --svg: marks {marks}")
    groups = [e for e in root.iter(SVG_NS + "g") if e.get("class") == "exhibit"]
    check(sorted(F(g.get("data-tension")) for g in groups) == FOUR_POINT_EXHIBITS, "trace --svg: exhibit pictures")
    for g in groups:
        curves = [e for e in g.iter() if e.get("class") == "limit-curve"]
        check(len(curves) == 1 and len(points_of(curves[0])) >= 200, f"trace --svg: the curve of {g.get('data-tension')}")


def check_shape_and_extrusion():
    """--degree 3 adds OpenCV's nu and Hu's invariants; --extrude the prism, against the formulas."""
    # The unit square under the linear scheme (the polygon itself): m00 = 1, mu20 = mu02 = 1/12,
    # so nu20 = nu02 = 1/12, hu1 = 1/6, every odd moment 0.
    obj = one(["--exact", "--scheme", "linear", "--degree", "3"], SQUARE)
    check(F(obj["nu20"]) == F(1, 12) and F(obj["nu02"]) == F(1, 12) and F(obj["nu11"]) == 0,
          f"square nu: {obj}")
    check([F(h) for h in obj["hu"]] == [F(1, 6)] + [F(0)] * 6, f"square hu: {obj['hu']}")
    # Clockwise: the same positive descriptors, as OpenCV's contour moments.
    reverse = one(["--exact", "--scheme", "linear", "--degree", "3"], "0 1\n1 1\n1 0\n0 0\n")
    check(reverse["hu"] == obj["hu"] and reverse["nu20"] == obj["nu20"], f"clockwise square: {reverse}")

    # A 2 x 1 rectangle from z = 0 to 3, exactly: mass 6, center (1, 1/2, 3/2),
    # I_xx = m (1 + 9) / 12, I_yy = m (4 + 9) / 12, I_zz = m (4 + 1) / 12, no products.
    rect = "0 0\n2 0\n2 1\n0 1\n"
    obj = one(["--exact", "--scheme", "linear", "--extrude", "0,3"], rect)
    e = obj.get("extruded")
    check(isinstance(e, dict), f"--extrude: {obj}")
    if isinstance(e, dict):
        check(F(e["mass"]) == 6 and [F(c) for c in e["center"]] == [1, F(1, 2), F(3, 2)], f"--extrude: {e}")
        want = [[F(5), 0, 0], [0, F(13, 2), 0], [0, 0, F(5, 2)]]
        check([[F(v) for v in row] for row in e["inertia"]] == want, f"--extrude inertia: {e['inertia']}")
        check([F(v) for v in e["principal_moments"]] == [F(13, 2), F(5), F(5, 2)], f"--extrude principal: {e}")
    # Double agrees; every scheme and a run-time one give a prism; the text shows it.
    for args in (["--scheme", "cubic-bspline"], ["--scheme", "four-point", "--tension", "1/10"]):
        d = one(args + ["--extrude", "-1,1"], WHALE)
        x = one(args + ["--extrude", "-1,1", "--exact"], WHALE)
        check(abs(d["extruded"]["mass"] - float(F(x["extruded"]["mass"]))) <= 1e-14 * abs(d["extruded"]["mass"]),
              f"{args} --extrude: double {d['extruded']} against exact {x['extruded']}")
        check(F(x["extruded"]["mass"]) == 2 * abs(F(x["area"])), f"{args}: prism mass = 2 |area|")
    code, out, err = run(["--scheme", "chaikin", "--extrude", "0,1"], WHALE)
    check(code == 0 and "3d mass" in out and "inertia" in out and "principal" in out, f"--extrude text: {out}")
    # No area: no prism, and it says so.
    obj = one(["--scheme", "chaikin", "--extrude", "0,1"], "0 0\n1 0\n3 0\n")
    check(obj["extruded"] is None, f"flat curve --extrude: {obj}")
    for bad in ("1,1", "2,1", "1", "1,2,3", "a,b"):
        code, out, err = run(["--extrude", bad], WHALE)
        check(code == 2 and out == "" and "--extrude" in err and err.count("\n") == 1, f"--extrude {bad}: {code} {err!r}")


# ---------------------------------------------------------------------------
OUTER = "0 0\n4 0\n4 4\n0 4\n"  # [0, 4]^2, counter-clockwise
HOLE = "1 1\n1 2\n2 2\n2 1\n"   # [1, 2]^2, clockwise
ISLAND = "3 0\n4 0\n7/2 1\n"    # a triangle beside the whale, counter-clockwise


def rectangle_moments(x0, y0, x1, y1):
    """m_pq (p + q <= 3) of [x0, x1] x [y0, y1]: the integral of x^p over [x0, x1] times that of y^q."""
    def integral(a, b, k):
        return (F(b) ** (k + 1) - F(a) ** (k + 1)) / (k + 1)
    return {f"m{d - q}{q}": integral(x0, x1, d - q) * integral(y0, y1, q) for d in range(4) for q in range(d + 1)}


def central_from_raw(m):
    """mu_pq (2 <= p + q <= 3) from the raw moments, by the binomial theorem about the centroid."""
    cx, cy = m["m10"] / m["m00"], m["m01"] / m["m00"]
    mu = {}
    for d in (2, 3):
        for q in range(d + 1):
            p = d - q
            mu[f"mu{p}{q}"] = sum(math.comb(p, i) * math.comb(q, j) * (-cx) ** (p - i) * (-cy) ** (q - j)
                                  * m[f"m{i}{j}"] for i in range(p + 1) for j in range(q + 1))
    return (cx, cy), mu


def check_holes():
    """Several curves in one file, separated by "---": one region, each curve with its winding."""
    os.makedirs(WORK, exist_ok=True)

    def write(name, text):
        path = os.path.join(WORK, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    # The square [0, 4]^2 with the hole [1, 2]^2 under the linear scheme (the polygons
    # themselves): the rectangles' moments subtracted.
    both = write("square-with-hole.txt", "# outer\n" + OUTER + "---\n# hole\n" + HOLE)
    outer, hole = rectangle_moments(0, 0, 4, 4), rectangle_moments(1, 1, 2, 2)
    m = {k: outer[k] - hole[k] for k in outer}
    check(m["m00"] == 15, f"the test's own area {m['m00']}")
    (cx, cy), mu = central_from_raw(m)
    obj = one(["--exact", "--scheme", "linear", "--degree", "3", "--extrude", "0,2", both], "")
    check(obj["n"] == 8 and obj["curves"] == 2, f"square with hole: n {obj['n']}, curves {obj['curves']}")
    check(F(obj["area"]) == 15 and [F(c) for c in obj["centroid"]] == [cx, cy],
          f"square with hole: area {obj['area']}, centroid {obj['centroid']}, want 15, ({cx}, {cy})")
    for key, value in list(m.items()) + list(mu.items()):
        check(F(obj[key]) == value, f"square with hole: {key} {obj[key]} != {value}")
    check(F(obj["nu20"]) == mu["mu20"] / 15**2 and F(obj["nu11"]) == mu["mu11"] / 15**2
          and F(obj["hu"][0]) == (mu["mu20"] + mu["mu02"]) / 15**2, f"square with hole: nu, hu {obj}")
    # The prism over [0, 2]: I_xx = h mu02 + A h^3 / 12, the product -h mu11, I_zz = h (mu20 + mu02).
    e = obj.get("extruded") or {}
    h = 2
    inertia = [[h * mu["mu02"] + 15 * F(h**3, 12), -h * mu["mu11"], 0],
               [-h * mu["mu11"], h * mu["mu20"] + 15 * F(h**3, 12), 0],
               [0, 0, h * (mu["mu20"] + mu["mu02"])]]
    check(e and F(e["mass"]) == 30 and [F(c) for c in e["center"]] == [cx, cy, 1]
          and [[F(v) for v in row] for row in e["inertia"]] == inertia, f"square with hole, prism: {e}")
    # The example file is the same region; the table names the curves, a single curve's does not.
    example = one(["--exact", "--scheme", "linear", "--degree", "3", "--extrude", "0,2",
                   os.path.join(EXAMPLES, "square-with-hole.txt")], "")
    check(example == obj, f"square-with-hole.txt: {example} != {obj}")
    code, out, err = run(["--exact", "--scheme", "linear", both])
    check(code == 0 and out.startswith("linear: 8 control points in 2 curves, exact rational arithmetic\n"),
          f"table of two curves: {out!r}")
    code, out, err = run(["--scheme", "linear"], OUTER)
    check(code == 0 and out.startswith("linear: 4 control points, double precision\n"), f"table of one curve: {out!r}")

    # Every scheme, built in or solved at run time: the region's moments are the sum of the
    # curves' moments, each curve in a file of its own, as written (a clockwise hole, or two
    # counter-clockwise curves).
    pairs = [("square with hole", OUTER, HOLE), ("whale and island", WHALE, ISLAND)]
    schemes = [["--scheme", s, "--degree", "2" if s == "six-point" else "3"] for s in SCHEMES]
    schemes += [["--scheme", "four-point", "--tension", "1/10", "--degree", "3"],
                ["--mask", "1/4,3/4,3/4,1/4", "--degree", "3"]]
    for name, first, second in pairs:
        files = [write("first.txt", first), write("second.txt", second), write("both.txt", first + "---\n" + second)]
        for args in schemes:
            a, b, ab = (one(["--exact"] + args + [f], "") for f in files)
            raw, central = moment_keys(int(args[-1]))
            for key in raw:
                check(F(ab[key]) == F(a[key]) + F(b[key]),
                      f"{name}, {args}: {key} {ab[key]} != {a[key]} + {b[key]}")
            area = F(ab["m00"])
            check(ab["curves"] == 2 and ab["n"] == a["n"] + b["n"]
                  and [F(c) for c in ab["centroid"]] == [F(ab["m10"]) / area, F(ab["m01"]) / area],
                  f"{name}, {args}: {ab}")
            d = one(args + [files[2]], "")
            check(d["curves"] == 2 and abs(d["area"] - float(area)) <= 1e-13 * abs(float(area))
                  and all(abs(x - float(F(y))) <= 1e-13 * 4 for x, y in zip(d["centroid"], ab["centroid"])),
                  f"{name}, {args}: double {d['area']}, {d['centroid']} against exact {float(area)}")
    # Descriptors and a prism of several curves with a scheme solved at run time.
    obj = one(["--exact", "--mask", "1/4,3/4,3/4,1/4", "--degree", "3", "--extrude", "-1,1", both], "")
    area = F(obj["area"])
    check(F(obj["nu20"]) == F(obj["mu20"]) / area**2 and F(obj["extruded"]["mass"]) == 2 * area,
          f"--mask, two curves: nu20 {obj['nu20']}, mass {obj['extruded']}")

    # The picture: per panel one path with a subpath per curve, filled by the nonzero rule; the
    # hole runs the other way round on the screen too.
    path = os.path.join(WORK, "square-with-hole.svg")
    code, out, err = run(["--exact", "--svg", path, both])
    check(code == 0 and err == "", f"--svg, two curves: exit {code}, {err!r}")
    curves = [[(float(F(x)), float(F(y))) for x, y in (l.split() for l in c.splitlines())] for c in (OUTER, HOLE)]
    check_svg_file(path, SCHEMES, curves, run_json(["--exact", both]))
    root = ET.parse(path).getroot()
    title = next(e for e in root.iter() if e.get("class") == "title")
    check(title.text == "square-with-hole.txt: 8 control points in 2 curves, exact", f"title {title.text!r}")

    def signed_area(points):
        return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1])) / 2
    for e in root.iter(SVG_NS + "path"):
        if e.get("class") == "limit-curve":
            a, b = (signed_area(p) for p in subpaths_of(e))
            check(a * b < 0 and abs(b) < abs(a), f"limit curves: signed areas {a}, {b} on the screen")

    # A separator before the first point, two in a row, one after the last: exit 2, one line.
    svg = os.path.join(WORK, "holes-bad.svg")
    for stdin, message in [
        ("---\n" + OUTER, 'line 1: "---" before the first point (a separator goes between two curves)'),
        ("# c\n  ---  \n" + OUTER, 'line 2: "---" before the first point (a separator goes between two curves)'),
        ("---\n", 'line 1: "---" before the first point (a separator goes between two curves)'),
        (OUTER + "---\n\n# c\n\t---\n" + HOLE,
         'line 8: "---" with no point since the one on line 5 (a curve needs at least one point)'),
        (OUTER + "---\n# the end\n\n", 'line 5: "---" after the last point (a separator goes between two curves)'),
        (OUTER + "----\n" + HOLE, 'line 5: expected two numbers, got one: "----"'),
    ]:
        for args in ([], ["--svg", svg, "--scheme", "chaikin", "--json"]):
            if os.path.exists(svg):
                os.remove(svg)
            code, out, err = run(args, stdin)
            check(code == 2 and out == "" and err == f"submoments: {message}\n",
                  f"{stdin!r}: exit {code}, stdout {out!r}, stderr {err!r}, want {message!r}")
            check(not os.path.exists(svg), f"{stdin!r}: an SVG was written despite the error")
    bad = write("trailing-separator.txt", OUTER + "---\n")
    code, out, err = run([bad])
    check(code == 2 and err == f'submoments: {bad}, line 5: "---" after the last point '
                               '(a separator goes between two curves)\n', f"file message: {err!r}")

    # The trace follows one curve: several are refused, and its --help says so.
    for args in ([], ["--symbolic"]):
        code, out, err = run(["trace", "--scheme", "four-point"] + args + [both])
        check(code == 2 and out == "" and err == f"submoments: {both}, trace follows one curve, and the input "
                                                  'has 2 curves (separated by "---" lines)\n',
              f"trace {args} of two curves: exit {code}, {out!r}, {err!r}")
    code, out, err = run(["trace", "--help"])
    check(code == 0 and "of several (separated by --- lines) is refused" in " ".join(out.split()), "trace --help")
    code, out, err = run(["--help"])
    words = " ".join(out.split())
    check(code == 0 and "A line holding only --- ends one curve" in words and "hole" in words, "--help on curves")


# ---------------------------------------------------------------------------
def points_in(text):
    """The points of a point file, exactly (the command's output: "x y" per line)."""
    return [tuple(F(v) for v in line.split()) for line in text.splitlines() if line.strip()]


SIGNIFICANT = re.compile(r"-?(\d+)(?:\.(\d+))?(?:e[-+]\d+)?")


def check_edit():
    """submoments edit: the returned points, evaluated exactly by the command itself, have the
    kept moments of the curve before the drag."""
    os.makedirs(WORK, exist_ok=True)
    whale_file = os.path.join(EXAMPLES, "whale.txt")
    star_file = os.path.join(EXAMPLES, "star.txt")
    star = open(star_file).read()
    everything = ["area", "centroid", "second-moments"]
    cases = [  # curve, its file and text, the drags (K, X, Y), --keep (None: the default, everything)
        ("whale", whale_file, WHALE, [(3, "0.6", "0.5")], None),
        ("star", star_file, star, [(0, "0", "1.3")], None),
        ("star", star_file, star, [(0, "0", "1.2"), (4, "-0.7", "-0.9")], None),
        ("whale", whale_file, WHALE, [(2, "2.2", "1.1")], "area,centroid"),
        ("star", star_file, star, [(5, "0.1", "-0.6")], "second-moments"),
    ]
    for name, path, text, drags, keep in cases:
        kept = keep.split(",") if keep else everything
        for scheme in ("cubic-bspline", "four-point"):
            args = ["edit", "--scheme", scheme] + [a for k, x, y in drags for a in ("--drag", f"{k}:{x},{y}")]
            args += ["--keep", keep] if keep else []
            label = f"{name}: {' '.join(args)}"
            code, out, err = run(args + [path])
            check(code == 0 and err == "", f"{label}: exit {code}, stderr {err!r}")
            if code != 0:
                continue
            before = [(F(x), F(y)) for x, y in (l.split() for l in text.splitlines() if l and l[0] != "#")]
            after = points_in(out)
            check(len(after) == len(before), f"{label}: {len(after)} points, want {len(before)}")
            # Two numbers per line, at most 17 significant digits each: a double, in full.
            for line in out.splitlines():
                fields = line.split()
                digits = [SIGNIFICANT.fullmatch(v) for v in fields]
                check(len(fields) == 2 and all(d and len((d[1] + (d[2] or "")).strip("0")) <= 17 for d in digits),
                      f"{label}: line {line!r}")
            for k, x, y in drags:
                check(after[k] == (F(x), F(y)), f"{label}: point {k} at {after[k]}, want ({x}, {y})")
            dragged = {k for k, _, _ in drags}
            free = [i for i in range(len(before)) if i not in dragged]
            moved = max(max(abs(after[i][0] - before[i][0]), abs(after[i][1] - before[i][1])) for i in free)
            check(moved > F(1, 1000), f"{label}: the free points did not move ({float(moved)})")

            # The exact moments of the returned points, against those of the curve before: the
            # area relative to itself, the centroid to the curve's size sqrt|area|, the central
            # second moments to area^2 (preserve_moments' promise).
            want = one(["--exact", "--scheme", scheme], text)
            got = one(["--exact", "--scheme", scheme], out)
            area = F(want["area"])
            size = math.sqrt(abs(float(area)))

            def close(what, a, b, scale):
                check(abs(float(a - b)) <= 1e-12 * scale, f"{label}: {what} {float(a)!r}, want {float(b)!r}")
            if "area" in kept:
                close("area", F(got["area"]), area, abs(float(area)))
            if "centroid" in kept:
                for i in range(2):
                    close("centroid", F(got["centroid"][i]), F(want["centroid"][i]), size)
            if "second-moments" in kept:
                for key in ("mu20", "mu11", "mu02"):
                    close(key, F(got[key]), F(want[key]), float(area) ** 2)
            else:  # what is not kept changes
                check(abs(float(F(got["mu20"]) - F(want["mu20"]))) > 1e-6, f"{label}: mu20 kept, unasked")
            if "area" not in kept:
                check(abs(float(F(got["area"]) - area)) > 1e-6, f"{label}: the area kept, unasked")

            # The JSON form: the same points, the drags, the quantities before and after.
            code, js, err = run(args + ["--json", path])
            check(code == 0 and err == "" and js.count("\n") == 1, f"{label} --json: exit {code}, {err!r}")
            obj = json.loads(js)
            check(list(obj) == ["scheme", "keep", "status", "n", "drags", "points", "before", "dragged", "after"],
                  f"{label} --json: keys {list(obj)}")
            check(obj["scheme"] == scheme and obj["keep"] == kept and obj["status"] == "ok"
                  and obj["n"] == len(before), f"{label} --json: header {obj}")
            check([tuple(p) for p in obj["points"]] == [tuple(float(v) for v in p) for p in after],
                  f"{label} --json: the points differ from the text form")
            check([d["index"] for d in obj["drags"]] == [k for k, _, _ in drags]
                  and all(d["to"] == [float(x), float(y)] and d["from"] == [float(c) for c in before[k]]
                          for d, (k, x, y) in zip(obj["drags"], drags)), f"{label} --json: drags {obj['drags']}")
            b, a = obj["before"], obj["after"]
            check(list(b) == ["area", "centroid", "mu20", "mu11", "mu02", "principal_angle"], f"{label}: {b}")
            check(abs(b["area"] - float(area)) <= 1e-12 * abs(float(area))
                  and abs(b["mu20"] - float(F(want["mu20"]))) <= 1e-12 * float(area) ** 2, f"{label}: before {b}")
            check(abs(a["area"] - float(F(got["area"]))) <= 1e-12 * abs(float(area)), f"{label}: after {a}")
            if "area" in kept:
                check(abs(a["area"] - b["area"]) <= 1e-12 * abs(b["area"]), f"{label}: after {a}, before {b}")
            if "centroid" in kept:
                check(all(abs(a["centroid"][i] - b["centroid"][i]) <= 1e-12 * size for i in range(2)),
                      f"{label}: centroid after {a['centroid']}, before {b['centroid']}")
            if "second-moments" in kept and name == "whale":  # the star's axes are any (mu20 = mu02)
                check(abs(a["principal_angle"] - b["principal_angle"]) <= 1e-9, f"{label}: axes {a}, {b}")
            check(obj["dragged"] is not None and obj["dragged"]["area"] != b["area"],
                  f"{label}: dragged {obj['dragged']}")

    # The whale is the default curve; the output is a point file for the command itself.
    code, default, err = run(["edit", "--drag", "3:0.6,0.5"])
    code2, from_file, err2 = run(["edit", "--drag", "3:0.6,0.5", whale_file])
    check(code == 0 and code2 == 0 and default == from_file, f"edit without a file: {default!r} vs {from_file!r}")
    code, zeros, err = run(["edit", "--drag", "003:0.6,0.5"])
    check(code == 0 and zeros == default, f"--drag 003: exit {code}, {err!r}")
    code, out, err = run(["--scheme", "cubic-bspline"], default)
    check(code == 0 and err == "" and out.startswith("cubic-bspline: 5 control points"), f"piped: {out!r} {err!r}")

    # The picture: well-formed, both curves and polygons, the drag, the centroids, both axes.
    svg = os.path.join(WORK, "edit-whale.svg")
    for keep in (None, "area,centroid"):
        if os.path.exists(svg):
            os.remove(svg)
        args = ["edit", "--drag", "3:0.6,0.5", "--svg", svg] + (["--keep", keep] if keep else [])
        code, out, err = run(args)
        check(code == 0 and err == "" and (keep or out == default), f"{args}: exit {code}, {err!r}")
        root = ET.parse(svg).getroot()  # well-formed XML
        check(root.tag == SVG_NS + "svg", f"edit --svg: root {root.tag}")
        by_class = {}
        for e in root.iter():
            by_class.setdefault(e.get("class") or "", []).append(e)
        curves = by_class.get("limit-curve before", []) + by_class.get("limit-curve after", [])
        check(len(curves) == 2 and len(by_class.get("limit-curve after", [])) == 1
              and all(len(points_of(c)) >= 200 for c in curves), f"edit --svg {keep}: two limit curves")
        check(all(len(by_class.get(f"control-polygon {w}", [])) == 1
                  and len(points_of(by_class[f"control-polygon {w}"][0])) == 5 for w in ("before", "after")),
              f"edit --svg {keep}: two control polygons")
        check(len(by_class.get("drag-arrow", [])) == 1 and len(by_class.get("dragged-point", [])) == 1
              and by_class["dragged-point"][0].get("data-index") == "3", f"edit --svg {keep}: the drag")
        check(len(by_class.get("centroid before", [])) == 1 and len(by_class.get("centroid after", [])) == 1,
              f"edit --svg {keep}: centroids")
        drawn_axes = [e for c, es in by_class.items() if c.startswith("principal-axis") for e in es]
        check(len(drawn_axes) == 4, f"edit --svg {keep}: {len(drawn_axes)} principal axes, want 4")
        # The polygon after is the output, at the screen map of the polygon before.
        (x0, y0), (x1, y1) = points_of(by_class["control-polygon before"][0])[:2]
        (u0, v0), (u1, v1) = [(float(F(x)), float(F(y))) for x, y in (l.split() for l in WHALE.splitlines()[:2])]
        scale = math.hypot(x1 - x0, y1 - y0) / math.hypot(u1 - u0, v1 - v0)
        for (sx, sy), (wx, wy) in zip(points_of(by_class["control-polygon after"][0]), points_in(out)):
            check(abs(sx - (x0 + (float(wx) - u0) * scale)) < 0.02 and abs(sy - (y0 - (float(wy) - v0) * scale)) < 0.02,
                  f"edit --svg {keep}: point ({float(wx)}, {float(wy)}) drawn at ({sx}, {sy})")
        captions = " ".join(t.text or "" for t in by_class.get("caption", []))
        check(all(w in captions for w in ("area", "centroid", "before", "after")), f"edit --svg: caption {captions!r}")

    # Errors: exit 2, one line on standard error, nothing on standard output, no picture.
    for args, stdin, message in [
        (["--drag", "5:1,1"], None, '--drag "5:1,1": there is no point 5; the 5 points are numbered 0 to 4'),
        (["--drag", "x:1,1"], None, 'the point number "x" is not a whole number'),
        (["--drag", "-1:1,1"], None, 'the point number "-1" is not a whole number'),
        (["--drag", ":1,1"], None, 'the point number "" is not a whole number'),
        (["--drag", "1:1"], None, '--drag expects K:X,Y (K the number of a control point, counted from 0), got "1:1"'),
        (["--drag", "1:1,2,3"], None, "--drag expects K:X,Y"),
        (["--drag", "1"], None, "--drag expects K:X,Y"),
        (["--drag", "1:a,2"], None, '--drag: "a" is not a number'),
        (["--drag", "1:1,2/0"], None, '--drag: "2/0" divides by zero'),
        (["--drag", "1:1e400,0"], None, "a coordinate is too large for double precision"),
        (["--drag"], None, "--drag needs a value"),
        (["--drag", "1:1,2", "--drag", "1:2,3"], None, "point 1 is dragged twice"),
        (["--drag", "1:1,2", "--keep", "area,shape"], None,
         '--keep: unknown "shape"; the words are area, centroid, second-moments'),
        (["--drag", "1:1,2", "--keep", "area,,centroid"], None, "--keep expects words separated by commas"),
        (["--drag", "1:1,2", "--scheme", "all"], None, 'edit: unknown scheme "all"; the schemes are linear,'),
        (["--drag", "1:1,2", "--frobnicate"], None, 'unknown option "--frobnicate" for edit'),
        ([], None, "edit needs at least one --drag K:X,Y"),
        (["--drag", "0:0,0", "--drag", "1:1,0", "--drag", "2:1,1", "--drag", "3:0,1", "-"], SQUARE,
         "edit: every control point is dragged (4 of 4): none is left free"),
        (["--drag", "0:0.1,0", "-"], "0 0\n1 0\n1 1\n",  # 4 free coordinates for 6 moments
         "edit: the free control points cannot restore the kept moments under cubic-bspline"),
        (["--drag", "3:100,100"], None, "edit: the kept moments could not be restored under cubic-bspline"),
        (["--drag", "0:1,1", "-"], "0 0\n1 0\n3 0\n", "edit: the curve encloses zero area under cubic-bspline"),
        (["--drag", "0:1,1", "-"], "0 0\n1 0\n1 1\n---\n5 5\n6 5\n6 6\n",
         'edit moves the points of one curve, and the input has 2 curves (separated by "---" lines)'),
        (["--drag", "1:1,1", ""], None, "an empty FILE argument: give a point file, or - for standard input"),
        (["--drag", "0:1,1", "-"], "0 0\n1 x\n", 'line 2: expected two numbers, got "1 x"'),
        (["--drag", "1:1,2", "--svg", os.path.join(WORK, "no-such-dir", "x.svg")], None, 'cannot write "'),
    ]:
        if os.path.exists(svg):
            os.remove(svg)
        full = ["edit"] + (args if "--svg" in args else ["--svg", svg] + args)
        code, out, err = run(full, stdin or "")
        check(code == 2 and out == "" and err.count("\n") == 1 and err.startswith("submoments: ") and message in err,
              f"{full}: exit {code}, stdout {out!r}, stderr {err!r}, want {message!r}")
        check(not os.path.exists(svg), f"{full}: an SVG was written despite the error")

    code, out, err = run(["edit", "--help"])
    check(code == 0 and out.startswith("usage: submoments edit") and "cubic-bspline" in out
          and "of several (separated by --- lines) is refused" in " ".join(out.split()), "edit --help")
    code, out, err = run(["--help"])
    check(code == 0 and "submoments edit --drag K:X,Y" in out, "submoments --help does not name edit")


CHECKS = {"paper_values": check_paper_values, "json": check_json,
          "exact_and_double": check_exact_and_double, "bad_input": check_bad_input, "svg": check_svg,
          "overflow": check_overflow, "run_time": check_run_time, "trace": check_trace,
          "shape_and_extrusion": check_shape_and_extrusion, "holes": check_holes,
          "edit": check_edit}

if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[1] not in CHECKS:
        sys.exit(__doc__)
    _, check_name, COMMAND, EXAMPLES, WORK = sys.argv
    CHECKS[check_name]()
    print(f"{check_name}: {len(failures)} failure(s)")
    sys.exit(1 if failures else 0)
