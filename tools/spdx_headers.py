#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Checks, or adds, the SPDX lines at the top of every source file the project wrote.

    tools/spdx_headers.py --check             exit 1 and list the files that lack them
    tools/spdx_headers.py --fix [PATH...]     add them where they are missing (idempotent;
                                              only under the PATHs, if given)
    --root DIR                                another checkout than this script's

The lines, in the file's comment syntax, after a shebang line if there is one:

    // SPDX-License-Identifier: MIT
    // SPDX-FileCopyrightText: 2026 The pinball authors

The files: C++ (.cpp, .hpp, .h), Python (.py, .pyi), shell (.sh), CMake (.cmake,
CMakeLists.txt) under src/, include/, tests/, bench/, tools/, python/src/, python/pinball/,
python/tests/ and python/examples/, plus the top-level CMakeLists.txt, build.sh, .ci/run and
python/pinball_build.py. Test data (tables, fuzz corpora) is not source and is left alone.
The licence itself is LICENSE; packaging/copyright is the Debian (DEP-5) form of it.
"""
import pathlib
import sys

LICENSE = "SPDX-License-Identifier: MIT"
COPYRIGHT = "SPDX-FileCopyrightText: 2026 The pinball authors"
DIRS = ["src", "include", "tests", "bench", "tools", "python/src", "python/pinball",
        "python/tests", "python/examples"]
FILES = ["CMakeLists.txt", "build.sh", ".ci/run", "python/pinball_build.py",
         "python/CMakeLists.txt"]
SUFFIXES = {".cpp": "//", ".hpp": "//", ".h": "//", ".py": "#", ".pyi": "#", ".sh": "#",
            ".cmake": "#"}
SKIP_PARTS = {"corpus", "regress", "hostile", "__pycache__"}


def comment_of(path: pathlib.Path):
    if path.name == "CMakeLists.txt":
        return "#"
    if path.suffix in SUFFIXES:
        return SUFFIXES[path.suffix]
    if path.suffix == "" and path.is_file():
        with open(path, "rb") as f:
            first = f.readline()
        if first.startswith(b"#!") and (b"sh" in first or b"python" in first):
            return "#"
    return None


def sources(root: pathlib.Path):
    out = []
    for d in DIRS:
        base = root / d
        if not base.is_dir():
            continue
        for p in sorted(base.rglob("*")):
            if not p.is_file() or SKIP_PARTS & set(p.relative_to(root).parts):
                continue
            if comment_of(p):
                out.append(p)
    for f in FILES:
        p = root / f
        if p.is_file():
            out.append(p)
    return sorted(set(out))


def has_header(text: str) -> bool:
    head = "\n".join(text.splitlines()[:5])
    return LICENSE in head and COPYRIGHT in head


def add_header(text: str, c: str) -> str:
    lines = text.splitlines(keepends=True)
    block = f"{c} {LICENSE}\n{c} {COPYRIGHT}\n"
    at = 0
    if lines and lines[0].startswith("#!"):
        at = 1
        # A Python encoding line stays on the first two lines.
        if c == "#" and len(lines) > 1 and "coding" in lines[1] and lines[1].startswith("#"):
            at = 2
    # Lines already there (one of the two) are replaced, not doubled.
    rest = [l for l in lines[at:at + 3] if LICENSE in l or COPYRIGHT in l]
    body = lines[at:]
    for l in rest:
        body.remove(l)
    return "".join(lines[:at]) + block + "".join(body)


def main(argv):
    fix = "--fix" in argv
    check = "--check" in argv
    root = pathlib.Path(__file__).resolve().parent.parent
    if "--root" in argv:
        i = argv.index("--root")
        if i + 1 >= len(argv):
            print("spdx_headers: --root needs a folder", file=sys.stderr)
            return 2
        root = pathlib.Path(argv[i + 1]).resolve()
        argv = argv[:i] + argv[i + 2:]
    only = [(pathlib.Path.cwd() / a).resolve() for a in argv if not a.startswith("--")]
    if fix == check or (check and only):
        print("\n".join(__doc__.strip().splitlines()[2:6]), file=sys.stderr)
        return 2
    missing = []
    for p in sources(root):
        if only and not any(p == o or o in p.parents for o in only):
            continue
        text = p.read_text(encoding="utf-8")
        if has_header(text):
            continue
        if fix:
            p.write_text(add_header(text, comment_of(p)), encoding="utf-8")
        missing.append(p.relative_to(root))
    if fix:
        print(f"spdx_headers: added the SPDX lines to {len(missing)} files")
        return 0
    if missing:
        print(f"spdx_headers: {len(missing)} source files lack the SPDX lines "
              f"('{LICENSE}', '{COPYRIGHT}') in their first lines:")
        for p in missing:
            print(f"  {p}")
        print("add them with: tools/spdx_headers.py --fix")
        return 1
    print(f"spdx_headers: all {len(sources(root))} source files have the SPDX lines")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
