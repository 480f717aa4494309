#!/usr/bin/env python3
"""Headless Neovim as hal lsp's client: the diagnostics Neovim received for a
script equal hal check's (code, message, 0-based line and byte column of
start and end).

usage: nvim_test.py NVIM HAL SCRIPT OUT_DIR
"""
import json
import os
import subprocess
import sys

nvim, hal, script, out_dir = sys.argv[1:5]
check = subprocess.run([hal, "check", "--format=json", script], capture_output=True)
want = [{"code": d["code"], "lnum": d["line"] - 1, "col": d["column"] - 1, "end_lnum": d["end_line"] - 1,
         "end_col": d["end_column"] - 1, "message": d["message"], "source": "hal"}
        for d in json.loads(check.stdout)["files"][0]["diagnostics"] if d["file"] == script]
want.sort(key=lambda d: (d["lnum"], d["col"]))
if not want:
    sys.exit("nvim_test: %s has no diagnostics to compare" % script)
os.makedirs(out_dir, exist_ok=True)
out = os.path.join(out_dir, os.path.basename(script) + ".nvim.json")
if os.path.exists(out):
    os.remove(out)
env = dict(os.environ, HAL=hal, HAL_FILE=script, HAL_OUT=out, HAL_COUNT=str(len(want)))
lua = os.path.join(os.path.dirname(os.path.abspath(__file__)), "nvim_client.lua")
subprocess.run([nvim, "--headless", "--clean", "-n", "-c", "luafile " + lua], env=env, timeout=60,
               stdin=subprocess.DEVNULL, capture_output=True)
got = json.load(open(out)) if os.path.exists(out) else None
if got != want:
    print("neovim received:", got)
    print("hal check:      ", want)
    sys.exit(1)
print("neovim received the %d diagnostics of hal check for %s" % (len(got), os.path.basename(script)))
