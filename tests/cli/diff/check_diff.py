#!/usr/bin/env python3
"""hal diff --format=json, parsed and checked against known answers.

usage: check_diff.py HAL SOURCE_DIR WORK_DIR CASE

identical  swing.bvh against itself, and an AMC against itself: every error exactly 0
shifted    swing.bvh against diff/shifted.bvh (Hips.Yrotation + 1 deg): exactly 1 deg there, 0
           elsewhere; LeftKnee's joint moves by 2 * 10 * sin(0.5 deg) (see below), the root not at all
rates      swing.bvh (120 fps) against diff/60fps.bvh (every other frame): exactly 0; against
           diff/100fps.bvh: within linear interpolation's bound h^2 / 8 * max |f''|
compiled   a script against its own compiled BVH: within the BVH writer's rounding (6 decimals); and
           against its BVH compiled at 60 fps: the script compiled at 60 fps, the same bound
"""
import json
import math
import os
import subprocess
import sys

hal, src, work, case = sys.argv[1:5]
captures = os.path.join(src, "tests", "cli", "captures")
motions = os.path.join(src, "tests", "cli", "diff")
swing = os.path.join(captures, "swing.bvh")
failures = []


def run(*args):
    p = subprocess.run([hal, *args], capture_output=True, text=True, cwd=work)
    if p.returncode != 0:
        sys.exit(f"hal {' '.join(args)}: exit status {p.returncode}\n{p.stdout}{p.stderr}")
    return p.stdout


def diff(a, b, *more):
    out = run("diff", a, b, "--format=json", *more)
    if out.count("\n") != 1 or not out.endswith("\n"):
        sys.exit(f"not one line of JSON:\n{out}")
    return json.loads(out)


def expect(what, actual, expected, tolerance=0.0):
    if not (abs(actual - expected) <= tolerance):
        failures.append(f"{what}: {actual!r}, expected {expected!r} (within {tolerance})")


def expect_at_most(what, actual, bound):
    if not (0 <= actual <= bound):
        failures.append(f"{what}: {actual!r}, expected 0 to {bound!r}")


error_fields = ["mean_angle", "max_angle", "mean_position", "p99_position", "max_position"]


def check_header(d, a, b, frames, rate, resampled=None, resampling=None):
    for key, value in [("frames", frames), ("resampled", resampled), ("resampling", resampling),
                       ("common_span", False), ("offsets_differ", 0), ("first_offset", None)]:
        if d[key] != value:
            failures.append(f"{key}: {d[key]!r}, expected {value!r}")
    expect("rate", d["rate"], rate, 1e-3)
    if not d["a"]["file"].endswith(a) or not d["b"]["file"].endswith(b):
        failures.append(f"files: {d['a']['file']}, {d['b']['file']}")


def check_rounding_bound(d, bvh):
    """A script against its BVH `bvh` (in the work folder): within the writer's rounding."""
    # the writer prints values with 6 decimals: each channel within 5e-7 deg (or units) of the compiled one
    rounding = 5e-7 + 1e-12
    expect_at_most(f"{bvh}: max_angle", d["max_angle"], rounding)
    for t in d["dofs"]:
        expect_at_most(f"{bvh}: {t['track']} max", t["max"], rounding)
    # positions: the root moves by at most sqrt(3) x 5e-7 (its three translations); a joint with
    # three rotation channels turns by at most 3 x 5e-7 deg more than compiled, so a joint's world
    # orientation by (its depth + 1) times that, and each bone below it carries that error times its
    # length. Bound: the largest, over the joints, of the sum along its chain.
    joints, stack = [], []
    with open(os.path.join(work, bvh)) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] in ("ROOT", "JOINT", "End"):
                joints.append({"parent": stack[-1] if stack else None, "end": words[0] == "End"})
            elif words[0] == "OFFSET":
                joints[-1]["length"] = math.dist([float(w) for w in words[1:4]], [0, 0, 0])
            elif words[0] == "{":
                stack.append(len(joints) - 1)
            elif words[0] == "}":
                stack.pop()
            elif words[0] == "MOTION":
                break
    turn = math.radians(3 * 5e-7)
    depth, bound = {}, {}
    for i, j in enumerate(joints):
        p = j["parent"]
        depth[i] = 0 if p is None else depth[p] + 1
        bound[i] = math.sqrt(3) * 5e-7 if p is None else bound[p] + (depth[p] + 1) * turn * j["length"]
    largest = max(b for i, b in bound.items() if not joints[i]["end"]) + 1e-12
    expect_at_most(f"{bvh}: max_position", d["max_position"], largest)
    expect_at_most(f"{bvh}: mean_position", d["mean_position"], d["max_position"])


swing_tracks = ["Hips.Xposition", "Hips.Yposition", "Hips.Zposition", "Hips.Zrotation", "Hips.Xrotation",
                "Hips.Yrotation", "LeftKnee.Zrotation", "LeftKnee.Xrotation", "LeftKnee.Yrotation"]


def check_tracks(d, tracks):
    names = [t["track"] for t in d["dofs"]]
    if names != tracks:
        failures.append(f"tracks: {names}")
    for t in d["dofs"]:
        kind = "translation" if "position" in t["track"] or t["track"].endswith((".tx", ".ty", ".tz")) else "rotation"
        if t["kind"] != kind:
            failures.append(f"{t['track']}: kind {t['kind']}")


if case == "identical":
    d = diff(swing, swing)
    check_header(d, "swing.bvh", "swing.bvh", 120, 120)
    check_tracks(d, swing_tracks)
    for key in error_fields:
        expect(key, d[key], 0)
    for t in d["dofs"]:
        expect(t["track"] + " mean", t["mean"], 0)
        expect(t["track"] + " max", t["max"], 0)
    expect("height", d["height"], 40)
    amc = os.path.join(captures, "amc", "step.amc")
    d = diff(amc, amc)
    check_tracks(d, ["root.tx", "root.ty", "root.tz", "root.rx", "root.ry", "root.rz", "lfemur.rx", "lfemur.ry",
                     "lfemur.rz", "ltibia.rx"])
    for key in error_fields:
        expect("amc " + key, d[key], 0)
elif case == "shifted":
    d = diff(swing, os.path.join(motions, "shifted.bvh"))
    check_header(d, "swing.bvh", "shifted.bvh", 120, 120)
    check_tracks(d, swing_tracks)
    for t in d["dofs"]:
        one = 1 if t["track"] == "Hips.Yrotation" else 0
        expect(t["track"] + " mean", t["mean"], one, 1e-12)
        expect(t["track"] + " max", t["max"], one, 1e-12)
    expect("mean_angle", d["mean_angle"], 1 / 6, 1e-12)  # 1 deg on one of 6 rotation DOFs
    expect("max_angle", d["max_angle"], 1, 1e-12)
    # Hips turn ZXY with Yrotation 0 on every frame: R' = Rz Rx Ry(1 deg) = R Ry(1 deg), so the
    # knee (offset o = 10 -40 0) moves by |Ry(1 deg) o - o| = 2 sin(0.5 deg) |o without its y| = 20 sin(0.5 deg)
    # on every frame and the root not at all: of the 240 joint-frames half are 0, half that distance
    knee = 20 * math.sin(math.radians(0.5))
    expect("max_position", d["max_position"], knee, 1e-12)
    expect("p99_position", d["p99_position"], knee, 1e-12)
    expect("mean_position", d["mean_position"], knee / 2, 1e-12)
elif case == "rates":
    d = diff(swing, os.path.join(motions, "60fps.bvh"))
    check_header(d, "swing.bvh", "60fps.bvh", 60, 60, "a", "linear")
    for key in error_fields:
        expect(key, d[key], 0)  # 60fps.bvh's frame time is exactly twice swing.bvh's: every other frame, as written
    d = diff(os.path.join(motions, "60fps.bvh"), swing)
    check_header(d, "60fps.bvh", "swing.bvh", 60, 60, "b", "linear")
    expect("max_angle (b resampled)", d["max_angle"], 0)
    d = diff(swing, os.path.join(motions, "100fps.bvh"))
    check_header(d, "swing.bvh", "100fps.bvh", 100, 100, "a", "linear")
    # swing.bvh at 100 fps: linear between frames h = 1/120 s apart is within h^2/8 max|f''| of the
    # curve; both files round to 3 decimals (0.0005 each); and swing.bvh's frame time 0.008333333 is
    # not 1/120 s: over 1 s its instants drift 4e-8 s, times the fastest curve's speed (the knee,
    # 40 * 4 pi deg/s) 2e-5 deg at most
    h = 1 / 120
    curvature = {"Hips.Yposition": 2 * (2 * math.pi) ** 2, "Hips.Xrotation": 5 * (2 * math.pi) ** 2,
                 "LeftKnee.Xrotation": 40 * (4 * math.pi) ** 2}
    for t in d["dofs"]:
        bound = h * h / 8 * curvature.get(t["track"], 0) + 0.001 + 2e-5
        expect_at_most(t["track"] + " max", t["max"], bound)
        expect_at_most(t["track"] + " mean", t["mean"], t["max"])
    # and the bound is not loose: the knee's error reaches most of it
    knee = next(t for t in d["dofs"] if t["track"] == "LeftKnee.Xrotation")
    if knee["max"] < 0.5 * h * h / 8 * curvature["LeftKnee.Xrotation"]:
        failures.append(f"LeftKnee.Xrotation max {knee['max']}: far below the interpolation bound")
elif case == "compiled":
    script = os.path.join(src, "examples", "walk.hal")
    run("compile", script, "-o", "walk.bvh")
    run("compile", script, "-o", "walk60.bvh", "--rate", "60")
    for bvh, rate, resampled, resampling in [("walk.bvh", 120, None, None), ("walk60.bvh", 60, "a", "compiled")]:
        d = diff(script, bvh)
        check_header(d, "walk.hal", bvh, d["b"]["frames"], rate, resampled, resampling)
        if d["a"]["script"] is not True or d["b"]["script"] is not False or d["frames_a"] != d["frames_b"]:
            failures.append(f"{bvh}: script flags or frames: {d['a']}, {d['b']}, {d['frames_a']}, {d['frames_b']}")
        check_rounding_bound(d, bvh)
else:
    sys.exit(f"unknown case {case}")

if failures:
    sys.exit("\n".join(failures))
