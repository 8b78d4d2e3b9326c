#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""How often the composite state changes Cheat's decisions along real balls.

Plays BALLS balls of seed SEED on TABLE with the aware Cheat (composite_state=1), then with the
blind one (composite_state=0). At each decision inside the control region it also asks the
other Cheat what it would do from the same exact state (`act(obs, env=env)`, docs/python.md)
and counts the decisions where both flip, and where only one does. Needs the Python module:

    PYTHONPATH=build/default/python /usr/bin/python3 tools/cheat_declines.py [BALLS] [SEED] [TABLE]

(defaults 2000, 1000001, composite). docs/results.md, Figure 6, quotes its output.
"""
import sys

import pinball


def main():
    balls = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 1000001
    table = sys.argv[3] if len(sys.argv) > 3 else "composite"
    for who in ("aware", "blind"):
        aware = pinball.agent("cheat", table, composite_state=1)
        blind = pinball.agent("cheat", table, composite_state=0)
        player, other = (aware, blind) if who == "aware" else (blind, aware)
        env = pinball.make(table, seed=seed)
        decisions = both = only_player = only_other = 0
        score = 0.0
        for b in range(balls):
            obs, info = env.reset(seed=seed) if b == 0 else env.reset()
            score += info["reward"]
            done = False
            while not done:
                a, o = player.act(obs, env=env), other.act(obs, env=env)
                if obs[4]:  # in the control region: a real decision
                    decisions += 1
                    both += a == 1 and o == 1
                    only_player += a == 1 and o == 0
                    only_other += a == 0 and o == 1
                obs, reward, terminated, truncated, info = env.step(a)
                score += reward
                done = terminated or truncated
        blind_shots = both + (only_other if who == "aware" else only_player)
        declined = only_other if who == "aware" else only_player
        print(f"{who} Cheat plays {balls} balls of seed {seed} on {table}: {score / balls:.2f} a ball; "
              f"{decisions} decisions; both flip {both}; only the {who} one {only_player}; "
              f"only the other {only_other}; the aware one declines {declined} of the blind one's "
              f"{blind_shots} shots ({100.0 * declined / max(1, blind_shots):.1f}%)")


if __name__ == "__main__":
    main()
