#!/usr/bin/env python3
"""Writes the small captures of the command-line tests (run in this folder).

swing.bvh   two joints, 1 s at 120 fps: a hip that sways and a knee that swings twice
sway.bvh    three joints, 0.75 s at 60 fps: a spine that bends once, a head that nods
amc/step.amc with amc/step.asf beside it: two bones, 100 frames (AMC: 120 fps)
rest.bvh    two joints, 4 s at 120 fps: a knee that rests, bends, rests, straightens and rests (holds)
"""
import math


def fmt(v):
    return f"{v:.3f}".rstrip("0").rstrip(".") if v != 0 else "0"


def write(path, text):
    with open(path, "w", newline="\n") as f:
        f.write(text)


def swing():
    frames = [
        [0, 90 + 2 * math.sin(2 * math.pi * t), 10 * t, 0, 5 * math.sin(2 * math.pi * t), 0,
         0, 40 * math.sin(4 * math.pi * t) + 20, 0]
        for t in (k / 120 for k in range(120))
    ]
    return frames


def sway():
    return [
        [0, 100, 0, 0, 15 * math.sin(math.pi * t / 0.75), 0,
         0, 8 * math.sin(2 * math.pi * t / 0.75), 0,
         0, 0, 20 * math.cos(2 * math.pi * t / 0.375)]
        for t in (k / 60 for k in range(45))
    ]


def rest():
    def knee(t):  # at rest 0.5 s, bends 40 deg in 1 s, rests 1 s, straightens in 1 s, rests 0.5 s
        def move(u):  # minimum jerk from 0 to 1 over u in [0, 1]
            u = min(max(u, 0), 1)
            return u * u * u * (10 - 15 * u + 6 * u * u)
        return 40 * (move(t - 0.5) - move(t - 2.5))
    return [[0, 90, 10 * t, 0, 0, 0, 0, knee(t), 0] for t in (k / 120 for k in range(481))]


def bvh(joints, frames, frame_time):
    out = ["HIERARCHY"]
    depth = 0
    for k, (name, offset, channels) in enumerate(joints):
        pad = "\t" * depth
        out.append(f"{pad}{'ROOT' if k == 0 else 'JOINT'} {name}")
        out.append(f"{pad}{{")
        out.append(f"{pad}\tOFFSET {offset}")
        out.append(f"{pad}\tCHANNELS {len(channels.split())} {channels}")
        depth += 1
    pad = "\t" * depth
    out += [f"{pad}End Site", f"{pad}{{", f"{pad}\tOFFSET 0 10 0", f"{pad}}}"]
    for d in range(depth - 1, -1, -1):
        out.append("\t" * d + "}")
    out += ["MOTION", f"Frames: {len(frames)}", f"Frame Time: {frame_time}"]
    out += [" ".join(fmt(v) for v in f) for f in frames]
    return "\n".join(out) + "\n"


position = "Xposition Yposition Zposition"
rotation = "Zrotation Xrotation Yrotation"
write("swing.bvh", bvh([("Hips", "0 0 0", f"{position} {rotation}"), ("LeftKnee", "10 -40 0", rotation)],
                        swing(), "0.008333333"))
write("rest.bvh", bvh([("Hips", "0 0 0", f"{position} {rotation}"), ("LeftKnee", "10 -40 0", rotation)],
                       rest(), "0.008333333"))
write("sway.bvh", bvh([("Hips", "0 0 0", f"{position} {rotation}"), ("Spine", "0 10 0", rotation),
                       ("Head", "0 30 0", rotation)], sway(), "0.016666667"))

with open("../../lang/skeletons/mini.asf") as f:
    write("amc/step.asf", f.read().replace("# a two-bone Acclaim skeleton for the language tests",
                                           "# a two-bone Acclaim skeleton for the command-line tests"))
lines = ["#!OML:ASF step.asf", ":FULLY-SPECIFIED", ":DEGREES"]
for k in range(100):
    t = k / 120
    lines += [str(k + 1),
              "root " + " ".join(fmt(v) for v in [0, 16 + math.sin(2 * math.pi * t), 3 * t, 0, 0, 0]),
              "lfemur " + " ".join(fmt(v) for v in [-30 * math.sin(2 * math.pi * t), 0, 2]),
              "ltibia " + fmt(35 - 35 * math.cos(2 * math.pi * t))]
write("amc/step.amc", "\n".join(lines) + "\n")
