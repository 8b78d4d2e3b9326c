# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Train in PyTorch, watch in the game: a small Double DQN trained in torch on the arcade
table with the player's actions and the state vector, exported as a `dqn` agent file that the
C++ game plays (eval, watch) with the same weights, bit for bit.

    apt-get install python3-torch        # Debian 12; only this example needs it
    PYTHONPATH=build/default/python python3 python/examples/dqn_torch.py [--decisions 200000]
    build/default/pinball watch --table arcade --agent dqn --load dqn-torch-arcade.agent

The network is the C++ agent's form (pinball.torch_export): the state vector in (already
scaled by the game: positions mapped to [-1, 1] across the table, velocities / 4 m/s, 0/1
flags), ReLU hidden layers of one width, one linear output per action, trained on rewards /
reward_scale.
The transition spans info["ticks"] physics ticks, so the target discounts by gamma ** ticks
(gamma per tick, as the C++ learners do, docs/agents.md):

    target = r + gamma ** k * Q_target(s', argmax_a Q(s', a))     (Double DQN)
    target = r                                                     (terminated: the ball drained)

A truncated ball (the ball-time limit) bootstraps from its final observation. Exploration is
epsilon-greedy; a random action at a flipper decision nudges with probability --explore-nudge
(nudges count tilt warnings), at a launch decision it is any plunge strength. After training,
the exported file is loaded back in C++ and plays balls 0 .. N-1 of --eval-seed (as `pinball
eval --load FILE --seed S --balls N`), beside an untrained network of the same shape and
Flail (the paper's baseline, which flips whenever asked). A short run like the default learns
to beat the untrained network, not Flail: see docs/python.md.
"""
import argparse
import sys
import time

import numpy as np

try:
    import torch
    from torch import nn
except ImportError:
    sys.exit("dqn_torch.py needs PyTorch, which is only for the torch examples: on Debian 12, "
             "apt-get install python3-torch")

import pinball
from pinball import torch_export

FIRST_NUDGE = 7  # the player's set: 0..6 release / hold / tap, 7..9 nudge (action_names)


class Replay:
    """A ring buffer of transitions (s, a, r, discount, s'); discount = gamma ** ticks, or 0
    after a drain."""

    def __init__(self, capacity, obs_size):
        self.s = np.zeros((capacity, obs_size), np.float32)
        self.s2 = np.zeros((capacity, obs_size), np.float32)
        self.a = np.zeros(capacity, np.int64)
        self.r = np.zeros(capacity, np.float32)
        self.discount = np.zeros(capacity, np.float32)
        self.capacity, self.size, self.next = capacity, 0, 0

    def add(self, s, a, r, discount, s2):
        idx = (self.next + np.arange(len(a))) % self.capacity
        self.s[idx], self.a[idx], self.r[idx], self.discount[idx], self.s2[idx] = (
            s, a, r, discount, s2)
        self.next = (self.next + len(a)) % self.capacity
        self.size = min(self.size + len(a), self.capacity)

    def sample(self, rng, batch):
        i = rng.integers(0, self.size, batch)
        return (torch.from_numpy(self.s[i]), torch.from_numpy(self.a[i]),
                torch.from_numpy(self.r[i]), torch.from_numpy(self.discount[i]),
                torch.from_numpy(self.s2[i]))


def random_actions(rng, launch, n_actions, explore_nudge):
    """Uniform plunges at a launch decision; otherwise a flipper action, or a nudge with
    probability explore_nudge (as the C++ dqn explores)."""
    n = len(launch)
    flipper = rng.integers(0, FIRST_NUDGE, n)
    nudge = rng.integers(FIRST_NUDGE, n_actions, n)
    a = np.where(rng.random(n) < explore_nudge, nudge, flipper)
    return np.where(launch, rng.integers(0, n_actions, n), a)


def train(args, vec, q, target, rng):
    opt = torch.optim.Adam(q.parameters(), lr=args.lr)
    n_actions = vec.single_action_space.n
    replay = Replay(args.replay, len(vec.observation_names))
    obs, info = vec.reset()
    s, launch = obs.astype(np.float32), info["launch"]
    ball_scores, done, updates, t0 = [], 0, 0, time.time()
    report_every = max(args.decisions // 10, vec.num_envs)
    next_report = report_every
    while done < args.decisions:
        eps = max(args.eps_final, 1 - done / (args.eps_fraction * args.decisions))
        with torch.no_grad():
            greedy = q(torch.from_numpy(s)).argmax(1).numpy()
        explore = rng.random(vec.num_envs) < eps
        a = np.where(explore, random_actions(rng, launch, n_actions, args.explore_nudge), greedy)
        obs, r, terminated, truncated, info = vec.step(a.astype(np.int64))
        discount = np.where(terminated, 0.0, args.gamma ** info["ticks"])
        replay.add(s, a, r / args.reward_scale, discount, info["final_obs"].astype(np.float32))
        s, launch = obs.astype(np.float32), info["launch"]
        ball_scores.extend(info["score"][terminated | truncated])
        done += vec.num_envs
        if replay.size >= max(args.batch, args.learn_start):
            for _ in range(args.updates_per_step):
                bs, ba, br, bd, bs2 = replay.sample(rng, args.batch)
                with torch.no_grad():
                    best = q(bs2).argmax(1, keepdim=True)
                    y = br + bd * target(bs2).gather(1, best).squeeze(1)
                pred = q(bs).gather(1, ba.unsqueeze(1)).squeeze(1)
                loss = nn.functional.smooth_l1_loss(pred, y)
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(q.parameters(), args.grad_clip)
                opt.step()
                updates += 1
                if updates % args.target_every == 0:
                    target.load_state_dict(q.state_dict())
        if done >= next_report:
            recent = ball_scores[-200:]
            print(f"  {done:>8,} decisions  {len(ball_scores):>5,} balls  eps {eps:.2f}  "
                  f"{updates:>7,} updates  mean score of the last {len(recent)} balls "
                  f"{np.mean(recent) if recent else 0:8.1f}  ({time.time() - t0:.0f} s)",
                  flush=True)
            next_report += report_every
    return replay


def ci95(x):
    return 1.96 * np.std(x, ddof=1) / np.sqrt(len(x)) if len(x) > 1 else 0.0


def main():
    ap = argparse.ArgumentParser(description="Train a DQN in PyTorch, export it for the game")
    ap.add_argument("--table", default="arcade")
    ap.add_argument("--decisions", type=int, default=200_000, help="training decisions")
    ap.add_argument("--envs", type=int, default=8, help="VectorEnv size")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=None, help="agent file (default dqn-torch-TABLE.agent)")
    ap.add_argument("--hidden", type=int, default=64)
    ap.add_argument("--layers", type=int, default=2, help="hidden layers, 1..4")
    ap.add_argument("--gamma", type=float, default=0.9998, help="per physics tick")
    ap.add_argument("--lr", type=float, default=5e-4)
    ap.add_argument("--batch", type=int, default=64)
    ap.add_argument("--replay", type=int, default=50_000)
    ap.add_argument("--learn-start", type=int, default=1000, help="transitions first")
    ap.add_argument("--updates-per-step", type=int, default=2,
                    help="per VectorEnv step (2 with 8 envs: one per 4 decisions)")
    ap.add_argument("--target-every", type=int, default=500, help="updates")
    ap.add_argument("--grad-clip", type=float, default=10.0)
    ap.add_argument("--eps-final", type=float, default=0.05)
    ap.add_argument("--eps-fraction", type=float, default=0.5)
    ap.add_argument("--explore-nudge", type=float, default=0.05)
    ap.add_argument("--reward-scale", type=float, default=1000.0, help="points per output unit")
    ap.add_argument("--eval-balls", type=int, default=200)
    ap.add_argument("--eval-seed", type=int, default=1000)
    ap.add_argument("--torch-threads", type=int, default=1)
    args = ap.parse_args()
    out = args.out or f"dqn-torch-{args.table}.agent"

    torch.manual_seed(args.seed)
    torch.set_num_threads(args.torch_threads)
    rng = np.random.default_rng(args.seed)
    vec = pinball.VectorEnv(args.envs, args.table, seed=args.seed, actions="player",
                            observation="state")
    sizes = ([len(vec.observation_names)] + [args.hidden] * args.layers
             + [vec.single_action_space.n])
    q, target = torch_export.to_torch(sizes), torch_export.to_torch(sizes)
    target.load_state_dict(q.state_dict())
    print(f"DQN (torch) on '{args.table}', the player's actions and the state vector: network "
          f"{sizes}, {args.decisions:,} decisions over {args.envs} envs, seed {args.seed}")
    t0 = time.time()
    replay = train(args, vec, q, target, rng)
    print(f"trained in {time.time() - t0:.0f} s")

    torch_export.export(q, args.table, out, reward_scale=args.reward_scale, gamma=args.gamma)
    agent = pinball.load_agent(out, args.table, kind="dqn")
    # The game's network is torch's: the same outputs on the replay's states.
    states = replay.s[:min(replay.size, 2000)]
    with torch.no_grad():
        mine = q(torch.from_numpy(states)).numpy()
    diff = float(np.abs(agent.network_outputs(states) - mine).max()) if len(states) else 0.0
    print(f"exported {out}; the C++ network's outputs on {len(states)} replay states differ from "
          f"torch's by at most {diff:.3g}")

    print(f"greedy, in C++, balls 0..{args.eval_balls - 1} of seed {args.eval_seed} "
          f"(pinball eval --seed {args.eval_seed} --balls {args.eval_balls}):")
    untrained = pinball.agent("dqn", args.table, hidden=args.hidden, layers=args.layers)
    flail = pinball.agent("flail", args.table)  # the paper's two actions: flip whenever asked
    for name, a, note in (("dqn-torch", agent, "this network"),
                          ("untrained", untrained, "dqn's initial weights, same shape"),
                          ("flail", flail, "flips both flippers at every decision")):
        s = a.evaluate(args.eval_balls, seed=args.eval_seed)["ball_scores"]
        print(f"  {name:10s} mean score per ball {s.mean():9.1f} (95% CI +-{ci95(s):.1f})  "
              f"{note}")
    print("watch it in the game:")
    print(f"  pinball watch --table {args.table} --agent dqn --load {out}")
    print(f"  pinball eval --table {args.table} --load {out} --balls 1000")


if __name__ == "__main__":
    main()
