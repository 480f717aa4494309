#!/usr/bin/env python3
"""Loads a BVH file with Assimp's command-line tool and fails on any problem.

    assimp_load.py ASSIMP FILE.bvh

`assimp info FILE.bvh` (Assimp's default post-processing, what a user sees)
must exit 0 and print no line containing "warn" or "error" (any case).
Assimp's BVH importer reports every problem of a file as an error that stops
the import: it then prints "ERROR: Failed to load file: FILE:LINE - ..." and
exits with status 3. For a good file it prints progress, statistics and the
node hierarchy only.

Not checked: the log that `-l` adds. For every BVH file, the hand-written
examples/skeletons/humanoid.bvh included, it has post-processing remarks
about the mesh Assimp builds to draw the skeleton ("Error, T0: Failed to
compute tangents; need UV data", "Warn, T0: ... vcache optimization",
"degenerated primitives" for zero-length bones) and about the motion
("Simplified dummy tracks with just one key" for a joint that never moves):
none is about the file.
"""
import re
import subprocess
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: assimp_load.py ASSIMP FILE.bvh")
    assimp, path = sys.argv[1:]
    p = subprocess.run([assimp, "info", path], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    lines = p.stdout.decode("utf-8", "replace").splitlines()
    problems = []
    if p.returncode != 0:
        problems.append(f"'assimp info' exited with status {p.returncode}")
    problems += [line for line in lines if re.search("warn|error", line, re.I)]
    if problems:
        for problem in problems:
            print(f"assimp_load.py: {path}: {problem}", file=sys.stderr)
        sys.exit(1)
    stats = [" ".join(line.split()) for line in lines
             if re.match(r"^(Nodes|Animations|Animation Channels):", line)]
    print(f"{path}: " + ", ".join(stats))


if __name__ == "__main__":
    main()
