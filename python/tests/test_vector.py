# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""VectorEnv: n environments in C++, bit for bit the same as n single ones."""
import threading

import numpy as np
import pytest

import pinball


def play_singles(table, seeds, actions):
    """What n single envs give for the same actions, auto-reset by hand as VectorEnv does."""
    envs = [pinball.make(table, seed=s) for s in seeds]
    obs = np.stack([e.reset()[0] for e in envs])
    out = []
    for a in actions:
        step = {k: [] for k in ("obs", "reward", "terminated", "truncated", "ticks", "final_obs",
                                "score", "reset_reward", "ball")}
        for i, e in enumerate(envs):
            o, r, te, tr, info = e.step(int(a[i]))
            step["final_obs"].append(o)
            step["score"].append(info["score"])
            step["reset_reward"].append(0.0)
            if te or tr:
                o, rinfo = e.reset()
                step["reset_reward"][-1] = rinfo["reward"]
            for k, v in (("obs", o), ("reward", r), ("terminated", te), ("truncated", tr),
                         ("ticks", info["ticks"]), ("ball", e.episode)):
                step[k].append(v)
        out.append({k: np.array(v) for k, v in step.items()})
    return obs, out


@pytest.mark.parametrize("table, n, threads", [("single", 5, 2), ("composite", 3, 1)])
def test_vector_env_equals_n_single_envs_bit_for_bit(table, n, threads):
    steps = 250  # several balls per env: auto-reset is exercised
    rng = np.random.default_rng(0)
    actions = rng.integers(0, 2, size=(steps, n))
    vec = pinball.VectorEnv(n, table, seed=21, num_threads=threads)
    seeds = [pinball.derive_seed(21, i) for i in range(n)]
    assert vec.seeds == seeds and vec.num_threads == threads
    obs0, _ = vec.reset()
    single0, single = play_singles(table, seeds, actions)
    assert np.array_equal(obs0, single0)
    ended = 0
    for a, s in zip(actions, single):
        obs, reward, terminated, truncated, info = vec.step(a)
        assert obs.shape == (n, len(vec.observation_names)) and obs.dtype == np.float64
        assert np.array_equal(obs, s["obs"])
        assert np.array_equal(reward, s["reward"])
        assert np.array_equal(terminated, s["terminated"])
        assert np.array_equal(truncated, s["truncated"])
        for k in ("ticks", "final_obs", "score", "reset_reward", "ball"):
            assert np.array_equal(info[k], s[k]), k
        ended += int(np.sum(terminated | truncated))
    assert ended >= 2 * n


def test_final_obs_is_the_ended_balls_last_and_obs_the_next_balls_first():
    vec = pinball.VectorEnv(2, "single", seed=3)
    vec.reset()
    for _ in range(2000):
        obs, _, te, tr, info = vec.step([0, 0])  # do-nothing: balls drain
        done = te | tr
        if done.any():
            i = int(np.argmax(done))
            assert info["final_obs"][i][4] == 0.0  # out of play
            assert obs[i][4] == 1.0  # the new ball at its first decision
            assert pinball.BALL_ENDS[info["ball_end"][i]] == "drain"
            assert info["ball"][i] == 1
            not_done = ~done
            assert np.array_equal(info["final_obs"][not_done], obs[not_done])
            return
    pytest.fail("no ball ended")


def test_explicit_seeds_and_reseeding_with_reset():
    vec = pinball.VectorEnv(3, "single", seed=[10, 11, 12])
    obs, info = vec.reset()
    assert vec.seeds == [10, 11, 12]
    for i, s in enumerate([10, 11, 12]):
        assert np.array_equal(obs[i], pinball.make("single", seed=s).reset()[0])
    vec.step([1, 1, 1])
    again, _ = vec.reset(seed=[10, 11, 12])
    assert np.array_equal(again, obs)
    nxt, info = vec.reset()  # the next ball of each env
    assert list(info["ball"]) == [1, 1, 1]
    assert np.array_equal(nxt[1], _second_ball(11))
    vec.reset(seed=4)
    assert vec.seeds == [pinball.derive_seed(4, i) for i in range(3)]


def _second_ball(seed):
    env = pinball.make("single", seed=seed)
    env.reset()
    return env.reset()[0]


def test_thread_count_defaults_to_min_of_n_and_hardware():
    assert pinball.VectorEnv(1, "single", seed=1).num_threads == 1
    assert pinball.VectorEnv(6, "single", seed=1, num_threads=3).num_threads == 3
    assert pinball.VectorEnv(2, "single", seed=1, num_threads=8).num_threads == 2
    hw = pinball._core.hardware_threads()
    assert pinball.VectorEnv(64, "single", seed=1).num_threads == min(64, hw)


def test_stepping_releases_the_gil():
    """The C++ side checks PyGILState_Check() on the calling thread inside reset and step.
    (A timing test would be flaky on a loaded 2-core machine.)"""
    vec = pinball.VectorEnv(4, "single", seed=1)
    assert vec._env._gil_held_while_stepping  # nothing stepped yet
    vec.reset()
    assert not vec._env._gil_held_while_stepping
    vec.step([1, 1, 1, 1])
    assert not vec._env._gil_held_while_stepping


def test_other_python_threads_run_while_one_steps():
    """Two threads step their own VectorEnv at once and both finish with the same results as
    stepping one after the other (the pool and the GIL release are thread-safe)."""
    def run(results, key):
        vec = pinball.VectorEnv(8, "composite", seed=key, num_threads=2)
        obs, _ = vec.reset()
        total = np.zeros(8)
        for _ in range(200):
            obs, r, *_ = vec.step((obs[:, 4] > 0).astype(np.int64))
            total += r
        results[key] = (obs, total)

    together = {}
    threads = [threading.Thread(target=run, args=(together, k)) for k in (1, 2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    alone = {}
    run(alone, 1)
    run(alone, 2)
    for k in (1, 2):
        assert np.array_equal(together[k][0], alone[k][0])
        assert np.array_equal(together[k][1], alone[k][1])
