"""Joint position, velocity and acceleration limits of decoded trajectories: the projection
that makes a decoded reference feasible, and the violation count.
"""

from __future__ import annotations

import numpy as np

from kinocatch.manifold.model import Limits


# --------------------------------------------------------------------------------------------
# held-out evaluation
# --------------------------------------------------------------------------------------------
def _accel_bounds(times: np.ndarray, qdd_max: float, dtype) -> np.ndarray:
    """Largest velocity increment per sample interval, (H-1, B) in ``dtype``."""
    amax = np.subtract(times[:, 1:], times[:, :-1]).T  # cheaper than np.diff
    amax *= qdd_max
    return amax.astype(dtype, copy=False)


def project_limits(
    q: np.ndarray, qd: np.ndarray, times: np.ndarray, lim: Limits
) -> tuple[np.ndarray, np.ndarray]:
    """Project decoded trajectories onto the limits, in place; returns ``(q, qd)``.

    Positions are clipped into the joint range; velocity increments between samples are clipped
    to ``qdd_max * dt`` and re-accumulated from the first sample, then velocities clipped to
    ``+-qd_max`` (clipping is 1-Lipschitz, so the acceleration bound survives it).  ``q``, ``qd``
    (B, H, 7), ``times`` (B, H).  Vectorized: a few passes over the arrays, no loop over time.

    The bounds are cast to the arrays' dtype first.  That gives exactly what clipping against
    the float64 bounds and rounding would (rounding to nearest is monotonic), without numpy's
    mixed-dtype loop.  Batches of 16 or more are copied to the time-major layout of
    :func:`project_limits_time_major` and back: numpy's inner loops there run over the batch,
    not over 7 joints.  Both paths do the same arithmetic in the same order (tested bit for bit).
    """
    if q.shape[0] >= 16:
        qt = np.ascontiguousarray(q.transpose(1, 2, 0))
        vt = np.ascontiguousarray(qd.transpose(1, 2, 0))
        project_limits_time_major(qt, vt, times, lim)
        q[...] = qt.transpose(2, 0, 1)
        qd[...] = vt.transpose(2, 0, 1)
        return q, qd
    lo, hi = lim.q_lo.astype(q.dtype), lim.q_hi.astype(q.dtype)
    np.minimum(q, hi, out=q)
    np.maximum(q, lo, out=q)
    qd_t = qd.transpose(1, 0, 2)  # time-major view: one (B, 7) slab per sample
    dv = np.subtract(qd_t[1:], qd_t[:-1])  # (H-1, B, 7), C-contiguous
    amax = _accel_bounds(times, lim.qdd_max, qd.dtype)[..., None]
    np.minimum(dv, amax, out=dv)
    np.negative(amax, out=amax)
    np.maximum(dv, amax, out=dv)
    np.add.accumulate(dv, axis=0, out=dv)  # np.cumsum without its Python wrapper
    np.add(dv, qd_t[:1], out=qd_t[1:])
    np.minimum(qd, lim.qd_max, out=qd)
    np.maximum(qd, -lim.qd_max, out=qd)
    return q, qd


def project_limits_time_major(
    qt: np.ndarray, qdt: np.ndarray, times: np.ndarray, lim: Limits
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`project_limits` for C-contiguous time-major arrays ``qt``, ``qdt`` (H, 7, B).

    The batch is the innermost axis, so every pass is SIMD over the batch; the running sum of
    the velocity increments goes slab by slab over time (``np.cumsum`` along a leading axis is
    a scalar loop).  ``times`` (B, H).  In place; returns ``(qt, qdt)``.
    """
    H = qt.shape[0]
    hi = lim.q_hi.astype(qt.dtype)[:, None]
    lo = lim.q_lo.astype(qt.dtype)[:, None]
    np.minimum(qt, hi, out=qt)
    np.maximum(qt, lo, out=qt)
    dv = np.subtract(qdt[1:], qdt[:-1])  # (H-1, 7, B)
    amax = _accel_bounds(times, lim.qdd_max, qdt.dtype)[:, None, :]  # (H-1, 1, B)
    np.minimum(dv, amax, out=dv)
    np.negative(amax, out=amax)
    np.maximum(dv, amax, out=dv)
    for k in range(1, H - 1):
        dv[k] += dv[k - 1]
    np.add(dv, qdt[0], out=qdt[1:])
    np.minimum(qdt, lim.qd_max, out=qdt)
    np.maximum(qdt, -lim.qd_max, out=qdt)
    return qt, qdt


def limit_violations(
    q: np.ndarray, qd: np.ndarray, times: np.ndarray, lim: Limits, tol: float = 1e-3
) -> dict[str, np.ndarray]:
    """Per-trajectory flags (B,) of position, velocity and acceleration limit violations.

    ``q``, ``qd`` (B, H, 7) raw units, ``times`` (B, H).  ``tol`` is a relative tolerance.
    """
    dt = np.diff(times, axis=1)[..., None]
    acc = np.diff(qd, axis=1) / dt
    pos = np.any((q < lim.q_lo - tol) | (q > lim.q_hi + tol), axis=(1, 2))
    vel = np.any(np.abs(qd) > lim.qd_max * (1 + tol), axis=(1, 2))
    accv = np.any(np.abs(acc) > lim.qdd_max * (1 + tol), axis=(1, 2))
    return {"position": pos, "velocity": vel, "acceleration": accv, "any": pos | vel | accv}
