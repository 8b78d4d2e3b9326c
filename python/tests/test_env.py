# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""One environment: the Gymnasium shape, and the same balls as `pinball eval`."""
import os
import subprocess
import sys

import numpy as np
import pytest

import pinball
from helpers import flail, play_ball


def test_reset_and_step_have_gymnasium_shapes():
    env = pinball.make("single", seed=1)
    obs, info = env.reset()
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and obs.shape == (7,)
    assert env.observation_space.shape == (7,) and env.observation_space.dtype == np.float64
    assert env.observation_space.contains(obs)
    assert env.action_space.n == 2
    assert env.observation_names == ("x", "y", "vx", "vy", "in_region", "left_flipper",
                                     "right_flipper")
    assert set(info) == {"ticks", "ball_end", "score", "reward", "ball", "seed"}
    assert info["ball_end"] is None and info["ball"] == 0
    assert info["seed"] == pinball.derive_seed(1, 0)
    obs, reward, terminated, truncated, info = env.step(1)
    assert obs.shape == (7,) and isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert set(info) == {"ticks", "ball_end", "score"}
    assert info["ticks"] >= 40  # decision_interval = 40 ticks on the shipped tables


def test_composite_table_observes_its_three_target_bits():
    env = pinball.make("composite", seed=3)
    assert env.observation_names[7:] == ("composite_0", "composite_1", "composite_2")
    seen_bits = np.zeros(3)
    for _ in range(10):
        _, _, _, observations = play_ball(env, flail)
        for o in observations:
            assert env.observation_space.contains(o)
            assert set(np.unique(o[7:])) <= {0.0, 1.0}
            seen_bits = np.maximum(seen_bits, o[7:])
    assert seen_bits.sum() >= 1  # Flail strikes some target in 10 balls


@pytest.mark.parametrize("table, seed, balls", [("single", 7, 40), ("composite", 5, 25)])
def test_flail_in_python_plays_the_balls_of_pinball_eval(run_pinball, table, seed, balls):
    cli = run_pinball("eval", "--agent", "flail", "--table", table, "--balls", str(balls),
                      "--seed", str(seed))
    env = pinball.make(table, seed=seed)
    scores, decisions, ticks = [], 0, 0
    for j in range(balls):
        s, d, t, _ = play_ball(env, flail)  # reset() without a seed: ball j of `seed`
        scores.append(s)
        decisions += d
        ticks += t
    assert decisions == cli["decisions"]
    assert ticks == cli["steps"]
    assert np.mean(scores) == pytest.approx(cli["mean_score"], rel=1e-12, abs=1e-12)
    # The C++ evaluation in-process gives the same balls, bit for bit.
    cpp = pinball.agent("flail", table).evaluate(balls, seed)
    assert np.array_equal(cpp["ball_scores"], np.array(scores))


def test_cheat_called_from_python_equals_pinball_eval_cheat(run_pinball):
    balls, seed = 12, 4
    cli = run_pinball("eval", "--agent", "cheat", "--table", "composite", "--balls", str(balls),
                      "--seed", str(seed))
    cheat = pinball.agent("cheat", "composite")
    env = pinball.make("composite")
    total, decisions = 0.0, 0
    for j in range(balls):
        # With env, Cheat plans from the environment's exact state, as `pinball eval` does.
        s, d, _, _ = play_ball(env, lambda o: cheat.act(o, env=env), seed=seed if j == 0 else None)
        total += s
        decisions += d
    assert decisions == cli["decisions"]
    assert total / balls == pytest.approx(cli["mean_score"], rel=1e-12)


def test_cheat_refuses_an_observation_that_is_not_the_envs():
    cheat = pinball.agent("cheat", "composite")
    env = pinball.make("composite")
    obs, _ = env.reset(seed=3)
    assert cheat.act(obs, env=env) in (0, 1)
    other = obs.copy()
    other[0] += 0.01
    with pytest.raises(ValueError, match="not env's current observation"):
        cheat.act(other, env=env)
    with pytest.raises(ValueError, match="plays table 'single'"):
        cheat.act(obs, env=pinball.make("single"))


def test_reset_with_a_seed_restarts_the_sequence_and_reset_without_continues_it():
    env = pinball.make("single", seed=99)
    first, info0 = env.reset(seed=5)
    again, _ = env.reset(seed=5)
    assert np.array_equal(first, again)
    second, info1 = env.reset()
    assert info1["ball"] == 1 and info1["seed"] == pinball.derive_seed(5, 1)
    assert not np.array_equal(first, second)
    assert env.base_seed == 5
    # make(seed=S) + reset() is reset(seed=S).
    assert np.array_equal(pinball.make("single", seed=5).reset()[0], first)


def test_unseeded_envs_draw_a_random_base_seed_they_report():
    a, b = pinball.make("single"), pinball.make("single")
    assert a.base_seed != b.base_seed
    obs, _ = a.reset()
    assert np.array_equal(pinball.make("single", seed=a.base_seed).reset()[0], obs)


def test_episode_ends_once_then_needs_reset_and_legal_actions_say_so():
    env = pinball.make("single", seed=2)
    assert env.legal_actions() == []
    env.reset()
    assert env.legal_actions() == [0, 1]
    terminated = truncated = False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(0)  # do-nothing: the ball drains
    assert terminated and not truncated and info["ball_end"] == "drain"
    assert obs[4] == 0.0  # no longer in the control region: out of play
    assert env.legal_actions() == [] and env.needs_reset
    with pytest.raises(pinball.ResetNeeded, match="call reset"):
        env.step(0)


def test_a_ball_that_never_reaches_the_control_region_is_one_zero_tick_transition(tmp_path):
    src = open(pinball.make("single").table_path).read()
    assert "region = [0.05, 0.06, 0.43, 0.30]" in src
    table = tmp_path / "nowhere.toml"
    # A control region in the top corner, where the ball never goes.
    table.write_text(src.replace("region = [0.05, 0.06, 0.43, 0.30]",
                                 "region = [0.0, 1.06, 0.001, 1.061]"))
    env = pinball.make(str(table), seed=1)
    obs, info = env.reset()
    assert info["ball_end"] is not None and obs[4] == 0.0
    assert env.legal_actions() == [0, 1]
    obs2, reward, terminated, truncated, info2 = env.step(1)
    assert (terminated or truncated) and reward == 0.0 and info2["ticks"] == 0
    assert np.array_equal(obs, obs2)
    with pytest.raises(pinball.ResetNeeded):
        env.step(0)
    # The vector env plays the same transition, then auto-resets.
    vec = pinball.VectorEnv(2, str(table), seed=[1, 2])
    vobs, _ = vec.reset()
    assert np.array_equal(vobs[0], obs)
    _, r, te, tr, vinfo = vec.step([1, 0])
    assert np.all(te | tr) and np.all(vinfo["ticks"] == 0) and np.all(r == 0)


def test_render_draws_the_game_offscreen_as_rgb():
    env = pinball.make("single", seed=1, render_height=300)
    env.reset()
    a = env.render()
    assert a.dtype == np.uint8 and a.ndim == 3 and a.shape[0] == 300 and a.shape[2] == 3
    for _ in range(3):
        env.step(1)
    b = env.render()
    assert a.shape == b.shape and not np.array_equal(a, b)  # the ball moved
    # The flippers' orange (view/renderer.hpp kFlipperColour: 1.0, 0.54, 0.24) is drawn.
    orange = np.all(np.abs(b.astype(int) - [255, 138, 61]) <= 3, axis=2)
    assert orange.sum() > 50
    assert pinball.make("single", render_width=100, render_height=120).render().shape == (120, 100, 3)


def test_import_make_reset_and_render_need_no_display():
    code = ("import pinball; e = pinball.make('single'); print(e.reset(seed=1)[0][0]); "
            "print(e.render().shape)")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "XAUTHORITY")}
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=60, check=True).stdout
    assert "(480," in out
