# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Observation and action spaces.

Gymnasium is not in Debian 12, so by default these are small duck-typed stand-ins with the
attributes and methods of ``gymnasium.spaces`` that agents use (``shape``, ``dtype``,
``low``/``high``, ``n``, ``nvec``, ``sample()``, ``contains()``, ``seed()``). When
``gymnasium`` can be imported, the real ``gymnasium.spaces`` classes are used instead.
"""

import numpy as np

try:  # pragma: no cover - depends on what is installed
    import gymnasium as _gym
except ImportError:  # the usual case on Debian 12
    _gym = None


class _Seeded:
    """What the spaces share: the generator sample() draws from, and seed() to restart it."""

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]


class Box(_Seeded):
    """A box in R^n: every component between ``low`` and ``high`` (inclusive)."""

    def __init__(self, low, high, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        self.low = np.asarray(low, dtype=self.dtype)
        self.high = np.asarray(high, dtype=self.dtype)
        if self.low.shape != self.high.shape:
            raise ValueError("low and high must have the same shape")
        self.shape = self.low.shape
        self.seed(seed)

    def sample(self):
        """Uniform where bounded, normal where a side is infinite (as Gymnasium)."""
        low, high = self.low, self.high
        out = np.empty(self.shape, dtype=self.dtype)
        both = np.isfinite(low) & np.isfinite(high)
        out[both] = self._rng.uniform(low[both], high[both])
        neither = ~np.isfinite(low) & ~np.isfinite(high)
        out[neither] = self._rng.normal(size=int(neither.sum()))
        lo_only = np.isfinite(low) & ~np.isfinite(high)
        out[lo_only] = low[lo_only] + self._rng.exponential(size=int(lo_only.sum()))
        hi_only = ~np.isfinite(low) & np.isfinite(high)
        out[hi_only] = high[hi_only] - self._rng.exponential(size=int(hi_only.sum()))
        return out

    def contains(self, x):
        x = np.asarray(x)
        return bool(
            x.shape == self.shape
            and np.can_cast(x.dtype, self.dtype)
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Discrete(_Seeded):
    """The integers ``start`` .. ``start + n - 1``."""

    def __init__(self, n, start=0, seed=None):
        self.n = int(n)
        self.start = int(start)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self.seed(seed)

    def sample(self):
        return np.int64(self.start + self._rng.integers(self.n))

    def contains(self, x):
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, (int, np.integer)) or (isinstance(x, np.ndarray) and x.shape == ()
                                                and np.issubdtype(x.dtype, np.integer)):
            return self.start <= int(x) < self.start + self.n
        return False

    __contains__ = contains

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"


class MultiDiscrete(_Seeded):
    """A vector of integers, component i in ``0 .. nvec[i] - 1``."""

    def __init__(self, nvec, seed=None):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        self.shape = self.nvec.shape
        self.dtype = np.dtype(np.int64)
        self.seed(seed)

    def sample(self):
        return self._rng.integers(self.nvec).astype(np.int64)

    def contains(self, x):
        x = np.asarray(x)
        return bool(
            x.shape == self.shape
            and np.issubdtype(x.dtype, np.integer)
            and np.all(x >= 0)
            and np.all(x < self.nvec)
        )

    __contains__ = contains

    def __repr__(self):
        return f"MultiDiscrete({self.nvec})"


def box(low, high):
    """A float64 Box (gymnasium.spaces.Box when Gymnasium is installed)."""
    if _gym is not None:
        return _gym.spaces.Box(np.asarray(low), np.asarray(high), dtype=np.float64)
    return Box(low, high, dtype=np.float64)


def discrete(n):
    if _gym is not None:
        return _gym.spaces.Discrete(n)
    return Discrete(n)


def multi_discrete(nvec):
    if _gym is not None:
        return _gym.spaces.MultiDiscrete(nvec)
    return MultiDiscrete(nvec)
