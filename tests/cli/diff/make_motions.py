#!/usr/bin/env python3
"""Writes the motions of the hal diff tests (run in this folder): captures/swing.bvh's
skeleton and motion (../captures/make_captures.py), changed in one known way each.

shifted.bvh  swing.bvh with Hips.Yrotation 1 degree more on every frame (the text's values + 1)
offset.bvh   swing.bvh's frames on a longer shin: LeftKnee's offset 10 -42 0 instead of 10 -40 0
60fps.bvh    swing.bvh's motion sampled at 60 fps: every other frame of swing.bvh, with a frame
             time that reads back as exactly twice swing.bvh's (0.016666666 = 2 x 0.008333333)
100fps.bvh   swing.bvh's motion sampled at 100 fps (1 s, 100 frames)
no_frames.bvh  swing.bvh's skeleton with no frame
"""
import math

swing_lines = open("../captures/swing.bvh").read().split("\n")
motion = swing_lines.index("MOTION")
header, frames = swing_lines[:motion + 3], [line for line in swing_lines[motion + 3:] if line]


def fmt(v):  # as make_captures.py writes values
    return f"{v:.3f}".rstrip("0").rstrip(".") if v != 0 else "0"


def write(path, lines):
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def swing(rate):  # make_captures.py's swing() at another rate
    return [
        [0, 90 + 2 * math.sin(2 * math.pi * t), 10 * t, 0, 5 * math.sin(2 * math.pi * t), 0,
         0, 40 * math.sin(4 * math.pi * t) + 20, 0]
        for t in (k / rate for k in range(rate))
    ]


def with_motion(values, frame_time):
    return header[:motion + 1] + [f"Frames: {len(values)}", f"Frame Time: {frame_time}"] + \
        [" ".join(fmt(v) for v in f) for f in values]


def shifted(line):
    v = line.split(" ")
    v[5] = fmt(float(v[5]) + 1)  # Hips: Xposition Yposition Zposition Zrotation Xrotation Yrotation
    return " ".join(v)


assert header[motion + 2] == "Frame Time: 0.008333333"
write("shifted.bvh", header + [shifted(line) for line in frames])
offset = [line.replace("OFFSET 10 -40 0", "OFFSET 10 -42 0") for line in header]
assert offset != header
write("offset.bvh", offset + frames)
write("60fps.bvh", with_motion(swing(60), "0.016666666"))
write("100fps.bvh", with_motion(swing(100), "0.01"))
write("no_frames.bvh", with_motion([], "0.008333333"))
