# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Helpers the tests share (conftest.py holds the fixtures)."""


def play_ball(env, policy, seed=None):
    """One ball through the Python API: (score, decisions, ticks, observations)."""
    obs, info = env.reset(seed=seed)
    score, decisions, ticks = info["reward"], 0, info["ticks"]
    seen = [obs]
    done = False
    while not done:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        score += reward
        decisions += 1
        ticks += info["ticks"]
        seen.append(obs)
        done = terminated or truncated
    assert score == info["score"]
    return score, decisions, ticks, seen


def flail(obs):
    """The Flail agent in Python: flip whenever the ball is in the control region."""
    return 1 if obs[4] else 0
