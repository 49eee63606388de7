#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs the code blocks of README.md and docs/*.md, so that a changed API breaks a test, not
the reader.

    check_doc_blocks.py cpp --cxx g++ --source DIR [--compiled LIB] [--generator EXE] FILE...
    check_doc_blocks.py console --source DIR --path BINDIR FILE...
    check_doc_blocks.py python --python EXE --source DIR FILE...

cpp: every ```cpp block is compiled on its own (C++17, the library's include folder): with a
main() it is linked and run, and must exit 0; when a ```text block follows it (blank lines
between at most), that is its standard output, compared exactly. A block preceded by the line
`<!-- compile with: submoments-generate ARGS -->` gets the headers the generator writes for
ARGS on its include path. GMP, Eigen, Box2D and Chipmunk are added when the block includes
them. With --compiled, blocks are built in the compiled mode against that library (fast).

console: in every ```console block, each line "$ COMMAND" is run by the shell in DIR (the
source tree) with BINDIR first on PATH, and the lines up to the next "$ " are its standard
output, compared exactly (trailing blanks ignored). Commands may pipe and redirect. Floating-
point output can differ in its last digits between instruction sets (README, Accuracy): after
a deliberate change, --update writes the outputs of this machine into the files instead.

python: every ```python block is run by EXE in DIR and must exit 0.

Nothing is printed for a block that passes; a failing block prints its file, its line and
what differed, and the exit status is 1.
"""

import argparse
import os
import re
import shlex
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```(\w*)\s*$")
GENERATE = re.compile(r"^<!-- compile with: submoments-generate (.*) -->\s*$")


class Block:
    def __init__(self, path, line, language, text, directive):
        self.path, self.line, self.language, self.text, self.directive = path, line, language, text, directive
        self.output = None  # a ```text block right after it


def blocks_of(path):
    """The fenced blocks of a Markdown file, each with the generator directive just before it."""
    lines = open(path, encoding="utf-8").read().split("\n")
    found, i, directive = [], 0, None
    while i < len(lines):
        g = GENERATE.match(lines[i])
        m = FENCE.match(lines[i])
        if g:
            directive = g.group(1)
        elif m and m.group(1):
            start, language, body = i + 1, m.group(1), []
            i += 1
            while i < len(lines) and not lines[i].startswith("```"):
                body.append(lines[i])
                i += 1
            block = Block(path, start, language, "\n".join(body) + "\n", directive)
            block.end = i  # the closing fence
            found.append(block)
            directive = None
        elif lines[i].strip():
            directive = None
        i += 1
    return found


def attach_outputs(path, blocks):
    """A ```text block that follows a ```cpp block with only blank lines between is its output."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out = []
    for b in blocks:
        if out and b.language == "text" and out[-1].language == "cpp" and out[-1].output is None:
            between = lines[out[-1].end + 1:b.line - 1]
            if all(not l.strip() for l in between):
                out[-1].output = b.text
                continue
        out.append(b)
    return out


def fail(block, what):
    print(f"{block.path}:{block.line}: {block.language} block: {what}")
    return False


def cpp_flags(text, args):
    flags = []
    libs = []
    if re.search(r"rational\.hpp|custom\.hpp|masks\.hpp|tension_function\.hpp|gmpxx", text):
        libs += ["-lgmpxx", "-lgmp"]
    if "eigen.hpp" in text or "Eigen/" in text:
        flags += ["-I" + args.eigen]
    if "box2d" in text:
        libs += ["-lbox2d"]
    if "chipmunk" in text:
        libs += ["-lchipmunk"]
    return flags, libs


def run_cpp(block, args, work):
    src = os.path.join(work, "block.cpp")
    with open(src, "w", encoding="utf-8") as f:
        f.write(block.text)
    includes = ["-I" + os.path.join(args.source, "include")]
    if block.directive:
        if not args.generator:
            return fail(block, "needs the generator (--generator) for: " + block.directive)
        out = os.path.join(work, "generated")
        cmd = [args.generator] + shlex.split(block.directive) + ["--out", out]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            return fail(block, f"submoments-generate {block.directive} failed:\n{r.stderr}")
        includes.append("-I" + out)
    flags, libs = cpp_flags(block.text, args)
    mode = []
    if args.compiled:
        mode = ["-DSUBMOMENTS_COMPILED"]
        libs = [args.compiled] + libs
    has_main = re.search(r"\bint\s+main\s*\(", block.text) is not None
    exe = os.path.join(work, "block")
    common = [args.cxx, "-std=c++17", "-O1", "-Wall", "-Wextra", "-Werror"] + includes + flags + mode
    if has_main:
        cmd = common + [src, "-o", exe] + libs + ["-lpthread"]
    else:
        cmd = common + ["-fsyntax-only", src]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return fail(block, "does not compile:\n" + r.stderr[:4000])
    if not has_main:
        return True
    r = subprocess.run([exe], capture_output=True, text=True, cwd=args.source, timeout=120)
    if r.returncode != 0:
        return fail(block, f"exits with {r.returncode}:\n{r.stdout}{r.stderr}")
    if block.output is not None and r.stdout.rstrip() != block.output.rstrip():
        return fail(block, "prints\n" + r.stdout + "instead of\n" + block.output)
    return True


def run_console(block, args, updates):
    commands, current = [], None
    for line in block.text.split("\n"):
        if line.startswith("$ "):
            current = [line[2:], []]
            commands.append(current)
        elif current is not None:
            current[1].append(line)
        elif line.strip():
            return fail(block, "text before the first command: " + line)
    env = dict(os.environ)
    env["PATH"] = args.path + os.pathsep + env.get("PATH", "")
    ok = True
    refreshed = []
    for command, expected in commands:
        r = subprocess.run(["bash", "-o", "pipefail", "-c", command], capture_output=True, text=True,
                           cwd=args.source, env=env, timeout=600)
        want = "\n".join(l.rstrip() for l in expected).rstrip()
        got = "\n".join(l.rstrip() for l in r.stdout.split("\n")).rstrip()
        refreshed += ["$ " + command] + (got.split("\n") if got else []) + ([""] if expected and not expected[-1].strip() else [])
        if r.returncode != 0:
            ok = fail(block, f"$ {command}\nexits with {r.returncode}: {r.stderr.strip()}")
        elif got != want and not args.update:
            ok = fail(block, f"$ {command}\nprints\n{got}\ninstead of\n{want}")
    if args.update and ok:
        updates.append((block, "\n".join(refreshed).rstrip("\n") + "\n"))
    return ok


def run_python(block, args):
    r = subprocess.run([args.python, "-c", block.text], capture_output=True, text=True, cwd=args.source,
                       timeout=600)
    if r.returncode != 0:
        return fail(block, f"exits with {r.returncode}:\n{r.stdout}{r.stderr}")
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("kind", choices=["cpp", "console", "python"])
    parser.add_argument("files", nargs="+")
    parser.add_argument("--source", required=True)
    parser.add_argument("--cxx", default="c++")
    parser.add_argument("--compiled")
    parser.add_argument("--generator")
    parser.add_argument("--eigen", default="/usr/include/eigen3")
    parser.add_argument("--path", default="")
    parser.add_argument("--python", default=sys.executable)
    parser.add_argument("--update", action="store_true", help="console: write this machine's outputs into the files")
    args = parser.parse_args()
    ok, count = True, 0
    updates = []
    with tempfile.TemporaryDirectory() as work:
        for path in args.files:
            for block in attach_outputs(path, blocks_of(path)):
                if block.language != args.kind:
                    continue
                count += 1
                if args.kind == "cpp":
                    ok = run_cpp(block, args, work) and ok
                elif args.kind == "console":
                    ok = run_console(block, args, updates) and ok
                else:
                    ok = run_python(block, args) and ok
    for path in sorted({b.path for b, _ in updates}):
        lines = open(path, encoding="utf-8").read().split("\n")
        for block, text in sorted((u for u in updates if u[0].path == path), key=lambda u: -u[0].line):
            lines[block.line:block.end] = text.rstrip("\n").split("\n")
        open(path, "w", encoding="utf-8").write("\n".join(lines))
    print(f"{count} {args.kind} blocks, {'all pass' if ok else 'some fail'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
