# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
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

import copy as _copy
import re as _re
import warnings as _warnings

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

#: The package's version: the CMake project's (``pinball --version``), compiled into the
#: module; pyproject.toml reads this line.
__version__ = "0.1.0"


def _env_property(attr, doc=None):
    """A read-only property that reads ``self._env.<attr>`` (the C++ object's field)."""
    return property(lambda self: getattr(self._env, attr), doc=doc)

__all__ = [
    "make",
    "make_vec",
    "PinballEnv",
    "VectorEnv",
    "agent",
    "load_agent",
    "agent_names",
    "agent_description",
    "action_names",
    "shipped_tables",
    "derive_seed",
    "ACTIONS",
    "ACTION_SETS",
    "OBSERVATIONS",
    "AUTORESET_MODES",
    "BALL_ENDS",
    "ENV_IDS",
    "RESET_OPTIONS",
    "ResetNeeded",
    "TableError",
    "UserError",
    "__version__",
]

#: Action names by index: 0 waits, 1 presses both flippers and releases them at once (the
#: paper's action set, the default; ``env.action_names`` gives any env's).
ACTIONS = ("wait", "flip")

#: The action sets ``make(actions=...)`` knows: the paper's two actions, a person's ten.
ACTION_SETS = ("paper", "player")

#: The observation layouts ``make(observation=...)`` knows: the paper's flat observation, the
#: game's state vector.
OBSERVATIONS = ("paper", "state")

#: What ``VectorEnv(autoreset_mode=...)`` does with an env whose ball ended (Gymnasium's
#: ``AutoresetMode`` SAME_STEP, NEXT_STEP, DISABLED; the enum's members are taken too).
AUTORESET_MODES = ("same-step", "next-step", "disabled")

#: The keys ``PinballEnv.reset(options=...)`` takes: ``ball`` (an int j: play ball j of the
#: base seed, or of ``seed`` when one is given, instead of the next one).
RESET_OPTIONS = ("ball",)

#: The keys ``VectorEnv.reset(options=...)`` takes: ``reset_mask`` (n bools: reset only those
#: envs, Gymnasium's vector API).
VECTOR_RESET_OPTIONS = ("reset_mask",)

_gym = _spaces._gym
_RENDER_OPTIONS = ("render_mode", "render_width", "render_height", "hud")
_RENDER_MODES = ("rgb_array",)
_GYM_AUTORESET = {
    "same-step": "SAME_STEP", "next-step": "NEXT_STEP", "disabled": "DISABLED",
}


class _SeedingBase:
    """What gymnasium.Env gives an env when Gymnasium is not installed: ``np_random``, seeded
    by ``reset(seed=...)`` exactly as Gymnasium seeds it (PCG64 from the seed's SeedSequence),
    ``spec``, ``metadata``, ``unwrapped``."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    _np_random = None
    _np_random_seed = None

    def _seed_np_random(self, seed):
        seq = np.random.SeedSequence(seed)
        self._np_random, self._np_random_seed = np.random.Generator(np.random.PCG64(seq)), \
            seq.entropy

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._seed_np_random(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self._seed_np_random(None)
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random, self._np_random_seed = value, -1

    @property
    def np_random_seed(self):
        if self._np_random_seed is None:
            self._seed_np_random(None)
        return self._np_random_seed

    @property
    def unwrapped(self):
        return self

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False


_EnvBase = _gym.Env if _gym is not None else _SeedingBase
_VectorBase = _gym.vector.VectorEnv if _gym is not None else _SeedingBase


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
    if mode == "human":
        raise ValueError(
            "render_mode must be 'rgb_array' or None, got 'human': this module draws offscreen "
            "only and opens no window. For a window, run `pinball watch`; to show the frames, "
            "make the env with render_mode='rgb_array' and wrap it (gymnasium.make(id, "
            "render_mode='human') does that with Gymnasium's HumanRendering, which needs pygame)"
        )
    if mode is not None and mode not in _RENDER_MODES:
        raise ValueError(f"render_mode must be 'rgb_array' or None, got {mode!r}")
    hud = options.get("hud", True)
    if not isinstance(hud, (bool, np.bool_)):
        raise TypeError(f"hud must be a bool (False: the table alone, without the HUD and the "
                        f"key hints), not {type(hud).__name__}")
    return mode, options.get("render_width", 0), options.get("render_height", 480), bool(hud)


def _options_dict(options, known, where):
    """`options` (None or a dict) with only `known` keys; refuses any other key by name."""
    if options is None:
        return {}
    if not isinstance(options, dict):
        raise TypeError(f"{where}: options must be a dict or None, not {type(options).__name__}")
    unknown = sorted((k for k in options if k not in known), key=str)
    if unknown:
        raise ValueError(
            f"{where}: unknown option(s) {', '.join(map(repr, unknown))} "
            f"(known: {', '.join(known)})"
        )
    return options


def _gym_seed(seed):
    """The seed as gymnasium.Env.reset takes it (a Python int), once _core has checked it."""
    return None if seed is None else int(seed)


class PinballEnv(_EnvBase):
    """One pinball environment; an episode is one ball (use :func:`make`).

    Pickle, ``copy.deepcopy`` and ``copy.copy`` give an independent env that goes on bit for bit
    as this one would: the
    copy replays this ball from its seed with the same actions (a ball is a pure function of
    the two) and restores the environment's snapshot; a pickle holds the table by file and by
    name with its fingerprint, and refuses to load against another table.
    """

    metadata = {"render_modes": list(_RENDER_MODES), "render_fps": 25}

    def __init__(self, table="single", seed=None, actions="paper", observation="paper",
                 **options):
        if not isinstance(table, str):
            raise TypeError(f"table must be a str (a shipped table's name or a file), not "
                            f"{type(table).__name__}")
        _check_choice(actions, "actions", ACTION_SETS)
        _check_choice(observation, "observation", OBSERVATIONS)
        mode, width, height, hud = _render_options(options, "make()")
        self._env = _core.Env(table, seed, width, height, actions, observation, hud)
        self.render_mode = mode
        self.observation_names = tuple(self._env.observation_names)
        self.observation_space = _spaces.box(self._env.observation_low,
                                             self._env.observation_high)
        self.action_space = _spaces.discrete(self._env.action_count)
        self.action_names = tuple(self._env.action_names)
        self.launch_action_names = tuple(self._env.launch_action_names)

    def reset(self, *, seed=None, options=None):
        """Starts the next ball (ball 0 of ``seed`` when one is given): ``(obs, info)``.

        ``options``: ``{"ball": j}`` plays ball j (of ``seed``, or of the base seed) instead;
        any other key is a ValueError naming it. ``seed`` also seeds ``self.np_random`` as
        Gymnasium's ``Env.reset`` does (the balls are seeded by pinball's own rule).

        info: ``reward`` (what scored before the first decision), ``score``, ``ticks``,
        ``ball_end`` (None while in play), ``ball`` (ball index j), ``seed`` (the ball's own
        seed, derive_seed(base, j), a numpy.uint64); with ``actions="player"`` also ``launch``
        (this decision is a launch decision: action a plunges at strength a / (n - 1)).
        """
        opts = _options_dict(options, RESET_OPTIONS, "reset()")
        out = self._env.reset(seed, opts.get("ball"))
        # gymnasium.Env.reset (or its stand-in) seeds self.np_random, as Gymnasium's checker
        # expects; the C++ side has checked the seed above.
        super().reset(seed=_gym_seed(seed))
        return out

    def step(self, action):
        """``(obs, reward, terminated, truncated, info)``; info: ``ticks``, ``score``,
        ``ball_end`` (and ``launch`` with the player's actions: the next decision is a launch
        decision). Raises ResetNeeded before reset() or after the ball ended."""
        return self._env.step(action)

    def render(self):
        """The current state drawn by the game's renderer: uint8 array (height, width, 3), the
        frame the window shows (HUD, playfield, key hints) or, made with ``hud=False``, the
        table alone at that size; with ``render_mode=None``, nothing is drawn and this returns
        None (with a warning)."""
        if self.render_mode is None:
            _warnings.warn("render() of an env made with render_mode=None draws nothing: make it "
                           "with render_mode='rgb_array'", stacklevel=2)
            return None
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

    table = _env_property("table_name")

    table_path = _env_property("table_path")

    hud = _env_property(
        "hud",
        'Whether render() draws the HUD and key hints (``make(..., hud=False)``: the table '
        'alone).')

    base_seed = _env_property(
        "base_seed",
        'S: ball j of this env is played with derive_seed(S, j).')

    episode = _env_property(
        "episode",
        'j, the index of the current (or last) ball since the last seed.')

    needs_reset = _env_property("needs_reset")

    action_set = _env_property(
        "action_set",
        '"paper" (0 wait, 1 flip) or "player" (action_names).')

    observation_layout = _env_property(
        "observation_layout",
        '"paper" (the flat observation) or "state" (the game\'s state vector).')

    launch_decisions = _env_property(
        "launch_decisions",
        "Whether this env makes launch decisions: the player's actions on a table with a "
        'plunger (arcade). Otherwise every ball is launched at full strength.')

    launch = _env_property(
        "launch",
        'Whether the current decision is a launch decision (as info["launch"]).')

    time_step = _env_property("time_step", "Seconds per physics tick (info['ticks'] counts them).")

    def __repr__(self):
        extra = ""
        if self.action_set != "paper" or self.observation_layout != "paper":
            extra = f" actions={self.action_set!r} observation={self.observation_layout!r}"
        return f"<PinballEnv table={self.table!r} base_seed={self.base_seed}{extra}>"

    __str__ = __repr__

    def __copy__(self):
        # A shallow copy would share the one simulator: copy.copy gives an independent env, as
        # copy.deepcopy does.
        return _copy.deepcopy(self)


def make(table="single", seed=None, actions="paper", observation="paper", **options):
    """An environment on ``table`` (a shipped table's name, "single", "composite" or
    "arcade", or a table file). ``seed``: an int in [0, 2**64 - 1], or None for a random one
    (see ``env.base_seed``). ``actions``: "paper" (0 wait, 1 flip; the default) or "player"
    (``action_names("player")``: release, hold, tap, nudge; at a launch decision, action a
    plunges at strength a / (n - 1)). ``observation``: "paper" (the flat observation; the
    default) or "state" (the game's state vector). Options: ``render_mode`` ("rgb_array", the
    default, or None: render() draws nothing), ``render_width`` (0: the table's aspect),
    ``render_height`` (480), ``hud`` (True: the frame the window shows, with the HUD and key
    hints; False: the table alone, its playfield filling the frame, for pixel observations)."""
    return PinballEnv(table, seed, actions, observation, **options)


def _autoreset_name(mode):
    """"same-step", "next-step" or "disabled", from one of those, Gymnasium's AutoresetMode or
    its value ("SameStep", ...)."""
    value = getattr(mode, "value", mode)
    if isinstance(value, str):
        for name, member in _GYM_AUTORESET.items():
            if value in (name, member) or value == "".join(p.capitalize() for p in
                                                           name.split("-")):
                return name
    raise ValueError(f"unknown autoreset_mode {mode!r} (known: {', '.join(AUTORESET_MODES)}, "
                     "or gymnasium.vector.AutoresetMode)")


def _autoreset_tag(name):
    """What metadata["autoreset_mode"] holds: Gymnasium's enum when it is installed."""
    if _gym is not None:
        return getattr(_gym.vector.AutoresetMode, _GYM_AUTORESET[name])
    return name


def _with_masks(info, mask):
    """Gymnasium's vector info layout: every key k gets a bool array ``_k`` telling which envs
    have it (here: every env, or those `mask` marks)."""
    out = {}
    for k, v in info.items():
        out[k] = v
        out[f"_{k}"] = mask.copy()
    return out


class VectorEnv(_VectorBase):
    """n environments stepped in C++ in one call, spread over threads, the GIL released (a
    ``gymnasium.vector.VectorEnv`` when Gymnasium is installed).

    Env i has base seed ``derive_seed(seed, i)`` (or ``seed[i]`` for a sequence of n ints),
    so it plays exactly what ``make(table, seed=derive_seed(seed, i))`` plays.

    ``autoreset_mode`` (``metadata["autoreset_mode"]``): "same-step" (the default): when env
    i's ball ends, ``step`` returns the ended transition's reward, terminated and truncated,
    and the first observation of env i's next ball; ``info["final_obs"][i]`` holds the ended
    ball's last observation and ``info["final_info"]`` its info, each with a mask of the envs
    that ended (``info["_final_obs"]``). "next-step": the step after the one that ended env i's
    ball starts its next ball (action ignored, reward 0). "disabled": ``reset(options=
    {"reset_mask": mask})`` starts the next balls of the envs in ``mask``.
    """

    metadata = {"autoreset_mode": _autoreset_tag("same-step"), "render_modes": []}

    def __init__(self, n, table="single", seed=None, num_threads=None, actions="paper",
                 observation="paper", autoreset_mode="same-step"):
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
        mode = _autoreset_name(autoreset_mode)
        self._env = _core.VectorEnv(int(n), table, seed, 0 if num_threads is None else
                                    int(num_threads), actions, observation, mode)
        self.metadata = {**type(self).metadata, "autoreset_mode": _autoreset_tag(mode)}
        self.render_mode = None
        self.closed = False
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
        # send()/recv(): the raw results sent and not yet received, in the order sent, and
        # which envs they are.
        self._sent = []
        self._pending = np.zeros(self.num_envs, dtype=np.bool_)

    autoreset_mode = _env_property(
        "autoreset",
        '"same-step", "next-step" or "disabled" (metadata["autoreset_mode"] as Gymnasium\'s enum'
        ' when it is installed).')

    def reset(self, *, seed=None, options=None):
        """Every env (or those of ``options["reset_mask"]``) starts its next ball: ``(obs[n, d],
        info)`` with arrays ``reward``, ``score``, ``ball_end`` (codes into BALL_ENDS),
        ``ball`` (j), ``seed`` (each ball's own seed, uint64), ``reset`` (which envs started a
        ball), each with Gymnasium's mask ``_key``; with the player's actions also ``launch``
        (bool: env i is at a launch decision). An int ``seed`` also seeds ``np_random``."""
        self._nothing_sent("reset()")
        opts = _options_dict(options, VECTOR_RESET_OPTIONS, "reset()")
        mask = opts.get("reset_mask")
        if mask is not None:
            mask = np.asarray(mask)
            if mask.dtype != np.bool_ or mask.shape != (self.num_envs,):
                raise ValueError(f"options['reset_mask'] must be a bool array of shape "
                                 f"({self.num_envs},), got {mask.dtype} {mask.shape}")
            if not mask.any():
                raise ValueError("options['reset_mask'] resets no env (all False)")
        obs, info = self._env.reset(seed, mask)
        if seed is None or isinstance(seed, (int, np.integer)):
            super().reset(seed=_gym_seed(seed))
        was_reset = info.pop("_reset")
        info["reset"] = was_reset
        return obs, _with_masks(info, was_reset)

    def step(self, actions):
        """``(obs, reward, terminated, truncated, info)``, stacked; info arrays: ``ticks``,
        ``score``, ``ball_end`` (of each env's transition: for an env whose ball ended, the
        ended one's), ``reset_reward``, ``ball``, ``reset`` (env i started a new ball in this
        step) and ``launch`` with the player's actions (``obs[i]`` is at a launch decision),
        each with its mask ``_key``; with autoreset "same-step" also ``final_obs`` (n, d) and
        ``final_info`` (``ticks``, ``score``, ``ball_end`` of the ended transitions), masked
        by ``_final_obs`` and ``_final_info``: the envs whose ball ended."""
        self._nothing_sent("step()")
        return self._step_result(*self._env.step(actions))

    @staticmethod
    def _step_result(obs, reward, terminated, truncated, info):
        """step()'s results as the user gets them, from the C++ side's (and send()/recv()'s,
        with their ``env_id``): Gymnasium's masks, final_obs and final_info."""
        was_reset = info.pop("_reset")
        info["reset"] = was_reset
        every = np.ones(len(reward), dtype=np.bool_)
        final_obs = info.pop("final_obs", None)
        out = _with_masks(info, every)
        if final_obs is not None:
            ended = terminated | truncated
            out["final_obs"], out["_final_obs"] = final_obs, ended.copy()
            final = {k: np.copy(info[k]) for k in ("ticks", "score", "ball_end")}
            out["final_info"] = _with_masks(final, ended)
            out["_final_info"] = ended.copy()
        return obs, reward, terminated, truncated, out

    # --- EnvPool's asynchronous API -------------------------------------------------------

    def _nothing_sent(self, what):
        if self._sent:
            envs = np.flatnonzero(self._pending)
            raise RuntimeError(f"{what} while the results of send() for env(s) "
                               f"{', '.join(map(str, envs[:8]))}{' ...' if len(envs) > 8 else ''} "
                               "wait: recv() them first")

    def async_reset(self, *, seed=None):
        """EnvPool's ``async_reset``: every env starts its next ball (as ``reset(seed=seed)``);
        the next ``recv()`` returns their first observations, as results of a step (reward 0,
        not terminated, ``info["reset"]`` True, ``info["reset_reward"]`` what scored before
        the first decision), so that a loop of ``recv()`` and ``send()`` can start."""
        obs, info = self.reset(seed=seed)
        n = self.num_envs
        raw = {
            "ticks": np.zeros(n, dtype=np.int64),
            "ball_end": info["ball_end"],
            "score": info["score"],
            "reset_reward": info["reward"],
            "ball": info["ball"],
        }
        if "launch" in info:
            raw["launch"] = info["launch"]
        raw["_reset"] = np.ones(n, dtype=np.bool_)
        if self.autoreset_mode == "same-step":
            raw["final_obs"] = np.copy(obs)
        raw["env_id"] = np.arange(n, dtype=np.int64)
        self._sent.append((obs, np.zeros(n), np.zeros(n, dtype=np.bool_),
                           np.zeros(n, dtype=np.bool_), raw))
        self._pending[:] = True

    def send(self, actions, env_ids=None):
        """EnvPool's ``send``: steps the envs ``env_ids`` (every env when None; distinct
        indices) with ``actions`` (one per env id, in that order). Their results wait for
        ``recv()``; an env sent and not yet received cannot be sent again. (The envs are stepped
        in C++ during this call, over the threads, as step() does: the API is EnvPool's, the
        execution synchronous.)"""
        ids = np.arange(self.num_envs) if env_ids is None else np.asarray(env_ids)
        if (ids.ndim == 1 and ids.size and ids.dtype.kind in "iu" and ids.min() >= 0
                and ids.max() < self.num_envs):
            again = ids[self._pending[ids]]
            if again.size:
                raise RuntimeError(f"env {again[0]} was sent and its result not received: "
                                   "recv() it before sending it again")
        raw = self._env.step_envs(actions, ids)  # checks ids and actions
        self._sent.append(raw)
        self._pending[raw[4]["env_id"]] = True

    def recv(self):
        """EnvPool's ``recv``: ``(obs, reward, terminated, truncated, info)`` of every env sent
        (``send()``, ``async_reset()``) since the last recv(), in the order sent, row k being
        env ``info["env_id"][k]``'s; info has step()'s keys (and masks, final_obs and final_info
        with autoreset "same-step"), each of that length."""
        if not self._sent:
            raise RuntimeError("recv() with nothing sent: call send() (or async_reset()) first")
        sent, self._sent = self._sent, []
        self._pending[:] = False
        if len(sent) == 1:
            return self._step_result(*sent[0])
        obs, reward, terminated, truncated = (np.concatenate([r[k] for r in sent])
                                              for k in range(4))
        info = {key: np.concatenate([r[4][key] for r in sent]) for key in sent[0][4]}
        return self._step_result(obs, reward, terminated, truncated, info)

    def render(self):
        """None: a VectorEnv draws nothing (render_mode None); make single envs to render."""
        return None

    def close(self, **kwargs):
        self.closed = True

    num_threads = _env_property("num_threads")

    seeds = _env_property("seeds", 'The base seed of each env.')

    table = _env_property("table_name")

    action_set = _env_property("action_set")

    observation_layout = _env_property("observation_layout")

    def __repr__(self):
        return (f"<pinball.VectorEnv n={self.num_envs} table={self.table!r} "
                f"threads={self.num_threads} autoreset={self.autoreset_mode!r}>")

    __str__ = __repr__


def make_vec(table="single", num_envs=1, seed=None, actions="paper", observation="paper",
             num_threads=None, autoreset_mode="same-step", render_mode=None):
    """``VectorEnv(num_envs, table, ...)``: the vector entry point of the registered ids, so
    ``gymnasium.make_vec(id, num_envs=n, **kwargs)`` gives pinball's own VectorEnv."""
    if render_mode is not None:
        raise ValueError(f"a VectorEnv draws nothing (render_mode None), got {render_mode!r}: "
                         "make single envs with render_mode='rgb_array' to render")
    return VectorEnv(num_envs, table, seed, num_threads, actions, observation, autoreset_mode)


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


def shipped_tables():
    """The names of the shipped tables (the *.toml files of the tables folder the module finds,
    as the ``pinball`` binary does), in order; [] when there is none."""
    try:
        return list(_core.shipped_tables())
    except UserError:
        return []


def _env_id_name(table):
    """"arcade" -> "Arcade", "my-table_2" -> "MyTable2"."""
    return "".join(p[:1].upper() + p[1:] for p in _re.split(r"[^0-9A-Za-z]+", table) if p)


def _env_ids():
    """Gymnasium ids: one per shipped table, and one with the player's action set for each."""
    ids = {}
    for table in shipped_tables():
        name = _env_id_name(table)
        if not name:
            continue
        ids[f"pinball/{name}-v0"] = {"table": table}
        ids[f"pinball/{name}-player-v0"] = {"table": table, "actions": "player"}
    return ids


#: The ids ``gymnasium.make`` knows once pinball is imported (with Gymnasium installed), with
#: the keywords each gives ``make``: ``pinball/Single-v0``, ``pinball/Composite-v0``,
#: ``pinball/Arcade-v0`` (the paper's two actions) and ``pinball/Single-player-v0``, ...,
#: ``pinball/Arcade-player-v0`` (the player's action set), one pair per shipped table.
ENV_IDS = _env_ids()


def _register_with_gymnasium():
    """Registers ENV_IDS through Gymnasium's entry points: ``pinball:PinballEnv`` for
    ``gymnasium.make`` (its metadata gives the render modes and fps) and ``pinball:make_vec``
    for ``gymnasium.make_vec`` (pinball's VectorEnv, stepped in C++)."""
    if _gym is None:
        return
    for env_id, kwargs in ENV_IDS.items():
        if env_id not in _gym.registry:
            _gym.register(id=env_id, entry_point="pinball:PinballEnv",
                          vector_entry_point="pinball:make_vec", kwargs=dict(kwargs))


_register_with_gymnasium()
