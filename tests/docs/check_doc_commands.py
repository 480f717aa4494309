#!/usr/bin/env python3
"""Every `hal` command line in the documents names a subcommand and options
that `hal` has.

    check_doc_commands.py HAL FILE.md...

Reads the fenced code blocks and the inline code of each file; on every
command that runs hal
(`build/hal ...`, `hal ...`, after an optional `$ `), takes the subcommand
words (a first word that `hal --help` lists, then a second word when that
subcommand has subcommands of its own) and every option (`-x`, `--name`,
`--name=value`; a bracketed usage form such as `[--rate FPS]` included), and
checks that `hal SUBCOMMAND --help` exits 0 and lists each option. Prints one
line per problem as FILE:LINE: ..., and exits 1 if there is any.
"""
import re
import subprocess
import sys

hal = sys.argv[1]
files = sys.argv[2:]
helps = {}


def help_text(words):
    key = tuple(words)
    if key not in helps:
        r = subprocess.run([hal, *words, '--help'], capture_output=True, text=True)
        helps[key] = r.stdout if r.returncode == 0 else None
    return helps[key]


def subcommands(words):
    text = help_text(words) or ''
    if 'Subcommands:' not in text:
        return set()
    names = set()
    for line in text.split('Subcommands:', 1)[1].splitlines():
        m = re.match(r'^  ([a-z][a-z0-9-]*)\b', line)
        if m:
            names.add(m.group(1))
    return names


top = subcommands([])
problems = []
commands = 0
hal_line = re.compile(r'^(?:\$ )?(?:\S*/)?hal((?: [^#]*)?)(?:#.*)?$')
for path in files:
    fence = None
    with open(path, encoding='utf-8') as f:
        for number, line in enumerate(f, 1):
            stripped = line.strip()
            if stripped.startswith('```'):
                fence = None if fence is not None else stripped[3:]
                continue
            if fence is None:
                # prose: inline code that runs hal (`hal roundtrip --dof lower-body`)
                pieces = [c for c in re.findall(r'`([^`]+)`', line) if re.match(r'(?:build/)?hal ', c)]
            else:
                pieces = re.split(r'&&|\|', stripped)
            for part in pieces:
                m = hal_line.match(part.strip())
                if not m:
                    continue
                words = m.group(1).split()
                if not words or words[0].startswith('-') or words[0] == 'SUBCOMMAND':
                    continue
                where = f'{path}:{number}'
                commands += 1
                if words[0] not in top:
                    if re.fullmatch(r'[a-z][a-z-]*', words[0]):
                        problems.append(f"{where}: 'hal {words[0]}': no such subcommand")
                    continue
                sub = [words[0]]
                if len(words) > 1 and words[1] in subcommands(sub):
                    sub.append(words[1])
                text = help_text(sub)
                if text is None:
                    problems.append(f"{where}: 'hal {' '.join(sub)} --help' fails")
                    continue
                for token in words[len(sub):]:
                    for option in re.findall(r'(?:^|[\[(|])(--?[A-Za-z][A-Za-z0-9-]*)', token):
                        if option in ('-', '--'):
                            continue
                        if not option.startswith('--'):
                            option = option[:2]  # -j2: the short option -j and its value
                        if not re.search(r'(?:^|[\s,])' + re.escape(option) + r'(?:[\s,=]|$)', text, re.M):
                            problems.append(f"{where}: 'hal {' '.join(sub)}' has no option '{option}'")
for p in problems:
    print(p)
print(f'{commands} hal command lines in {len(files)} documents: {len(problems)} problems', file=sys.stderr)
sys.exit(1 if problems else 0)
