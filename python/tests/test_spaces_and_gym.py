# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""The duck-typed spaces, and the Gymnasium path (against a stand-in gymnasium module: the
real one is not in Debian 12)."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import pinball
from helpers import flail, play_ball


def test_spaces_describe_shapes_bounds_and_dtypes():
    env = pinball.make("single", seed=1)
    box = env.observation_space
    assert box.dtype == np.float64 and box.shape == (7,)
    table_w, table_h = box.high[0], box.high[1]
    assert (box.low[:2] == 0).all() and 0.4 < table_w < 0.6 and 1.0 < table_h < 1.1
    assert np.isinf(box.low[2:4]).all() and np.isinf(box.high[2:4]).all()
    assert box.low[4] == 0 and box.high[4] == 1
    assert (box.low[5:7] < box.high[5:7]).all()  # each flipper's angle range
    for _ in range(5):
        for o in play_ball(env, flail)[3]:
            assert box.contains(o)
            assert o[5] == box.low[5] or o[5] == box.high[5]  # flippers at rest or up
    assert not box.contains(np.zeros(6))
    assert env.action_space.contains(1) and not env.action_space.contains(2)
    assert env.action_space.sample() in (0, 1)
    assert box.sample().shape == (7,)
    vec = pinball.VectorEnv(3, "composite", seed=1)
    assert vec.observation_space.shape == (3, 10)
    assert vec.single_observation_space.shape == (10,)
    assert vec.action_space.shape == (3,) and vec.action_space.contains(np.array([0, 1, 1]))
    assert vec.observation_space.contains(vec.reset()[0])


FAKE_GYMNASIUM = textwrap.dedent('''
    """A stand-in with the parts of Gymnasium's API that pinball uses."""
    registry = {}

    class EnvSpec:
        def __init__(self, id, entry_point, kwargs):
            self.id, self.entry_point, self.kwargs = id, entry_point, kwargs

    def register(id, entry_point, kwargs=None, **_):
        registry[id] = EnvSpec(id, entry_point, kwargs or {})

    def make(id, **kwargs):
        import importlib
        spec = registry[id]
        module, name = spec.entry_point.split(":")
        return getattr(importlib.import_module(module), name)(**{**spec.kwargs, **kwargs})

    class Env:
        _np_random = None

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                import numpy as np
                self._np_random = np.random.default_rng(seed)

    class vector:
        import enum

        class AutoresetMode(enum.Enum):
            NEXT_STEP = "NextStep"
            SAME_STEP = "SameStep"
            DISABLED = "Disabled"

        class VectorEnv:
            def reset(self, *, seed=None, options=None):
                pass

    class spaces:
        class Box:
            def __init__(self, low, high, dtype=None):
                self.low, self.high, self.dtype, self.shape = low, high, dtype, low.shape
        class Discrete:
            def __init__(self, n):
                self.n = n
        class MultiDiscrete:
            def __init__(self, nvec):
                self.nvec = nvec
''')


def test_with_gymnasium_installed_pinball_registers_ids_and_uses_its_spaces(tmp_path):
    (tmp_path / "gymnasium.py").write_text(FAKE_GYMNASIUM)
    code = textwrap.dedent('''
        import gymnasium, pinball
        assert set(gymnasium.registry) == set(pinball.ENV_IDS) == {
            f"pinball/{t}{a}-v0" for t in ("Single", "Composite", "Arcade", "Comet")
            for a in ("", "-player")}
        assert gymnasium.registry["pinball/Arcade-player-v0"].kwargs == {
            "table": "arcade", "actions": "player"}
        env = gymnasium.make("pinball/Composite-v0", seed=3, render_mode="rgb_array")
        assert isinstance(env, gymnasium.Env) and env.table == "composite"
        assert isinstance(env.observation_space, gymnasium.spaces.Box)
        assert env.observation_space.shape == (10,)
        assert isinstance(env.action_space, gymnasium.spaces.Discrete)
        vec = pinball.VectorEnv(2, "single", seed=1)
        assert isinstance(vec.action_space, gymnasium.spaces.MultiDiscrete)
        assert isinstance(vec, gymnasium.vector.VectorEnv)
        assert vec.metadata["autoreset_mode"] is gymnasium.vector.AutoresetMode.SAME_STEP
        obs, info = env.reset()
        print("ok", obs.shape)
    ''')
    path = os.pathsep.join([str(tmp_path), *sys.path])
    out = subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": path},
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert "ok (10,)" in out.stdout


def test_without_gymnasium_the_spaces_are_pinballs_own():
    if pinball._spaces._gym is not None:
        pytest.skip("gymnasium is installed here")
    assert type(pinball.make().observation_space) is pinball._spaces.Box
    assert type(pinball.make().action_space) is pinball._spaces.Discrete
