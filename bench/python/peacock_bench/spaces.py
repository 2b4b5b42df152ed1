"""Action and observation spaces in plain numpy terms, shaped like gymnasium.spaces.Box
(shape, dtype, low, high, sample(), contains()), without depending on Gymnasium."""

import numpy as np


class Box:
    """A box in R^n: every element in [low, high]."""

    def __init__(self, low, high, shape, dtype=np.float64):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """As gymnasium's Box: uniform where bounded, standard normal where unbounded, and
        an exponential beyond the one bound where only one is finite."""
        lo_finite, hi_finite = np.isfinite(self.low), np.isfinite(self.high)
        normal = self._rng.standard_normal(self.shape)
        exponential = self._rng.exponential(size=self.shape)
        uniform = self._rng.uniform(np.where(lo_finite, self.low, 0.0),
                                    np.where(hi_finite, self.high, 1.0))
        x = np.select([lo_finite & hi_finite, lo_finite, hi_finite],
                      [uniform, np.where(lo_finite, self.low, 0.0) + exponential,
                       np.where(hi_finite, self.high, 0.0) - exponential], normal)
        return x.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
