#!/usr/bin/env python3
"""Drives the real `hal lsp` over pipes, as an editor would, and compares what
it says with `hal check --format=json` and `hal fmt` on the same files.

usage: lsp_client.py HAL SOURCE_DIR

  1. initialize; the capabilities the server announces;
  2. every examples/*.hal and tests/lang/*.hal opened: the diagnostics
     published (main file and imported files) equal hal check's in code,
     range (UTF-16), message and notes; closing clears them;
  3. a line typed character by character into examples/walk.hal, and 10,000
     random edits (fixed seed), each followed by a request: every request gets
     its reply and the server stays up;
  4. completion after a G atom: exactly B, R (and H under hal 2), never Y;
     hover on that G: its meaning, times and values; hover on a transition's
     time and on a track name (which way it moves the limb); references of
     walk.hal's action in walk.hal and in sequence.hal, which imports it;
  5. formatting of every example, as written and with its blanks scrambled,
     equals `hal fmt` of the same text;
  6. an unknown request gets MethodNotFound; shutdown, exit: exit status 0.
Exit status 0 when every check holds, 1 otherwise (each failure printed).
"""
import glob
import json
import os
import queue
import random
import re
import subprocess
import sys
import threading
import urllib.parse

HAL, SOURCE = sys.argv[1], os.path.abspath(sys.argv[2])
failures = []
TIMEOUT = 60


def fail(what):
    failures.append(what)
    print("FAIL:", what)


def uri_of(path):
    return "file://" + urllib.parse.quote(os.path.normpath(os.path.abspath(path)), safe="/-._~")


class Client:
    def __init__(self):
        self.proc = subprocess.Popen([HAL, "lsp"], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        self.inbox = queue.Queue()
        self.next_id = 1
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        out = self.proc.stdout
        while True:
            length = None
            while True:
                line = out.readline()
                if not line:
                    self.inbox.put(None)
                    return
                line = line.rstrip(b"\r\n")
                if not line:
                    break
                name, _, value = line.partition(b":")
                if name.strip().lower() == b"content-length":
                    length = int(value.strip())
            self.inbox.put(json.loads(out.read(length)))

    def send(self, message):
        message["jsonrpc"] = "2.0"
        body = json.dumps(message).encode()
        self.proc.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.proc.stdin.flush()

    def notify(self, method, params):
        self.send({"method": method, "params": params})

    def request(self, method, params):
        """Sends a request; returns (reply, notifications received before it)."""
        rid = self.next_id
        self.next_id += 1
        self.send({"id": rid, "method": method, "params": params})
        notes = []
        while True:
            message = self.inbox.get(timeout=TIMEOUT)
            if message is None:
                raise RuntimeError("the server closed its output (request %s %s)" % (rid, method))
            if message.get("id") == rid and "method" not in message:
                return message, notes
            notes.append(message)


def units_to(line_bytes, column):
    """hal's 1-based code-point column on a line -> LSP's 0-based UTF-16 character."""
    points = units = 0
    for b in line_bytes:
        if points >= column - 1 and (b & 0xC0) != 0x80:
            break
        if (b & 0xC0) != 0x80:
            points += 1
            units += 2 if b >= 0xF0 else 1
    return units


def expected_position(lines, line, column):
    text = lines[line - 1] if line - 1 < len(lines) else b""
    return {"line": line - 1, "character": units_to(text, column)}


def hal_check(path):
    run = subprocess.run([HAL, "check", "--format=json", path], capture_output=True)
    return json.loads(run.stdout)["files"][0]


def file_lines(path, cache={}):
    if path not in cache:
        with open(path, "rb") as f:
            cache[path] = f.read().split(b"\n")
    return cache[path]


def expected_diagnostics(path):
    """uri -> [(code, range, message, [(note message, note start or None)])] from hal check."""
    by_uri = {uri_of(path): []}
    for d in hal_check(path)["diagnostics"]:
        lines = file_lines(d["file"])
        rng = {"start": expected_position(lines, d["line"], d["column"]),
               "end": expected_position(lines, d["end_line"], d["end_column"])}
        notes = []
        for n in d["notes"]:
            if "line" in n:
                nlines = file_lines(n.get("file", d["file"]))
                notes.append((n["message"], expected_position(nlines, n["line"], n["column"])))
            else:
                notes.append((n["message"], rng["start"]))
        by_uri.setdefault(uri_of(d["file"]), []).append((d["code"], rng, d["message"], notes))
    return by_uri


def received_diagnostics(notifications):
    by_uri = {}
    for n in notifications:
        if n.get("method") != "textDocument/publishDiagnostics":
            continue
        p = n["params"]
        by_uri[p["uri"]] = [(d["code"], d["range"], d["message"],
                             [(r["message"], r["location"]["range"]["start"]) for r in d.get("relatedInformation", [])])
                            for d in p["diagnostics"]]
    return by_uri


def sync(client):
    """A request the server does not know: its MethodNotFound reply, and what came before it."""
    reply, notes = client.request("hal/sync", {})
    if reply.get("error", {}).get("code") != -32601:
        fail("unknown request: expected MethodNotFound, got %s" % reply)
    return notes


def apply_edits(text, edits):
    lines = text.split("\n")

    def offset(p):  # ASCII documents only here
        if p["line"] >= len(lines):
            return len(text)
        return sum(len(l) + 1 for l in lines[:p["line"]]) + min(p["character"], len(lines[p["line"]]))

    for e in sorted(edits, key=lambda e: offset(e["range"]["start"]), reverse=True):
        text = text[:offset(e["range"]["start"])] + e["newText"] + text[offset(e["range"]["end"]):]
    return text


def hal_fmt(text):
    run = subprocess.run([HAL, "fmt", "-"], input=text.encode(), capture_output=True)
    return run.stdout.decode() if run.returncode == 0 else None


def main():
    c = Client()
    reply, _ = c.request("initialize", {"processId": os.getpid(), "rootUri": uri_of(SOURCE), "capabilities": {}})
    caps = reply.get("result", {}).get("capabilities", {})
    if caps.get("textDocumentSync", {}).get("change") != 2 or caps.get("documentFormattingProvider") is not True \
            or "completionProvider" not in caps:
        fail("initialize: unexpected capabilities %s" % caps)
    c.notify("initialized", {})

    # 2. diagnostics against hal check
    files = sorted(glob.glob(os.path.join(SOURCE, "examples", "*.hal"))) + \
        sorted(glob.glob(os.path.join(SOURCE, "tests", "lang", "*.hal")))
    compared = with_errors = diagnostics_compared = skipped = 0
    for path in files:
        raw = open(path, "rb").read()
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            skipped += 1  # LSP carries Unicode text only
            continue
        uri = uri_of(path)
        c.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "hal", "version": 1, "text": text}})
        got = received_diagnostics(sync(c))
        want = expected_diagnostics(path)
        for u in set(got) | set(want):
            if got.get(u, []) != want.get(u, []):
                fail("%s: diagnostics for %s differ:\n  lsp:       %s\n  hal check: %s" %
                     (os.path.relpath(path, SOURCE), u, got.get(u), want.get(u)))
        compared += 1
        with_errors += bool(want[uri])
        diagnostics_compared += sum(len(v) for v in want.values())
        c.notify("textDocument/didClose", {"textDocument": {"uri": uri}})
        cleared = received_diagnostics(sync(c))
        if cleared.get(uri) != []:
            fail("%s: closing did not clear its diagnostics" % path)
    print("diagnostics: %d files compared with hal check (%d with errors, %d diagnostics), %d not UTF-8 skipped" %
          (compared, with_errors, diagnostics_compared, skipped))

    # 3. typing and random edits
    walk_path = os.path.join(SOURCE, "examples", "walk.hal")
    walk = open(walk_path).read()
    uri = uri_of(walk_path)
    c.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "hal", "version": 1, "text": walk}})
    lines = walk.split("\n")
    at = next(i for i, l in enumerate(lines) if l.startswith("action left_leg")) + 1
    typed = '  LeftKnee.Yrotation  5 | B 53f +30  G 13f +10  R 33f -30  Y "x # 33f'
    version = 1
    c.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 2},
                                        "contentChanges": [{"range": {"start": {"line": at, "character": 0},
                                                                      "end": {"line": at, "character": 0}},
                                                            "text": "\n"}]})
    version = 2
    answered = 0
    for k, ch in enumerate(typed):
        version += 1
        c.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                            "contentChanges": [{"range": {"start": {"line": at, "character": k},
                                                                          "end": {"line": at, "character": k}},
                                                                "text": ch}]})
        reply, notes = c.request("textDocument/completion",
                                 {"textDocument": {"uri": uri}, "position": {"line": at, "character": k + 1}})
        answered += "result" in reply
        published = [n for n in notes if n.get("method") == "textDocument/publishDiagnostics"
                     and n["params"]["uri"] == uri]
        if not published or published[-1]["params"].get("version") != version:
            fail("typing: no diagnostics for version %d" % version)
    if answered != len(typed):
        fail("typing: %d of %d completion requests answered with a result" % (answered, len(typed)))
    rng = random.Random(17)
    alphabet = "BGRYH |.:#\"=+-0123456789fs\nabcdé😀\t"
    edits = 10000
    replies = 0
    for k in range(edits):
        n_lines = walk.count("\n") + 1  # about: the server clamps positions past the end
        line = rng.randrange(n_lines + 1)
        start = {"line": line, "character": rng.randrange(60)}
        end = {"line": min(line + rng.randrange(2), n_lines), "character": rng.randrange(60)}
        if (end["line"], end["character"]) < (start["line"], start["character"]):
            start, end = end, start
        insert = "".join(rng.choice(alphabet) for _ in range(rng.randrange(6)))
        version += 1
        c.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                            "contentChanges": [{"range": {"start": start, "end": end}, "text": insert}]})
        method = ["textDocument/completion", "textDocument/formatting", "hal/unknown"][k % 3]
        params = {"textDocument": {"uri": uri}, "position": start, "options": {"tabSize": 2, "insertSpaces": True}}
        reply, _ = c.request(method, params)
        replies += ("result" in reply) or (method == "hal/unknown" and reply.get("error", {}).get("code") == -32601)
    if replies != edits:
        fail("random edits: %d of %d requests answered as expected" % (replies, edits))
    print("edits: %d characters typed, %d random edits; every request answered" % (len(typed), edits))
    c.notify("textDocument/didClose", {"textDocument": {"uri": uri}})

    # 4. completion after G
    for name, holds in (("walk.hal", True), ("jump.hal", None)):
        path = os.path.join(SOURCE, "examples", name)
        text = open(path).read()
        v2 = re.search(r"^hal 2$", text, re.M) is not None
        lines = text.split("\n")
        at = next(i for i, l in enumerate(lines) if l.startswith("action ")) + 1
        line = "  LeftHip.Yrotation  -30.0 | B 26f +15.0  G 40f +25.0  "
        lines.insert(at, line)
        u = uri_of(path) + ".completion"
        c.notify("textDocument/didOpen", {"textDocument": {"uri": u, "languageId": "hal", "version": 1,
                                                           "text": "\n".join(lines)}})
        reply, _ = c.request("textDocument/completion",
                             {"textDocument": {"uri": u}, "position": {"line": at, "character": len(line)}})
        labels = sorted(i["label"] for i in reply["result"]["items"])
        want = ["B", "H", "R"] if v2 else ["B", "R"]
        if labels != want:
            fail("completion after G in %s: %s, expected %s" % (name, labels, want))
        else:
            print("completion after G in %s (hal %d): %s" % (name, 2 if v2 else 1, " ".join(labels)))
        rate = float(re.search(r"^rate (\S+)", text, re.M).group(1))
        reply, _ = c.request("textDocument/hover",
                             {"textDocument": {"uri": u}, "position": {"line": at, "character": line.index("G")}})
        want = ("**G** — velocity +, acceleration −: the angle rises, slower and slower\n\n"
                "atom 2 of LeftHip.Yrotation: frame 26 (%g s) → frame 66 (%g s); value -15 → 10" % (26 / rate, 66 / rate))
        if (reply.get("result") or {}).get("contents", {}).get("value") != want:
            fail("hover on G in %s: %s" % (name, reply))
        c.notify("textDocument/didClose", {"textDocument": {"uri": u}})

    # 4b. hover on a time outside atoms and on a track name; references of
    # walk.hal's action walk, which sequence.hal (open, importing it) plays
    seq_path = os.path.join(SOURCE, "examples", "sequence.hal")
    walk_path = os.path.join(SOURCE, "examples", "walk.hal")
    seq, walk = open(seq_path).read(), open(walk_path).read()
    for path, text in ((seq_path, seq), (walk_path, walk)):
        c.notify("textDocument/didOpen", {"textDocument": {"uri": uri_of(path), "languageId": "hal", "version": 1,
                                                           "text": text}})

    def position_of(text, offset):  # ASCII files
        return {"line": text.count("\n", 0, offset), "character": offset - (text.rfind("\n", 0, offset) + 1)}

    def hover_text(path, text, offset):
        reply, _ = c.request("textDocument/hover", {"textDocument": {"uri": uri_of(path)},
                                                    "position": position_of(text, offset)})
        return (reply.get("result") or {}).get("contents", {}).get("value")
    got = hover_text(seq_path, seq, seq.index("then transition 0.5s") + len("then transition "))
    if got != "**0.5s** — 60 frames, 0.5 s at rate 120":
        fail("hover on 'transition 0.5s' in sequence.hal: %r" % got)
    got = hover_text(walk_path, walk, walk.index("  LeftHip.Zrotation") + 3)
    want = ("**LeftHip.Zrotation** — joint `LeftHip`, channel `Zrotation`: a rotation, in degrees\n\n"
            "a positive value moves LeftKnee toward +X (outwards, to the left) at the rest pose")
    if got != want:
        fail("hover on LeftHip.Zrotation in walk.hal: %r" % got)
    name = walk.index("action walk") + len("action ")
    reply, _ = c.request("textDocument/references", {"textDocument": {"uri": uri_of(walk_path)},
                                                     "position": position_of(walk, name + 1),
                                                     "context": {"includeDeclaration": True}})

    def location(path, text, offset):
        return {"uri": uri_of(path), "range": {"start": position_of(text, offset), "end": position_of(text, offset + 4)}}
    want = [location(seq_path, seq, m.start(2)) for m in re.finditer(r"^ *(play|then) (walk)\b", seq, re.M)]
    want += [location(walk_path, walk, m.start(2)) for m in re.finditer(r"^ *(play|then|action) (walk)\b", walk, re.M)]
    want.sort(key=lambda l: (l["uri"], l["range"]["start"]["line"], l["range"]["start"]["character"]))
    if reply.get("result") != want or len(want) != 2:
        fail("references of walk across sequence.hal and walk.hal: %s, expected %s" % (reply.get("result"), want))
    else:
        print("references of walk: %d, in sequence.hal and walk.hal" % len(want))
    for path in (seq_path, walk_path):
        c.notify("textDocument/didClose", {"textDocument": {"uri": uri_of(path)}})

    # 5. formatting equals hal fmt
    formatted = 0
    for path in sorted(glob.glob(os.path.join(SOURCE, "examples", "*.hal"))):
        original = open(path).read()
        scrambled = "\n".join(re.sub(r"  +", lambda m: " " * (1 + len(m.group()) % 3), l) + ("   " if i % 3 else "")
                              for i, l in enumerate(original.split("\n")))
        for text in (original, scrambled):
            u = uri_of(path) + ".fmt"
            c.notify("textDocument/didOpen", {"textDocument": {"uri": u, "languageId": "hal", "version": 1, "text": text}})
            reply, _ = c.request("textDocument/formatting",
                                 {"textDocument": {"uri": u}, "options": {"tabSize": 2, "insertSpaces": True}})
            c.notify("textDocument/didClose", {"textDocument": {"uri": u}})
            want = hal_fmt(text)
            if want is None or reply.get("result") is None:
                fail("formatting %s: hal fmt or the server refused it" % path)
                continue
            if apply_edits(text, reply["result"]) != want:
                fail("formatting %s: the edits do not give hal fmt's output" % path)
            formatted += 1
    print("formatting: %d texts equal to hal fmt" % formatted)

    # 6. shutdown and exit
    reply, _ = c.request("shutdown", None)
    if "result" not in reply or reply["result"] is not None:
        fail("shutdown: %s" % reply)
    c.notify("exit", None)
    try:
        status = c.proc.wait(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        c.proc.kill()
        status = None
    if status != 0:
        fail("exit status %s, expected 0" % status)
    print("%d failures" % len(failures))
    return 1 if failures else 0


sys.exit(main())
