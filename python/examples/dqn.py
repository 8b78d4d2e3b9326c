# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""A small DQN (PyTorch) on pinball, trained on a VectorEnv, then its greedy score per ball
against Flail and Cheat on the same balls.

    apt-get install python3-torch        # Debian 12; only this example needs it
    PYTHONPATH=build/default/python python3 python/examples/dqn.py [--decisions 600000]

The training (dqn_common.py, shared with dqn_torch.py) is a Double DQN with gamma ** ticks
targets, gamma per physics tick. Evaluation plays balls 0 .. N-1 of --eval-seed, the balls
`pinball eval --seed S --balls N` plays, so Flail's and Cheat's numbers here are the CLI's.
"""
import sys
import time

import numpy as np

try:
    import torch
    from torch import nn
except ImportError:
    sys.exit("dqn.py needs PyTorch, which is only for this example: on Debian 12, "
             "apt-get install python3-torch")

import dqn_common
import pinball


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


def main():
    ap = dqn_common.argument_parser(
        "Train a small DQN on pinball (PyTorch)", table="single", decisions=600_000, envs=16,
        seed=1, hidden=128, gamma=0.9995, lr=5e-4, batch=128, replay=100_000,
        updates_per_step=1, target_every=500, eps_final=0.05, eps_fraction=0.5,
        reward_scale=6.0, eval_balls=1000, eval_seed=1000, torch_threads=1)
    args = ap.parse_args()

    rng = dqn_common.seed_everything(args)
    vec = pinball.VectorEnv(args.envs, args.table, seed=args.seed)
    scale = Scaler(vec.single_observation_space)
    q = make_network(len(vec.observation_names), args.hidden)
    target = make_network(len(vec.observation_names), args.hidden)
    target.load_state_dict(q.state_dict())
    print(f"DQN on '{args.table}': {args.decisions:,} decisions over {args.envs} envs "
          f"({vec.num_threads} threads), seed {args.seed}")
    t0 = time.time()
    dqn_common.train(args, vec, q, target, rng, observe=scale,
                     random_actions=lambda rng, info: rng.integers(0, 2, vec.num_envs))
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
        print(f"  {name:6s} mean score per ball {s.mean():6.2f} "
              f"(95% CI +-{dqn_common.ci95(s):.2f})")


if __name__ == "__main__":
    main()
