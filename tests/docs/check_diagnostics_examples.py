#!/usr/bin/env python3
"""Runs every example of docs/diagnostics.md and compares with what the page shows.

An example is an input block (a line "`NAME.hal`:" — or .bvh, .asf — then a ```text block) and a
```console block of "$ hal check ..." and "$ echo $?" commands, each followed
by the output it printed (stderr and stdout together). Exits 1 on the first
difference, naming the command.
Usage: check_diagnostics_examples.py HAL DOC WORKDIR
"""
import os
import re
import subprocess
import sys

hal, doc, workdir = sys.argv[1:4]
text = open(doc, encoding="utf-8").read()
os.makedirs(workdir, exist_ok=True)

inputs = re.findall(r"^`([\w.-]+\.(?:hal|bvh|asf))`:\n\n```text\n(.*?)^```", text, re.S | re.M)
for name, body in inputs:
    with open(os.path.join(workdir, name), "w", encoding="utf-8", newline="") as f:
        f.write(body)

commands = 0
for block in re.findall(r"^```console\n(.*?)^```", text, re.S | re.M):
    status = None
    for command, shown in re.findall(r"^\$ (.*)\n((?:(?!\$ ).*\n)*)", block, re.M):
        commands += 1
        if command == "echo $?":
            actual = f"{status}\n"
        elif command.startswith("hal "):
            run = subprocess.run([hal] + command.split()[1:], cwd=workdir,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
            status = run.returncode
            actual = run.stdout.decode("utf-8", "replace")
        else:
            sys.exit(f"unknown command in docs: {command}")
        if actual != shown:
            sys.exit(f"docs/diagnostics.md: '{command}' prints\n{actual}\nbut the page shows\n{shown}")

if len(inputs) < 30 or commands < 30:
    sys.exit(f"found only {len(inputs)} inputs and {commands} commands: the page format changed?")
print(f"{len(inputs)} inputs, {commands} commands: all as documented")
