# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Decisions per second: one env, VectorEnv at several n, and `pinball eval` (the C++
environment on its own) for the same work: Flail on the single table.

    PYTHONPATH=build/default/python python3 python/examples/speed.py [--runs 5] [--seconds 2]

Prints one line per configuration: the median over the runs of decisions per wall second and
of decisions per CPU second (user + system time of all the process's threads, or of the
pinball processes: on a shared machine the wall figure depends on who else runs, the CPU one
much less). docs/performance.md has the results.
"""
import argparse
import json
import os
import pathlib
import resource
import statistics
import subprocess
import time

import numpy as np

import pinball

ROOT = pathlib.Path(__file__).resolve().parents[2]


def single_env(seconds, seed, table):
    env = pinball.make(table, seed=seed)
    obs, _ = env.reset()
    decisions, ticks = 0, 0
    t0, c0 = time.perf_counter(), time.process_time()
    deadline = t0 + seconds
    while True:
        for _ in range(1000):
            obs, reward, terminated, truncated, info = env.step(1 if obs[4] else 0)
            decisions += 1
            ticks += info["ticks"]
            if terminated or truncated:
                obs, info = env.reset()
                ticks += info["ticks"]
        if time.perf_counter() >= deadline:
            break
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return decisions / wall, decisions / cpu, ticks / wall


def vector_env(n, seconds, seed, table, threads):
    vec = pinball.VectorEnv(n, table, seed=seed, num_threads=threads)
    obs, _ = vec.reset()
    decisions = 0
    t0, c0 = time.perf_counter(), time.process_time()
    deadline = t0 + seconds
    while time.perf_counter() < deadline:
        obs, reward, terminated, truncated, info = vec.step((obs[:, 4] > 0).astype(np.int64))
        decisions += n
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return decisions / wall, decisions / cpu, None  # info["ticks"] omits the resets' ticks


def cpp_eval(binary, processes, balls, seed, table):
    """`pinball eval --agent flail`, `processes` at once: summed decisions per wall second
    (each process's own wall_seconds), decisions per CPU second, ticks per wall second."""
    cmd = [binary, "eval", "--agent", "flail", "--table", table, "--balls", str(balls), "--json"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    procs = [subprocess.Popen(cmd + ["--seed", str(seed + p)], stdout=subprocess.PIPE, text=True)
             for p in range(processes)]
    d = t = decisions = 0.0
    for p in procs:
        j = json.loads(p.communicate()[0].strip().splitlines()[-1])
        d += j["decisions"] / j["wall_seconds"]
        t += j["steps"] / j["wall_seconds"]
        decisions += j["decisions"]
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return d, decisions / cpu, t


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--seconds", type=float, default=2.0, help="per run")
    ap.add_argument("--table", default="single")
    ap.add_argument("--sizes", default="1,16,64,256")
    ap.add_argument("--threads", type=int, default=None, help="VectorEnv threads (default auto)")
    ap.add_argument("--binary", default=os.environ.get("PINBALL_BINARY",
                                                       str(ROOT / "build/default/pinball")))
    ap.add_argument("--balls", type=int, default=2000, help="per pinball eval run")
    args = ap.parse_args()

    hw = pinball._core.hardware_threads()
    configs = [("C++ pinball eval, 1 process",
                lambda r: cpp_eval(args.binary, 1, args.balls, r + 1, args.table))]
    if hw > 1:
        configs.append((f"C++ pinball eval, {hw} processes",
                        lambda r: cpp_eval(args.binary, hw, args.balls, 10 * r + 1, args.table)))
    configs.append(("Python, one env (make)",
                    lambda r: single_env(args.seconds, r + 1, args.table)))
    for n in map(int, args.sizes.split(",")):
        configs.append((f"Python, VectorEnv n={n} ({args.threads or min(n, hw)} thr)",
                        lambda r, n=n: vector_env(n, args.seconds, r + 1, args.table,
                                                  args.threads)))
    # Run r of every configuration, then run r + 1: a change of load on a shared machine
    # then falls on all of them alike.
    results = {name: [] for name, _ in configs}
    for r in range(args.runs):
        for name, f in configs:
            results[name].append(f(r))
    medians = {}
    for name, _ in configs:
        d, c, t = zip(*results[name])
        medians[name] = statistics.median(d)
        ticks = f"{statistics.median(t):>12,.0f} ticks/s" if t[0] is not None else " " * 20
        print(f"{name:32s} {statistics.median(d):>8,.0f} decisions/s  {statistics.median(c):>8,.0f}"
              f" per CPU-s  {ticks}  (runs, wall: {', '.join(f'{x:,.0f}' for x in d)})")
    print(f"(PinBall domain, the issue's figure: 9,000 steps/s; one env here is "
          f"{medians['Python, one env (make)'] / 9000:.1f}x that)")


if __name__ == "__main__":
    main()
