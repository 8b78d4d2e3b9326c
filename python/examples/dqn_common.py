# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""What the two DQN examples, dqn.py and dqn_torch.py, share (not an example itself): the
options both take, the replay buffer, the Double DQN training loop over a VectorEnv, and the
95% interval of their reports. It imports PyTorch: each example checks first that it can.

The decision process is semi-Markov: a transition spans info["ticks"] physics ticks, so the
target discounts by gamma ** ticks (gamma per tick, as the C++ learners do, docs/agents.md):

    target = r + gamma ** k * Q_target(s', argmax_a Q(s', a))     (Double DQN)
    target = r                                                     (terminated: the ball drained)

A truncated ball (the ball-time limit) bootstraps from its final observation.
"""
import argparse
import time

import numpy as np
import torch
from torch import nn


def argument_parser(description, **defaults):
    """The options both examples take, with the example's defaults (by dest: table="arcade",
    updates_per_step=2, ...); the example adds its own."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--table")
    ap.add_argument("--decisions", type=int, help="training decisions")
    ap.add_argument("--envs", type=int, help="VectorEnv size")
    ap.add_argument("--seed", type=int)
    ap.add_argument("--hidden", type=int, help="hidden layer width")
    ap.add_argument("--gamma", type=float, help="per physics tick")
    ap.add_argument("--lr", type=float)
    ap.add_argument("--batch", type=int)
    ap.add_argument("--replay", type=int, help="replay capacity (transitions)")
    ap.add_argument("--updates-per-step", type=int, help="per VectorEnv step")
    ap.add_argument("--target-every", type=int, help="updates")
    ap.add_argument("--eps-final", type=float)
    ap.add_argument("--eps-fraction", type=float)
    ap.add_argument("--reward-scale", type=float, help="points per output unit")
    ap.add_argument("--eval-balls", type=int)
    ap.add_argument("--eval-seed", type=int)
    ap.add_argument("--torch-threads", type=int)
    ap.set_defaults(**defaults)
    return ap


def seed_everything(args):
    """Seeds torch (on --torch-threads threads: one makes a run repeat exactly) and returns
    the numpy generator the training draws from."""
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.torch_threads)
    return np.random.default_rng(args.seed)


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


def train(args, vec, q, target, rng, observe, random_actions, learn_start=0, grad_clip=None,
          report_window=500, score_format=".2f"):
    """Trains q (and target, copied from q every --target-every updates) for --decisions
    decisions of `vec`, epsilon-greedy (epsilon from 1 down to --eps-final over
    --eps-fraction of them), with Adam on the Huber loss of the Double DQN target, rewards
    divided by --reward-scale. `observe(obs)`: the network's float32 input for observations;
    `random_actions(rng, info)`: an action per env to explore with, from the last reset's or
    step's info. Updates start when the replay holds max(--batch, learn_start) transitions;
    `grad_clip`: the gradients' largest norm (None: not clipped). Ten times in the run it
    prints progress and the mean score of the last `report_window` balls. Returns the replay.
    """
    opt = torch.optim.Adam(q.parameters(), lr=args.lr)
    replay = Replay(args.replay, len(vec.observation_names))
    obs, info = vec.reset()
    s = observe(obs)
    ball_scores, done, updates, t0 = [], 0, 0, time.time()
    report_every = max(args.decisions // 10, vec.num_envs)
    next_report = report_every
    while done < args.decisions:
        eps = max(args.eps_final, 1 - done / (args.eps_fraction * args.decisions))
        with torch.no_grad():
            greedy = q(torch.from_numpy(s)).argmax(1).numpy()
        explore = rng.random(vec.num_envs) < eps
        a = np.where(explore, random_actions(rng, info), greedy).astype(np.int64)
        obs, r, terminated, truncated, info = vec.step(a)
        discount = np.where(terminated, 0.0, args.gamma ** info["ticks"])
        replay.add(s, a, r / args.reward_scale, discount, observe(info["final_obs"]))
        s = observe(obs)
        ball_scores.extend(info["score"][terminated | truncated])
        done += vec.num_envs
        if replay.size >= max(args.batch, learn_start):
            for _ in range(args.updates_per_step):
                bs, ba, br, bd, bs2 = replay.sample(rng, args.batch)
                with torch.no_grad():
                    best = q(bs2).argmax(1, keepdim=True)
                    y = br + bd * target(bs2).gather(1, best).squeeze(1)
                pred = q(bs).gather(1, ba.unsqueeze(1)).squeeze(1)
                loss = nn.functional.smooth_l1_loss(pred, y)
                opt.zero_grad()
                loss.backward()
                if grad_clip is not None:
                    nn.utils.clip_grad_norm_(q.parameters(), grad_clip)
                opt.step()
                updates += 1
                if updates % args.target_every == 0:
                    target.load_state_dict(q.state_dict())
        if done >= next_report:
            recent = ball_scores[-report_window:]
            mean = np.mean(recent) if recent else 0
            print(f"  {done:>9,} decisions  {len(ball_scores):>6,} balls  eps {eps:.2f}  "
                  f"{updates:>7,} updates  mean score of the last {len(recent)} balls "
                  f"{mean:{score_format}}  ({time.time() - t0:.0f} s)", flush=True)
            next_report += report_every
    return replay


def ci95(x):
    """The half width of the 95% confidence interval of the mean of x (normal)."""
    return 1.96 * np.std(x, ddof=1) / np.sqrt(len(x)) if len(x) > 1 else 0.0
