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
reward_scale by the Double DQN with gamma ** ticks targets (gamma per physics tick) that
dqn_common.py shares with dqn.py. Exploration is epsilon-greedy; a random action at a flipper
decision nudges with probability --explore-nudge (nudges count tilt warnings), at a launch
decision it is any plunge strength. After training, the exported file is loaded back in C++
and plays balls 0 .. N-1 of --eval-seed (as `pinball eval --load FILE --seed S --balls N`),
beside an untrained network of the same shape and Flail (the paper's baseline, which flips
whenever asked). A short run like the default learns to beat the untrained network, not
Flail: see docs/python.md.
"""
import sys
import time

import numpy as np

try:
    import torch
except ImportError:
    sys.exit("dqn_torch.py needs PyTorch, which is only for the torch examples: on Debian 12, "
             "apt-get install python3-torch")

import dqn_common
import pinball
from pinball import torch_export

FIRST_NUDGE = 7  # the player's set: 0..6 release / hold / tap, 7..9 nudge (action_names)


def random_actions(rng, launch, n_actions, explore_nudge):
    """Uniform plunges at a launch decision; otherwise a flipper action, or a nudge with
    probability explore_nudge (as the C++ dqn explores)."""
    n = len(launch)
    flipper = rng.integers(0, FIRST_NUDGE, n)
    nudge = rng.integers(FIRST_NUDGE, n_actions, n)
    a = np.where(rng.random(n) < explore_nudge, nudge, flipper)
    return np.where(launch, rng.integers(0, n_actions, n), a)


def main():
    ap = dqn_common.argument_parser(
        "Train a DQN in PyTorch, export it for the game", table="arcade", decisions=200_000,
        envs=8, seed=1, hidden=64, gamma=0.9998, lr=5e-4, batch=64, replay=50_000,
        updates_per_step=2, target_every=500, eps_final=0.05, eps_fraction=0.5,
        reward_scale=1000.0, eval_balls=200, eval_seed=1000, torch_threads=1)
    ap.add_argument("--out", default=None, help="agent file (default dqn-torch-TABLE.agent)")
    ap.add_argument("--layers", type=int, default=2, help="hidden layers, 1..4")
    ap.add_argument("--learn-start", type=int, default=1000, help="transitions first")
    ap.add_argument("--grad-clip", type=float, default=10.0)
    ap.add_argument("--explore-nudge", type=float, default=0.05)
    args = ap.parse_args()
    out = args.out or f"dqn-torch-{args.table}.agent"

    rng = dqn_common.seed_everything(args)
    vec = pinball.VectorEnv(args.envs, args.table, seed=args.seed, actions="player",
                            observation="state")
    sizes = ([len(vec.observation_names)] + [args.hidden] * args.layers
             + [vec.single_action_space.n])
    q, target = torch_export.to_torch(sizes), torch_export.to_torch(sizes)
    target.load_state_dict(q.state_dict())
    print(f"DQN (torch) on '{args.table}', the player's actions and the state vector: network "
          f"{sizes}, {args.decisions:,} decisions over {args.envs} envs, seed {args.seed}")
    t0 = time.time()
    n_actions = vec.single_action_space.n
    replay = dqn_common.train(
        args, vec, q, target, rng, observe=lambda obs: obs.astype(np.float32),
        random_actions=lambda rng, info: random_actions(rng, info["launch"], n_actions,
                                                        args.explore_nudge),
        learn_start=args.learn_start, grad_clip=args.grad_clip, report_window=200,
        score_format="8.1f")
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
        print(f"  {name:10s} mean score per ball {s.mean():9.1f} "
              f"(95% CI +-{dqn_common.ci95(s):.1f})  {note}")
    print("watch it in the game:")
    print(f"  pinball watch --table {args.table} --agent dqn --load {out}")
    print(f"  pinball eval --table {args.table} --load {out} --balls 1000")


if __name__ == "__main__":
    main()
