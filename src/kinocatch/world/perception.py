"""What the policy and the planners perceive: noisy, delayed object and joint readings
(:class:`kinocatch.world.randomization.ObservationRandomizer`), an optional launch-state error
(the sensitivity analysis), and the 50 observation features of the catching env.
"""

from __future__ import annotations

import numpy as np

from kinocatch.world.randomization import ObservationRandomizer
from kinocatch.world.reward import vector_norm
from kinocatch.world.throws import ClosestApproach

OBS_DIM = 50


class Perception:
    """The env's perception: randomized readings, launch-state error and features."""

    def __init__(self, randomizer: ObservationRandomizer, approach: ClosestApproach):
        self.randomizer = randomizer
        self.approach = approach
        self.bias: np.ndarray | None = None  # None: no launch-state error (all zeros)
        self.bias_steps: int | None = None
        self.noise_bound: np.ndarray | None = None  # None: no extra noise on each reading
        self._noise_rng: np.random.Generator | None = None

    def set_bias(self, delta, steps: int | None = None) -> None:
        """Perceive the object as if it had been launched from ``x_o0 + delta``.

        The perceived state is shifted by the ballistic propagation of ``delta`` (position
        ``delta_p + delta_v t``, velocity ``delta_v``).  ``steps=None``: every estimate carries
        it; ``steps=k``: only the first ``k`` + 1 estimates of each episode do.
        """
        d = np.array(delta, dtype=float).reshape(-1)  # a copy: the caller's array may change
        if d.shape != (6,) or not np.all(np.isfinite(d)):
            raise ValueError(f"estimate bias must be 6 finite numbers, got {delta!r}")
        if steps is not None and (int(steps) != steps or steps < 0):
            raise ValueError(f"estimate bias steps must be an integer >= 0 or None, got {steps!r}")
        self.bias = d if d.any() else None
        self.bias_steps = None if steps is None else int(steps)

    def set_reading_noise(self, bound, seed) -> None:
        """Add bounded uniform noise, drawn afresh on every object reading, ``U(-bound, bound)``
        per component (6 bounds; zeros remove it), from a generator seeded by ``seed``."""
        b = np.array(bound, dtype=float).reshape(-1)
        if b.shape != (6,) or not np.all(np.isfinite(b)) or np.any(b < 0):
            raise ValueError(f"reading noise bounds must be 6 finite numbers >= 0, got {bound!r}")
        self.noise_bound = b if b.any() else None
        self._noise_rng = np.random.default_rng(seed) if b.any() else None

    def read(self, proprio: np.ndarray, obj: np.ndarray, t: float, step: int):
        """Perceived (proprioception, object state) at time ``t`` after ``step`` control steps."""
        proprio, est = self.randomizer.observe(proprio, obj)
        if self.bias is not None and (self.bias_steps is None or step <= self.bias_steps):
            d = self.bias
            est = est + np.concatenate([d[:3] + d[3:] * t, d[3:]])
        if self.noise_bound is not None:
            est = est + self._noise_rng.uniform(-1.0, 1.0, 6) * self.noise_bound
        return proprio, est

    def features(
        self,
        proprio,
        obj_est,
        palm,
        normal,
        palm_vel,
        progress: float,
        touching: float,
        q_err,
        out: np.ndarray | None = None,
    ) -> np.ndarray:
        """The observation vector (OBS_DIM,): object estimate, robot state, relative geometry.

        Relative geometry: object minus palm position and velocity, the palm normal's alignment
        with the incoming velocity, the ballistic closest-approach point (relative to the palm)
        and time to go; then episode progress, a touching flag and the joint-target error.
        ``out``: a float64 work array of OBS_DIM entries to assemble it in (the returned
        float32 vector is always a new array).
        """
        v = obj_est[3:]
        align = float(np.dot(normal, -v) / (vector_norm(v) + 1e-9))
        pred, ttg = self.approach(obj_est, palm)
        x = np.empty(OBS_DIM) if out is None else out
        n = 6 + proprio.size
        x[:6] = obj_est
        x[6:n] = proprio
        np.subtract(obj_est[:3], palm, out=x[n : n + 3])
        np.subtract(v, palm_vel, out=x[n + 3 : n + 6])
        x[n + 6] = align
        np.subtract(pred, palm, out=x[n + 7 : n + 10])
        x[n + 10], x[n + 11], x[n + 12] = ttg, progress, touching
        x[n + 13 :] = q_err
        return x.astype(np.float32)
