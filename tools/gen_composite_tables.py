#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Seeded layouts of the composite table, for the fair test of the composite claim.

    /usr/bin/python3 tools/gen_composite_tables.py --seed 3              # the table on stdout
    /usr/bin/python3 tools/gen_composite_tables.py --seed 3 --out FILE   # or into FILE

Each table keeps the shipped composite table's frame (walls, top arc, shooter lane and its
gate, inlane guides), flippers, launcher, drain, control region, stuck rule and bonus rule:
three scoring obstacles of radius 18 mm, restitution 0.7, 2 points each, each inside its own
guard arc (radius 0.05 m, 6 mm thick, restitution 0.6, an 80-degree opening), all three in
group "abc", whose [[bonus]] pays 100. What is drawn, uniformly and independently:

  - each obstacle's centre: x in [0.083, 0.393] m, y in [0.40, 0.98] m (the guard's outer
    edge, 53 mm from the centre, at least MARGIN = 30 mm, more than a ball's 27 mm, from the
    left wall x = 0 and the shooter lane's wall x = 0.476; above the control region and the
    inlane guides, whose tops are at y = 0.30);
  - the direction its guard's opening faces, in [-135, -45] degrees (straight down, towards
    the flippers, +-45 degrees; the shipped table has -90 for all three).

Positions are rounded to 1 mm and directions to 1 degree before the checks. A draw of all
three is rejected, and the next one drawn from the same stream, unless:

  1. inside the playfield: each guard's outer edge is MARGIN inside the top arc (centre
     (0.257, 0.81), radius 0.257) where it is above y = 0.81 (the side walls are covered by
     the x range);
  2. no overlap: any two centres at least 2 x 53 mm + MARGIN apart (a ball passes between
     any two guards);
  3. clear of the shooter lane and of the flippers: given by the ranges above;
  4. the opening faces the flippers: the line from the centre through the opening meets
     y = 0.20 (the flippers' height) within the control region's x span [0.05, 0.43];
  5. the opening is not shadowed: that line, from the guard's mouth down to y = 0.20, passes
     no other guard closer than 53 mm + the ball's radius (13.5 mm).

The random stream is Python's random.Random(seed) and only its random() is used (the seeding
from an int and random() have been the same since Python 3.2), and numbers are written with
fixed formats, so a seed gives the same bytes on every run. Plain Python 3 standard library;
the test composite_test_tables runs it with /usr/bin/python3.
"""
import argparse
import math
import random
import sys

GUARD_RADIUS = 0.05
GUARD_THICKNESS = 0.006
GUARD_OUTER = GUARD_RADIUS + GUARD_THICKNESS / 2  # 0.053
BALL_RADIUS = 0.0135
MARGIN = 0.030
LANE_WALL_X = 0.476
X_RANGE = (GUARD_OUTER + MARGIN, LANE_WALL_X - GUARD_OUTER - MARGIN)  # (0.083, 0.393)
Y_RANGE = (0.40, 0.98)
TOP_ARC_CENTRE = (0.257, 0.81)
TOP_ARC_RADIUS = 0.257
OPENING_DEG = 80.0  # as shipped
DIRECTION_RANGE = (-135.0, -45.0)
FLIPPER_Y = 0.20
CONTROL_X = (0.05, 0.43)
MAX_DRAWS = 100000

FRAME_TOP = """\
[table]
name = "{name}"
description = "Generated composite layout (seed {seed}): three guarded obstacles, 2 points each, 100-point bonus for all three"
width = 0.514
height = 1.067
slope_deg = 6.5
time_step = 0.001
max_ball_time = 90.0
jitter_deg = 1.0

[ball]
radius = 0.0135

# Outer wall: left side, then (after the top arc) the right side and the shooter lane.
[[wall]]
points = [[0.0, 0.0], [0.0, 0.81]]
restitution = 0.5

[[arc]]
centre = [0.257, 0.81]
radius = 0.257
start_deg = 0.0
end_deg = 180.0
restitution = 0.5

[[wall]]
points = [[0.514, 0.81], [0.514, 0.03], [0.476, 0.03], [0.476, 0.76]]
restitution = 0.5

# One-way gate over the shooter lane: the ball leaves the lane but never falls back into it.
[[wall]]
points = [[0.476, 0.76], [0.514, 0.79]]
one_way = true
restitution = 0.3

# Inlane guides leading down to the flipper pivots.
[[wall]]
points = [[0.0, 0.30], [0.123, 0.175]]
restitution = 0.2

[[wall]]
points = [[0.353, 0.175], [0.476, 0.30]]
restitution = 0.2
"""

# The two flippers are one shape, the right one the left one's mirror image about x = 0.238:
# side, pivot x, rest and up angles (degrees) of each.
FLIPPER = """\
[[flipper]]
side = "{side}"
pivot = [{x}, 0.16]
length = 0.072
base_radius = 0.012
tip_radius = 0.007
rest_deg = {rest}
up_deg = {up}
omega = 75.0
restitution = 0.5

"""
FLIPPERS = [("left", "0.135", "-28.0", "28.0"), ("right", "0.341", "208.0", "152.0")]

FRAME_BOTTOM = """\
[[bonus]]
group = "abc"
points = 100

""" + "".join(FLIPPER.format(side=side, x=x, rest=rest, up=up)
              for side, x, rest, up in FLIPPERS) + """\
[launcher]
position = [0.495, 0.05]
direction_deg = 90.0
speed = 2.2
random = 0.03

[drain]
y = 0.02

[control]
region = [0.05, 0.06, 0.43, 0.30]
decision_interval = 0.04

[stuck]
time = 3.0
distance = 0.005
"""


def draw(rng):
    """One draw of the three (x, y, direction_deg), rounded as written."""
    out = []
    for _ in range(3):
        x = X_RANGE[0] + (X_RANGE[1] - X_RANGE[0]) * rng.random()
        y = Y_RANGE[0] + (Y_RANGE[1] - Y_RANGE[0]) * rng.random()
        d = DIRECTION_RANGE[0] + (DIRECTION_RANGE[1] - DIRECTION_RANGE[0]) * rng.random()
        out.append((round(x, 3), round(y, 3), float(round(d))))
    return out


def segment_point_distance(a, b, p):
    ax, ay = a
    bx, by = b
    px, py = p
    dx, dy = bx - ax, by - ay
    t = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)
    t = max(0.0, min(1.0, t))
    return math.hypot(ax + t * dx - px, ay + t * dy - py)


def rejection(targets):
    """Why the draw fails the checks (docs above), or None if it passes."""
    for i, (x, y, d) in enumerate(targets):
        if y > TOP_ARC_CENTRE[1]:
            r = math.hypot(x - TOP_ARC_CENTRE[0], y - TOP_ARC_CENTRE[1])
            if r + GUARD_OUTER + MARGIN > TOP_ARC_RADIUS:
                return "guard %d too close to the top arc" % i
        for j in range(i):
            xj, yj, _ = targets[j]
            if math.hypot(x - xj, y - yj) < 2 * GUARD_OUTER + MARGIN:
                return "guards %d and %d overlap or leave no way between them" % (j, i)
        ux, uy = math.cos(math.radians(d)), math.sin(math.radians(d))
        mouth = (x + GUARD_OUTER * ux, y + GUARD_OUTER * uy)
        t = (FLIPPER_Y - mouth[1]) / uy  # uy < 0: the opening faces down
        foot = (mouth[0] + t * ux, FLIPPER_Y)
        if not CONTROL_X[0] <= foot[0] <= CONTROL_X[1]:
            return "guard %d opens away from the flippers" % i
        for j, (xj, yj, _) in enumerate(targets):
            if j != i and segment_point_distance(mouth, foot, (xj, yj)) < GUARD_OUTER + BALL_RADIUS:
                return "guard %d's opening is shadowed by guard %d" % (i, j)
    return None


def fmt(v):
    s = "%.3f" % v
    s = s.rstrip("0")
    return s + "0" if s.endswith(".") else s


def table_text(seed):
    rng = random.Random(seed)
    for n in range(1, MAX_DRAWS + 1):
        targets = draw(rng)
        if rejection(targets) is None:
            break
    else:
        raise SystemExit("gen_composite_tables: no acceptable draw in %d for seed %d" % (MAX_DRAWS, seed))
    targets.sort()  # left to right: a, b, c
    names = ["a", "b", "c"]
    head = [
        "# Generated by tools/gen_composite_tables.py --seed %d: do not edit (the test" % seed,
        "# composite_test_tables regenerates it and compares the bytes). The shipped composite",
        "# table's frame, flippers, launcher, drain, control region and bonus rule, with the three",
        "# guarded obstacles placed at random within the generator's bounds (draw %d of the seed's" % n,
        "# stream, the first that passed its geometric checks):",
    ]
    for name, (x, y, d) in zip(names, targets):
        head.append("#   %s: centre (%s, %s), guard opening faces %s degrees" % (name, fmt(x), fmt(y), fmt(d)))
    parts = ["\n".join(head) + "\n\n", FRAME_TOP.format(name="gen-%d" % seed, seed=seed)]
    parts.append("\n# Three guarded scoring obstacles, 2 points per collision each; striking all three in one\n"
                 "# ball pays a 100-point bonus, after which the group starts again.\n")
    for name, (x, y, _) in zip(names, targets):
        parts.append('[[obstacle]]\nname = "%s"\ncentre = [%s, %s]\nradius = 0.018\n'
                     'restitution = 0.7\npoints = 2\ngroup = "abc"\n\n' % (name, fmt(x), fmt(y)))
    for name, (x, y, d) in zip(names, targets):
        half = OPENING_DEG / 2
        parts.append("# %s's guard: an %d-degree opening facing %s degrees.\n" % (name, OPENING_DEG, fmt(d)))
        parts.append("[[arc]]\ncentre = [%s, %s]\nradius = 0.05\nstart_deg = %s\nend_deg = %s\n"
                     "thickness = 0.006\nrestitution = 0.6\n\n"
                     % (fmt(x), fmt(y), fmt(d + half), fmt(d + 360 - half)))
    parts.append(FRAME_BOTTOM)
    return "".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, required=True, help="the layout's seed (gen-N.toml has seed N)")
    ap.add_argument("--out", help="write the table here (default: stdout)")
    a = ap.parse_args()
    text = table_text(a.seed)
    if a.out:
        with open(a.out, "w", encoding="ascii", newline="\n") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
