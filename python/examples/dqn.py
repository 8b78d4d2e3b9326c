# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""A small DQN (PyTorch) on pinball, trained on a VectorEnv, then its greedy score per ball
against Flail and Cheat on the same balls.

    apt-get install python3-torch        # Debian 12; only this example needs it
    PYTHONPATH=build/default/python python3 python/examples/dqn.py [--decisions 600000]

The decision process is semi-Markov: a transition spans info["ticks"] physics ticks, so the
target discounts by gamma ** ticks (gamma per tick, as the C++ learners do, docs/agents.md):

    target = r + gamma ** k * Q_target(s', argmax_a Q(s', a))     (Double DQN)
    target = r                                                     (terminated: the ball drained)

A truncated ball (the maximum ball time) bootstraps from its final observation. Evaluation
plays balls 0 .. N-1 of --eval-seed, the balls `pinball eval --seed S --balls N` plays, so
Flail's and Cheat's numbers here are the CLI's.
"""
import argparse
import sys
import time

import numpy as np

try:
    import torch
    from torch import nn
except ImportError:
    sys.exit("dqn.py needs PyTorch, which is only for this example: on Debian 12, "
             "apt-get install python3-torch")

import pinball


class Replay:
    """A ring buffer of transitions (s, a, r, discount, s', not_terminal)."""

    def __init__(self, capacity, obs_size):
        self.s = np.zeros((capacity, obs_size), np.float32)
        self.s2 = np.zeros((capacity, obs_size), np.float32)
        self.a = np.zeros(capacity, np.int64)
        self.r = np.zeros(capacity, np.float32)
        self.discount = np.zeros(capacity, np.float32)  # gamma ** ticks, 0 if terminated
        self.capacity, self.size, self.next = capacity, 0, 0

    def add(self, s, a, r, discount, s2):
        n = len(a)
        idx = (self.next + np.arange(n)) % self.capacity
        self.s[idx], self.a[idx], self.r[idx], self.discount[idx], self.s2[idx] = (
            s, a, r, discount, s2)
        self.next = (self.next + n) % self.capacity
        self.size = min(self.size + n, self.capacity)

    def sample(self, rng, batch):
        i = rng.integers(0, self.size, batch)
        return (torch.from_numpy(self.s[i]), torch.from_numpy(self.a[i]),
                torch.from_numpy(self.r[i]), torch.from_numpy(self.discount[i]),
                torch.from_numpy(self.s2[i]))


def make_network(obs_size, hidden):
    return nn.Sequential(nn.Linear(obs_size, hidden), nn.ReLU(), nn.Linear(hidden, hidden),
                         nn.ReLU(), nn.Linear(hidden, 2))


class Scaler:
    """Observations to roughly [-1, 1]: positions by the table, velocities by 4 m/s; the
    flipper angles (constant at decisions) and the flags pass through."""

    def __init__(self, space):
        low, high = np.array(space.low), np.array(space.high)
        self.centre = np.zeros(low.shape, np.float32)
        self.scale = np.ones(low.shape, np.float32)
        self.centre[:2] = (low[:2] + high[:2]) / 2
        self.scale[:2] = (high[:2] - low[:2]) / 2
        self.scale[2:4] = 4.0

    def __call__(self, obs):
        return ((np.asarray(obs, np.float32) - self.centre) / self.scale).astype(np.float32)


def train(args, vec, scale, q, target, rng):
    opt = torch.optim.Adam(q.parameters(), lr=args.lr)
    replay = Replay(args.replay, len(vec.observation_names))
    obs, info = vec.reset()
    s = scale(obs)
    ball_scores, done_decisions, updates, t0 = [], 0, 0, time.time()
    next_report = args.decisions // 10
    while done_decisions < args.decisions:
        eps = max(args.eps_final, 1 - done_decisions / (args.eps_fraction * args.decisions))
        with torch.no_grad():
            greedy = q(torch.from_numpy(s)).argmax(1).numpy()
        explore = rng.random(vec.num_envs) < eps
        a = np.where(explore, rng.integers(0, 2, vec.num_envs), greedy).astype(np.int64)
        obs, r, terminated, truncated, info = vec.step(a)
        discount = np.where(terminated, 0.0, args.gamma ** info["ticks"])
        replay.add(s, a, r / args.reward_scale, discount, scale(info["final_obs"]))
        s = scale(obs)
        ball_scores.extend(info["score"][terminated | truncated])
        done_decisions += vec.num_envs
        if replay.size >= args.batch:
            for _ in range(args.updates_per_step):
                bs, ba, br, bd, bs2 = replay.sample(rng, args.batch)
                with torch.no_grad():
                    best = q(bs2).argmax(1, keepdim=True)
                    y = br + bd * target(bs2).gather(1, best).squeeze(1)
                pred = q(bs).gather(1, ba.unsqueeze(1)).squeeze(1)
                loss = nn.functional.smooth_l1_loss(pred, y)
                opt.zero_grad()
                loss.backward()
                opt.step()
                updates += 1
                if updates % args.target_every == 0:
                    target.load_state_dict(q.state_dict())
        if done_decisions >= next_report:
            recent = ball_scores[-500:]
            print(f"  {done_decisions:>9,} decisions  {len(ball_scores):>6,} balls  "
                  f"eps {eps:.2f}  mean score of the last {len(recent)} balls "
                  f"{np.mean(recent) if recent else 0:.2f}  ({time.time() - t0:.0f} s)",
                  flush=True)
            next_report += args.decisions // 10


def greedy_scores(q, scale, table, balls, seed):
    """Balls 0 .. balls-1 of `seed` (as pinball eval --seed), played greedily."""
    env = pinball.make(table, seed=seed)
    scores = []
    for _ in range(balls):
        obs, info = env.reset()
        score, done = info["reward"], False
        while not done:
            with torch.no_grad():
                a = int(q(torch.from_numpy(scale(obs)[None])).argmax(1))
            obs, r, terminated, truncated, info = env.step(a)
            score += r
            done = terminated or truncated
        scores.append(score)
    return np.array(scores)


def ci95(x):
    return 1.96 * np.std(x, ddof=1) / np.sqrt(len(x)) if len(x) > 1 else 0.0


def main():
    ap = argparse.ArgumentParser(description="Train a small DQN on pinball (PyTorch)")
    ap.add_argument("--table", default="single")
    ap.add_argument("--decisions", type=int, default=600_000, help="training decisions")
    ap.add_argument("--envs", type=int, default=16, help="VectorEnv size")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--eval-balls", type=int, default=1000)
    ap.add_argument("--eval-seed", type=int, default=1000)
    ap.add_argument("--gamma", type=float, default=0.9995, help="per physics tick")
    ap.add_argument("--lr", type=float, default=5e-4)
    ap.add_argument("--hidden", type=int, default=128)
    ap.add_argument("--batch", type=int, default=128)
    ap.add_argument("--replay", type=int, default=100_000)
    ap.add_argument("--updates-per-step", type=int, default=1)
    ap.add_argument("--target-every", type=int, default=500, help="updates")
    ap.add_argument("--eps-final", type=float, default=0.05)
    ap.add_argument("--eps-fraction", type=float, default=0.5)
    ap.add_argument("--reward-scale", type=float, default=6.0)
    ap.add_argument("--torch-threads", type=int, default=1)
    args = ap.parse_args()

    torch.manual_seed(args.seed)
    torch.set_num_threads(args.torch_threads)
    rng = np.random.default_rng(args.seed)
    vec = pinball.VectorEnv(args.envs, args.table, seed=args.seed)
    scale = Scaler(vec.single_observation_space)
    q = make_network(len(vec.observation_names), args.hidden)
    target = make_network(len(vec.observation_names), args.hidden)
    target.load_state_dict(q.state_dict())
    print(f"DQN on '{args.table}': {args.decisions:,} decisions over {args.envs} envs "
          f"({vec.num_threads} threads), seed {args.seed}")
    t0 = time.time()
    train(args, vec, scale, q, target, rng)
    print(f"trained in {time.time() - t0:.0f} s; greedy evaluation on balls 0..{args.eval_balls - 1}"
          f" of seed {args.eval_seed} (pinball eval --seed {args.eval_seed} --balls "
          f"{args.eval_balls}):")
    q.eval()
    dqn = greedy_scores(q, scale, args.table, args.eval_balls, args.eval_seed)
    rows = [("dqn", dqn)]
    for name in ("flail", "cheat"):
        r = pinball.agent(name, args.table).evaluate(args.eval_balls, seed=args.eval_seed)
        rows.append((name, r["ball_scores"]))
    for name, s in rows:
        print(f"  {name:6s} mean score per ball {s.mean():6.2f} (95% CI +-{ci95(s):.2f})")


if __name__ == "__main__":
    main()
