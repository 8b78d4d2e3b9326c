# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Train in PyTorch, watch in the game (pinball.torch_export): the C++ network and its torch
copy give the same outputs on real states, an exported torch model loads back bit for bit and
plays in the CLI, and models of another form are refused with a clear message. Skipped
without PyTorch."""
import json
import subprocess

import numpy as np
import pytest

torch = pytest.importorskip("torch")
from torch import nn  # noqa: E402

import pinball  # noqa: E402
from pinball import torch_export  # noqa: E402

TOL = 1e-5  # max abs difference of raw network outputs, C++ against torch (float32)


@pytest.fixture(scope="module")
def arcade_states():
    """1,000 state vectors from play on arcade: random player actions, several balls."""
    env = pinball.make("arcade", seed=11, actions="player", observation="state")
    rng = np.random.default_rng(11)
    obs, _ = env.reset()
    out = []
    while len(out) < 1000:
        out.append(obs)
        obs, _, terminated, truncated, _ = env.step(int(rng.integers(env.action_space.n)))
        if terminated or truncated:
            obs, _ = env.reset()
    x = np.array(out)
    assert x.shape == (1000, env.observation_space.shape[0]) and len(np.unique(x, axis=0)) > 900
    return x


def torch_outputs(model, x):
    with torch.no_grad():
        return model(torch.from_numpy(x.astype(np.float32))).numpy()


def max_diff(agent, model, x):
    return float(np.abs(agent.network_outputs(x).astype(np.float64)
                        - torch_outputs(model, x)).max())


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(np.asarray(a, np.float32).view(np.uint32),
                                                 np.asarray(b, np.float32).view(np.uint32))


def test_to_torch_of_an_untrained_agent_matches_cpp(arcade_states):
    dqn = pinball.agent("dqn", "arcade")
    model = torch_export.to_torch(dqn)
    assert [type(m) for m in model] == [nn.Linear, nn.ReLU, nn.Linear, nn.ReLU, nn.Linear]
    assert torch_export.model_sizes(model) == dqn.network_sizes == [57, 128, 128, 10]
    for lin, (w, b) in zip(model[::2], dqn.network_weights()):
        assert same_bits(lin.weight.detach().numpy(), w) and same_bits(lin.bias.detach().numpy(), b)
    d = max_diff(dqn, model, arcade_states)
    print(f"untrained dqn 57-128-128-10: max |C++ - torch| = {d:.3g}")
    assert d <= TOL
    # Greedy actions agree wherever the best two outputs are not within the tolerance.
    t = torch_outputs(model, arcade_states)
    top2 = np.sort(t, axis=1)[:, -2:]
    clear = top2[:, 1] - top2[:, 0] > 2 * TOL
    assert np.array_equal(dqn.act_batch(arcade_states)[clear], t.argmax(1)[clear])


def test_a_dqn_trained_by_the_cli_matches_torch(arcade_states, tmp_path, binary):
    path = tmp_path / "cli.agent"
    subprocess.run([binary, "train", "--agent", "dqn", "--table", "arcade", "--balls", "30",
                    "--set", "hidden=32", "--set", "learn_start=200", "--save", str(path)],
                   check=True, capture_output=True, timeout=120)
    dqn = pinball.load_agent(path, "arcade", kind="dqn")
    untrained = pinball.agent("dqn", "arcade", hidden=32)
    assert any(not np.array_equal(w, u) for (w, _), (u, _) in
               zip(dqn.network_weights(), untrained.network_weights()))  # it did learn
    for model in (torch_export.to_torch(dqn), torch_export.from_agent_file(path, "arcade")):
        assert torch_export.model_sizes(model) == [57, 32, 32, 10]
        d = max_diff(dqn, model, arcade_states)
        print(f"CLI-trained dqn 57-32-32-10: max |C++ - torch| = {d:.3g}")
        assert d <= TOL
    scale = dqn.parameters["reward_scale"]
    assert np.array_equal(dqn.q_values(arcade_states),
                          dqn.network_outputs(arcade_states).astype(np.float64) * scale)


def test_an_exported_torch_model_loads_back_bit_for_bit_and_plays(arcade_states, tmp_path,
                                                                   binary):
    torch.manual_seed(5)
    model = nn.Sequential(nn.Linear(57, 48), nn.ReLU(), nn.Linear(48, 48), nn.ReLU(inplace=True),
                          nn.Linear(48, 48), nn.ReLU(), nn.Linear(48, 10))
    with torch.no_grad():
        for p in model.parameters():
            p.add_(torch.randn_like(p) * 0.1)  # not the default initialisation's values
    path = tmp_path / "torch.agent"
    assert torch_export.export(model, "arcade", path, reward_scale=500) == str(path)

    dqn = pinball.load_agent(path, "arcade", kind="dqn")
    assert dqn.network_sizes == [57, 48, 48, 48, 10]
    assert dqn.action_set == "player" and dqn.observation_layout == "state"
    params = dqn.parameters
    assert (params["hidden"], params["layers"], params["actions"]) == (48, 3, 1)
    assert params["reward_scale"] == 500 and params["save_replay"] == 0
    for lin, (w, b) in zip(model[::2], dqn.network_weights()):
        assert same_bits(w, lin.weight.detach().numpy()) and same_bits(b, lin.bias.detach().numpy())
    back = torch_export.from_agent_file(path, "arcade")
    for (k, v), (k2, v2) in zip(model.state_dict().items(), back.state_dict().items()):
        assert k == k2 and torch.equal(v, v2)
    d = max_diff(dqn, model, arcade_states)
    print(f"exported torch 57-48-48-48-10: max |C++ - torch| = {d:.3g}")
    assert d <= TOL
    assert np.allclose(dqn.q_values(arcade_states), torch_outputs(model, arcade_states) * 500,
                       rtol=0, atol=TOL * 500)

    out = subprocess.run([binary, "eval", "--load", str(path), "--table", "arcade", "--balls",
                          "5", "--json"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    summary = json.loads(out.stdout.strip().splitlines()[-1])
    assert summary["balls"] == 5
    # The game plays it too (offscreen: no display needed).
    png = tmp_path / "watch.png"
    out = subprocess.run([binary, "watch", "--table", "arcade", "--agent", "dqn", "--load",
                          str(path), "--screenshot", str(png), "--frames", "30"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert png.stat().st_size > 0
    # And Python's C++ agent plays what the CLI plays.
    assert dqn.evaluate(5, seed=1)["mean_score"] == pytest.approx(summary["mean_score"],
                                                                  abs=1e-9)


def test_the_paper_action_set_and_a_single_hidden_layer(tmp_path):
    model = torch_export.to_torch([20, 8, 2])
    path = torch_export.export(model, "single", tmp_path / "paper.agent", actions="paper")
    dqn = pinball.load_agent(path, "single")
    assert dqn.action_set == "paper" and dqn.network_sizes == [20, 8, 2]
    x = np.random.default_rng(0).uniform(-1, 1, (50, 20))
    assert max_diff(dqn, model, x) <= TOL


def test_a_linear_without_bias_exports_zero_biases(tmp_path):
    model = nn.Sequential(nn.Linear(57, 8, bias=False), nn.ReLU(), nn.Linear(8, 10))
    dqn = pinball.load_agent(torch_export.export(model, "arcade", tmp_path / "nb.agent"),
                             "arcade")
    assert not dqn.network_weights()[0][1].any()


def seq(*mods):
    return nn.Sequential(*mods)


@pytest.mark.parametrize("make_model, params, message", [
    (lambda: seq(nn.Linear(20, 64), nn.ReLU(), nn.Linear(64, 10)), {},
     r"model\[0\].in_features is 20, but the state vector of table 'arcade' has 57 entries"),
    (lambda: seq(nn.Linear(57, 64), nn.ReLU(), nn.Linear(64, 4)), {},
     r"the last Linear has out_features 4, but dqn with the player action set has 10 actions"),
    (lambda: seq(nn.Linear(57, 64), nn.ReLU(), nn.Linear(64, 10)), {"actions": 0},
     r"out_features 10, but dqn with the paper action set has 2 actions .*actions=1"),
    (lambda: seq(nn.Linear(57, 64), nn.Tanh(), nn.Linear(64, 10)), {},
     r"model\[1\] is Tanh, not ReLU: dqn's network is Linear, ReLU, Linear, \.\.\."),
    (lambda: seq(nn.Linear(57, 64), nn.Linear(64, 10)), {},
     r"model\[1\] is Linear right after model\[0\] \(Linear\)"),
    (lambda: seq(nn.Linear(57, 64), nn.ReLU(), nn.Linear(64, 10), nn.ReLU()), {},
     r"model\[3\] \(ReLU\) is last: the output layer must be a Linear"),
    (lambda: seq(nn.ReLU(), nn.Linear(57, 10)), {}, r"model\[0\] is ReLU where a Linear must be"),
    (lambda: seq(nn.Linear(57, 64), nn.ReLU(), nn.Linear(32, 10)), {},
     r"model\[2\].in_features is 32, but the layer before gives 64"),
    (lambda: seq(nn.Linear(57, 64), nn.ReLU(), nn.Linear(64, 32), nn.ReLU(), nn.Linear(32, 10)),
     {}, r"dqn's hidden layers are all one width .* the model's are \[64, 32\]"),
    (lambda: seq(nn.Linear(57, 10)), {}, r"1 to 4 hidden layers .* the model has 0"),
    (lambda: torch_export.to_torch([57] + [16] * 5 + [10]), {},
     r"1 to 4 hidden layers .* the model has 5"),
    (lambda: torch_export.to_torch([57, 4, 10]), {},
     r"hidden width .* 8 to 1024; the model's is 4"),
    (lambda: torch_export.to_torch([57, 16, 10]), {"hidden": 32},
     r"hidden=32 was given, but the model has hidden 16"),
    (lambda: seq(), {}, r"empty Sequential"),
])
def test_models_of_another_form_are_refused(tmp_path, make_model, params, message):
    path = tmp_path / "bad.agent"
    with pytest.raises(ValueError, match=message):
        torch_export.export(make_model(), "arcade", path, **params)
    assert not path.exists()


def test_a_model_that_is_not_a_sequential_is_a_type_error(tmp_path):
    with pytest.raises(TypeError, match="must be a torch.nn.Sequential"):
        torch_export.export(nn.Linear(57, 10), "arcade", tmp_path / "x.agent")
    with pytest.raises(TypeError, match="a dqn agent or a list of layer sizes"):
        torch_export.to_torch(pinball)


def test_from_agent_file_refuses_another_kind(tmp_path, binary):
    path = tmp_path / "q.agent"
    subprocess.run([binary, "train", "--agent", "q", "--table", "single", "--balls", "5",
                    "--save", str(path)], check=True, capture_output=True, timeout=120)
    with pytest.raises(pinball.UserError, match="dqn"):
        torch_export.from_agent_file(path, "single")
