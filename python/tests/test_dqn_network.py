# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""dqn's network from Python without PyTorch: network_outputs, q_values, network_sizes,
network_weights, _core.write_dqn_agent and its checks; pinball.torch_export imports without
torch and says what is missing when used."""
import os
import subprocess
import sys

import numpy as np
import pytest

import pinball
from pinball import _core


def states(n, seed=0, table="arcade"):
    """n state vectors from play: random player actions."""
    env = pinball.make(table, seed=seed, actions="player", observation="state")
    rng = np.random.default_rng(seed)
    obs, _ = env.reset()
    out = []
    while len(out) < n:
        out.append(obs)
        obs, _, terminated, truncated, _ = env.step(int(rng.integers(env.action_space.n)))
        if terminated or truncated:
            obs, _ = env.reset()
    return np.array(out)


def test_the_network_is_readable_and_its_outputs_are_the_agents():
    dqn = pinball.agent("dqn", "arcade", hidden=16, layers=3, reward_scale=250)
    assert dqn.network_sizes == [57, 16, 16, 16, 10]
    weights = dqn.network_weights()
    assert [(w.shape, b.shape) for w, b in weights] == [
        ((16, 57), (16,)), ((16, 16), (16,)), ((16, 16), (16,)), ((10, 16), (10,))]
    assert all(w.dtype == np.float32 and b.dtype == np.float32 for w, b in weights)
    assert dqn.parameters["hidden"] == 16 and dqn.parameters["reward_scale"] == 250
    x = states(200)
    out = dqn.network_outputs(x)
    assert out.shape == (200, 10) and out.dtype == np.float32
    # The same as numpy's float64 forward pass, to float32 rounding.
    a = x
    for i, (w, b) in enumerate(weights):
        a = a @ w.T.astype(np.float64) + b
        if i < len(weights) - 1:
            a = np.maximum(a, 0)
    assert np.abs(out - a).max() < 1e-5
    q = dqn.q_values(x)
    assert q.dtype == np.float64 and np.array_equal(q, out.astype(np.float64) * 250)
    # One row is the batch's row (and the greedy action its argmax).
    assert np.array_equal(dqn.network_outputs(x[7]), out[7])
    assert list(dqn.act_batch(x)) == list(np.argmax(out, axis=1))
    assert dqn.network_outputs(np.zeros((0, 57))).shape == (0, 10)


def test_network_members_need_a_dqn_agent_and_the_state_vector():
    with pytest.raises(TypeError, match="q_values needs a dqn agent .* this agent is 'flail'"):
        pinball.agent("flail", "arcade").q_values(np.zeros(7))
    with pytest.raises(TypeError, match="network_weights needs a dqn agent"):
        pinball.agent("q", "single").network_weights()
    dqn = pinball.agent("dqn", "arcade", hidden=8)
    with pytest.raises(ValueError, match=r"obs must have shape \(57,\) or \(n, 57\) for table "
                                         r"'arcade', got \(3, 7\)"):
        dqn.network_outputs(np.zeros((3, 7)))


def test_write_dqn_agent_copies_the_weights_bit_for_bit(tmp_path, binary):
    src = pinball.agent("dqn", "arcade", hidden=24, layers=1)
    rng = np.random.default_rng(3)
    layers = [(rng.normal(size=w.shape).astype(np.float32), rng.normal(size=b.shape)
               .astype(np.float32)) for w, b in src.network_weights()]
    layers[0][0][0, 0] = -0.0
    path = tmp_path / "np.agent"
    _core.write_dqn_agent("arcade", str(path), ["hidden=24", "layers=1", "reward_scale=7"],
                          layers)
    back = pinball.load_agent(path, "arcade", kind="dqn")
    assert back.network_sizes == [57, 24, 10]
    assert back.parameters["save_replay"] == 0 and back.parameters["reward_scale"] == 7
    for (w, b), (w2, b2) in zip(layers, back.network_weights()):
        assert np.array_equal(w.view(np.uint32), w2.view(np.uint32))
        assert np.array_equal(b.view(np.uint32), b2.view(np.uint32))
    out = subprocess.run([binary, "eval", "--load", str(path), "--table", "arcade", "--balls",
                          "3"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr


@pytest.mark.parametrize("change, message", [
    (lambda L: L[:2], r"has 3 layers, got 2 \(W, b\) pairs"),
    (lambda L: [(L[0][0][:, :20], L[0][1])] + L[1:],
     r"layer 0: W must have shape \(16, 57\) \(out, in\) for dqn's network on table 'arcade' "
     r"\(sizes 57, 16, 16, 10\), got \(16, 20\)"),
    (lambda L: L[:2] + [(L[2][0], L[2][1][:2])],
     r"layer 2: b must have shape \(10,\) .* got \(2,\)"),
    (lambda L: L[:1] + [(L[1][0][None], L[1][1])] + L[2:],
     r"layer 1: W must have shape \(16, 16\) .* got \(1, 16, 16\)"),
    (lambda L: L[:1] + [(np.full((16, 16), np.nan, np.float32), L[1][1])] + L[2:],
     r"layer 1: W\[0, 0\] is not finite"),
])
def test_write_dqn_agent_refuses_layers_that_do_not_fit(tmp_path, change, message):
    layers = pinball.agent("dqn", "arcade", hidden=16).network_weights()
    path = tmp_path / "bad.agent"
    with pytest.raises(ValueError, match=message):
        _core.write_dqn_agent("arcade", str(path), ["hidden=16"], change(layers))
    assert not path.exists()


def test_write_dqn_agent_refuses_bad_settings_with_the_agents_message(tmp_path):
    with pytest.raises(pinball.UserError, match="hidden"):
        _core.write_dqn_agent("arcade", str(tmp_path / "x.agent"), ["hidden=3"], [])


def test_torch_export_imports_without_torch_and_says_what_is_missing():
    code = ("import sys; sys.modules['torch'] = None\n"
            "import pinball, pinball.torch_export as te\n"
            "assert 'torch' not in sys.modules or sys.modules['torch'] is None\n"
            "print(te.state_size('arcade'))\n"
            "try:\n"
            "    te.to_torch([57, 8, 10])\n"
            "except ImportError as e:\n"
            "    print('ImportError:', e)\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines()[0] == "57"
    assert "pinball.torch_export needs PyTorch" in out.stdout
    assert "apt-get install python3-torch" in out.stdout


def test_import_pinball_does_not_import_torch():
    code = "import sys, pinball; print('torch' in sys.modules)"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"
