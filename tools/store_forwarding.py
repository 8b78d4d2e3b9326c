#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Find likely store-forwarding stalls in a built binary's hot functions.

A 16-byte load (movapd and kin) of memory that was written, a few instructions before, by an
8-byte store (movsd, movq, ...) into either half cannot take its data from the store buffer:
it waits until the stores reach the cache, a dozen or more cycles. Eigen's Vec2(x, y) stores
its two halves one at a time, so a vector made that way and used at once stalls; in the
physics step that cost about a sixth of the time (docs/performance.md, item 9). vec2() in
core/types.hpp makes the vector in a register instead.

Usage: tools/store_forwarding.py BINARY [NAME ...]
  NAME: substrings of the (demangled) functions to check; by default the simulation's hot
  path. Prints each suspect pair; exits 1 if there is one, 0 if none.
A heuristic over objdump's listing (a store within 24 instructions before the load, no call,
return or whole 16-byte store to the same place between): it can miss a stall or name a pair
on a path never taken together. It is a guide for profiling, not a proof.
"""
import re
import subprocess
import sys

HOT = [
    "World::advance", "World::slide_along", "World::resolve", "World::step(",
    "World::find_hit", "arc_hit", "segment_hit", "enter_circle", "time_of_impact",
    "Game::step(", "Environment::run_to_decision", "flipper_first_touch", "flipper_distance",
    "World::sweep_flipper", "World::build_flipper", "make_flipper_pose", "pinball::rotate",
    "World::sense", "World::push_out_of_everything",
]
LOAD = re.compile(r"\t(movapd|movaps|movdqa|movupd|movups|movdqu)\s+([^,]+),%xmm\d+$")
HALF_STORE = re.compile(r"\t(movsd|movq|movlpd|movhpd|movlps|movhps)\s+[^,]+,([^,]+)$")
WHOLE_STORE = re.compile(r"\t(movapd|movaps|movdqa|movupd|movups|movdqu)\s+%xmm\d+,([^,]+)$")
MEM = re.compile(r"(-?0x[0-9a-f]+|)\((%r[a-z0-9]+)\)$")
FUNC = re.compile(r"^[0-9a-f]+ <(.*)>:$")


def place(operand):
    m = MEM.search(operand.strip())
    if not m:
        return None
    return m.group(2), int(m.group(1), 16) if m.group(1) else 0


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 2
    names = sys.argv[2:] or HOT
    listing = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", sys.argv[1]],
                             check=True, capture_output=True, text=True).stdout
    found = 0
    func, body = None, []

    def check():
        nonlocal found
        if func is None or not any(n in func for n in names):
            return
        for i, line in enumerate(body):
            m = LOAD.search(line)
            where = place(m.group(2)) if m else None
            if not where:
                continue
            for j in range(i - 1, max(-1, i - 25), -1):
                before = body[j]
                if "\tcall" in before or "\tret" in before:
                    break
                w = WHOLE_STORE.search(before)
                if w and place(w.group(2)) == where:
                    break
                h = HALF_STORE.search(before)
                if h:
                    there = place(h.group(2))
                    if there and there[0] == where[0] and there[1] in (where[1], where[1] + 8):
                        print(f"{func}\n  {before.strip()}\n  {line.strip()}")
                        found += 1
                        break

    for line in listing.split("\n"):
        m = FUNC.match(line)
        if m:
            check()
            func, body = m.group(1), []
        elif line.strip():
            body.append(line)
    check()
    print(f"{found} suspect pair(s) in {len(names)} function name(s) checked")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
