"""Three-stage impact-aware reward: r = R_s1 + R_s2 + R_s3 - R_pen.

Every term is a pure function of a few numbers; :func:`compute_reward` combines them with the
weights of ``params.reward.weights`` and returns the total and each weighted term, so learning
curves can show per-stage shares.

Stages: stage 1 (pre-catch) until the object enters the soft zone; stage 2 from then through
the post-contact drag buffer; stage 3 after the buffer.

The 3-vector terms take any three numbers (arrays, tuples, lists) and compute in Python float
arithmetic, a product and a sum at a time: the env calls them at every control step, where
numpy's per-call cost on 3 entries exceeded the arithmetic.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from kinocatch.params import RewardParams


def vector_norm(v: np.ndarray) -> float:
    """Euclidean norm of a 1-D vector: exactly ``np.linalg.norm(v)`` (sqrt of the dot), cheaper."""
    return math.sqrt(v.dot(v))


def norm3(v) -> float:
    """Euclidean norm of three numbers, ``sqrt(x x + y y + z z)`` summed left to right."""
    x, y, z = v
    return math.sqrt(x * x + y * y + z * z)


def dist3(a, b) -> float:
    """``norm3(a - b)``, the difference taken entry by entry."""
    ax, ay, az = a
    bx, by, bz = b
    dx, dy, dz = ax - bx, ay - by, az - bz
    return math.sqrt(dx * dx + dy * dy + dz * dz)


def dot3(a, b) -> float:
    """Dot product of two triples, summed left to right."""
    ax, ay, az = a
    bx, by, bz = b
    return ax * bx + ay * by + az * bz


def _unit(v) -> tuple[float, float, float]:
    n = norm3(v)
    x, y, z = v
    return (x / n, y / n, z / n) if n > 1e-9 else (0.0, 0.0, 0.0)


# ---- stage 1: pre-catch ---------------------------------------------------------------------
def r_dist(palm_to_intercept_m: float, scale_m: float) -> float:
    """Proximity of the palm to the predicted interception point, in (0, 1]."""
    return float(np.exp(-palm_to_intercept_m / scale_m))


def r_align(palm_normal, obj_vel) -> float:
    """Palm normal facing the incoming object: cos(normal, -v) clipped to [0, 1]."""
    vx, vy, vz = _unit(obj_vel)
    return float(max(0.0, dot3(_unit(palm_normal), (-vx, -vy, -vz))))


def r_progress(prev_dist_m: float, dist_m: float) -> float:
    """Decrease of the palm-to-interception distance during the step (m)."""
    return float(prev_dist_m - dist_m)


# ---- stage 2: soft contact and cushioning ---------------------------------------------------
def r_vel(palm_vel, obj_vel, scale_m_s: float) -> float:
    """Velocity matching between palm and object, in (0, 1]."""
    return float(np.exp(-dist3(obj_vel, palm_vel) / scale_m_s))


def r_drag(palm_vel, incoming_dir, incoming_speed: float) -> float:
    """Compliant following after contact: palm speed along the incoming direction, in [0, 1]."""
    if incoming_speed <= 1e-6:
        return 0.0
    return float(min(max(dot3(palm_vel, _unit(incoming_dir)) / incoming_speed, 0.0), 1.0))


def r_impact(peak_force_n: float, threshold_n: float, scale_n: float) -> float:
    """Peak-contact-force penalty (<= 0): -(F - threshold)_+ / scale."""
    return -max(0.0, peak_force_n - threshold_n) / scale_n


def r_contact_speed(rel_contact_speed_m_s: float, scale_m_s: float) -> float:
    """Impact speed penalty (<= 0), once at first contact: -(relative contact speed) / scale.

    The first impact peak is proportional to the object's speed relative to the palm when it
    arrives, so this is the term that rewards a palm moving with the object.
    """
    return -max(0.0, rel_contact_speed_m_s) / scale_m_s


def gentle_fraction(peak_force_n: float, soft_n: float, hard_n: float) -> float:
    """Softness of a catch: 1 at or below ``soft_n`` of peak force, 0 at or above ``hard_n``."""
    return float(min(1.0, max(0.0, (hard_n - peak_force_n) / (hard_n - soft_n))))


# ---- stage 3: post-catch --------------------------------------------------------------------
def r_grasp(tip_dists_m: np.ndarray, radius_m: float) -> float:
    """Fingertip enclosure: fraction of fingertips within ``radius_m`` of the object."""
    return float(np.mean(np.asarray(tip_dists_m) <= radius_m))


def r_stable(rel_speed_m_s: float, scale_m_s: float) -> float:
    """Low residual object-hand motion, in (0, 1]."""
    return float(np.exp(-rel_speed_m_s / (0.2 * scale_m_s)))


# ---- penalties ------------------------------------------------------------------------------
def p_impulse(force_change_n: float, scale_n: float) -> float:
    """Abrupt force variation between control steps (>= 0)."""
    return abs(force_change_n) / scale_n


def p_collision(arm_contact: bool) -> float:
    """Object touching an arm link (not the hand): 1 per step."""
    return 1.0 if arm_contact else 0.0


def p_limit(q, lo, hi, margin: float) -> float:
    """Joint-limit proximity: summed intrusion into the ``margin`` band, normalized.

    Joint by joint in floats, summed in joint order (numpy's sum of a few entries adds them in
    order too); a NaN joint gives NaN, as ``np.maximum`` would.
    """
    total = 0.0
    q, lo, hi = (v.tolist() if isinstance(v, np.ndarray) else v for v in (q, lo, hi))
    for qj, lj, hj in zip(q, lo, hi, strict=True):
        below, above = lj + margin - qj, qj - (hj - margin)
        total += (0.0 if 0.0 >= below else below) + (0.0 if 0.0 >= above else above)
    return float(total / margin)


def p_drop(floor_contact: bool) -> float:
    """Object on the floor (the episode ends): 1 once."""
    return 1.0 if floor_contact else 0.0


@dataclass(slots=True)
class RewardInput:
    """Everything the reward needs from one control step."""

    stage: int  # 1, 2 or 3
    palm_to_intercept_m: float
    prev_palm_to_intercept_m: float
    palm_normal: Sequence[float]  # three numbers each (arrays or tuples)
    palm_vel: Sequence[float]
    obj_vel: Sequence[float]
    incoming_vel: Sequence[float]  # object velocity before first contact (or current before it)
    in_contact_buffer: bool
    peak_force_n: float  # max over the step's substeps
    force_change_n: float
    tip_dists_m: np.ndarray | None  # fingertip-object distances (read in stage 3 only)
    rel_speed_m_s: float
    arm_contact: bool
    floor_contact: bool
    q: np.ndarray
    q_lo: np.ndarray
    q_hi: np.ndarray
    success: bool  # terminal strict success (last step only)
    contact_speed_m_s: float = 0.0  # relative contact speed, in the first-contact step only
    episode_peak_force_n: float = 0.0  # the episode's peak so far (scales the success bonus)


def compute_reward(x: RewardInput, cfg: RewardParams) -> tuple[float, dict[str, float]]:
    """Total reward and the weighted terms (keys ``s1_*``, ``s2_*``, ``s3_*``, ``pen_*``)."""
    w = cfg.weights
    terms: dict[str, float] = {}
    if x.stage == 1:
        terms["s1_dist"] = w.dist * r_dist(x.palm_to_intercept_m, cfg.dist_scale_m)
        terms["s1_align"] = w.align * r_align(x.palm_normal, x.obj_vel)
        terms["s1_progress"] = (
            w.progress
            * r_progress(x.prev_palm_to_intercept_m, x.palm_to_intercept_m)
            / cfg.dist_scale_m
        )
    elif x.stage == 2:
        terms["s2_vel"] = w.vel * r_vel(x.palm_vel, x.obj_vel, cfg.match_scale_m_s)
        if x.in_contact_buffer:
            speed = norm3(x.incoming_vel)
            terms["s2_drag"] = w.drag * r_drag(x.palm_vel, x.incoming_vel, speed)
    else:
        terms["s3_grasp"] = w.grasp * r_grasp(x.tip_dists_m, cfg.enclosure_radius_m)
        terms["s3_stable"] = w.stable * r_stable(x.rel_speed_m_s, cfg.vel_scale_m_s)
    # the impact penalty counts whenever there is force (also a stage-1 collision)
    terms["s2_impact"] = w.impact * r_impact(
        x.peak_force_n, cfg.force_threshold_n, cfg.force_scale_n
    )
    if x.contact_speed_m_s > 0:
        terms["s2_contact"] = w.contact_speed * r_contact_speed(
            x.contact_speed_m_s, cfg.match_scale_m_s
        )
    terms["pen_impulse"] = -w.impulse * p_impulse(x.force_change_n, cfg.impulse_scale_n)
    terms["pen_collision"] = -w.collision * p_collision(x.arm_contact)
    terms["pen_limit"] = -w.limit * p_limit(x.q, x.q_lo, x.q_hi, cfg.limit_margin_rad)
    terms["pen_drop"] = -w.drop * p_drop(x.floor_contact)
    if x.success:
        # part of the bonus is paid only for a soft catch: gentleness is worth a real share
        g = gentle_fraction(x.episode_peak_force_n, *cfg.gentle_force_n)
        terms["success"] = w.success * (1.0 - cfg.success_impact_share * (1.0 - g))
    return float(sum(terms.values())), terms
