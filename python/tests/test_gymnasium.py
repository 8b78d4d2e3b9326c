# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Against Gymnasium itself (1.x; its released source is not a Debian package: CTest puts
../shared/third_party/gymnasium-1.3.0 on PYTHONPATH when it is there, python/CMakeLists.txt):
Gymnasium's own check_env on every registered id, gymnasium.make_vec in each vectorization
mode, pinball's VectorEnv step for step against Gymnasium's SyncVectorEnv in each autoreset
mode, and Gymnasium's vector wrappers on it. Skipped, with the reason, when Gymnasium does not
import; test_conformance.py checks the same properties without it."""
import copy
import pickle
import warnings

import numpy as np
import pytest

gym = pytest.importorskip(
    "gymnasium", reason="Gymnasium is not importable (not a Debian package): put "
    "../shared/third_party/gymnasium-1.3.0 on PYTHONPATH to run Gymnasium's own checks")

import pinball  # noqa: E402  (after the skip)
from gymnasium.utils.env_checker import check_env  # noqa: E402
from gymnasium.vector import AutoresetMode  # noqa: E402

IDS = sorted(pinball.ENV_IDS)

# What check_env may say about pinball's spaces: the ball's velocities are unbounded.
EXPECTED_WARNINGS = (
    "A Box observation space minimum value is -infinity",
    "A Box observation space maximum value is infinity",
)


def test_pinball_uses_gymnasium():
    assert pinball._spaces._gym is gym
    assert issubclass(pinball.PinballEnv, gym.Env)
    assert issubclass(pinball.VectorEnv, gym.vector.VectorEnv)
    assert set(IDS) <= set(gym.registry)
    assert len(IDS) == 2 * len(pinball.shipped_tables()) >= 6


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasiums_check_env_passes(env_id):
    env = gym.make(env_id)
    assert env.unwrapped.spec.id == env_id
    with warnings.catch_warnings(record=True) as said:
        warnings.simplefilter("always")
        check_env(env.unwrapped)  # with its spec: the render modes are checked too
    unexpected = [str(w.message) for w in said
                  if not any(e in str(w.message) for e in EXPECTED_WARNINGS)]
    assert unexpected == []
    kwargs = pinball.ENV_IDS[env_id]
    assert env.unwrapped.table == kwargs["table"]
    assert env.unwrapped.action_set == kwargs.get("actions", "paper")
    # The checker's render check ran: a spec, and an rgb_array frame.
    frame = gym.make(env_id, render_mode="rgb_array", render_height=60)
    frame.reset(seed=1)
    assert frame.render().shape[0] == 60
    quiet = gym.make(env_id, render_mode=None)
    quiet.reset(seed=1)
    with pytest.warns(UserWarning, match="draws nothing"):
        assert quiet.render() is None


@pytest.mark.parametrize("env_id", IDS)
def test_make_vec_resets_and_steps(env_id):
    vec = gym.make_vec(env_id, num_envs=4)  # the vector entry point: pinball's VectorEnv
    assert isinstance(vec, pinball.VectorEnv) and isinstance(vec, gym.vector.VectorEnv)
    assert vec.metadata["autoreset_mode"] is AutoresetMode.SAME_STEP
    assert vec.spec.id == env_id and vec.num_envs == 4
    obs, info = vec.reset(seed=1)
    assert obs in vec.observation_space
    vec.action_space.seed(1)
    ended = 0
    for _ in range(300):
        obs, r, te, tr, info = vec.step(vec.action_space.sample())
        assert obs in vec.observation_space and r.shape == (4,)
        ended += int((te | tr).sum())
    assert ended > 0
    vec.close()


@pytest.mark.parametrize("mode", ["sync", "async"])
@pytest.mark.parametrize("env_id", ["pinball/Single-v0", "pinball/Arcade-player-v0"])
def test_make_vec_with_gymnasiums_vector_envs(env_id, mode):
    """Gymnasium's own Sync/AsyncVectorEnv over pinball's envs: info stacked into numpy arrays
    (the ball seeds as uint64: this overflowed int64 before)."""
    vec = gym.make_vec(env_id, num_envs=4, vectorization_mode=mode)
    obs, info = vec.reset(seed=[pinball.derive_seed(1, i) for i in range(4)])
    assert info["seed"].dtype == np.uint64
    assert [int(s) for s in info["seed"]] == [
        pinball.derive_seed(pinball.derive_seed(1, i), 0) for i in range(4)]
    assert max(int(s) for s in info["seed"]) >= 2**63  # derive_seed(1, i) for i < 4: some are
    vec.action_space.seed(2)
    for _ in range(200):
        obs, r, te, tr, info = vec.step(vec.action_space.sample())
    vec.close()


def _pair(table, n, seed, mode, actions="paper"):
    ours = pinball.VectorEnv(n, table, seed=seed, actions=actions, autoreset_mode=mode)
    theirs = gym.vector.SyncVectorEnv(
        [lambda i=i: pinball.make(table, seed=pinball.derive_seed(seed, i), actions=actions)
         for i in range(n)], autoreset_mode=getattr(AutoresetMode, mode.upper().replace("-", "_")))
    return ours, theirs


@pytest.mark.parametrize("mode", ["same-step", "next-step"])
def test_vector_env_steps_as_gymnasiums_sync_vector_env(mode):
    n = 4
    ours, theirs = _pair("arcade", n, 3, mode, actions="player")
    assert ours.metadata["autoreset_mode"] is theirs.metadata["autoreset_mode"]
    a, ai = ours.reset()
    b, bi = theirs.reset()
    assert a.tobytes() == b.tobytes()
    rng = np.random.default_rng(0)
    ended = 0
    for _ in range(400):
        acts = rng.integers(0, ours.single_action_space.n, size=n)
        a, ar, ate, atr, ai = ours.step(acts)
        b, br, bte, btr, bi = theirs.step(acts)
        assert a.tobytes() == b.tobytes()
        assert np.array_equal(ar, br) and np.array_equal(ate, bte) and np.array_equal(atr, btr)
        if mode == "same-step":
            assert np.array_equal(ai["_final_obs"], bi.get("_final_obs", np.zeros(n, bool)))
            for i in np.flatnonzero(ai["_final_obs"]):
                assert ai["final_obs"][i].tobytes() == bi["final_obs"][i].tobytes()
                assert ai["final_info"]["score"][i] == bi["final_info"]["score"][i]
                assert ai["final_info"]["ticks"][i] == bi["final_info"]["ticks"][i]
        ended += int((ate | atr).sum())
    assert ended >= n


def test_disabled_autoreset_and_reset_mask_as_gymnasiums():
    n = 3
    ours, theirs = _pair("single", n, 8, "disabled")
    a, _ = ours.reset()
    b, _ = theirs.reset()
    resets = 0
    done = np.zeros(n, dtype=bool)
    for _ in range(600):
        if done.any():
            a, ai = ours.reset(options={"reset_mask": done.copy()})
            b, bi = theirs.reset(options={"reset_mask": done.copy()})
            assert a.tobytes() == b.tobytes()
            assert np.array_equal(ai["_ball"], bi["_ball"])
            resets += 1
        acts = (a[:, 4] > 0).astype(np.int64)
        a, ar, ate, atr, _ = ours.step(acts)
        b, br, bte, btr, _ = theirs.step(acts)
        assert a.tobytes() == b.tobytes() and np.array_equal(ar, br)
        done = ate | atr
    assert resets >= 2


def test_gymnasiums_vector_wrappers_take_it():
    vec = gym.wrappers.vector.RecordEpisodeStatistics(
        pinball.VectorEnv(4, "composite", seed=5))  # same-step, pinball's default
    obs, info = vec.reset()
    first = info["reward"].copy()  # what each ball scored before its first decision
    episodes = 0
    for _ in range(500):
        obs, r, te, tr, info = vec.step((obs[:, 4] > 0).astype(np.int64))
        if "episode" in info:
            for i in np.flatnonzero(info["_episode"]):
                # The wrapper's return is the ball's score less what came before the first
                # decision (reset's reward, not a step's).
                assert info["episode"]["r"][i] + first[i] == info["final_info"]["score"][i]
                episodes += 1
        first = np.where(te | tr, info["reset_reward"], first)
    assert episodes >= 4
    # NormalizeObservation keeps running statistics: it takes next-step vector envs only.
    norm = gym.wrappers.vector.NormalizeObservation(
        pinball.VectorEnv(2, "single", seed=1, autoreset_mode="next-step"))
    norm.reset(seed=1)
    for _ in range(20):
        obs, *_ = norm.step(np.ones(2, dtype=np.int64))
    assert np.isfinite(obs).all()


def test_wrapped_envs_pickle_and_deepcopy():
    env = gym.make("pinball/Arcade-player-v0")
    env.reset(seed=4)
    for a in (9, 3, 3, 7):
        env.step(a)
    twins = [copy.deepcopy(env), pickle.loads(pickle.dumps(env))]
    for k in range(100):
        a = k % env.action_space.n
        want = env.step(a)
        for t in twins:
            got = t.step(a)
            assert got[0].tobytes() == want[0].tobytes() and got[1:4] == want[1:4]
        if want[2] or want[3]:
            break
