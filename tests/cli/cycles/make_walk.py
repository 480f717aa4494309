#!/usr/bin/env python3
"""Writes the captures of the `hal analyze --cycles` command-line tests (run in this folder).

walk.asf    the two-bone skeleton of tests/lang/skeletons/mini.asf (root, lfemur, ltibia)
walk.amc    5 s at 120 fps (AMC), a steady walk: 1 s gait cycles, the hip's flexion maxima (minima of
            lfemur.rx) at 0.25 s, 1.25 s, ... (4 cycles between them), the knee bending twice a cycle,
            the root bobbing twice a cycle and travelling forward
short.amc   the same walk's first 2.2 s: its period is found, but only two flexion maxima (one cycle)
"""
import math


def fmt(v):
    return f"{v:.3f}".rstrip("0").rstrip(".") if v != 0 else "0"


def write(path, text):
    with open(path, "w", newline="\n") as f:
        f.write(text)


def amc(frames):
    lines = ["#!OML:ASF walk.asf", ":FULLY-SPECIFIED", ":DEGREES"]
    for k in range(frames):
        t = k / 120
        phase = 2 * math.pi * t
        lines += [str(k + 1),
                  "root " + " ".join(fmt(v) for v in [0, 16 + 0.3 * math.sin(2 * phase), 10 * t, 0, 0, 0]),
                  "lfemur " + " ".join(fmt(v) for v in [-25 * math.sin(phase) - 5, 4 * math.sin(phase + 1), 2]),
                  "ltibia " + fmt(30 - 30 * math.cos(2 * phase))]
    return "\n".join(lines) + "\n"


with open("../../lang/skeletons/mini.asf") as f:
    write("walk.asf", f.read().replace("# a two-bone Acclaim skeleton for the language tests",
                                       "# a two-bone Acclaim skeleton for the command-line tests of --cycles"))
write("walk.amc", amc(600))
write("short.amc", amc(264))
