# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Train in PyTorch, watch in the game: dqn's network to and from ``torch.nn.Sequential``.

    from pinball import torch_export
    model = torch_export.to_torch(pinball.agent("dqn", "arcade"))   # weights copied
    ...                                                              # train it in torch
    torch_export.export(model, "arcade", "mine.agent", reward_scale=1000)
    # pinball watch --table arcade --agent dqn --load mine.agent

The C++ agent ``dqn`` (docs/agents.md) is a multilayer perceptron on the game's state vector
(``make(table, observation="state")``): sizes ``{state size, hidden x layers, actions}``, ReLU
between the layers and a linear output, float32. The same network in torch is
``Sequential(Linear, ReLU, Linear, ReLU, ..., Linear)``; its ``Linear.weight`` is the C++
layer's matrix as it stands (out x in), so the weights go across unchanged, bit for bit.

PyTorch is needed only here, and only when a function is called: ``import pinball`` and
``import pinball.torch_export`` never import it (docs/python.md).
"""
import os

from . import _core

__all__ = ["to_torch", "export", "from_agent_file", "model_sizes", "state_size"]

#: dqn's ``layers`` parameter: 1 to 4 hidden layers, and its ``hidden`` width range.
DQN_LAYERS = (1, 4)
DQN_HIDDEN = (8, 1024)


def _torch():
    try:
        import torch
        from torch import nn
    except ImportError as e:
        raise ImportError(
            "pinball.torch_export needs PyTorch (on Debian 12: apt-get install python3-torch); "
            "the rest of pinball does not") from e
    return torch, nn


def state_size(table):
    """The length of ``table``'s state vector: the network's input size."""
    return len(_core.Env(table, 0, 0, 480, "player", "state").observation_names)


def _action_count(actions):
    """dqn's ``actions`` parameter (1 or "player", 0 or "paper") -> (set name, action count)."""
    names = {"1": "player", "player": "player", "0": "paper", "paper": "paper"}
    key = actions if isinstance(actions, str) else str(actions)
    if isinstance(actions, bool) or key not in names:
        raise ValueError(f"actions must be 1 or 'player' (the player's set) or 0 or 'paper' "
                         f"(the paper's), got {actions!r}")
    name = names[key]
    return name, len(_core.action_names(name, False))


def model_sizes(model):
    """The layer sizes ``[in, h1, ..., out]`` of an ``nn.Sequential`` of ``Linear`` layers with a
    ``ReLU`` between each two and a ``Linear`` last: the only form dqn's network has. Anything
    else is a ValueError naming the module at fault (a non-Sequential: TypeError)."""
    torch, nn = _torch()
    if not isinstance(model, nn.Sequential):
        raise TypeError(f"the model must be a torch.nn.Sequential of Linear and ReLU layers "
                        f"(Linear, ReLU, ..., Linear), not {type(model).__name__}")
    mods = list(model)
    if not mods:
        raise ValueError("the model is an empty Sequential: dqn's network is Linear, ReLU, ..., "
                         "Linear")
    form = "dqn's network is Linear, ReLU, Linear, ..., ReLU, Linear (ReLU between layers, a " \
           "linear output)"
    sizes = []
    for i, m in enumerate(mods):
        want_linear = i % 2 == 0
        kind = type(m).__name__
        if want_linear and not isinstance(m, nn.Linear):
            raise ValueError(f"model[{i}] is {kind} where a Linear must be: {form}")
        if not want_linear and not isinstance(m, nn.ReLU):
            if isinstance(m, nn.Linear):
                raise ValueError(f"model[{i}] is Linear right after model[{i - 1}] (Linear): "
                                 f"{form}")
            raise ValueError(f"model[{i}] is {kind}, not ReLU: {form}")
        if want_linear:
            if sizes and m.in_features != sizes[-1]:
                raise ValueError(f"model[{i}].in_features is {m.in_features}, but the layer "
                                 f"before gives {sizes[-1]}")
            if not sizes:
                sizes.append(m.in_features)
            sizes.append(m.out_features)
    if not isinstance(mods[-1], nn.Linear):
        raise ValueError(f"model[{len(mods) - 1}] ({type(mods[-1]).__name__}) is last: the "
                         f"output layer must be a Linear (dqn's outputs are linear)")
    return sizes


def _linears(model):
    torch, nn = _torch()
    return [m for m in model if isinstance(m, nn.Linear)]


def to_torch(agent_or_sizes):
    """An ``nn.Sequential`` (float32) of dqn's form: from a pinball dqn agent
    (``pinball.agent("dqn", ...)``, ``pinball.load_agent(...)``) with its weights copied bit for
    bit, or from layer sizes ``[in, h1, ..., out]`` with torch's default initialisation."""
    torch, nn = _torch()
    weights = None
    if hasattr(agent_or_sizes, "network_sizes"):
        sizes = list(agent_or_sizes.network_sizes)
        weights = agent_or_sizes.network_weights()
    else:
        try:
            sizes = [int(s) for s in agent_or_sizes]
        except TypeError:
            raise TypeError(f"to_torch takes a dqn agent or a list of layer sizes, not "
                            f"{type(agent_or_sizes).__name__}") from None
        if len(sizes) < 2 or min(sizes) < 1:
            raise ValueError(f"sizes must be [in, h1, ..., out] (at least two, each >= 1), "
                             f"got {sizes}")
    mods = []
    for l in range(len(sizes) - 1):
        if l:
            mods.append(nn.ReLU())
        mods.append(nn.Linear(sizes[l], sizes[l + 1]))
    model = nn.Sequential(*mods)
    if weights is not None:
        with torch.no_grad():
            for lin, (w, b) in zip(_linears(model), weights):
                lin.weight.copy_(torch.from_numpy(w))
                lin.bias.copy_(torch.from_numpy(b))
    return model


def _setting(value):
    if isinstance(value, bool):
        return "1" if value else "0"
    return repr(value) if isinstance(value, float) else str(value)


def export(model, table, path, **params):
    """Writes ``model`` (an ``nn.Sequential`` of dqn's form, see :func:`model_sizes`) as a dqn
    agent file for ``table``, which ``pinball.load_agent``, ``pinball eval --load`` and
    ``pinball watch --agent dqn --load`` read. Keyword arguments are dqn's parameters
    (``pinball agents``), e.g. ``reward_scale`` (points per unit of the network's output, for
    q_values and the overlay) or ``actions=0`` for the paper's two actions; ``hidden`` and
    ``layers`` come from the model (given, they must agree with it).

    Checked, each a ValueError saying what was expected: the form (Linear and ReLU
    alternating, a Linear last), the first ``in_features`` against the table's state size, the
    last ``out_features`` against the action set's count, the hidden layers of one width in
    dqn's ``hidden`` range and 1 to 4 of them. The weights are copied as float32 (a Linear
    without bias gets zeros). The file holds the online network only, as ``train --small``
    writes; its training counters are zero. Returns ``path``."""
    torch, nn = _torch()
    sizes = model_sizes(model)
    table_name = str(table)
    n_in = state_size(table_name)
    if sizes[0] != n_in:
        raise ValueError(f"model[0].in_features is {sizes[0]}, but the state vector of table "
                         f"{table_name!r} has {n_in} entries (make({table_name!r}, "
                         f"observation='state'))")
    actions = params.pop("actions", 1)
    set_name, n_out = _action_count(actions)
    if sizes[-1] != n_out:
        other = "actions=0 (the paper's 2)" if set_name == "player" else \
            f"actions=1 (the player's {len(_core.action_names('player', False))})"
        raise ValueError(f"the last Linear has out_features {sizes[-1]}, but dqn with the "
                         f"{set_name} action set has {n_out} actions (for the other set pass "
                         f"{other})")
    hidden = sizes[1:-1]
    lo, hi = DQN_LAYERS
    if not lo <= len(hidden) <= hi:
        raise ValueError(f"dqn's network has {lo} to {hi} hidden layers (its 'layers' "
                         f"parameter); the model has {len(hidden)}")
    if len(set(hidden)) != 1:
        raise ValueError(f"dqn's hidden layers are all one width (its 'hidden' parameter); the "
                         f"model's are {hidden}")
    hlo, hhi = DQN_HIDDEN
    if not hlo <= hidden[0] <= hhi:
        raise ValueError(f"dqn's hidden width (its 'hidden' parameter) is {hlo} to {hhi}; the "
                         f"model's is {hidden[0]}")
    for key, value in (("hidden", hidden[0]), ("layers", len(hidden))):
        if key in params and float(params[key]) != value:
            raise ValueError(f"{key}={params[key]!r} was given, but the model has {key} "
                             f"{value}")
        params[key] = value
    settings = [f"actions={0 if set_name == 'paper' else 1}"]
    settings += [f"{k}={_setting(v)}" for k, v in params.items()]
    layers = []
    for lin in _linears(model):
        w = lin.weight.detach().to("cpu", torch.float32).contiguous().numpy()
        if lin.bias is None:
            b = torch.zeros(lin.out_features, dtype=torch.float32).numpy()
        else:
            b = lin.bias.detach().to("cpu", torch.float32).contiguous().numpy()
        layers.append((w, b))
    path = os.fspath(path)
    _core.write_dqn_agent(table_name, path, settings, layers)
    return path


def from_agent_file(path, table):
    """A dqn agent file (``pinball train --agent dqn``, or :func:`export`'s) as an
    ``nn.Sequential`` with its weights, bit for bit."""
    _torch()
    return to_torch(_core.load_agent(os.fspath(path), str(table), "dqn"))
