#!/usr/bin/env python3
"""The steps of the interop tests that are more than one command.

    interop_test.py fk-vs-blender BLENDER HAL_FK_DUMP IN.bvh WORKDIR [--every K] [--source F]
        Blender's joint positions (blender_positions.py) and ours
        (hal_fk_dump) for IN.bvh, written to WORKDIR/blender.csv and
        WORKDIR/hal.csv, then compared (compare_positions.py) against
        1e-4 x the skeleton height that hal_fk_dump reports. F: the corpus
        file IN.bvh was written from.
    interop_test.py convert HAL IN OUT [ASF]
        `HAL convert IN -o OUT [--asf ASF]`, after removing OUT.
    interop_test.py load SOURCE -- COMMAND...
        Runs COMMAND (a tool loading a file written from SOURCE).

Each skips (exit status 77, with a message) when its corpus input (IN,
SOURCE or F) is absent: the corpus is read from HAL_MOCAP_DIR, never copied.
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77


def skip_if_absent(path):
    if not os.path.exists(path):
        print(f"interop_test.py: SKIPPED: {path} not found: the motion-capture corpus is read from "
              f"HAL_MOCAP_DIR (CMake cache variable, default ../shared/mocap)")
        sys.exit(SKIP)


def run(command, **kwargs):
    print("+ " + " ".join(command), flush=True)
    return subprocess.run(command, **kwargs).returncode


def blender_command(blender, bvh, csv, every=1):
    command = [blender, "-b", "--factory-startup", "--python-exit-code", "1",
               "-P", os.path.join(HERE, "blender_positions.py"), "--", bvh, csv]
    return command + (["--every", str(every)] if every != 1 else [])


def fk_vs_blender(args):
    every, source = 1, None
    if "--every" in args:
        i = args.index("--every")
        every = int(args[i + 1])
        del args[i:i + 2]
    if "--source" in args:
        i = args.index("--source")
        source = args[i + 1]
        del args[i:i + 2]
    if len(args) != 4:
        sys.exit("usage: interop_test.py fk-vs-blender BLENDER HAL_FK_DUMP IN.bvh WORKDIR [--every K] [--source F]")
    blender, fk_dump, bvh, work = args
    skip_if_absent(source or bvh)
    os.makedirs(work, exist_ok=True)
    expected, actual = os.path.join(work, "blender.csv"), os.path.join(work, "hal.csv")
    for path in (expected, actual):
        if os.path.exists(path):
            os.remove(path)
    # Blender's console chatter goes to a log, shown only when it fails.
    log_path = os.path.join(work, "blender.log")
    with open(log_path, "wb") as log:
        status = run(blender_command(blender, bvh, expected, every), stdout=log, stderr=subprocess.STDOUT)
    if status != 0:
        with open(log_path, "rb") as log:
            sys.stdout.write(log.read().decode("utf-8", "replace"))
        sys.exit(f"interop_test.py: Blender failed (status {status})")
    fk_command = [fk_dump, bvh, "-o", actual] + (["--every", str(every)] if every != 1 else [])
    if run(fk_command) != 0:
        sys.exit("interop_test.py: hal_fk_dump failed")
    with open(actual) as f:
        first = f.readline().split()
    if len(first) != 3 or first[:2] != ["#", "height"]:
        sys.exit(f"interop_test.py: {actual} does not start with '# height H'")
    sys.exit(run([sys.executable, os.path.join(HERE, "compare_positions.py"), expected, actual, first[2]]))


def convert(args):
    if len(args) not in (3, 4):
        sys.exit("usage: interop_test.py convert HAL IN OUT [ASF]")
    hal, source, output = args[:3]
    # No file from an earlier run may stand in for this one's.
    if os.path.exists(output):
        os.remove(output)
    skip_if_absent(source)
    command = [hal, "convert", source, "-o", output]
    if len(args) == 4:
        skip_if_absent(args[3])
        command += ["--asf", args[3]]
    os.makedirs(os.path.dirname(output) or ".", exist_ok=True)
    sys.exit(run(command))


def load(args):
    if len(args) < 3 or args[1] != "--":
        sys.exit("usage: interop_test.py load SOURCE -- COMMAND...")
    skip_if_absent(args[0])
    sys.exit(run(args[2:]))


def main():
    commands = {"fk-vs-blender": fk_vs_blender, "convert": convert, "load": load}
    if len(sys.argv) < 2 or sys.argv[1] not in commands:
        sys.exit("usage: interop_test.py fk-vs-blender|convert|load ... (see the top of this file)")
    commands[sys.argv[1]](sys.argv[2:])


if __name__ == "__main__":
    main()
