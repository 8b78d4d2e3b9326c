#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Issue 13's tuning protocol (docs/agents.md, "How the defaults were tuned").

Every arm gets the same budget: 8 configurations x 2 tuning seeds (101, 102). Configuration 0
is the current defaults; 1 to 7 are drawn by a seeded random search over the arm's space. Each
trial is one `pinball experiment`; its score is the mean over the two seeds of the greedy
evaluation mean (aggregate.csv). Resumable: a trial folder holding its aggregate.csv is not run
again, and an unfinished one is resumed by `experiment` itself.

Writes data/tuning/<figure>-<agent>.csv per arm and data/tuning/README.md.
Python 3 standard library only.

    /usr/bin/python3 tools/tune.py --pinball /tmp/ci1/build/default/pinball
    /usr/bin/python3 tools/tune.py --plan           # print the configurations, run nothing
    /usr/bin/python3 tools/tune.py --report-only    # rewrite the CSVs and README from the runs
"""

import argparse
import csv
import json
import math
import os
import random
import resource
import shlex
import subprocess
import sys
import time
from decimal import Decimal
from pathlib import Path

SEED = 20261219
TUNING_SEEDS = (101, 102)
CONFIGS = 8
EVAL_BALLS = 2000
JOBS = 2
NICE = 5

# Searched parameters: (key, kind, lo, hi). kind: "log" log-uniform, "uniform", or "log1m":
# the parameter is gamma and 1 - gamma is drawn log-uniform in [lo, hi].
Q_SPACE = [
    ("alpha_final", "log", 0.001, 0.1),
    ("epsilon_final", "log", 0.01, 0.2),
    ("gamma", "log1m", 1e-5, 1e-3),
]
Q_DEFAULTS = {"alpha_final": "0.01", "epsilon_final": "0.05", "gamma": "0.99995"}
Q_FIXED = "alpha_count=1, epsilon=1, epsilon_balls=30000, grid 50 x 25 x 50 x 25"

ARMS = [
    # figure, table, agent, training balls, the figure's own length, space, defaults, fixed
    ("fig5", "single", "q", 30000, 30000, Q_SPACE, Q_DEFAULTS, Q_FIXED),
    ("fig5", "single", "directed-q", 30000, 30000,
     Q_SPACE + [("random_fraction", "uniform", 0.05, 0.5)],
     dict(Q_DEFAULTS, random_fraction="0.25"), Q_FIXED),
    ("fig6", "composite", "q", 50000, 100000, Q_SPACE, Q_DEFAULTS, Q_FIXED),
    ("fig6", "composite", "switched-q", 50000, 100000,
     Q_SPACE + [("switch_lr", "log", 0.005, 0.5), ("temperature", "log", 1, 100)],
     dict(Q_DEFAULTS, switch_lr="0.05", temperature="10"),
     Q_FIXED + ", maps=3, baseline_lr=0.05"),
    ("fig6", "composite", "cq-l", 50000, 100000,
     Q_SPACE + [("gate_lr", "log", 0.005, 0.5), ("sigma", "log", 1, 100),
                ("bias_lr", "log", 0.001, 0.1)],
     dict(Q_DEFAULTS, gate_lr="0.05", sigma="10", bias_lr="0.01"),
     Q_FIXED + ", modules=3, bias=1, init_spread=1"),
    ("beyond", "single", "tile-q", 50000, 100000,
     [("alpha", "log", 0.02, 0.5), ("epsilon_final", "log", 0.01, 0.2),
      ("gamma", "log1m", 1e-5, 1e-3)],
     {"alpha": "0.1", "epsilon_final": "0.05", "gamma": "0.99995"},
     "epsilon=1, epsilon_balls=30000, 16 tilings of 12 x 8 x 6 x 6"),
]


def arm_id(arm):
    return f"{arm[0]}-{arm[2]}"


def sig3(x):
    """x rounded to 3 significant figures, as a plain decimal string (no exponent)."""
    d = Decimal(f"{x:.3g}")
    s = format(d, "f")
    return s.rstrip("0").rstrip(".") if "." in s else s


def draw(arm, seed):
    """The arm's 8 configurations: 0 the defaults, 1-7 drawn from the arm's own stream."""
    space, defaults = arm[5], arm[6]
    rng = random.Random(f"{seed}:{arm_id(arm)}")
    configs = [dict(defaults)]
    for _ in range(1, CONFIGS):
        c = {}
        for key, kind, lo, hi in space:
            if kind == "uniform":
                c[key] = sig3(rng.uniform(lo, hi))
            else:
                x = math.exp(rng.uniform(math.log(lo), math.log(hi)))
                if kind == "log1m":
                    c[key] = format(Decimal(1) - Decimal(sig3(x)), "f")
                else:
                    c[key] = sig3(x)
        configs.append(c)
    return configs


def one_minus(g):
    return format(Decimal(1) - Decimal(g), "f")


def set_args(agent, config):
    out = []
    for k, v in config.items():
        out += ["--set", f"{agent}:{k}={v}"]
    return out


def trial_dir(runs, arm, k):
    return Path(runs) / arm_id(arm) / f"config-{k}"


def command(pinball, arm, k, config, runs):
    _, table, agent, balls = arm[:4]
    return (["nice", "-n", str(NICE), pinball, "experiment", "--table", table, "--agents", agent,
             "--seeds", f"{TUNING_SEEDS[0]}-{TUNING_SEEDS[-1]}", "--balls", str(balls),
             "--eval-balls", str(EVAL_BALLS), "--jobs", str(JOBS),
             "--out", str(trial_dir(runs, arm, k))] + set_args(agent, config))


def run_trial(pinball, arm, k, config, runs):
    d = trial_dir(runs, arm, k)
    if (d / "aggregate.csv").exists():
        return False
    d.mkdir(parents=True, exist_ok=True)
    cmd = command(pinball, arm, k, config, runs)
    print(f"[{time.strftime('%H:%M:%S')}] {arm_id(arm)} config {k}: {shlex.join(cmd)}",
          flush=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    with open(d / "experiment.log", "a") as log:
        code = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    # One line per invocation: a resumed trial's time is the sum of its invocations.
    with open(d / "invocations.jsonl", "a") as f:
        f.write(json.dumps({"started": time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(time.time() - wall)),
                            "wall_seconds": round(wall, 2), "cpu_seconds": round(cpu, 2),
                            "exit": code, "command": shlex.join(cmd)}) + "\n")
    print(f"    exit {code}, {wall:.1f} s wall, {cpu:.1f} s CPU", flush=True)
    if code != 0:
        raise SystemExit(f"tune.py: {d}: experiment exited {code} (see experiment.log)")
    return True


def read_trial(arm, k, runs):
    """Per-seed greedy means, score, wall and CPU seconds of a finished trial, else None."""
    d = trial_dir(runs, arm, k)
    agg = d / "aggregate.csv"
    if not agg.exists():
        return None
    agent = arm[2]
    with open(agg) as f:
        row = next(r for r in csv.DictReader(f) if r["agent"] == agent)
    per_seed = []
    for s in TUNING_SEEDS:
        with open(d / agent / f"seed-{s}" / "eval.csv") as f:
            e = next(csv.DictReader(f))
        per_seed.append((float(e["mean_score"]), float(e["ci95_high"]) - float(e["mean_score"])))
    score = float(row["mean_score"])
    assert abs(score - sum(m for m, _ in per_seed) / len(per_seed)) < 1e-9, agg
    wall = cpu = 0.0
    inv = d / "invocations.jsonl"
    if inv.exists():
        for line in inv.read_text().splitlines():
            j = json.loads(line)
            wall += j["wall_seconds"]
            cpu += j["cpu_seconds"]
    return {"per_seed": per_seed, "score": score, "wall": wall, "cpu": cpu}


def columns(arm):
    cols = ["config"]
    for key, kind, _, _ in arm[5]:
        cols += ["one_minus_gamma", "gamma"] if kind == "log1m" else [key]
    cols += [f"greedy_mean_seed_{s}" for s in TUNING_SEEDS]
    cols += [f"ci95_halfwidth_seed_{s}" for s in TUNING_SEEDS]
    cols += ["score", "delta_vs_config0", "wall_seconds", "cpu_seconds", "set"]
    return cols


def fmt(x, nd=4):
    return f"{x:.{nd}f}"


def arm_rows(arm, seed, runs):
    configs = draw(arm, seed)
    results = [read_trial(arm, k, runs) for k in range(CONFIGS)]
    rows = []
    for k, (c, r) in enumerate(zip(configs, results)):
        row = {"config": k}
        for key, kind, _, _ in arm[5]:
            if kind == "log1m":
                row["one_minus_gamma"] = one_minus(c[key])
            row[key] = c[key]
        row["set"] = " ".join(f"--set {arm[2]}:{k2}={v}" for k2, v in c.items())
        if r:
            for s, (m, h) in zip(TUNING_SEEDS, r["per_seed"]):
                row[f"greedy_mean_seed_{s}"] = fmt(m)
                row[f"ci95_halfwidth_seed_{s}"] = fmt(h)
            row["score"] = fmt(r["score"])
            if results[0]:
                row["delta_vs_config0"] = fmt(r["score"] - results[0]["score"])
            row["wall_seconds"] = fmt(r["wall"], 1)
            row["cpu_seconds"] = fmt(r["cpu"], 1)
        rows.append(row)
    return configs, results, rows


def write_csv(arm, rows, data):
    p = Path(data) / f"{arm_id(arm)}.csv"
    p.parent.mkdir(parents=True, exist_ok=True)
    with open(p, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns(arm), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow(r)


def space_text(arm):
    parts = []
    for key, kind, lo, hi in arm[5]:
        if kind == "log1m":
            parts.append(f"1-gamma log-uniform [{lo:g}, {hi:g}]")
        else:
            parts.append(f"`{key}` {'log-uniform' if kind == 'log' else 'uniform'} [{lo:g}, {hi:g}]")
    return "; ".join(parts)


def write_readme(seed, runs, data, argv):
    lines = [
        "# Tuning data (issue 13, item 3)",
        "",
        "The protocol is in docs/agents.md, \"How the defaults were tuned\". Made by",
        "",
        "    " + argv,
        "",
        f"(random-search seed {seed}; tuning seeds {TUNING_SEEDS[0]} and {TUNING_SEEDS[1]}, "
        f"evaluation seeds 1,000,{TUNING_SEEDS[0]} and 1,000,{TUNING_SEEDS[1]}, "
        f"{EVAL_BALLS} greedy balls each; run folders in `{runs}`, not in git).",
        "`/usr/bin/python3 tools/tune.py --report-only` rewrites these files from the run folders.",
        "",
        "The binary was built from commit 91cf8d2, whose defaults are configuration 0 of every arm.",
        "",
        "One CSV per arm: `config` (0 = the defaults when tuned), every searched value, each tuning",
        "seed's greedy mean and the half-width of its 95% t interval over the 2,000 balls, the",
        "score (the mean of the two), `delta_vs_config0` (score minus configuration 0's, the same",
        "seeds and evaluation balls: a paired difference), wall and CPU seconds of the trial (two",
        "runs at a time under `nice -n 5` on the shared 2-core machine), and the `--set` flags.",
        "",
    ]
    total_cpu = total_wall = 0.0
    for arm in ARMS:
        configs, results, rows = arm_rows(arm, seed, runs)
        done = [r for r in results if r]
        total_cpu += sum(r["cpu"] for r in done)
        total_wall += sum(r["wall"] for r in done)
        lines += [f"## {arm_id(arm)}: `{arm[2]}` on `{arm[1]}`, {arm[3]:,} training balls"
                  + (f" (the figure uses {arm[4]:,})" if arm[4] != arm[3] else ""), ""]
        lines += [f"Searched: {space_text(arm)}. Fixed: {arm[7]}.", ""]
        keys = [k for k, _, _, _ in arm[5]]
        head = ["config"] + [("1-gamma" if k == "gamma" else k) for k in keys] + \
            [f"seed {s}" for s in TUNING_SEEDS] + ["score", "vs config 0 (per seed)"]
        lines.append("| " + " | ".join(head) + " |")
        lines.append("|" + "---|" * len(head))
        for k, (c, r) in enumerate(zip(configs, results)):
            vals = [one_minus(c[key]) if key == "gamma" else c[key] for key in keys]
            if r:
                seeds = [f"{m:.2f} ± {h:.2f}" for m, h in r["per_seed"]]
                if results[0]:
                    d = [m - m0 for (m, _), (m0, _) in zip(r["per_seed"], results[0]["per_seed"])]
                    delta = f"{r['score'] - results[0]['score']:+.2f} ({', '.join(f'{x:+.2f}' for x in d)})"
                else:
                    delta = ""
                tail = seeds + [f"{r['score']:.2f}", delta]
            else:
                tail = ["not run"] * len(TUNING_SEEDS) + ["", ""]
            lines.append("| " + " | ".join([str(k)] + vals + tail) + " |")
        lines.append("")
        if len(done) == CONFIGS:
            best = max(range(CONFIGS), key=lambda i: results[i]["score"])
            scores = sorted((r["score"] for r in results), reverse=True)
            lines += [f"**Chosen: configuration {best}** (score {results[best]['score']:.2f}; "
                      f"configuration 0 {results[0]['score']:.2f}; runner-up "
                      f"{scores[1]:.2f}; range of the 8 scores {scores[-1]:.2f} to {scores[0]:.2f}):",
                      "", "    " + rows[best]["set"], ""]
            lines += [f"Compute: {sum(r['cpu'] for r in results):,.0f} s of CPU, "
                      f"{sum(r['wall'] for r in results):,.0f} s of wall time for the 16 runs.", ""]
        else:
            lines += [f"**Not tuned**: {len(done)} of {CONFIGS} configurations finished.", ""]
    lines += [f"Total: {total_cpu:,.0f} s of CPU, {total_wall:,.0f} s of wall time.", ""]
    (Path(data) / "README.md").write_text("\n".join(lines))


def summary_table(seed, runs):
    """The one-line-per-arm table of docs/agents.md: defaults against the chosen configuration."""
    head = ("| arm | training balls | configuration 0 (defaults) | chosen | its score | "
            "chosen - defaults (per seed) | chosen values |")
    lines = [head, "|---|---|---|---|---|---|---|"]
    for arm in ARMS:
        configs, results, _ = arm_rows(arm, seed, runs)
        if not all(results):
            lines.append(f"| `{arm[2]}` ({arm[0]}) | {arm[3]:,} | "
                         + (f"{results[0]['score']:.2f}" if results[0] else "") +
                         f" | not tuned ({sum(1 for r in results if r)} of {CONFIGS} done) | | | |")
            continue
        best = max(range(CONFIGS), key=lambda i: results[i]["score"])
        d = [m - m0 for (m, _), (m0, _) in zip(results[best]["per_seed"], results[0]["per_seed"])]
        vals = ", ".join(f"`{k}={v}`" for k, v in configs[best].items())
        lines.append(f"| `{arm[2]}` ({arm[0]}) | {arm[3]:,} | {results[0]['score']:.2f} | {best} | "
                     f"{results[best]['score']:.2f} | {results[best]['score'] - results[0]['score']:+.2f} "
                     f"({', '.join(f'{x:+.2f}' for x in d)}) | {vals if best else '(the defaults)'} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pinball", default="/tmp/ci1/build/default/pinball")
    ap.add_argument("--runs", default="/work/tune-runs", help="run folders (out of git)")
    ap.add_argument("--data", default=str(Path(__file__).resolve().parent.parent / "data" / "tuning"))
    ap.add_argument("--seed", type=int, default=SEED, help="random-search seed")
    ap.add_argument("--arms", default="", help="comma-separated subset, e.g. fig5-q,fig5-directed-q")
    ap.add_argument("--plan", action="store_true", help="print the configurations and commands only")
    ap.add_argument("--report-only", action="store_true", help="only rewrite the CSVs and README")
    ap.add_argument("--summary", action="store_true",
                    help="print the one-line-per-arm table of docs/agents.md only")
    a = ap.parse_args()
    arms = [x for x in ARMS if not a.arms or arm_id(x) in a.arms.split(",")]
    if a.arms and len(arms) != len(a.arms.split(",")):
        raise SystemExit(f"tune.py: unknown arm in {a.arms}; arms: {', '.join(map(arm_id, ARMS))}")
    print(f"tune.py: random-search seed {a.seed}", flush=True)
    argv = "/usr/bin/python3 tools/tune.py --pinball " + a.pinball
    if a.summary:
        print(summary_table(a.seed, a.runs))
        return
    if a.plan:
        for arm in arms:
            for k, c in enumerate(draw(arm, a.seed)):
                print(shlex.join(command(a.pinball, arm, k, c, a.runs)))
        return
    for arm in arms:
        if not a.report_only:
            for k, c in enumerate(draw(arm, a.seed)):
                if run_trial(a.pinball, arm, k, c, a.runs):
                    write_csv(arm, arm_rows(arm, a.seed, a.runs)[2], a.data)
                    write_readme(a.seed, a.runs, a.data, argv)
        write_csv(arm, arm_rows(arm, a.seed, a.runs)[2], a.data)
    write_readme(a.seed, a.runs, a.data, argv)


if __name__ == "__main__":
    main()
