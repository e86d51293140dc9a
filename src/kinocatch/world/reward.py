"""Three-stage impact-aware reward: r = R_s1 + R_s2 + R_s3 - R_pen.

Every term is a pure function of a few numbers; :func:`compute_reward` combines them with the
weights of ``params.reward.weights`` and returns the total and each weighted term, so learning
curves can show per-stage shares.

Stages: stage 1 (pre-catch) until the object enters the soft zone; stage 2 from then through
the post-contact drag buffer; stage 3 after the buffer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kinocatch.params import RewardParams


def vector_norm(v: np.ndarray) -> float:
    """Euclidean norm of a 1-D vector: exactly ``np.linalg.norm(v)`` (sqrt of the dot), cheaper."""
    return math.sqrt(v.dot(v))


def _unit(v: np.ndarray) -> np.ndarray:
    n = vector_norm(v)
    return v / n if n > 1e-9 else np.zeros_like(v)


# ---- stage 1: pre-catch ---------------------------------------------------------------------
def r_dist(palm_to_intercept_m: float, scale_m: float) -> float:
    """Proximity of the palm to the predicted interception point, in (0, 1]."""
    return float(np.exp(-palm_to_intercept_m / scale_m))


def r_align(palm_normal: np.ndarray, obj_vel: np.ndarray) -> float:
    """Palm normal facing the incoming object: cos(normal, -v) clipped to [0, 1]."""
    return float(max(0.0, np.dot(_unit(palm_normal), -_unit(obj_vel))))


def r_progress(prev_dist_m: float, dist_m: float) -> float:
    """Decrease of the palm-to-interception distance during the step (m)."""
    return float(prev_dist_m - dist_m)


# ---- stage 2: soft contact and cushioning ---------------------------------------------------
def r_vel(palm_vel: np.ndarray, obj_vel: np.ndarray, scale_m_s: float) -> float:
    """Velocity matching between palm and object, in (0, 1]."""
    return float(np.exp(-vector_norm(obj_vel - palm_vel) / scale_m_s))


def r_drag(palm_vel: np.ndarray, incoming_dir: np.ndarray, incoming_speed: float) -> float:
    """Compliant following after contact: palm speed along the incoming direction, in [0, 1]."""
    if incoming_speed <= 1e-6:
        return 0.0
    return float(np.clip(np.dot(palm_vel, _unit(incoming_dir)) / incoming_speed, 0.0, 1.0))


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


def p_limit(q: np.ndarray, lo: np.ndarray, hi: np.ndarray, margin: float) -> float:
    """Joint-limit proximity: summed intrusion into the ``margin`` band, normalized."""
    intr = np.maximum(0.0, lo + margin - q) + np.maximum(0.0, q - (hi - margin))
    return float(intr.sum() / margin)


def p_drop(floor_contact: bool) -> float:
    """Object on the floor (the episode ends): 1 once."""
    return 1.0 if floor_contact else 0.0


@dataclass
class RewardInput:
    """Everything the reward needs from one control step."""

    stage: int  # 1, 2 or 3
    palm_to_intercept_m: float
    prev_palm_to_intercept_m: float
    palm_normal: np.ndarray
    palm_vel: np.ndarray
    obj_vel: np.ndarray
    incoming_vel: np.ndarray  # object velocity just before first contact (or current before it)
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
            speed = vector_norm(x.incoming_vel)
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
