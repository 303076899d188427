# SPDX-License-Identifier: MIT
"""gymnasium's ``Box`` and ``Dict`` spaces, or small stand-ins with the same fields.

With gymnasium importable, ``box`` and ``dict_space`` return real ``gymnasium.spaces``
objects, so RL libraries can wrap ``dgap.Env``. Without it (Debian does not package
gymnasium) they return ``Box``/``Dict`` below: the fields (``shape``, ``dtype``, ``low``,
``high``, ``spaces``, ``np_random``), ``sample()``, ``contains()`` and ``seed()`` behave as
gymnasium's do for these two kinds.
"""

import numpy as np

try:
    import gymnasium.spaces as _gym_spaces
except ImportError:
    _gym_spaces = None


def _generator(seed):
    return np.random.Generator(np.random.PCG64(seed))


class _Space:
    """What Box and Dict share: a lazily seeded generator, ``in`` as ``contains``."""

    _np_random = None

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        self._np_random = _generator(seed)
        return [seed]

    def contains(self, x):
        raise NotImplementedError

    def __contains__(self, x):
        return self.contains(x)


class Box(_Space):
    """A box in R^shape: every element within [low, high] (either may be ±inf)."""

    def __init__(self, low, high, shape=None, dtype=np.float64):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        self.shape = tuple(int(n) for n in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()

    def sample(self):
        """Uniform where bounded on both sides, exponential from a single bound, normal where
        unbounded, as gymnasium's Box samples."""
        rng = self.np_random
        low, high = self.low, self.high
        bounded_low, bounded_high = np.isfinite(low), np.isfinite(high)
        out = rng.normal(size=self.shape)
        both = bounded_low & bounded_high
        out[both] = rng.uniform(low[both], high[both])
        only_low = bounded_low & ~bounded_high
        out[only_low] = low[only_low] + rng.exponential(size=only_low.sum())
        only_high = ~bounded_low & bounded_high
        out[only_high] = high[only_high] - rng.exponential(size=only_high.sum())
        return out.astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Dict(_Space):
    """A dict of named sub-spaces; a sample is a dict of their samples."""

    def __init__(self, spaces):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None

    def seed(self, seed=None):
        super().seed(seed)
        seeds = self._np_random.integers(2**32, size=len(self.spaces))
        for space, s in zip(self.spaces.values(), seeds):
            space.seed(int(s))
        return [seed]

    def sample(self):
        return {name: space.sample() for name, space in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(space.contains(x[name]) for name, space in self.spaces.items()))

    def __getitem__(self, name):
        return self.spaces[name]

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {v}" for k, v in self.spaces.items()) + ")"


def box(low, high, shape=None):
    """A float64 box: gymnasium's when importable, else ours."""
    if _gym_spaces is not None:
        return _gym_spaces.Box(low=low, high=high, shape=shape, dtype=np.float64)
    return Box(low, high, shape)


def dict_space(spaces):
    """A Dict space: gymnasium's when importable, else ours."""
    if _gym_spaces is not None:
        return _gym_spaces.Dict(spaces)
    return Dict(spaces)
