#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Developer tool: draw a table file (and optionally a trajectory CSV from pinball_trace) to a
PNG with ImageMagick, to check layouts before the X11 view exists.
Usage: render_table.py TABLE.toml OUT.png [trace.csv]"""
import csv, math, subprocess, sys, tomllib

tab = tomllib.load(open(sys.argv[1], 'rb'))
out = sys.argv[2]
S = 800  # pixels per metre
W, H = tab['table']['width'], tab['table']['height']
def px(p): return (p[0] * S + 10, (H - p[1]) * S + 10)
cmds = []
def line(a, b, col='black', w=2):
    (x0, y0), (x1, y1) = px(a), px(b)
    cmds.append(f'<line x1="{x0:.1f}" y1="{y0:.1f}" x2="{x1:.1f}" y2="{y1:.1f}" stroke="{col}" stroke-width="{w}"/>')
def circle(c, r, col='black', fill='none'):
    x, y = px(c)
    cmds.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="{r * S:.1f}" stroke="{col}" stroke-width="2" fill="{fill}"/>')
for w in tab.get('wall', []):
    pts = w['points']
    for a, b in zip(pts, pts[1:]):
        line(a, b, 'blue' if w.get('one_way') else 'black', 2 + w.get('thickness', 0) * S)
for a in tab.get('arc', []):
    c, r = a['centre'], a['radius']
    n = 60
    s0, s1 = math.radians(a['start_deg']), math.radians(a['end_deg'])
    pts = [(c[0] + r * math.cos(s0 + (s1 - s0) * i / n), c[1] + r * math.sin(s0 + (s1 - s0) * i / n)) for i in range(n + 1)]
    for p, q in zip(pts, pts[1:]):
        line(p, q, 'black', 2 + a.get('thickness', 0) * S)
for o in tab.get('obstacle', []):
    circle(o['centre'], o['radius'], 'red', 'pink' if o.get('points', 0) else 'none')
for o in tab.get('post', []):
    circle(o['centre'], o['radius'], 'gray')
for f in tab.get('flipper', []):
    for ang, col in ((f['rest_deg'], 'green'), (f['up_deg'], 'lightgreen')):
        t = math.radians(ang)
        tip = (f['pivot'][0] + f['length'] * math.cos(t), f['pivot'][1] + f['length'] * math.sin(t))
        circle(f['pivot'], f['base_radius'], col)
        circle(tip, f['tip_radius'], col)
        line(f['pivot'], tip, col, 2)
r = tab['control']['region']
for a, b in (((r[0], r[1]), (r[2], r[1])), ((r[2], r[1]), (r[2], r[3])), ((r[2], r[3]), (r[0], r[3])), ((r[0], r[3]), (r[0], r[1]))):
    line(a, b, 'orange', 1)
line((0, tab['drain']['y']), (W, tab['drain']['y']), 'purple', 1)
if len(sys.argv) > 3:
    rows = list(csv.DictReader(open(sys.argv[3])))
    keep = sorted({r['ball'] for r in rows}, key=int)[:int(sys.argv[4]) if len(sys.argv) > 4 else 4]
    rows = [r for r in rows if r['ball'] in keep]
    cols = ['red', 'magenta', 'cyan', 'brown', 'darkgreen', 'navy']
    prev = None
    for row in rows:
        p = (float(row['x']), float(row['y']))
        if prev and prev[0] == row['ball']:
            line(prev[1], p, cols[int(row['ball']) % len(cols)], 1)
        prev = (row['ball'], p)
size = f"{int(W * S) + 20}x{int(H * S) + 20}"
svg = out + '.svg'
w, h = size.split('x')
open(svg, 'w').write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}">'
                     f'<rect width="{w}" height="{h}" fill="white"/>' + "\n".join(cmds) + '</svg>')
subprocess.run(['convert', svg, out], check=True)
