#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""The shell completions and the man page hold every command and option the CLI has.

They are generated at build time (packaging/gen_cli_docs.py); this test reads the CLI again
on its own terms (any `-x` or `--word` at the start of an option line of `BIN CMD --help`, the
words under Subcommands:, the agents of `BIN agents`, the tables/*.toml names) and checks
each one is in the bash file (in its command's case), the zsh file (in its command's branch)
and the man page (in its command's section). Then bash itself completes a few command lines
through the generated function, and zsh, when it is installed, parses its file.
"""
import argparse
import gzip
import pathlib
import re
import shutil
import subprocess
import sys

failures = []


def fail(msg):
    failures.append(msg)


def out(*args):
    return subprocess.run(list(args), capture_output=True, text=True, check=True).stdout


def cli(bin_path):
    top = out(bin_path, "--help")
    commands = re.findall(r"^  ([a-z][a-z0-9-]*)\s", top.split("Subcommands:", 1)[1], re.M)
    def opts(text):
        found = []
        for line in text.splitlines():
            m = re.match(r"^  (-[^ ]+)", line)
            if m:
                found += [n for n in m.group(1).split(",") if n.startswith("-")]
        return found
    top_opts = opts(top.split("Subcommands:", 1)[0])
    per = {c: opts(out(bin_path, c, "--help")) for c in commands}
    agents = re.findall(r"^([a-z][a-z0-9-]*)\s", out(bin_path, "agents"), re.M)
    return commands, top_opts, per, agents


def section(text, start_pat, end_pat):
    m = re.search(start_pat, text, re.M)
    if not m:
        return None
    rest = text[m.end():]
    e = re.search(end_pat, rest, re.M)
    return rest[:e.start()] if e else rest


def bash_complete(bash_file, fn, words):
    """COMPREPLY of the generated function for a command line whose last word is completed."""
    script = (f"source {pathlib.Path(bash_file).resolve()}\n"
              f"COMP_WORDS=({' '.join(repr(w) for w in words)})\n"
              f"COMP_CWORD={len(words) - 1}\n"
              f"{fn} 2>/dev/null\n"
              "printf '%s\\n' \"${COMPREPLY[@]}\"\n")
    r = subprocess.run(["bash", "--norc", "--noprofile", "-c", script], capture_output=True,
                       text=True, cwd="/")
    return [l for l in r.stdout.splitlines() if l]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--exe", required=True)
    ap.add_argument("--tables", required=True)
    ap.add_argument("--bash", required=True)
    ap.add_argument("--zsh", required=True)
    ap.add_argument("--man")
    a = ap.parse_args()

    commands, top_opts, per, agents = cli(a.bin)
    tables = sorted(p.stem for p in pathlib.Path(a.tables).glob("*.toml"))
    if len(commands) < 14 or "eval" not in commands or "help" not in commands:
        fail(f"too few commands read from {a.bin} --help: {commands}")
    if "flail" not in agents:
        fail(f"no agents read from {a.bin} agents: {agents}")
    for c in commands:
        if not per[c]:
            fail(f"no options read from {a.bin} {c} --help")
    if not {"single", "composite", "arcade", "comet"} <= set(tables):
        fail(f"the shipped tables are not all in {a.tables}: {tables}")
    bash = pathlib.Path(a.bash).read_text()
    zsh = pathlib.Path(a.zsh).read_text()
    man = gzip.decompress(pathlib.Path(a.man).read_bytes()).decode() if a.man else None

    m = re.search(r'local commands="([^"]*)"', bash)
    bash_commands = m.group(1).split() if m else []
    for c in commands:
        if c not in bash_commands:
            fail(f"bash: command {c} missing")
        if not re.search(rf"^    '{re.escape(c)}:", zsh, re.M):
            fail(f"zsh: command {c} missing")
        case = section(bash, rf"^    {re.escape(c)}\)$", r"^      ;;$")
        if case is None:
            fail(f"bash: no case for {c}")
        branch = section(zsh, rf"^        {re.escape(c)}\)$", r"&& ret=0 ;;$")
        if branch is None:
            fail(f"zsh: no branch for {c}")
        page = None
        if man is not None:
            roff_c = c.replace("-", "\\-")
            page = section(man, rf'^\.SS "{re.escape(roff_c)}"$', r"^\.S[SH] ")
            if page is None:
                fail(f"man page: no section for {c}")
        for o in per[c]:
            if case is not None and not re.search(rf'(?<![\w-]){re.escape(o)}(?![\w-])', case):
                fail(f"bash: {c} {o} missing")
            if branch is not None and f"'{o}" not in branch and f"'*{o}" not in branch:
                fail(f"zsh: {c} {o} missing")
            roff_o = o.replace("-", "\\-")
            if page is not None and f"\\fB{roff_o}\\fR" not in page:
                fail(f"man page: {c} {o} missing")
    # The top level: its own options and play's (pinball --table single plays).
    top_case = section(bash, r'^    ""\)$', r"^      ;;$") or ""
    top_zsh = section(zsh, r"^  _arguments -C \\$", r"'1: :->command'") or ""
    for o in top_opts + per.get("play", []):
        if not re.search(rf'(?<![\w-]){re.escape(o)}(?![\w-])', top_case):
            fail(f"bash: top-level {o} missing")
        if f"'{o}" not in top_zsh and f"'*{o}" not in top_zsh:
            fail(f"zsh: top-level {o} missing")
    for name in agents + tables:
        if not re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", bash):
            fail(f"bash: {name} missing")
        if not re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", zsh):
            fail(f"zsh: {name} missing")

    # bash completes through the function the file registers.
    fn = "_" + re.sub(r"[^A-Za-z0-9_]", "_", a.exe)
    if f"complete -F {fn} {a.exe}" not in bash:
        fail(f"bash: no 'complete -F {fn} {a.exe}'")
    exe = a.exe
    cases = [
        ([exe, "ev"], ["eval"]),
        ([exe, "help", "che"], ["check-table"]),
        ([exe, "eval", "--ag"], ["--agent"]),
        ([exe, "eval", "--agent", "fl"], ["flail"]),
        ([exe, "watch", "--agent", ""], agents),
        ([exe, "eval", "--table", "arc"], ["arcade"]),
        ([exe, "--tab"], ["--table"]),
        ([exe, "compare", "--agents", "flail,ch"], ["flail,cheat"]),
        ([exe, "eval", "--ball-time", "p"], ["person"]),
    ]
    if shutil.which("bash"):
        for words, want in cases:
            got = bash_complete(a.bash, fn, words)
            for w in want:
                if w not in got:
                    fail(f"bash: completing {' '.join(words)!r} gave {got}, not {w}")
    if shutil.which("zsh"):
        r = subprocess.run(["zsh", "-n", a.zsh], capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"zsh -n {a.zsh}: {r.stderr}")
    else:
        print("completions_test: zsh is not installed: its file is checked as text only")

    if failures:
        print(f"completions_test: {len(failures)} problems:")
        for f in failures:
            print("  " + f)
        return 1
    n = sum(len(v) for v in per.values())
    print(f"completions_test: {len(commands)} commands, {n} options, {len(agents)} agents and "
          f"{len(tables)} tables in the bash and zsh completions"
          + (" and the man page" if man else "") + "; bash completes them")
    return 0


if __name__ == "__main__":
    sys.exit(main())
