# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""The player's action set (actions="player": hold, release, tap, nudge, and the plunge at a
launch decision) and the state-vector observation (observation="state"), docs/python.md."""
import os
import pathlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import pinball

# The state vector's fixed entries (Environment::state_names), before the per-table ones.
# docs/python.md's table; a change to the state vector must update it (and the module's bounds,
# state_bounds in python/src/py_env.cpp).
FIXED = ("x", "y", "vx", "vy", "left_u", "left_v", "right_u", "right_v", "left_angle",
         "right_angle", "left_pressed", "right_pressed", "in_region", "at_launch", "ball_save",
         "multiplier", "extra_ball", "tilt_warnings", "tilted", "ball_time")
UNIT = FIXED[8:19]  # flags and fractions, [0, 1]
# After the per-element entries, on a table with multiball the further balls by urgency, then
# the rules' progress the table has (docs/agents.md, "Several balls"): arcade's.
BALLS = tuple(f"ball{k}_{e}" for k in (1, 2) for e in ("x", "y", "vx", "vy", "present"))
PROGRESS = ("mode_0", "mode_1", "mode_2", "mode_3", "mode_time", "lock_lit", "balls_locked",
            "multiball", "kickback_lit", "extra_ball_lit")


def player(table="arcade", seed=1, **kw):
    return pinball.make(table, seed=seed, actions="player", observation="state", **kw)


def ix(env, name):
    return env.observation_names.index(name)


def act(env, name):
    return env.action_names.index(name)


def to_first_flipper_decision(env, seed):
    """Resets to ball 0 of `seed` and, at a launch decision, plunges at full strength: returns
    the first observation in the control region (in_region 1)."""
    obs, info = env.reset(seed=seed)
    while info.get("launch"):
        obs, _, terminated, truncated, info = env.step(env.action_space.n - 1)
        assert not (terminated or truncated)
    assert obs[ix(env, "in_region")] == 1.0
    return obs


def random_ball(env, rng, seed=None):
    obs, info = env.reset(seed=seed)
    seen, launches, done = [obs], [info.get("launch", False)], False
    while not done:
        obs, _, terminated, truncated, info = env.step(int(rng.integers(env.action_space.n)))
        seen.append(obs)
        launches.append(info.get("launch", False))
        done = terminated or truncated
    return seen, launches, info


def test_the_defaults_are_the_papers_and_unchanged():
    env = pinball.make("arcade", seed=1)
    assert env.action_set == "paper" and env.observation_layout == "paper"
    assert env.action_space.n == 2 and env.action_names == pinball.ACTIONS == ("wait", "flip")
    assert env.observation_names[:7] == ("x", "y", "vx", "vy", "in_region", "left_flipper",
                                         "right_flipper")
    assert not env.launch_decisions and env.launch_action_names == ()
    obs, info = env.reset()
    assert "launch" not in info and not env.launch
    assert "launch" not in env.step(1)[4]
    assert pinball.ACTION_SETS == ("paper", "player")
    assert pinball.OBSERVATIONS == ("paper", "state")


def test_the_player_action_space_and_names():
    names = pinball.action_names("player")
    assert names[:4] == ("release", "hold L", "hold R", "hold both")
    assert {"nudge L", "nudge R", "nudge up"} <= set(names)
    assert pinball.action_names("paper") == pinball.ACTIONS
    n = len(names)
    assert n >= 7
    assert pinball.action_names("player", launch=True) == tuple(
        f"plunge {a}/{n - 1}" for a in range(n))
    for table in ("single", "arcade"):
        env = pinball.make(table, seed=1, actions="player")
        assert env.action_set == "player" and env.observation_layout == "paper"
        assert env.action_space.n == n and env.action_names == names
        assert env.action_space.contains(n - 1) and not env.action_space.contains(n)
        env.reset()
        assert env.legal_actions() == list(range(n))
    assert pinball.make("arcade", actions="player").launch_action_names == \
        pinball.action_names("player", launch=True)
    assert pinball.make("single", actions="player").launch_action_names == ()


def test_arcade_with_the_players_actions_starts_with_a_launch_decision_single_never():
    env = player("arcade", seed=2)
    assert env.launch_decisions
    obs, info = env.reset()
    assert info["launch"] is True and env.launch
    assert info["ticks"] == 0 and info["reward"] == 0
    assert obs[ix(env, "at_launch")] == 1.0 and obs[ix(env, "in_region")] == 0.0
    obs, _, _, _, info = env.step(env.action_space.n - 1)  # a full plunge
    assert info["ticks"] > 0 and not env.launch
    assert info["launch"] == bool(obs[ix(env, "at_launch")])
    # The flat observation gives the same launch decision (info, env.launch).
    flat = pinball.make("arcade", seed=2, actions="player")
    _, info = flat.reset()
    assert info["launch"] and flat.launch
    # The single table has no plunger: every ball is launched at full strength.
    single = player("single", seed=2)
    assert not single.launch_decisions
    rng = np.random.default_rng(1)
    for _ in range(10):
        seen, launches, _ = random_ball(single, rng)
        assert not any(launches)
        assert all(o[ix(single, "at_launch")] == 0.0 for o in seen)


def test_the_plunge_strength_changes_the_launch():
    env = player("arcade")
    n = env.action_space.n
    outcomes = []
    for a in range(n):
        obs, info = env.reset(seed=5)
        assert info["launch"]
        obs, reward, _, _, info = env.step(a)
        outcomes.append((obs.tobytes(), info["ticks"], reward))
    assert len(set(outcomes)) >= n // 2  # plunges of different strength go different ways
    assert outcomes[0] != outcomes[-1]
    again = player("arcade")
    obs, _ = again.reset(seed=5)
    assert again.step(0)[0].tobytes() == outcomes[0][0]  # and each is reproducible


def test_hold_left_keeps_the_left_flipper_up_across_a_step():
    env = player("arcade")
    L, R = ix(env, "left_pressed"), ix(env, "right_pressed")
    obs = to_first_flipper_decision(env, seed=5)
    assert obs[L] == 0.0 and obs[R] == 0.0
    obs, _, done, cut, info = env.step(act(env, "hold L"))
    assert not (done or cut) and info["ticks"] >= 40
    assert obs[L] == 1.0 and obs[R] == 0.0 and obs[ix(env, "left_angle")] > 0
    obs, *_ = env.step(act(env, "hold L"))  # held again: still up, not pressed anew
    assert obs[L] == 1.0 and obs[R] == 0.0
    obs, *_ = env.step(act(env, "hold both"))
    assert obs[L] == 1.0 and obs[R] == 1.0
    obs, *_ = env.step(act(env, "hold R"))
    assert obs[L] == 0.0 and obs[R] == 1.0
    obs, *_ = env.step(act(env, "release"))
    assert obs[L] == 0.0 and obs[R] == 0.0
    # In the flat layout a held flipper shows as its up angle.
    flat = pinball.make("arcade", actions="player")
    flat.reset(seed=5)
    before, *_ = flat.step(flat.action_space.n - 1)
    assert before[4] == 1.0  # in_region
    obs, *_ = flat.step(act(flat, "hold L"))
    assert obs[5] != before[5] and obs[6] == before[6]  # left_flipper up, right at rest
    assert flat.observation_space.contains(obs)


def test_nudges_move_the_ball_and_count_tilt_warnings():
    env = player("arcade")
    W = ix(env, "tilt_warnings")
    base = to_first_flipper_decision(env, seed=5)
    after = {}
    for name in ("release", "nudge L", "nudge R", "nudge up"):
        to_first_flipper_decision(env, seed=5)  # the same decision again (deterministic)
        obs, *_ = env.step(act(env, name))
        after[name] = obs
    assert base[W] == 0.0
    for name in ("nudge L", "nudge R", "nudge up"):
        assert not np.array_equal(after[name][:4], after["release"][:4]), name
    assert len({after[n][:4].tobytes() for n in after}) == 4
    # Nudging at every decision soon draws tilt warnings, then the tilt.
    to_first_flipper_decision(env, seed=5)
    warnings, tilted, done = [], 0.0, False
    while not done and not tilted:
        obs, _, terminated, truncated, info = env.step(act(env, "nudge up"))
        warnings.append(obs[W])
        tilted = obs[ix(env, "tilted")]
        done = terminated or truncated
    assert 0 < max(warnings) <= 1 and tilted == 1.0 and not done
    # On a tilt the flippers go dead: holding them does nothing any more.
    obs, *_ = env.step(act(env, "hold both"))
    assert obs[ix(env, "left_pressed")] == 0.0 and obs[ix(env, "right_pressed")] == 0.0


def test_the_state_vector_names_length_and_dtype():
    for table in ("single", "composite", "arcade"):
        env = player(table)
        names = env.observation_names
        assert names[:len(FIXED)] == FIXED
        assert names == tuple(pinball._core.Env(table, 1, 0, 480, "paper", "state")
                              .observation_names)
        rest = names[len(FIXED):]
        lanes = [n for n in rest if n.startswith("skill_lane_")]
        members = [n for n in rest if n.startswith("member_")]
        drops = [n for n in rest if n.startswith("drop_up_")]
        more = BALLS + PROGRESS if table == "arcade" else ()
        assert rest == tuple(lanes + members + drops) + more
        assert len(members) == sum(n.startswith("composite_")  # composite bits
                                   for n in pinball.make(table).observation_names)
        obs, _ = env.reset()
        assert obs.dtype == np.float64 and obs.shape == (len(names),)
        assert env.observation_space.shape == obs.shape
        assert env.observation_space.dtype == np.float64
        # Exactly the C++ floats: converting back to float32 loses nothing.
        assert np.array_equal(obs.astype(np.float32).astype(np.float64), obs)
    assert len(player("single").observation_names) == len(FIXED)
    assert len(player("composite").observation_names) == len(FIXED) + 3


def test_the_state_vector_bounds_hold_over_random_balls():
    env = player("arcade")
    box = env.observation_space
    low, high = box.low, box.high
    names = env.observation_names
    for n in ("x", "y"):
        assert low[ix(env, n)] == -2 and high[ix(env, n)] == 2
    for n in ("vx", "vy"):
        assert np.isneginf(low[ix(env, n)]) and np.isposinf(high[ix(env, n)])
    for n in ("left_u", "left_v", "right_u", "right_v"):
        assert low[ix(env, n)] == -4 and high[ix(env, n)] == 4
    t = ix(env, "ball_time")
    assert low[t] == 0 and 1 < high[t] < 1.001
    for i, n in enumerate(names):
        if n in UNIT or n in PROGRESS or n.endswith("_present") or n.startswith(
                ("skill_lane_", "member_", "drop_up_")):
            assert (low[i], high[i]) == (0, 1), n
        elif n in BALLS and n[-2:] in ("_x", "_y"):
            assert (low[i], high[i]) == (-2, 2), n
        elif n in BALLS:
            assert np.isneginf(low[i]) and np.isposinf(high[i]), n
        else:
            assert n in FIXED[:8] + ("ball_time",), n
    flags = [ix(env, n) for n in ("left_pressed", "right_pressed", "in_region", "at_launch",
                                  "extra_ball", "tilted")]
    flags += [i for i, n in enumerate(names) if n.startswith(("skill_lane_", "member_",
                                                              "drop_up_"))]
    rng = np.random.default_rng(7)
    balls = 0
    for table, n in (("arcade", 200), ("single", 60), ("composite", 60)):
        for layout in ("state", "paper"):
            e = pinball.make(table, seed=11, actions="player", observation=layout)
            b = e.observation_space
            for _ in range(n if layout == "state" else n // 4):
                seen, _, _ = random_ball(e, rng)
                balls += 1
                for o in seen:
                    assert b.contains(o), (table, layout, dict(zip(e.observation_names, o)))
                    if layout == "state" and table == "arcade":
                        assert set(np.unique(o[flags])) <= {0.0, 1.0}
    assert balls >= 300


def test_the_same_seed_gives_the_same_observations_bit_for_bit():
    def run(seed):
        env = player("arcade", seed=seed)
        rng = np.random.default_rng(3)
        out = []
        for _ in range(4):
            seen, launches, info = random_ball(env, rng)
            out.append((np.stack(seen).tobytes(), tuple(launches), info["score"]))
        return out

    first = run(9)
    assert run(9) == first
    assert run(10) != first
    env = player("arcade", seed=9)
    a, _ = env.reset()
    env.step(3)
    b, _ = env.reset(seed=9)  # ball 0 of 9 again
    assert a.tobytes() == b.tobytes()


@pytest.mark.parametrize("threads", [1, 2])
def test_vector_env_with_the_players_actions_equals_single_envs(threads):
    n, seed = 4, 21
    vec = pinball.VectorEnv(n, "arcade", seed=seed, num_threads=threads, actions="player",
                            observation="state")
    count = len(pinball.action_names("player"))
    assert vec.action_set == "player" and vec.observation_layout == "state"
    assert vec.single_action_space.n == count
    assert list(vec.action_space.nvec) == [count] * n
    assert vec.action_names == pinball.action_names("player")
    assert vec.observation_names == player("arcade").observation_names
    singles = [player("arcade", seed=pinball.derive_seed(seed, i)) for i in range(n)]
    obs, info = vec.reset()
    assert info["launch"].dtype == np.bool_ and info["launch"].all()
    for i, e in enumerate(singles):
        o, si = e.reset()
        assert o.tobytes() == obs[i].tobytes() and si["launch"]
    rng = np.random.default_rng(5)
    ended = 0
    for _ in range(300):
        actions = rng.integers(count, size=n)
        obs, reward, terminated, truncated, info = vec.step(actions)
        assert vec.observation_space.contains(obs)
        for i, e in enumerate(singles):
            o, r, te, tr, si = e.step(int(actions[i]))
            assert o.tobytes() == info["final_obs"][i].tobytes()
            assert (r, te, tr) == (reward[i], terminated[i], truncated[i])
            if te or tr:
                ended += 1
                o, si = e.reset()
                assert si["reward"] == info["reset_reward"][i]
            assert o.tobytes() == obs[i].tobytes()
            assert si["launch"] == info["launch"][i]
    assert ended >= 2


def test_actions_outside_the_set_are_refused():
    env = player("arcade")
    n = env.action_space.n
    env.reset()
    with pytest.raises(ValueError, match=rf"in 0\.\.{n - 1} \(the player action set\), got {n}"):
        env.step(n)
    with pytest.raises(ValueError, match="player action set.*got -1"):
        env.step(-1)
    with pytest.raises(TypeError, match=rf"int in 0\.\.{n - 1} \(the player action set\), not "
                                        "float"):
        env.step(1.0)
    env.step(np.int64(n - 1))  # the env still works: a plunge
    paper = pinball.make("single", seed=1)
    paper.reset()
    with pytest.raises(ValueError, match=r"0 \(wait\) or 1 \(flip\), got 2 \(the paper action "
                                         r"set; actions='player' has"):
        paper.step(2)
    vec = pinball.VectorEnv(2, "arcade", seed=1, actions="player")
    vec.reset()
    with pytest.raises(ValueError, match=rf"actions\[1\] must be in 0\.\.{n - 1} \(the player "
                                         rf"action set\), got {n}"):
        vec.step([0, n])
    with pytest.raises(ValueError, match=r"actions\[0\] must be in .*got -3"):
        vec.step(np.array([-3, 0]))
    with pytest.raises(ValueError, match=r"actions\[0\].*got 18446744073709551615"):
        vec.step(np.array([2**64 - 1, 0], dtype=np.uint64))
    with pytest.raises(TypeError, match="integers in 0"):
        vec.step(np.zeros(2))
    vec.step([n - 1, 0])


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(actions="human"), ValueError, r"unknown actions 'human' \(known: paper, player\)"),
    (dict(observation="pixels"), ValueError,
     r"unknown observation 'pixels' \(known: paper, state\)"),
    (dict(actions=1), TypeError, "actions must be a str"),
    (dict(observation=None), TypeError, "observation must be a str"),
])
def test_bad_keywords(kwargs, error, message):
    with pytest.raises(error, match=message):
        pinball.make("single", **kwargs)
    with pytest.raises(error, match=message):
        pinball.VectorEnv(2, "single", **kwargs)


def test_the_core_checks_the_keywords_too():
    with pytest.raises(pinball.UserError, match=r"unknown action set 'x' \(known: paper, player"):
        pinball._core.Env("single", 1, 0, 480, "x", "paper")
    with pytest.raises(ValueError, match=r"unknown observation 'x' \(known: paper, state"):
        pinball._core.VectorEnv(2, "single", 1, 0, "paper", "x")
    with pytest.raises(ValueError, match="known: paper, player"):
        pinball.action_names("x")


def test_dqn_acts_in_python_as_in_cpp():
    dqn = pinball.agent("dqn", "arcade")
    assert dqn.action_set == "player" and dqn.observation_layout == "state"
    assert dqn.env_kwargs == {"actions": "player", "observation": "state"}
    assert dqn.action_names == pinball.action_names("player")
    balls, seed = 4, 3
    cpp = dqn.evaluate(balls, seed=seed)
    for with_env in (False, True):
        env = pinball.make("arcade", seed=seed, **dqn.env_kwargs)
        scores, decisions = [], 0
        for _ in range(balls):
            obs, info = env.reset()
            score, done = info["reward"], False
            while not done:
                a = dqn.act(obs, env=env) if with_env else dqn.act(obs)
                assert 0 <= a < env.action_space.n
                obs, r, terminated, truncated, info = env.step(a)
                score += r
                decisions += 1
                done = terminated or truncated
            scores.append(score)
        assert np.array_equal(cpp["ball_scores"], scores)
        assert decisions == cpp["decisions"]
    vec = pinball.VectorEnv(8, "arcade", seed=1, **dqn.env_kwargs)
    obs, _ = vec.reset()
    for _ in range(20):
        a = dqn.act_batch(obs)
        assert list(a) == [dqn.act(o) for o in obs]
        obs, *_ = vec.step(a)


def test_a_trained_dqn_file_plays_in_python_as_pinball_eval_load(tmp_path, binary, run_pinball):
    path = tmp_path / "dqn.agent"
    subprocess.run([binary, "train", "--agent", "dqn", "--table", "arcade", "--balls", "30",
                    "--seed", "1", "--set", "save_replay=0", "--save", str(path)], check=True,
                   capture_output=True, timeout=120)
    cli = run_pinball("eval", "--load", str(path), "--table", "arcade", "--balls", "6",
                      "--seed", "2")
    dqn = pinball.load_agent(path, "arcade", kind="dqn")
    assert dqn.env_kwargs == {"actions": "player", "observation": "state"}
    env = pinball.make("arcade", seed=2, **dqn.env_kwargs)
    scores = []
    for _ in range(6):
        obs, info = env.reset()
        score, done = info["reward"], False
        while not done:
            obs, r, terminated, truncated, info = env.step(dqn.act(obs))
            score += r
            done = terminated or truncated
        scores.append(score)
    assert np.mean(scores) == pytest.approx(cli["mean_score"], rel=1e-12, abs=1e-12)
    assert np.array_equal(dqn.evaluate(6, seed=2)["ball_scores"], scores)


def test_the_planner_plays_the_players_actions_on_the_flat_observation_given_env():
    planner = pinball.agent("planner", "arcade")
    assert planner.env_kwargs == {"actions": "player", "observation": "paper"}
    cpp = pinball.agent("planner", "arcade").evaluate(2, seed=3)
    env = pinball.make("arcade", seed=3, **planner.env_kwargs)
    scores = []
    for _ in range(2):
        obs, info = env.reset()
        assert info["launch"]
        score, done = info["reward"], False
        while not done:
            obs, r, terminated, truncated, info = env.step(planner.act(obs, env=env))
            score += r
            done = terminated or truncated
        scores.append(score)
    assert np.array_equal(cpp["ball_scores"], scores)
    with pytest.raises(pinball.UserError, match="planner plans from the live game"):
        planner.act(obs)  # it needs env=: the flat array has no game to plan from


def test_an_agent_and_an_env_that_do_not_match_are_refused():
    flail = pinball.agent("flail", "arcade")
    assert flail.action_set == "paper" and flail.observation_layout == "paper"
    assert flail.env_kwargs == {"actions": "paper", "observation": "paper"}
    env = pinball.make("arcade", seed=1, actions="player")
    obs, _ = env.reset()
    with pytest.raises(ValueError, match=r"agent 'flail' chooses among the paper action set's "
                                         r"2 actions, but env takes the player set's.*"
                                         r"actions='paper'"):
        flail.act(obs, env=env)
    flat_size = len(obs)
    with pytest.raises(ValueError, match=rf"shape \({flat_size},\) for table 'arcade'"):
        flail.act(player("arcade").reset()[0])  # a state vector
    dqn = pinball.agent("dqn", "arcade")
    with pytest.raises(ValueError, match=r"agent 'dqn' reads the state observation: make the "
                                         r"env with observation='state'"):
        dqn.act(obs)  # the flat observation
    with pytest.raises(ValueError, match=r"observation='state'"):
        dqn.act_batch(obs[None, :])
    state_paper = pinball.make("arcade", seed=1, observation="state")
    sobs, _ = state_paper.reset()
    with pytest.raises(ValueError, match="chooses among the player.*actions='player'"):
        dqn.act(sobs, env=state_paper)
    cheat = pinball.agent("cheat", "arcade")
    with pytest.raises(ValueError, match="reads the paper observation.*observation='paper'"):
        cheat.act(pinball.make("arcade").reset()[0], env=state_paper)
    good = player("arcade", seed=1)
    gobs, _ = good.reset()
    other = gobs.copy()
    other[0] += 0.25
    with pytest.raises(ValueError, match="not env's current observation"):
        dqn.act(other, env=good)
    assert 0 <= dqn.act(gobs, env=good) < good.action_space.n


def test_gymnasium_make_passes_the_keywords(tmp_path):
    import test_spaces_and_gym

    (tmp_path / "gymnasium.py").write_text(test_spaces_and_gym.FAKE_GYMNASIUM)
    code = textwrap.dedent('''
        import gymnasium, pinball
        env = gymnasium.make("pinball/Single-v0", seed=3, actions="player", observation="state")
        assert env.action_set == "player" and env.observation_layout == "state"
        assert env.action_space.n == len(pinball.action_names("player"))
        obs, info = env.reset()
        print("ok", obs.shape, info["launch"])
    ''')
    path = os.pathsep.join([str(tmp_path), *sys.path])
    out = subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": path},
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert f"ok ({len(FIXED)},) False" in out.stdout


THIRD_PARTY_GYMNASIUM = pathlib.Path(__file__).resolve().parents[2].parent / "shared" / \
    "third_party" / "gymnasium-1.3.0"


def test_gymnasiums_own_env_checker_accepts_the_new_spaces():
    """Gymnasium's released source (not a Debian package; /work/shared/third_party), when it
    is there: its check_env on the player's actions with both layouts."""
    root = pathlib.Path(os.environ.get("PINBALL_GYMNASIUM_SRC", THIRD_PARTY_GYMNASIUM))
    if not (root / "gymnasium" / "__init__.py").exists():
        pytest.skip(f"no Gymnasium source at {root}")
    code = textwrap.dedent('''
        import warnings
        import gymnasium, pinball
        from gymnasium.utils.env_checker import check_env
        warnings.simplefilter("ignore")   # the unbounded velocities, no spec for render modes
        for table in ("single", "arcade"):
            for obs in ("paper", "state"):
                env = gymnasium.make("pinball/Single-v0", table=table, seed=1,
                                     actions="player", observation=obs)
                check_env(env.unwrapped)
                assert isinstance(env.unwrapped.action_space, gymnasium.spaces.Discrete)
        print("checked")
    ''')
    path = os.pathsep.join([str(root), *sys.path])
    out = subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": path},
                         capture_output=True, text=True, timeout=120)
    if out.returncode != 0 and "ModuleNotFoundError" in out.stderr and "pinball" not in \
            out.stderr.splitlines()[-1]:
        pytest.skip(f"Gymnasium does not import here: {out.stderr.splitlines()[-1]}")
    assert out.returncode == 0, out.stderr
    assert "checked" in out.stdout


def test_multiball_shows_the_further_balls_in_both_layouts():
    # Cheat plays arcade into multiball on the paper layout; a state-layout env of the same
    # seed takes the same actions (the same game). Every decision of both carries the further
    # balls (all 0 in an empty slot), and in the state vector a second ball means multiball.
    cheat = pinball.agent("cheat", "arcade")
    paper = pinball.make("arcade", seed=2)
    state = pinball.make("arcade", seed=2, observation="state")
    several = 0
    for _ in range(40):
        (po, _), (so, _) = paper.reset(), state.reset()
        done = False
        while not done:
            for env, obs in ((paper, po), (state, so)):
                assert env.observation_space.contains(obs)
                names = env.observation_names
                for p in (ix(env, "ball1_present"), ix(env, "ball2_present")):
                    if obs[p] == 0:
                        assert not obs[p - 4:p].any(), dict(zip(names, obs))
            assert po[ix(paper, "ball1_present")] == so[ix(state, "ball1_present")]
            if so[ix(state, "ball1_present")] == 1:
                several += 1
                assert so[ix(state, "multiball")] == 1
            a = cheat.act(po, paper)
            po, _, term, trunc, _ = paper.step(a)
            so, *_ = state.step(a)
            done = term or trunc
    assert several > 0
