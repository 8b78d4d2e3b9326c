#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Paired statistics of agents evaluated on the same balls (docs/results.md, "Beyond 1996:
mastering the people's table").

    tools/beyond1996.py --ref flail NAME=balls.csv [NAME=balls.csv ...] [--json OUT]

Each CSV (or CSV.gz) is `pinball eval --balls-csv` output (ball,score,seconds) of the same --seed and
--balls, so row i is the same ball (derive_seed(S, i)) for every agent. For each agent: the
mean score per ball and its 95% CI (normal, n is thousands), the interquartile mean (IQM,
Agarwal et al. 2021) of the ball scores with a 95% percentile-bootstrap CI (2,000 resamples
of balls, seeded), the score per minute of play, and, against each --ref agent, the paired
difference of means with its 95% CI and the ratio of means with a paired-bootstrap 95% CI.
"""
import argparse
import csv
import gzip
import json
import math
import sys

import numpy as np


def read(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or set(rows[0]) != {"ball", "score", "seconds"}:
        sys.exit(f"{path}: not a pinball eval --balls-csv file")
    return (np.array([float(r["score"]) for r in rows]),
            np.array([float(r["seconds"]) for r in rows]))


def iqm(x):
    x = np.sort(x)
    n = len(x)
    lo, hi = int(math.floor(0.25 * n)), int(math.ceil(0.75 * n))
    return float(x[lo:hi].mean())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="NAME=balls.csv")
    ap.add_argument("--ref", action="append", default=[], help="reference agent (repeatable)")
    ap.add_argument("--resamples", type=int, default=10000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", help="also write the figures here")
    a = ap.parse_args()
    runs = {}
    for r in a.runs:
        name, _, path = r.partition("=")
        if not path:
            sys.exit(f"{r}: want NAME=FILE")
        runs[name] = read(path)
    n = {len(s) for s, _ in runs.values()}
    if len(n) != 1:
        sys.exit(f"the files hold different numbers of balls: {sorted(n)}")
    n = n.pop()
    # Points on the paper's tables are tens a ball, on arcade thousands.
    big = max(s.mean() for s, _ in runs.values()) >= 1000
    f = (lambda v: f"{v:,.0f}") if big else (lambda v: f"{v:.2f}")
    g = (lambda v: f"{v:+,.0f}") if big else (lambda v: f"{v:+.2f}")
    rng = np.random.default_rng(a.seed)
    idx = rng.integers(0, n, size=(a.resamples, n))
    out = {"balls": n, "agents": {}}
    print(f"{n} balls per agent, the same balls for every agent\n")
    print("| agent | mean per ball [95% CI] | IQM [95% CI] | ball life (s) | per minute |")
    print("|---|---|---|---|---|")
    for name, (s, t) in runs.items():
        half = 1.96 * s.std(ddof=1) / math.sqrt(n)
        boot = np.sort(np.array([iqm(s[i]) for i in idx[: min(a.resamples, 2000)]]))
        lo, hi = boot[int(0.025 * len(boot))], boot[int(0.975 * len(boot)) - 1]
        per_min = s.sum() / (t.sum() / 60)
        out["agents"][name] = {"mean": s.mean(), "ci95": [s.mean() - half, s.mean() + half],
                               "iqm": iqm(s), "iqm_ci95": [lo, hi], "life": t.mean(),
                               "per_minute": per_min}
        print(f"| {name} | {f(s.mean())} [{f(s.mean() - half)}, {f(s.mean() + half)}] | "
              f"{f(iqm(s))} [{f(lo)}, {f(hi)}] | {t.mean():.1f} | {per_min:,.0f} |")
    for ref in a.ref:
        if ref not in runs:
            sys.exit(f"--ref {ref}: no such run")
        print(f"\nPaired against {ref} (the same balls):\n")
        print(f"| agent | mean − {ref} [95% CI] | mean / {ref} [95% CI] | balls better |")
        print("|---|---|---|---|")
        r = runs[ref][0]
        for name, (s, _) in runs.items():
            if name == ref:
                continue
            d = s - r
            half = 1.96 * d.std(ddof=1) / math.sqrt(n)
            ratios = np.sort(s[idx].mean(axis=1) / r[idx].mean(axis=1))
            rlo, rhi = ratios[int(0.025 * len(ratios))], ratios[int(0.975 * len(ratios)) - 1]
            better = float((d > 0).mean())
            out["agents"][name][f"minus_{ref}"] = [d.mean(), d.mean() - half, d.mean() + half]
            out["agents"][name][f"ratio_{ref}"] = [s.mean() / r.mean(), rlo, rhi]
            print(f"| {name} | {g(d.mean())} [{g(d.mean() - half)}, {g(d.mean() + half)}] | "
                  f"{s.mean() / r.mean():.2f} [{rlo:.2f}, {rhi:.2f}] | {better:.0%} |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
