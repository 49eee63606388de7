#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs `submoments surface` on the meshes of tests/surfaces/data and checks what it prints.

    check_surface_command.py CHECK PROGRAM DATA_FOLDER WORK_FOLDER
"""

import json
import os
import subprocess
import sys
from fractions import Fraction


def run(program, *args, stdin=None):
    r = subprocess.run([program, "surface", *args], input=stdin, capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def close(a, b, tolerance=1e-14):
    return abs(a - b) <= tolerance * max(1.0, abs(b))


def check(condition, what):
    if not condition:
        print("FAILED: " + what)
        sys.exit(1)


def main():
    name, program, data, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    cubes = os.path.join(data, "four_cubes.obj")
    torus = os.path.join(data, "torus.obj")
    if name == "values":
        code, out, err = run(program, "--scheme", "doo-sabin", "--json", cubes)
        check(code == 0 and err == "", "exit 0, nothing on standard error: " + err)
        r = json.loads(out)
        # the paper's (10357799098161 + 2535566756 sqrt(5)) / 3238292736000
        paper = (10357799098161 + 2535566756 * 5 ** 0.5) / 3238292736000
        check(close(r["volume"], paper), f"the paper's volume: {r['volume']} against {paper}")
        for c in r["centroid"]:
            check(close(c, 0.7385187206241862, 1e-13), f"the centroid on the diagonal: {r['centroid']}")
        code, out, _ = run(program, "--scheme", "doo-sabin", cubes)
        check(code == 0 and "volume             3.20028781912720" in out, "the table: " + out)
    elif name == "json":
        code, out, _ = run(program, "--scheme", "catmull-clark", "--json", "--density", "2.5", torus)
        check(code == 0, "exit 0")
        r = json.loads(out)
        for key in ("scheme", "vertices", "faces", "exact", "density", "volume", "mass", "centroid", "inertia",
                    "principal_moments", "principal_axes"):
            check(key in r, "key " + key)
        check(r["vertices"] == 24 and r["faces"] == 24 and r["exact"] is False, "the counts")
        check(close(r["mass"], 2.5 * r["volume"]), "mass = density x volume")
        check(len(r["inertia"]) == 3 and all(len(row) == 3 for row in r["inertia"]), "a 3 x 3 inertia")
        check(r["principal_moments"][0] >= r["principal_moments"][1] >= r["principal_moments"][2], "largest first")
        for c in r["centroid"]:
            check(abs(c) < 1e-14, "the symmetric torus's centroid at the origin")
    elif name == "exact":
        code, out, _ = run(program, "--scheme", "catmull-clark", "--exact", "--json", torus)
        check(code == 0, "exit 0")
        r = json.loads(out)
        check(r["exact"] is True and isinstance(r["volume"], str), "exact values as strings")
        volume = Fraction(r["volume"])
        code, out, _ = run(program, "--scheme", "catmull-clark", "--json", torus)
        check(close(float(volume), json.loads(out)["volume"]), "the exact volume and the double one agree")
        check(r["centroid"] == ["0", "0", "0"], "the exact centroid: " + str(r["centroid"]))
        code, out, err = run(program, "--scheme", "loop", "--exact", "-",
                             stdin="v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n")
        r = json.loads(subprocess.run([program, "surface", "--scheme", "loop", "--exact", "--json", "-"], capture_output=True,
                                      text=True, input="v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n").stdout)
        check(code == 0 and r["centroid"] == ["1/4", "1/4", "1/4"] and r["inertia"] is None and "second moments" in r["not_exact"],
              "a tetrahedron under Loop exactly: the volume and the centroid, no inertia: " + str(r))
        code, out, err = run(program, "--scheme", "loop", "--exact", "-",
                             stdin="v 0 0 1\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 1 1 -1\nv -1 1 -1\nv -1 -1 -1\n"
                                   "v 1 -1 -1\nv 0 0 -2\n" + "".join(
                                       "f %d %d %d\n" % t for t in [(1, 2, 3), (1, 3, 4), (1, 4, 5), (1, 5, 2)]))
        check(code == 2, "a bad exact mesh: exit 2")
    elif name == "bad_input":
        cases = [
            (["--scheme", "nope", cubes], "unknown scheme"),
            (["--scheme", "loop", cubes], "Loop takes triangles only"),
            (["--density", "x", cubes], "--density"),
            ([os.path.join(data, "missing.obj")], "cannot read"),
            ([], "no mesh file given"),
        ]
        for args, expected in cases:
            code, out, err = run(program, *args)
            check(code == 2 and out == "" and expected in err and err.count("\n") == 1,
                  f"{args}: exit 2, one line with {expected!r}: {code} {err!r}")
        bad = os.path.join(work, "bad.obj")
        with open(bad, "w") as f:
            f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 x\n")
        code, out, err = run(program, bad)
        check(code == 2 and out == "" and err == "submoments: " + bad + ", line 5: corner \"x\" does not start with a vertex number\n",
              "the line of a bad face: " + err)
        with open(bad, "w") as f:
            f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
        code, out, err = run(program, bad)
        check(code == 2 and "edge (1, 2) is on the boundary: it belongs to face 1 (line 4) only" in err,
              "a mesh the library refuses, in the file's numbering: " + err)
    elif name == "svg":
        picture = os.path.join(work, "four_cubes.svg")
        code, out, _ = run(program, "--scheme", "doo-sabin", "--svg", picture, cubes)
        check(code == 0 and out != "", "exit 0 and the table")
        with open(picture) as f:
            svg = f.read()
        check(svg.startswith("<svg") and svg.count("<polygon") > 500 and "<circle" in svg and svg.count("<line") == 3,
              "the picture: shaded faces, the centroid, three axes")
    else:
        print("unknown check " + name)
        sys.exit(2)
    print("ok")


if __name__ == "__main__":
    main()
