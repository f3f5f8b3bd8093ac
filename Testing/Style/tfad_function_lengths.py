#!/usr/bin/env python3
"""Functions fit on a screen: none in the libraries or the command line runs over 80 lines.

Lengths come from Universal Ctags (first to last line of each function). The functions that were
longer when the rule came in are listed in long-functions.txt with their length then: each may
shrink but not grow, and leaves the list once it fits (the check says so), so the list only
shortens. Tests are exempt. Usage: tfad_function_lengths.py SOURCE_DIR, or --self-test.
"""
import os
import subprocess
import sys

LIMIT = 80
ROOTS = ("Modules", "Applications")


def function_lengths(source_dir):
    """{(path, name): lines} of every C++ function outside tests, from ctags."""
    output = subprocess.run(
        ["ctags", "--languages=C++", "--kinds-C++=f", "--fields=+ne", "--output-format=u-ctags", "-o", "-", "-R"]
        + [os.path.join(source_dir, root) for root in ROOTS],
        check=True, capture_output=True, text=True).stdout
    lengths = {}
    for line in output.splitlines():
        fields = line.split("\t")
        if len(fields) < 4 or fields[0].startswith("!_"):
            continue
        extra = dict(f.split(":", 1) for f in fields[3:] if ":" in f)
        if "line" not in extra or "end" not in extra:
            continue
        path = os.path.relpath(fields[1], source_dir)
        if "/test/" in path:
            continue
        key = (path, fields[0])
        lengths[key] = max(lengths.get(key, 0), int(extra["end"]) - int(extra["line"]) + 1)
    return lengths


def read_allowed(path):
    """{(path, name): lines} of the listed long functions."""
    allowed = {}
    with open(path, encoding="utf-8") as listing:
        for line in listing:
            line = line.split("#", 1)[0].strip()
            if line:
                lines, file, name = line.split()
                allowed[(file, name)] = int(lines)
    return allowed


def problems(lengths, allowed):
    found = []
    for key, lines in sorted(lengths.items()):
        ceiling = allowed.get(key)
        if ceiling is None and lines > LIMIT:
            found.append(f"{key[0]}: {key[1]} has {lines} lines (at most {LIMIT}): split it along its stages")
        elif ceiling is not None and lines > ceiling:
            found.append(f"{key[0]}: {key[1]} grew to {lines} lines (listed at {ceiling}): split it, do not grow it")
        elif ceiling is not None and lines <= LIMIT:
            found.append(f"{key[0]}: {key[1]} now fits ({lines} lines): remove it from long-functions.txt")
    for key in sorted(set(allowed) - set(lengths)):
        found.append(f"{key[0]}: {key[1]} is listed in long-functions.txt but no longer exists: remove it")
    return found


def self_test():
    lengths = {("a.cxx", "Short"): 10, ("a.cxx", "Long"): 81, ("b.cxx", "Listed"): 120, ("b.cxx", "Fits"): 70,
               ("b.cxx", "Grew"): 101}
    allowed = {("b.cxx", "Listed"): 120, ("b.cxx", "Fits"): 90, ("b.cxx", "Grew"): 100, ("c.cxx", "Gone"): 95}
    found = problems(lengths, allowed)
    expected = ["a.cxx: Long has 81 lines (at most 80): split it along its stages",
                "b.cxx: Fits now fits (70 lines): remove it from long-functions.txt",
                "b.cxx: Grew grew to 101 lines (listed at 100): split it, do not grow it",
                "c.cxx: Gone is listed in long-functions.txt but no longer exists: remove it"]
    if found != expected:
        print("self-test failed:\n" + "\n".join(found))
        return 1
    print("self-test: each kind of breach found")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    source_dir = sys.argv[1]
    found = problems(function_lengths(source_dir), read_allowed(os.path.join(os.path.dirname(__file__), "long-functions.txt")))
    for problem in found:
        print(problem)
    print(f"{len(found)} problems" if found else f"every function fits in {LIMIT} lines, or shrinks from its listed length")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
