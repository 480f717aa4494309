#!/usr/bin/env python3
"""Compares two joint-position tables (CSV `frame,joint,x,y,z`).

    compare_positions.py EXPECTED.csv ACTUAL.csv HEIGHT [--tolerance R]

Joins the rows on (frame, joint): every (frame, joint) must be in both files,
once. Fails if any distance between the two positions exceeds R x HEIGHT
(R = 1e-4 unless given). Prints the max and mean distance, both also relative
to HEIGHT, and the (frame, joint) of the largest. Lines starting with '#' are
comments. Exit status 0 when within tolerance, 1 otherwise or on bad input.
"""
import csv
import math
import sys


def read(path):
    rows = {}
    with open(path, newline="") as f:
        lines = (line for line in f if not line.startswith("#"))
        reader = csv.reader(lines)
        header = next(reader, None)
        if header != ["frame", "joint", "x", "y", "z"]:
            raise ValueError(f"{path}: the header is {header}, not frame,joint,x,y,z")
        for n, row in enumerate(reader, start=2):
            if len(row) != 5:
                raise ValueError(f"{path}: row {n} has {len(row)} fields, not 5")
            key = (int(row[0]), row[1])
            if key in rows:
                raise ValueError(f"{path}: frame {key[0]} joint {key[1]} twice")
            rows[key] = tuple(float(v) for v in row[2:])
    return rows


def main():
    args = sys.argv[1:]
    tolerance = 1e-4
    if "--tolerance" in args:
        i = args.index("--tolerance")
        tolerance = float(args[i + 1])
        del args[i:i + 2]
    if len(args) != 3:
        sys.exit("usage: compare_positions.py EXPECTED.csv ACTUAL.csv HEIGHT [--tolerance R]")
    expected_path, actual_path, height = args[0], args[1], float(args[2])
    if not height > 0:
        sys.exit(f"compare_positions.py: error: the height must be positive, not {height}")
    try:
        expected, actual = read(expected_path), read(actual_path)
    except (OSError, ValueError) as e:
        sys.exit(f"compare_positions.py: error: {e}")

    missing = sorted(expected.keys() - actual.keys())
    extra = sorted(actual.keys() - expected.keys())
    for what, keys, path in (("missing from", missing, actual_path), ("only in", extra, actual_path)):
        for frame, joint in keys[:10]:
            print(f"compare_positions.py: frame {frame} joint {joint} {what} {path}", file=sys.stderr)
        if len(keys) > 10:
            print(f"compare_positions.py: ... {len(keys) - 10} more {what} {path}", file=sys.stderr)
    if not expected:
        sys.exit(f"compare_positions.py: error: {expected_path} has no positions")
    if missing or extra:
        sys.exit(1)

    worst_key, worst, total = None, -1.0, 0.0
    for key, e in sorted(expected.items()):
        d = math.dist(e, actual[key])
        total += d
        if d > worst:
            worst, worst_key = d, key
    mean = total / len(expected)
    frames = len({frame for frame, _ in expected})
    joints = len({joint for _, joint in expected})
    limit = tolerance * height
    print(f"{len(expected)} positions ({frames} frames x {joints} joints), height {height:.6g}: "
          f"max {worst:.3g} ({worst / height:.3g} x height) at frame {worst_key[0]} joint {worst_key[1]}, "
          f"mean {mean:.3g} ({mean / height:.3g} x height); limit {limit:.3g} ({tolerance:g} x height)")
    if worst > limit:
        print(f"compare_positions.py: FAILED: frame {worst_key[0]} joint {worst_key[1]}: "
              f"expected {expected[worst_key]}, actual {actual[worst_key]}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
