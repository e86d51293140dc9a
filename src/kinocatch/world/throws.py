"""Throws: sampling initial object states and ballistic prediction.

A throw is sampled as a launch point, a target interception point in the catch zone and a
flight time T; the launch velocity then follows in closed form,
``v0 = (p_target - p0 - g T^2 / 2) / T``, so the drag-free object passes through the target
exactly at time T.  All positions are in the robot base (= world) frame.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from kinocatch.params import ThrowParams


@dataclass(frozen=True)
class Throw:
    """One sampled throw: the initial object state plus how it was generated."""

    p0: np.ndarray  # launch position (3,)
    v0: np.ndarray  # launch velocity (3,)
    target: np.ndarray  # intended interception point (3,)
    flight_time: float  # time to reach ``target`` (s)
    spin: np.ndarray  # initial angular velocity (3,)

    @property
    def x0(self) -> np.ndarray:
        """Initial object state ``[p, v]`` (6,)."""
        return np.concatenate([self.p0, self.v0])

    @property
    def speed(self) -> float:
        return float(np.linalg.norm(self.v0))

    @classmethod
    def from_state(cls, x0) -> Throw:
        """A throw given only by its initial state ``[p, v]`` (no target, flight time, spin)."""
        x = np.asarray(x0, dtype=float)
        if x.shape != (6,) or not np.all(np.isfinite(x)):
            raise ValueError(f"options['x0'] must be 6 finite numbers, got {x0!r}")
        return cls(
            p0=x[:3], v0=x[3:], target=np.full(3, np.nan), flight_time=np.nan, spin=np.zeros(3)
        )


def launch_velocity(p0: np.ndarray, target: np.ndarray, T: float, g: np.ndarray) -> np.ndarray:
    """Velocity that carries a point from ``p0`` to ``target`` in time ``T`` under gravity ``g``."""
    if not T > 0:
        raise ValueError(f"flight time must be positive, got {T}")
    return (np.asarray(target) - np.asarray(p0) - 0.5 * np.asarray(g) * T**2) / T


def in_box(p: np.ndarray, box) -> bool:
    return all(lo <= v <= hi for v, (lo, hi) in zip(p, (box.x, box.y, box.z), strict=True))


def sample_throw(rng: np.random.Generator, cfg: ThrowParams, g: np.ndarray) -> Throw:
    """Sample one throw (see module docstring)."""
    box = lambda b: np.array([rng.uniform(*b.x), rng.uniform(*b.y), rng.uniform(*b.z)])  # noqa: E731
    p0 = box(cfg.launch)
    target = box(cfg.target)
    T = float(rng.uniform(*cfg.flight_time_s))
    v0 = launch_velocity(p0, target, T, g)
    spin = (
        rng.uniform(-cfg.spin_rad_s, cfg.spin_rad_s, size=3) if cfg.spin_rad_s > 0 else np.zeros(3)
    )
    return Throw(p0=p0, v0=v0, target=target, flight_time=T, spin=spin)


def sample_throws(n: int, seed: int, cfg: ThrowParams, g) -> list[Throw]:
    """``n`` throws from one seeded generator (the same seed gives the same throws)."""
    rng = np.random.default_rng(seed)
    g = np.asarray(g, dtype=float)
    return [sample_throw(rng, cfg, g) for _ in range(n)]


def validate_throw(throw: Throw, cfg: ThrowParams, g, tol: float = 0.02) -> None:
    """Raise ``ValueError`` if a (user-given) throw never enters the catch zone.

    The check is on the drag-free ballistic path over the flight-time window extended by 50 %.
    """
    x0 = np.asarray(throw.x0, dtype=float)
    if x0.shape != (6,) or not np.all(np.isfinite(x0)):
        raise ValueError(f"initial object state must be 6 finite numbers, got {x0!r}")
    t = np.linspace(0.0, 1.5 * cfg.flight_time_s[1], 400)
    p = ballistic_positions(x0, t, g)
    tb = cfg.target
    inside = (
        (p[:, 0] >= tb.x[0] - tol)
        & (p[:, 0] <= tb.x[1] + tol)
        & (p[:, 1] >= tb.y[0] - tol)
        & (p[:, 1] <= tb.y[1] + tol)
        & (p[:, 2] >= tb.z[0] - tol)
        & (p[:, 2] <= tb.z[1] + tol)
    )
    if not inside.any():
        raise ValueError(
            "throw never passes through the catch zone "
            f"x{tb.x} y{tb.y} z{tb.z} (initial state {np.round(x0, 3).tolist()})"
        )


def ballistic_positions(x0: np.ndarray, t: np.ndarray, g) -> np.ndarray:
    """Positions (len(t), 3) of a drag-free point with state ``x0`` after times ``t``."""
    x0 = np.asarray(x0, dtype=float)
    t = np.asarray(t, dtype=float)[:, None]
    return x0[:3] + x0[3:] * t + 0.5 * np.asarray(g) * t**2


def ballistic_state(x0: np.ndarray, t: float, g) -> np.ndarray:
    """State ``[p, v]`` of a drag-free point after time ``t``: ``p + v t + (g / 2) t^2``,
    ``v + g t`` (entry by entry in floats for a number ``t``: the same operations as numpy's
    on the 3-vectors, so the same bits, at a fraction of the calls)."""
    if not isinstance(t, (float, int, np.floating, np.integer)):
        x0, g = np.asarray(x0, dtype=float), np.asarray(g, dtype=float)
        return np.concatenate([x0[:3] + x0[3:] * t + 0.5 * g * t * t, x0[3:] + g * t])
    px, py, pz, vx, vy, vz = np.asarray(x0, dtype=float).reshape(6).tolist()
    gx, gy, gz = np.asarray(g, dtype=float).reshape(3).tolist()
    t = float(t)
    return np.array(
        [
            px + vx * t + 0.5 * gx * t * t,
            py + vy * t + 0.5 * gy * t * t,
            pz + vz * t + 0.5 * gz * t * t,
            vx + gx * t,
            vy + gy * t,
            vz + gz * t,
        ]
    )


def ballistic_states(x0: np.ndarray, t: np.ndarray, g) -> tuple[np.ndarray, np.ndarray]:
    """Positions and velocities (len(t), 3) of a drag-free point with state ``x0`` at times ``t``.

    Row for row the arithmetic of :func:`ballistic_state`, so the same bits.
    """
    x0 = np.asarray(x0, dtype=float)
    g = np.asarray(g, dtype=float)
    t = np.asarray(t, dtype=float).reshape(-1, 1)
    return x0[:3] + x0[3:] * t + 0.5 * g * t * t, x0[3:] + g * t


def closest_approach(
    x: np.ndarray, point: np.ndarray, g, horizon: float = 1.2, n: int = 61
) -> tuple[np.ndarray, float]:
    """Predicted object position closest to ``point`` and the time to go until then.

    Uses the ballistic prediction from the current state ``x`` on a grid over ``[0, horizon]``.
    One-off calls; a caller that asks every step keeps a :class:`ClosestApproach`.
    """
    x, point = np.asarray(x, dtype=float), np.asarray(point, dtype=float)
    if x.shape != (6,) or point.shape != (3,):
        raise ValueError(f"need a state (6,) and a point (3,), got {x.shape} and {point.shape}")
    return ClosestApproach(g, horizon, n)(x, point)


class ClosestApproach:
    """Closest approach of the ballistic path to a point, for a fixed gravity and time grid.

    The grid terms are precomputed and the work arrays reused: the env asks twice per control
    step, where a function's temporaries were a visible cost.
    """

    def __init__(self, g, horizon: float = 1.2, n: int = 61):
        t, half_t2 = _grid(horizon, n)
        self._t, self._tt = t, t[:, 0]
        self._g_term = np.asarray(g, dtype=float) * half_t2
        self._p = np.empty((n, 3))
        self._d = np.empty((n, 3))

    def __call__(self, x: np.ndarray, point: np.ndarray) -> tuple[np.ndarray, float]:
        p = np.multiply(x[3:], self._t, out=self._p)
        p += x[:3]
        p += self._g_term
        d = np.subtract(p, point, out=self._d)
        d *= d
        k = int(np.add.reduce(d, axis=1).argmin())
        return p[k].copy(), float(self._tt[k])


@lru_cache(maxsize=8)
def _grid(horizon: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, horizon, n)[:, None]
    t.flags.writeable = False
    half_t2 = 0.5 * t**2
    half_t2.flags.writeable = False
    return t, half_t2


def _solve_launch(n: float, st: float, stt: float, syp, styp, syv, ps: float, vs: float):
    """Launch position and velocity (two lists of 3) from the weighted normal equations of the
    ballistic fit, a 2 x 2 system per axis.

    Per axis the unknowns are ``p0, v0``; a position reading at ``t`` gives the row
    ``(1, t) / ps`` with right-hand side ``yp / ps``, ``yp = p - g t^2 / 2``, a velocity
    reading the row ``(0, 1) / vs`` with ``yv / vs``, ``yv = v - g t``.  ``n, st, stt`` are the
    count and the sums of ``t`` and ``t^2``; ``syp, styp, syv`` (3 each) the sums of ``yp``,
    ``t yp`` and ``yv``.
    """
    wp, wv = 1.0 / ps**2, 1.0 / vs**2
    a, b, d = n * wp, st * wp, stt * wp + n * wv
    det = a * d - b * b
    p0, v0 = [], []
    for i in range(3):
        r0 = float(syp[i]) * wp
        r1 = float(styp[i]) * wp + float(syv[i]) * wv
        p0.append((d * r0 - b * r1) / det)
        v0.append((a * r1 - b * r0) / det)
    return p0, v0


class LaunchFit:
    """The least-squares launch-state fit of :func:`fit_launch_state`, kept as running sums.

    :meth:`add` takes one reading, :meth:`estimate` returns the fit of all readings so far, in
    constant time per reading (a controller fits at every control step; plain floats, as numpy's
    per-call cost dominates on 3-vectors).
    """

    def __init__(
        self,
        g,
        pos_sigma: float = 0.015,
        vel_sigma: float = 0.1,
        forgetting: float = 1.0,
        reset_sigma: float | None = None,
        reset_count: int = 3,
    ):
        if not 0.0 < forgetting <= 1.0:
            raise ValueError(f"LaunchFit: forgetting must be in (0, 1], got {forgetting}")
        if reset_sigma is not None and (reset_sigma <= 0 or reset_count < 1):
            raise ValueError("LaunchFit: reset_sigma must be > 0 and reset_count >= 1")
        # the disagreement test: a reading farther than reset_sigma noise levels from the fit's
        # prediction is a strike; reset_count strikes in a row restart the fit from them
        self.reset_sigma, self.reset_count = reset_sigma, int(reset_count)
        self._recent: deque[tuple[float, list[float]]] = deque(maxlen=self.reset_count)
        self._strikes = 0
        self.resets = 0
        self.g = [float(v) for v in np.asarray(g, dtype=float).reshape(3)]
        self.ps, self.vs = pos_sigma, vel_sigma
        self.forgetting = float(forgetting)
        self.n = 0  # readings so far
        self._w = 0.0  # their summed weight (n when nothing is forgotten)
        self._st = self._stt = 0.0
        self._syp, self._styp, self._syv = [0.0] * 3, [0.0] * 3, [0.0] * 3
        self.last = np.full(6, np.nan)  # the latest reading

    def add(self, t: float, state: np.ndarray) -> None:
        """Add the reading ``state = [p, v]`` taken at time ``t``; raises on non-finite input."""
        t = float(t)
        x = np.array(state, dtype=float).reshape(6)
        xs = x.tolist()
        if not math.isfinite(t + math.fsum(xs)):
            raise ValueError("LaunchFit.add: non-finite observation")
        if self.reset_sigma is not None and self._disagrees(t, xs):
            self._restart()
        if self.forgetting != 1.0:  # older readings weigh forgetting^age: a wrong start fades
            self._forget(self.forgetting)
        self._accumulate(t, xs)
        self.n += 1
        self.last = x

    def _disagrees(self, t: float, xs: list[float]) -> bool:
        """Count a strike if the reading is far from the fit; True after ``reset_count`` in a
        row (the strikes are the readings kept in ``_recent``)."""
        if self.n >= self.reset_count:
            pred = ballistic_state(self.estimate(), t, self.g)
            z = max(
                max(abs(xs[i] - pred[i]) for i in range(3)) / self.ps,
                max(abs(xs[i] - pred[i]) for i in range(3, 6)) / self.vs,
            )
            self._strikes = self._strikes + 1 if z > self.reset_sigma else 0
        self._recent.append((t, xs))
        return self._strikes >= self.reset_count

    def _restart(self) -> None:
        """Forget every reading but the disagreeing ones (the current one is added after)."""
        kept = list(self._recent)[:-1]
        self._w = self._st = self._stt = 0.0
        self._syp, self._styp, self._syv = [0.0] * 3, [0.0] * 3, [0.0] * 3
        for t, xs in kept:
            self._accumulate(t, xs)
        self._strikes = 0
        self.resets += 1

    def _accumulate(self, t: float, xs: list[float]) -> None:
        self._w += 1.0
        self._st += t
        self._stt += t * t
        for i, gi in enumerate(self.g):
            yp = xs[i] - 0.5 * t * t * gi
            self._syp[i] += yp
            self._styp[i] += t * yp
            self._syv[i] += xs[3 + i] - t * gi

    def _forget(self, lam: float) -> None:
        self._w *= lam
        self._st *= lam
        self._stt *= lam
        self._syp = [v * lam for v in self._syp]
        self._styp = [v * lam for v in self._styp]
        self._syv = [v * lam for v in self._syv]

    def estimate(self) -> np.ndarray:
        """The launch state ``[p0, v0]`` fitted to every reading so far (with forgetting < 1,
        each weighted by forgetting^age; after a restart, those since)."""
        if self.n == 0 or self._w == 0.0:
            raise ValueError("LaunchFit.estimate: no readings yet")
        p0, v0 = _solve_launch(
            self._w, self._st, self._stt, self._syp, self._styp, self._syv, self.ps, self.vs
        )
        return np.array(p0 + v0)


def fit_launch_state(
    times: np.ndarray,
    states: np.ndarray,
    g,
    pos_sigma: float = 0.015,
    vel_sigma: float = 0.1,
) -> np.ndarray:
    """Least-squares ballistic fit of the launch state ``[p0, v0]`` (at ``t = 0``).

    ``states`` (n, 6) are noisy observations ``[p, v]`` at ``times`` (n,); each row is weighted
    by the inverse of its noise level.  With one observation this is that observation carried
    back to ``t = 0``.  Raises ``ValueError`` on empty or non-finite input.
    """
    t = np.asarray(times, dtype=float).reshape(-1)
    x = np.asarray(states, dtype=float).reshape(-1, 6)
    if t.size == 0 or t.size != x.shape[0]:
        raise ValueError(f"need matching non-empty times and states, got {t.shape}, {x.shape}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise ValueError("fit_launch_state: non-finite observation")
    g = np.asarray(g, dtype=float)
    yp = x[:, :3] - 0.5 * t[:, None] ** 2 * g
    yv = x[:, 3:] - t[:, None] * g
    p0, v0 = _solve_launch(
        t.size,
        t.sum(),
        (t * t).sum(),
        yp.sum(0),
        (t[:, None] * yp).sum(0),
        yv.sum(0),
        pos_sigma,
        vel_sigma,
    )
    return np.array(p0 + v0)
