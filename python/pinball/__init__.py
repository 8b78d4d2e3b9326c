"""pinball: the pinball simulator as a Gymnasium-shaped environment (docs/python.md).

    import pinball
    env = pinball.make("single", seed=1)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(1)   # 0 = wait, 1 = flip

One episode is one ball. Ball j after seed S is the ball ``pinball eval --seed S`` plays as
its ball j (seed ``derive_seed(S, j)``). ``VectorEnv(n, ...)`` steps n environments in C++
over a thread pool. ``agent(name, table)`` and ``load_agent(path, table)`` give the built-in
agents and trained agent files.

``make(table, actions="player", observation="state")`` gives a person's controls (hold,
release, tap, nudge, and the plunge at a launch decision: ``info["launch"]``) and the game's state
vector as the observation; the defaults are the paper's two actions and its flat observation.
"""

import numpy as np

from . import _core, _spaces
from ._core import (  # noqa: F401  (the public API)
    BALL_ENDS,
    ResetNeeded,
    TableError,
    UserError,
    agent_description,
    agent_names,
    derive_seed,
)

__all__ = [
    "make",
    "PinballEnv",
    "VectorEnv",
    "agent",
    "load_agent",
    "agent_names",
    "agent_description",
    "action_names",
    "derive_seed",
    "ACTIONS",
    "ACTION_SETS",
    "OBSERVATIONS",
    "BALL_ENDS",
    "ResetNeeded",
    "TableError",
    "UserError",
]

#: Action names by index: 0 waits, 1 presses both flippers and releases them at once (the
#: paper's action set, the default; ``env.action_names`` gives any env's).
ACTIONS = ("wait", "flip")

#: The action sets ``make(actions=...)`` knows: the paper's two actions, a person's seven.
ACTION_SETS = ("paper", "player")

#: The observation layouts ``make(observation=...)`` knows: the paper's flat observation, the
#: game's state vector.
OBSERVATIONS = ("paper", "state")

_gym = _spaces._gym
_EnvBase = _gym.Env if _gym is not None else object
_RENDER_OPTIONS = ("render_mode", "render_width", "render_height")
_gym_reset = getattr(_EnvBase, "reset", None) if _gym is not None else None


def _check_choice(value, name, known):
    """`value` must be a str of `known` (the C++ side checks the value again)."""
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a str ({', '.join(map(repr, known))}), not "
                        f"{type(value).__name__}")
    if value not in known:
        raise ValueError(f"unknown {name} {value!r} (known: {', '.join(known)})")
    return value


def _render_options(options, where):
    unknown = sorted(set(options) - set(_RENDER_OPTIONS))
    if unknown:
        raise TypeError(
            f"{where} got unknown option(s) {', '.join(map(repr, unknown))} "
            f"(known: {', '.join(_RENDER_OPTIONS)})"
        )
    mode = options.get("render_mode", "rgb_array")
    if mode not in (None, "rgb_array"):
        raise ValueError(
            f"render_mode must be 'rgb_array' (or None), got {mode!r}: for a window, run "
            "`pinball watch`"
        )
    return options.get("render_width", 0), options.get("render_height", 480)


class PinballEnv(_EnvBase):
    """One pinball environment; an episode is one ball (use :func:`make`)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}

    def __init__(self, table="single", seed=None, actions="paper", observation="paper",
                 **options):
        if not isinstance(table, str):
            raise TypeError(f"table must be a str (a shipped table's name or a file), not "
                            f"{type(table).__name__}")
        _check_choice(actions, "actions", ACTION_SETS)
        _check_choice(observation, "observation", OBSERVATIONS)
        width, height = _render_options(options, "make()")
        self._env = _core.Env(table, seed, width, height, actions, observation)
        self.render_mode = "rgb_array"
        self.observation_names = tuple(self._env.observation_names)
        self.observation_space = _spaces.box(self._env.observation_low,
                                             self._env.observation_high)
        self.action_space = _spaces.discrete(self._env.action_count)
        self.action_names = tuple(self._env.action_names)
        self.launch_action_names = tuple(self._env.launch_action_names)

    def reset(self, *, seed=None, options=None):
        """Starts the next ball (ball 0 of ``seed`` when one is given): ``(obs, info)``.

        info: ``reward`` (what scored before the first decision), ``score``, ``ticks``,
        ``ball_end`` (None while in play), ``episode`` (ball index j), ``seed`` (the ball's
        own seed, derive_seed(base, j)); with ``actions="player"`` also ``launch`` (this
        decision is a launch decision: action a plunges at strength a / (n - 1)).
        """
        if options:
            raise ValueError(f"reset() takes no options, got {options!r}")
        out = self._env.reset(seed)
        if _gym_reset is not None:
            # gymnasium.Env.reset seeds self.np_random, which Gymnasium's env checker expects;
            # the balls themselves are seeded by pinball's own rule above.
            _gym_reset(self, seed=seed)
        return out

    def step(self, action):
        """``(obs, reward, terminated, truncated, info)``; info: ``ticks``, ``score``,
        ``ball_end`` (and ``launch`` with the player's actions: the next decision is a launch
        decision). Raises ResetNeeded before reset() or after the ball ended."""
        return self._env.step(action)

    def render(self):
        """The current state drawn by the game's renderer: uint8 array (height, width, 3)."""
        return self._env.render()

    def legal_actions(self):
        """Every action of the set while a ball is in play ([0, 1] for the paper's, 0..n-1 for
        the player's: all are legal at every decision point), [] when reset() is needed."""
        return self._env.legal_actions()

    def close(self):
        self._env.close()

    @property
    def unwrapped(self):
        return self

    @property
    def table(self):
        return self._env.table_name

    @property
    def table_path(self):
        return self._env.table_path

    @property
    def base_seed(self):
        """S: ball j of this env is played with derive_seed(S, j)."""
        return self._env.base_seed

    @property
    def episode(self):
        """j, the index of the current (or last) ball since the last seed."""
        return self._env.episode

    @property
    def needs_reset(self):
        return self._env.needs_reset

    @property
    def action_set(self):
        """"paper" (0 wait, 1 flip) or "player" (action_names)."""
        return self._env.action_set

    @property
    def observation_layout(self):
        """"paper" (the flat observation) or "state" (the game's state vector)."""
        return self._env.observation_layout

    @property
    def launch_decisions(self):
        """Whether this env makes launch decisions: the player's actions on a table with a
        plunger (arcade). Otherwise every ball is launched at full strength."""
        return self._env.launch_decisions

    @property
    def launch(self):
        """Whether the current decision is a launch decision (as info["launch"])."""
        return self._env.launch

    @property
    def time_step(self):
        """Seconds per physics tick (info['ticks'] counts them)."""
        return self._env.time_step

    def __repr__(self):
        extra = ""
        if self.action_set != "paper" or self.observation_layout != "paper":
            extra = f" actions={self.action_set!r} observation={self.observation_layout!r}"
        return f"<PinballEnv table={self.table!r} base_seed={self.base_seed}{extra}>"


def make(table="single", seed=None, actions="paper", observation="paper", **options):
    """An environment on ``table`` (a shipped table's name, "single", "composite" or
    "arcade", or a table file). ``seed``: an int in [0, 2**64 - 1], or None for a random one
    (see ``env.base_seed``). ``actions``: "paper" (0 wait, 1 flip; the default) or "player"
    (``action_names("player")``: release, hold, tap, nudge; at a launch decision, action a
    plunges at strength a / (n - 1)). ``observation``: "paper" (the flat observation; the
    default) or "state" (the game's state vector). Options: ``render_mode`` ("rgb_array"),
    ``render_width`` (0: the table's aspect), ``render_height`` (480)."""
    return PinballEnv(table, seed, actions, observation, **options)


class VectorEnv:
    """n environments stepped in C++ in one call, spread over threads, the GIL released.

    Env i has base seed ``derive_seed(seed, i)`` (or ``seed[i]`` for a sequence of n ints),
    so it plays exactly what ``make(table, seed=derive_seed(seed, i))`` plays. Auto-reset on
    the same step: when env i's ball ends, ``step`` returns the ended transition's reward,
    terminated and truncated, and the first observation of env i's next ball;
    ``info["final_obs"][i]`` holds the ended ball's last observation.
    """

    def __init__(self, n, table="single", seed=None, num_threads=None, actions="paper",
                 observation="paper"):
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
            raise TypeError(f"n must be an int, not {type(n).__name__}")
        if not isinstance(table, str):
            raise TypeError(f"table must be a str, not {type(table).__name__}")
        if num_threads is not None and (isinstance(num_threads, bool)
                                        or not isinstance(num_threads, (int, np.integer))):
            raise TypeError(f"num_threads must be an int or None, not "
                            f"{type(num_threads).__name__}")
        _check_choice(actions, "actions", ACTION_SETS)
        _check_choice(observation, "observation", OBSERVATIONS)
        self._env = _core.VectorEnv(int(n), table, seed, 0 if num_threads is None else
                                    int(num_threads), actions, observation)
        self.num_envs = int(n)
        self.observation_names = tuple(self._env.observation_names)
        self.action_names = tuple(self._env.action_names)
        count = self._env.action_count
        low, high = self._env.observation_low, self._env.observation_high
        self.single_observation_space = _spaces.box(low, high)
        self.single_action_space = _spaces.discrete(count)
        self.observation_space = _spaces.box(np.tile(low, (self.num_envs, 1)),
                                             np.tile(high, (self.num_envs, 1)))
        self.action_space = _spaces.multi_discrete(np.full(self.num_envs, count))

    def reset(self, *, seed=None, options=None):
        """Every env starts its next ball: ``(obs[n, d], info)`` with arrays ``reward``,
        ``score``, ``ball_end`` (codes into BALL_ENDS), ``episode``; with the player's
        actions also ``launch`` (bool: env i is at a launch decision)."""
        if options:
            raise ValueError(f"reset() takes no options, got {options!r}")
        return self._env.reset(seed)

    def step(self, actions):
        """``(obs, reward, terminated, truncated, info)``, stacked; info arrays: ``ticks``,
        ``score``, ``ball_end``, ``final_obs``, ``reset_reward``, ``episode`` (and ``launch``
        with the player's actions: ``obs[i]`` is at a launch decision)."""
        return self._env.step(actions)

    def close(self):
        pass

    @property
    def num_threads(self):
        return self._env.num_threads

    @property
    def seeds(self):
        """The base seed of each env."""
        return self._env.seeds

    @property
    def table(self):
        return self._env.table_name

    @property
    def action_set(self):
        return self._env.action_set

    @property
    def observation_layout(self):
        return self._env.observation_layout

    def __repr__(self):
        return (f"<pinball.VectorEnv n={self.num_envs} table={self.table!r} "
                f"threads={self.num_threads}>")


def action_names(actions="paper", launch=False):
    """The names of an action set's actions, by index: at a decision in the control region,
    or (``launch=True``, the player's set) at a launch decision ("plunge a/N")."""
    _check_choice(actions, "actions", ACTION_SETS)
    return tuple(_core.action_names(actions, bool(launch)))


def agent(name, table="single", **params):
    """A built-in agent (see agent_names()) for ``table``; keyword arguments set its
    parameters as ``pinball train --set key=value`` does. ``.act(obs, env=None)`` gives its
    greedy action, ``.act_batch(obs[n, d])`` one per row, ``.evaluate(balls, seed)`` plays
    ``pinball eval``'s balls in C++. ``.action_set`` and ``.observation_layout`` tell which
    environment it acts in: ``make(table, **agent.env_kwargs)`` (dqn: the player's actions
    and the state vector). A dqn agent also gives its network: ``network_outputs(obs)`` (raw,
    float32; ``q_values`` in points), ``network_sizes``, ``network_weights()`` (``(W, b)``
    pairs, W as torch's Linear.weight); ``pinball.torch_export`` converts it to and from
    PyTorch (docs/python.md, "Train in PyTorch, watch in the game")."""
    settings = [f"{k}={v}" for k, v in params.items()]
    return _core.make_agent(name, table, settings)


def load_agent(path, table="single", kind=""):
    """A trained agent file (``pinball train --save``), playing greedily. ``kind``, if given,
    is the agent kind the file must hold."""
    return _core.load_agent(str(path), table, kind)


def _register_with_gymnasium():
    if _gym is None:
        return
    for env_id, table in (("pinball/Single-v0", "single"), ("pinball/Composite-v0", "composite")):
        if env_id not in _gym.registry:
            _gym.register(id=env_id, entry_point="pinball:make", kwargs={"table": table})


_register_with_gymnasium()
