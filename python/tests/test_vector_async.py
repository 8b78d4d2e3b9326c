# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""VectorEnv's EnvPool-style asynchronous API: async_reset(), send(actions, env_ids), recv()."""
import numpy as np
import pytest

import pinball


def test_send_and_recv_of_every_env_is_step():
    stepped = pinball.VectorEnv(4, "single", seed=9, num_threads=2)
    sent = pinball.VectorEnv(4, "single", seed=9, num_threads=2)
    obs, _ = stepped.reset()
    sent.async_reset()
    first = sent.recv()
    assert np.array_equal(first[0], obs)
    assert np.array_equal(first[4]["env_id"], np.arange(4))
    assert not first[2].any() and not first[3].any() and np.all(first[1] == 0)
    assert first[4]["reset"].all()
    rng = np.random.default_rng(1)
    for _ in range(200):  # several balls each: the auto-reset is exercised
        actions = rng.integers(0, 2, size=4)
        want = stepped.step(actions)
        sent.send(actions)
        got = sent.recv()
        for k in range(4):
            assert np.array_equal(got[k], want[k])
        assert np.array_equal(got[4]["env_id"], np.arange(4))
        assert set(got[4]) == set(want[4]) | {"env_id", "_env_id"}
        for key, value in want[4].items():
            if key == "final_info":
                for fk, fv in value.items():
                    assert np.array_equal(got[4][key][fk], fv), fk
            else:
                assert np.array_equal(got[4][key], value), key


@pytest.mark.parametrize("table, actions_set", [("composite", "paper"), ("arcade", "player")])
def test_subsets_in_any_order_play_what_single_envs_play(table, actions_set):
    # An EnvPool loop: some envs are sent (in shuffled subsets, one send or several before a
    # recv), others wait a round or more. Each env's results are what a single env with its
    # seed gives for the same actions, with pinball's same-step auto-reset.
    n, base = 5, 33
    vec = pinball.VectorEnv(n, table, seed=base, num_threads=2, actions=actions_set)
    singles = [pinball.make(table, seed=pinball.derive_seed(base, i), actions=actions_set)
               for i in range(n)]
    first = [e.reset()[0] for e in singles]
    vec.async_reset()
    obs, _, _, _, info = vec.recv()
    assert list(info["env_id"]) == list(range(n))
    assert all(np.array_equal(obs[i], first[i]) for i in range(n))
    count = vec.single_action_space.n
    rng = np.random.default_rng(2)
    waiting = list(range(n))  # received and not sent since
    ended = 0
    for _ in range(300):
        rng.shuffle(waiting)
        sends = []
        while waiting and (not sends or rng.random() < 0.5):
            cut = int(rng.integers(1, len(waiting) + 1))
            batch, waiting = waiting[:cut], waiting[cut:]
            acts = rng.integers(0, count, size=len(batch))
            vec.send(acts, batch)
            sends.append((batch, acts))
        obs, reward, terminated, truncated, info = vec.recv()
        order = [(i, a) for batch, acts in sends for i, a in zip(batch, acts)]
        assert list(info["env_id"]) == [i for i, _ in order], "in the order sent"
        assert info["ticks"].shape == (len(order),) and info["_env_id"].all()
        for row, (i, a) in enumerate(order):
            o, r, te, tr, single = singles[i].step(int(a))
            assert (reward[row], terminated[row], truncated[row]) == (r, te, tr)
            assert info["ticks"][row] == single["ticks"]
            assert info["score"][row] == single["score"]
            assert info["_final_obs"][row] == (te or tr)
            if te or tr:
                ended += 1
                assert np.array_equal(info["final_obs"][row], o)
                o, rinfo = singles[i].reset()
                assert info["reset"][row] and info["reset_reward"][row] == rinfo["reward"]
            assert np.array_equal(obs[row], o)
        waiting.extend(i for i, _ in order)
    assert ended >= n, "balls ended and were auto-reset"


def test_next_step_autoreset_through_send_and_recv():
    vec = pinball.VectorEnv(2, "single", seed=4, autoreset_mode="next-step")
    ref = pinball.VectorEnv(2, "single", seed=4, autoreset_mode="next-step")
    ref.reset()
    vec.async_reset()
    first = vec.recv()
    assert "final_obs" not in first[4]
    for _ in range(150):
        want = ref.step(np.array([1, 0]))
        vec.send(np.array([0]), [1])
        vec.send(np.array([1]), [0])
        got = vec.recv()
        assert list(got[4]["env_id"]) == [1, 0]
        for k in range(4):
            assert np.array_equal(got[k], want[k][[1, 0]])


def test_misuse_is_refused_with_a_clear_error():
    vec = pinball.VectorEnv(3, "single", seed=1)
    with pytest.raises(RuntimeError, match="nothing sent"):
        vec.recv()
    with pytest.raises(pinball.ResetNeeded):
        vec.send([1, 1, 1])  # before any reset
    vec.async_reset()
    with pytest.raises(RuntimeError, match=r"step\(\) while the results of send\(\).*recv\(\)"):
        vec.step([0, 0, 0])
    with pytest.raises(RuntimeError, match=r"reset\(\) while"):
        vec.reset()
    with pytest.raises(RuntimeError, match="env 1 was sent and its result not received"):
        vec.send([0], [1])  # async_reset's results wait
    vec.recv()
    vec.send([1], [2])
    with pytest.raises(RuntimeError, match="env 2 was sent"):
        vec.send([1, 0], [0, 2])
    with pytest.raises(ValueError, match=r"env_ids\[0\] must be an env index in \[0, 3\), got 3"):
        vec.send([1], [3])
    with pytest.raises(ValueError, match=r"got -1"):
        vec.send([1], [-1])
    with pytest.raises(ValueError, match="names env 0 twice"):
        vec.send([1, 1], [0, 0])
    with pytest.raises(TypeError, match="env_ids must be integers"):
        vec.send([1], [0.5])
    with pytest.raises(ValueError, match=r"actions must have shape \(2,\)"):
        vec.send([1], [0, 1])
    with pytest.raises(ValueError, match="at least one env index"):
        vec.send([], np.array([], dtype=np.int64))
    # A refused send changes nothing: env 2's result still waits, alone.
    got = vec.recv()
    assert list(got[4]["env_id"]) == [2]
    obs, _, _, _, info = vec.step([0, 0, 0])  # nothing waits: step() is fine again
    assert obs.shape[0] == 3 and "env_id" not in info
