# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Gymnasium's API, checked without Gymnasium (it is not a Debian package): seeding of np_random,
reset options, info values that Gymnasium's vector envs can stack, render_mode None, pickle and
deepcopy continuing bit for bit, the registered ids, and the vector API (autoreset modes, final
observations with masks, reset masks). test_gymnasium.py runs Gymnasium's own checker and
vector envs when Gymnasium is importable."""
import copy
import pathlib
import pickle
import warnings

import numpy as np
import pytest

import pinball

TABLES = ("single", "composite", "arcade", "comet")


def stack_like_gymnasium(infos):
    """What gymnasium.vector.VectorEnv._add_info does with n envs' infos (Gymnasium 1.x): an
    array per key of the first value's type (np.zeros(n, dtype=type(value)) for int, float,
    bool and numpy scalars), filled env by env. Raises OverflowError where it would."""
    out = {}
    for i, info in enumerate(infos):
        for k, v in info.items():
            if k not in out:
                if type(v) in (int, float, bool) or isinstance(v, np.number):
                    out[k] = np.zeros(len(infos), dtype=type(v))
                elif isinstance(v, np.ndarray):
                    out[k] = np.zeros((len(infos), *v.shape), dtype=v.dtype)
                else:
                    out[k] = np.full(len(infos), None, dtype=object)
            out[k][i] = v
    return out


def play(env, actions, steps):
    """Steps env with actions[k % len], resetting after each ball: everything it returned."""
    seen = []
    for k in range(steps):
        if env.needs_reset:
            obs, info = env.reset()
            seen.append(("reset", obs.tobytes(), sorted(info.items(), key=str)))
            continue
        obs, r, te, tr, info = env.step(actions[k % len(actions)])
        seen.append(("step", obs.tobytes(), r, te, tr, sorted(info.items(), key=str)))
    return seen


# --- seeding -------------------------------------------------------------------------------


def test_reset_seed_seeds_np_random_as_gymnasium_does():
    env = pinball.make("single")
    env.reset(seed=123)
    a = env.np_random.bit_generator.state
    # Gymnasium's seeding.np_random: PCG64 from the seed's SeedSequence.
    want = np.random.Generator(np.random.PCG64(np.random.SeedSequence(123))).bit_generator.state
    assert a == want
    env.reset()  # no seed: np_random goes on, the ball is the next one
    assert env.np_random.bit_generator.state == a
    env.reset(seed=123)
    assert env.np_random.bit_generator.state == a
    env.reset(seed=456)
    assert env.np_random.bit_generator.state != a
    # A numpy integer and the largest seed are taken, as by the balls.
    env.reset(seed=np.uint64(2**64 - 1))
    assert env.base_seed == 2**64 - 1
    assert env.np_random.bit_generator.state == np.random.Generator(np.random.PCG64(
        np.random.SeedSequence(2**64 - 1))).bit_generator.state


def test_a_bad_seed_leaves_np_random_and_the_env_as_they_were():
    env = pinball.make("single")
    obs, _ = env.reset(seed=5)
    before = env.np_random.bit_generator.state
    for bad, err in (("5", TypeError), (-1, ValueError), (2**64, ValueError), (1.0, TypeError)):
        with pytest.raises(err):
            env.reset(seed=bad)
        assert env.np_random.bit_generator.state == before
    assert env.base_seed == 5


def test_same_seed_same_balls_and_the_next_reset_is_the_next_ball():
    env = pinball.make("composite")
    o1, i1 = env.reset(seed=123)
    o2, i2 = env.reset()
    o3, i3 = env.reset(seed=123)
    o4, i4 = env.reset()
    assert o1.tobytes() == o3.tobytes() and o2.tobytes() == o4.tobytes()
    assert o1.tobytes() != o2.tobytes()
    assert (i1["ball"], i2["ball"], i3["ball"], i4["ball"]) == (0, 1, 0, 1)


# --- options -------------------------------------------------------------------------------


def test_reset_options_ball_plays_that_ball():
    env = pinball.make("single", seed=9)
    seq = [env.reset()[0].tobytes() for _ in range(4)]  # balls 0..3 of seed 9
    obs, info = env.reset(options={"ball": 2})
    assert obs.tobytes() == seq[2] and info["ball"] == 2
    assert info["seed"] == pinball.derive_seed(9, 2)
    assert env.reset()[0].tobytes() == seq[3]  # then the next one
    # With a seed: ball j of that seed.
    obs, info = env.reset(seed=9, options={"ball": np.int64(1)})
    assert obs.tobytes() == seq[1] and env.base_seed == 9
    # {} and None are no options.
    assert env.reset(seed=9, options={})[0].tobytes() == seq[0]
    assert env.reset(seed=9, options=None)[0].tobytes() == seq[0]


def test_unknown_options_are_refused_by_name():
    env = pinball.make("single", seed=1)
    with pytest.raises(ValueError, match=r"unknown option\(s\) 'speed' \(known: ball\)"):
        env.reset(options={"speed": 2})
    with pytest.raises(ValueError, match=r"options\['ball'\] must be in"):
        env.reset(options={"ball": -1})
    with pytest.raises(TypeError, match=r"options\['ball'\] must be an int"):
        env.reset(options={"ball": True})
    vec = pinball.VectorEnv(2, "single", seed=1)
    with pytest.raises(ValueError, match=r"unknown option\(s\) 'ball' \(known: reset_mask\)"):
        vec.reset(options={"ball": 1})


# --- info values -----------------------------------------------------------------------------


def _seed_with_high_bit():
    """A base seed whose ball 0 has a seed >= 2**63 (half of them do)."""
    for s in range(100):
        if pinball.derive_seed(s, 0) >= 2**63:
            return s
    raise AssertionError("no ball seed >= 2**63 among 100 base seeds")


def test_info_values_stack_into_gymnasium_vector_arrays_with_any_seed():
    s = _seed_with_high_bit()
    envs = [pinball.make(t, seed=s, actions=a) for t in TABLES for a in pinball.ACTION_SETS]
    resets = [e.reset()[1] for e in envs]
    for info in resets:
        assert isinstance(info["seed"], np.uint64)
        assert int(info["seed"]) == pinball.derive_seed(s, 0) >= 2**63
    for group in (resets[0::2], resets[1::2]):  # the same keys within an action set
        stacked = stack_like_gymnasium(group)
        assert stacked["seed"].dtype == np.uint64
        assert [int(x) for x in stacked["seed"]] == [pinball.derive_seed(s, 0)] * len(group)
    steps = [e.step(0)[4] for e in envs]
    for group in (steps[0::2], steps[1::2]):
        stack_like_gymnasium(group)
    # Python ints would not fit: this is the case that overflowed before.
    with pytest.raises(OverflowError):
        stack_like_gymnasium([{"seed": 1}, {"seed": pinball.derive_seed(s, 0)}])


def test_vector_info_arrays_are_numeric_and_masked():
    vec = pinball.VectorEnv(3, "arcade", seed=_seed_with_high_bit(), actions="player")
    obs, info = vec.reset()
    assert info["seed"].dtype == np.uint64 and int(info["seed"].max()) < 2**64
    for k in ("reward", "score", "ball_end", "ball", "seed", "launch", "reset"):
        assert info[f"_{k}"].dtype == np.bool_ and info[f"_{k}"].all(), k
    obs, r, te, tr, info = vec.step(np.zeros(3, dtype=np.int64))
    for k, v in info.items():
        if k == "final_info":
            continue
        assert isinstance(v, np.ndarray) and v.dtype != object, k


# --- render_mode ---------------------------------------------------------------------------


def test_render_mode_none_draws_nothing():
    # A size the renderer refuses: render() would raise if it drew anything.
    env = pinball.make("single", seed=1, render_mode=None, render_width=100000)
    assert env.render_mode is None
    env.reset()
    with pytest.warns(UserWarning, match="render_mode=None draws nothing"):
        assert env.render() is None
    drawn = pinball.make("single", seed=1, render_mode="rgb_array", render_height=40)
    drawn.reset()
    assert drawn.render().shape == (40, drawn.render().shape[1], 3)
    assert pinball.make("single").render_mode == "rgb_array"  # the default
    assert pinball.PinballEnv.metadata["render_modes"] == ["rgb_array"]
    assert pinball.PinballEnv.metadata["render_fps"] > 0


def test_render_mode_human_is_a_clear_error():
    with pytest.raises(ValueError, match="opens no window.*pinball watch"):
        pinball.make("single", render_mode="human")
    with pytest.raises(ValueError, match="render_mode must be 'rgb_array' or None"):
        pinball.make("single", render_mode="ansi")


# --- pickle and deepcopy -------------------------------------------------------------------


def _advance(env, steps, actions):
    for k in range(steps):
        if env.needs_reset:
            env.reset()
        else:
            env.step(actions[k % len(actions)])


@pytest.mark.parametrize("table", TABLES)
@pytest.mark.parametrize("actions", pinball.ACTION_SETS)
@pytest.mark.parametrize("observation", pinball.OBSERVATIONS)
def test_pickle_and_deepcopy_go_on_bit_for_bit(table, actions, observation):
    rng = np.random.default_rng(7)
    env = pinball.make(table, seed=11, actions=actions, observation=observation)
    n = env.action_space.n
    acts = [int(a) for a in rng.integers(0, n, size=97)]
    env.reset()
    env.np_random  # noqa: B018  (seeded or not, it must be carried over)
    for at in (0, 1, 5, 40):  # at the first decision, after a few steps, several balls on
        _advance(env, at, acts)
        clones = [copy.deepcopy(env), pickle.loads(pickle.dumps(env)), copy.copy(env)]
        for c in clones:
            assert type(c) is type(env) and c is not env and c._env is not env._env
            assert c.base_seed == env.base_seed and c.episode == env.episode
            assert c.needs_reset == env.needs_reset
            assert c._env.total_ticks == env._env.total_ticks
            assert c.np_random.bit_generator.state == env.np_random.bit_generator.state
        want = play(copy.deepcopy(env), acts[at:] + acts[:at], 300)
        for c in clones:
            assert play(c, acts[at:] + acts[:at], 300) == want
    # The original is untouched by being copied: it plays what a fresh env plays.
    fresh = pinball.make(table, seed=11, actions=actions, observation=observation)
    fresh.reset()
    for at in (0, 1, 5, 40):
        _advance(fresh, at, acts)
    assert play(env, acts, 50) == play(fresh, acts, 50)


def test_pickle_before_reset_and_after_the_ball_ended():
    env = pinball.make("single", seed=3)
    c = pickle.loads(pickle.dumps(env))
    assert c.needs_reset and c.base_seed == 3
    with pytest.raises(pinball.ResetNeeded):
        c.step(0)
    assert c.reset()[0].tobytes() == env.reset()[0].tobytes()
    while True:
        *_, te, tr, _ = env.step(0)
        if te or tr:
            break
    for c in (pickle.loads(pickle.dumps(env)), copy.deepcopy(env)):
        assert c.needs_reset and c.legal_actions() == []
        with pytest.raises(pinball.ResetNeeded):
            c.step(0)
        assert c.reset()[1]["ball"] == 1
    # A launch decision that a plunge rolled back from (arcade, the player's softest plunge):
    # the count of launch decisions is part of the ball, so the copy goes on as the original.
    env = pinball.make("arcade", seed=2, actions="player")
    env.reset()
    env.step(0)
    want = play(copy.deepcopy(env), [0], 40)
    assert play(pickle.loads(pickle.dumps(env)), [0], 40) == want


def test_unpickling_against_another_table_is_refused(tmp_path):
    src = pathlib.Path(pinball.make("single").table_path).read_text()
    assert 'name = "single"' in src
    src = src.replace('name = "single"', 'name = "mine"', 1)
    path = tmp_path / "mine.toml"
    path.write_text(src)
    env = pinball.make(str(path), seed=1)
    env.reset()
    env.step(1)
    blob = pickle.dumps(env)
    assert pickle.loads(blob).step(0)[0].tobytes() == copy.deepcopy(env).step(0)[0].tobytes()
    # The table file changed since: its fingerprint is not the pickled one's.
    path.write_text(src.replace("restitution = 0.", "restitution = 0.1", 1))
    assert path.read_text() != src
    with pytest.raises(pinball.UserError, match="nor a shipped table 'mine' is the table it was "
                                                "pickled with"):
        pickle.loads(blob)
    # A pickle of a shipped table's env loads by the table's name where the file is not there.
    state = pinball.make("single", seed=1)._env.__getstate__()
    state["table_path"] = str(tmp_path / "gone" / "single.toml")
    moved = pinball._core.Env.__new__(pinball._core.Env)
    moved.__setstate__(state)
    assert moved.table_name == "single" and moved.base_seed == 1


def test_a_vector_env_is_not_silently_copied():
    # The C++ batch (threads, buffers) has no pickle support: it says so instead of half-copying.
    with pytest.raises(TypeError):
        pickle.dumps(pinball.VectorEnv(2, "single", seed=1))


# --- registered ids ------------------------------------------------------------------------


def test_an_id_for_every_shipped_table_and_its_player_variant():
    shipped = sorted(p.stem for p in pathlib.Path(pinball._core.tables_dir()).glob("*.toml"))
    assert sorted(pinball.shipped_tables()) == shipped
    assert set(shipped) >= set(TABLES)
    for t in shipped:
        name = pinball._env_id_name(t)
        assert pinball.ENV_IDS[f"pinball/{name}-v0"] == {"table": t}
        assert pinball.ENV_IDS[f"pinball/{name}-player-v0"] == {"table": t, "actions": "player"}
    assert len(pinball.ENV_IDS) == 2 * len(shipped)
    assert "pinball/Arcade-player-v0" in pinball.ENV_IDS
    for kwargs in pinball.ENV_IDS.values():
        env = pinball.PinballEnv(**kwargs)  # the entry point, with the id's keywords
        assert env.table == kwargs["table"]
        assert env.action_set == kwargs.get("actions", "paper")


# --- the vector API ------------------------------------------------------------------------


def _vector_and_singles(table, n, seed, **vec_kwargs):
    """A VectorEnv of n and, beside it, the n single envs it must match (env i: seed
    derive_seed(seed, i)), all reset: (vec, singles, obs, info), obs the same in both."""
    vec = pinball.VectorEnv(n, table, seed=seed, **vec_kwargs)
    singles = [pinball.make(table, seed=pinball.derive_seed(seed, i)) for i in range(n)]
    obs, info = vec.reset()
    assert np.array_equal(obs, np.stack([e.reset()[0] for e in singles]))
    return vec, singles, obs, info


def test_autoreset_modes_are_declared():
    for mode in pinball.AUTORESET_MODES:
        vec = pinball.VectorEnv(2, "single", seed=1, autoreset_mode=mode)
        assert vec.autoreset_mode == mode
        tag = vec.metadata["autoreset_mode"]
        assert getattr(tag, "value", tag) in (mode, "".join(p.capitalize()
                                                          for p in mode.split("-")))
    assert pinball.VectorEnv.metadata["autoreset_mode"] == \
        pinball.VectorEnv(1, "single").metadata["autoreset_mode"]


def test_same_step_gives_final_obs_and_final_info_with_masks():
    n, seed = 3, 4
    vec, singles, obs, _ = _vector_and_singles("single", n, seed)
    ended_total = 0
    for _ in range(600):
        acts = (obs[:, 4] > 0).astype(np.int64)  # Flail
        obs, r, te, tr, info = vec.step(acts)
        ended = te | tr
        assert np.array_equal(info["_final_obs"], ended)
        assert np.array_equal(info["_final_info"], ended)
        for k in ("ticks", "score", "ball_end"):
            assert np.array_equal(info["final_info"][f"_{k}"], ended)
        assert np.array_equal(info["reset"], ended)
        for i, e in enumerate(singles):
            o, ri, tei, tri, si = e.step(int(acts[i]))
            assert info["final_obs"][i].tobytes() == o.tobytes()
            assert (r[i], te[i], tr[i]) == (ri, tei, tri)
            if ended[i]:
                assert info["final_info"]["ticks"][i] == si["ticks"]
                assert info["final_info"]["score"][i] == si["score"]
                assert pinball.BALL_ENDS[info["final_info"]["ball_end"][i]] == si["ball_end"]
                o, ri = e.reset()
                assert info["reset_reward"][i] == ri["reward"]
                ended_total += 1
            assert obs[i].tobytes() == o.tobytes()
    assert ended_total >= n


def test_next_step_resets_on_the_step_after_the_end():
    n, seed = 3, 5
    vec, singles, obs, _ = _vector_and_singles("composite", n, seed, autoreset_mode="next-step")
    done_before = np.zeros(n, dtype=bool)
    resets = 0
    for _ in range(600):
        acts = (obs[:, 4] > 0).astype(np.int64)
        obs, r, te, tr, info = vec.step(acts)
        assert "final_obs" not in info and "final_info" not in info
        assert np.array_equal(info["reset"], done_before)
        for i, e in enumerate(singles):
            if done_before[i]:  # the ended ball's env starts the next one, action ignored
                o, ri = e.reset()
                assert (r[i], te[i], tr[i]) == (0.0, False, False)
                assert info["reset_reward"][i] == ri["reward"] and info["ticks"][i] == 0
                resets += 1
            else:
                o, ri, tei, tri, _ = e.step(int(acts[i]))
                assert (r[i], te[i], tr[i]) == (ri, tei, tri)
            assert obs[i].tobytes() == o.tobytes()
        done_before = te | tr
    assert resets >= n


def test_disabled_autoreset_and_the_reset_mask():
    n, seed = 3, 6
    vec, singles, obs, info = _vector_and_singles("single", n, seed, autoreset_mode="disabled")
    with pytest.raises(pinball.ResetNeeded, match="autoreset is disabled.*reset_mask"):
        while True:  # do-nothing until a ball ends, then one more step
            obs, r, te, tr, info = vec.step(np.zeros(n, dtype=np.int64))
            for i, e in enumerate(singles):
                if not e.needs_reset:
                    e.step(0)
            ended = te | tr
            if ended.any():
                vec.step(np.zeros(n, dtype=np.int64))
    # Nothing moved in the refused step; reset only the ended envs.
    mask = np.array([e.needs_reset for e in singles])
    assert mask.any()
    obs2, info = vec.reset(options={"reset_mask": mask})
    assert np.array_equal(info["reset"], mask)
    for k in ("reward", "score", "ball_end", "ball", "seed", "reset"):
        assert np.array_equal(info[f"_{k}"], mask), k
    for i, e in enumerate(singles):
        if mask[i]:
            o, si = e.reset()
            assert obs2[i].tobytes() == o.tobytes() and info["ball"][i] == 1
            assert int(info["seed"][i]) == pinball.derive_seed(pinball.derive_seed(seed, i), 1)
        else:
            assert obs2[i].tobytes() == obs[i].tobytes() and info["ball"][i] == 0
    # A masked reset with seeds reseeds only the masked envs.
    only = np.array([False, True, False])
    obs3, info = vec.reset(seed=[7, 8, 9], options={"reset_mask": only})
    assert vec.seeds[1] == 8 and vec.seeds[0] == pinball.derive_seed(seed, 0)
    assert obs3[1].tobytes() == pinball.make("single", seed=8).reset()[0].tobytes()


def test_bad_reset_masks():
    vec = pinball.VectorEnv(2, "single", seed=1)
    with pytest.raises(pinball.ResetNeeded, match="first reset"):
        vec.reset(options={"reset_mask": np.array([True, False])})
    vec.reset()
    for bad in (np.array([1, 0]), np.array([True]), [[True, False]]):
        with pytest.raises(ValueError, match="bool array of shape"):
            vec.reset(options={"reset_mask": bad})
    assert list(vec.reset(options={"reset_mask": [False, True]})[1]["reset"]) == [False, True]
    with pytest.raises(ValueError, match="resets no env"):
        vec.reset(options={"reset_mask": np.zeros(2, dtype=bool)})


def test_make_vec_is_the_vector_entry_point():
    vec = pinball.make_vec("arcade", num_envs=3, seed=2, actions="player",
                           autoreset_mode="next-step")
    assert isinstance(vec, pinball.VectorEnv) and vec.num_envs == 3
    assert vec.action_set == "player" and vec.autoreset_mode == "next-step"
    with pytest.raises(ValueError, match="draws nothing"):
        pinball.make_vec("single", num_envs=2, render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert vec.render() is None
