"""Success and impact metrics, defined once and used by every method.

Contact forces are read after *every physics substep*, because the impact peak lasts only a
few milliseconds: the env reads them from the scene's contact sensors
(:mod:`kinocatch.world.substeps`); :class:`ContactMonitor` computes the same force from
``mujoco.mj_contactForce`` contact by contact, the reference the sensors are tested against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from kinocatch.params import SuccessParams

HAND, ARM, FLOOR, OBJECT = 1, 2, 3, 4


@dataclass
class ContactSample:
    """Contacts of the object after one physics substep."""

    force_robot: np.ndarray  # net contact force of the robot on the object, world frame (3,)
    hand: bool
    arm: bool
    floor: bool


NO_CONTACT = ContactSample(np.zeros(3), False, False, False)


class ContactMonitor:
    """The object's contacts after a substep, contact by contact with ``mj_contactForce``."""

    def __init__(self, model: mujoco.MjModel, geom_class: np.ndarray, object_geom: int):
        self.model = model
        self.geom_class = geom_class
        self.object_geom = object_geom
        self._f6 = np.zeros(6)

    def sample(self, data: mujoco.MjData) -> ContactSample:
        n = data.ncon
        if n == 0:
            return NO_CONTACT
        geom = data.contact.geom[:n]
        og = self.object_geom
        idx = np.nonzero((geom[:, 0] == og) | (geom[:, 1] == og))[0]
        if idx.size == 0:
            return NO_CONTACT
        f_robot = np.zeros(3)
        hand = arm = floor = False
        f6 = self._f6
        for i in idx:
            mujoco.mj_contactForce(self.model, data, int(i), f6)
            frame = data.contact.frame[i].reshape(3, 3)
            fw = frame.T @ f6[:3]  # force of geom1 on geom2, world frame
            g1, g2 = geom[i]
            if g1 == og:  # the object is geom1: it feels the opposite force
                fw = -fw
                other = g2
            else:
                other = g1
            cls = self.geom_class[other]
            if cls == HAND:
                hand = True
                f_robot += fw
            elif cls == ARM:
                arm = True
                f_robot += fw
            elif cls == FLOOR:
                floor = True
        return ContactSample(f_robot, hand, arm, floor)


@dataclass
class EpisodeRecorder:
    """Accumulates per-substep and per-control-step signals of one episode."""

    t: list = field(default_factory=list)  # substep times
    force_n: list = field(default_factory=list)  # |robot force on object| per substep
    obj_vz: list = field(default_factory=list)  # object vertical velocity per substep
    rel_speed: list = field(default_factory=list)  # object speed relative to palm per substep
    palm_dist: list = field(default_factory=list)  # palm-object distance per substep
    rel_normal: list = field(default_factory=list)  # relative speed into the palm (along -normal)
    obj_speed: list = field(default_factory=list)  # object speed per substep
    hand: list = field(default_factory=list)
    arm: list = field(default_factory=list)
    floor: list = field(default_factory=list)
    max_torque_nm: float = 0.0
    first_contact_t: float | None = None

    def add(
        self,
        t: float,
        s: ContactSample,
        vz: float,
        rel_speed: float,
        dist: float,
        rel_normal: float = math.nan,
        obj_speed: float = math.nan,
    ) -> None:
        self.t.append(t)
        self.rel_normal.append(rel_normal)
        self.obj_speed.append(obj_speed)
        f = s.force_robot
        self.force_n.append(math.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]))
        self.obj_vz.append(vz)
        self.rel_speed.append(rel_speed)
        self.palm_dist.append(dist)
        self.hand.append(s.hand)
        self.arm.append(s.arm)
        self.floor.append(s.floor)
        if self.first_contact_t is None and (s.hand or s.arm):
            self.first_contact_t = t

    def extend(
        self, t, force_n, vz, rel_speed, dist, rel_normal, obj_speed, hand, arm, floor
    ) -> None:
        """Add several substeps at once: a list per signal (as :meth:`add` one by one, with the
        robot's force already reduced to its norm)."""
        if self.first_contact_t is None:
            for ti, h, a in zip(t, hand, arm, strict=True):
                if h or a:
                    self.first_contact_t = ti
                    break
        self.t += t
        self.force_n += force_n
        self.obj_vz += vz
        self.rel_speed += rel_speed
        self.palm_dist += dist
        self.rel_normal += rel_normal
        self.obj_speed += obj_speed
        self.hand += hand
        self.arm += arm
        self.floor += floor

    def arrays(self) -> dict[str, np.ndarray]:
        return {
            "t": np.asarray(self.t),
            "force_n": np.asarray(self.force_n),
            "obj_vz": np.asarray(self.obj_vz),
            "rel_speed": np.asarray(self.rel_speed),
            "palm_dist": np.asarray(self.palm_dist),
            "rel_normal": np.asarray(self.rel_normal),
            "obj_speed": np.asarray(self.obj_speed),
            "hand": np.asarray(self.hand, dtype=bool),
            "arm": np.asarray(self.arm, dtype=bool),
            "floor": np.asarray(self.floor, dtype=bool),
        }


def in_hand(dist: float, hand: bool, arm: bool, floor: bool, cfg: SuccessParams) -> bool:
    """The object is held: near the palm, touching the hand, touching no arm link nor the floor."""
    return bool(dist <= cfg.palm_radius_m and hand and not arm and not floor)


def is_success(rec: dict[str, np.ndarray], cfg: SuccessParams) -> bool:
    """Strict success at episode end.

    Held at the final substep; relative speed below ``rel_speed_m_s`` over the last ``window_s``;
    never touched the floor.  The arm-link condition is what stops 'pinned against the forearm'
    from counting as a catch.
    """
    t = rec["t"]
    if t.size == 0 or rec["floor"].any():
        return False
    if not in_hand(rec["palm_dist"][-1], rec["hand"][-1], rec["arm"][-1], rec["floor"][-1], cfg):
        return False
    w = t >= t[-1] - cfg.window_s
    # the object must have stayed near the palm and slow over the whole window
    return bool(
        np.all(rec["rel_speed"][w] < cfg.rel_speed_m_s)
        and np.all(rec["palm_dist"][w] <= cfg.palm_radius_m)
    )


def pulse_width(t: np.ndarray, force: np.ndarray) -> float:
    """Width (s) of the force pulse around its peak: the span where force >= half the peak.

    The contiguous run of samples at or above half the peak that contains the peak, plus one
    sample period (a single-sample spike has the width of one substep).
    """
    if t.size == 0 or force.max() <= 0:
        return math.nan
    k = int(np.argmax(force))
    above = force >= 0.5 * force[k]
    lo = k
    while lo > 0 and above[lo - 1]:
        lo -= 1
    hi = k
    while hi < t.size - 1 and above[hi + 1]:
        hi += 1
    dt = float(np.median(np.diff(t))) if t.size > 1 else 0.0
    return float(t[hi] - t[lo] + dt)


def contact_approach(rec: dict[str, np.ndarray], first_contact_t: float | None) -> dict:
    """Relative speed of the object to the palm at the substep before first contact.

    ``rel_contact_speed_m_s``: the norm; ``rel_contact_normal_speed_m_s``: its component into
    the palm (along minus the palm normal); ``incoming_speed_m_s``: the object's own speed then.
    NaN without contact or without a recorded substep before it.
    """
    out = {
        "rel_contact_speed_m_s": math.nan,
        "rel_contact_normal_speed_m_s": math.nan,
        "incoming_speed_m_s": math.nan,
    }
    if first_contact_t is None:
        return out
    before = np.nonzero(rec["t"] < first_contact_t)[0]
    if before.size == 0:
        return out
    k = int(before[-1])
    out["rel_contact_speed_m_s"] = float(rec["rel_speed"][k])
    # records built by hand (tests, older callers) may lack the two optional channels
    if "rel_normal" in rec:
        out["rel_contact_normal_speed_m_s"] = float(rec["rel_normal"][k])
    if "obj_speed" in rec:
        out["incoming_speed_m_s"] = float(rec["obj_speed"][k])
    return out


def episode_metrics(
    rec: dict[str, np.ndarray], first_contact_t: float | None, cfg: SuccessParams
) -> dict:
    """Per-episode impact metrics from the substep record."""
    t = rec["t"]
    out = {
        "success": is_success(rec, cfg),
        "peak_contact_force_n": float(rec["force_n"].max()) if t.size else 0.0,
        "net_force_n": np.nan,
        "peak_velocity_mm_s": np.nan,
        "first_contact_time_s": np.nan if first_contact_t is None else float(first_contact_t),
        "interception_error_m": float(rec["palm_dist"].min()) if t.size else np.nan,
        "time_to_stabilize_s": np.nan,
        "floor_contact": bool(rec["floor"].any()),
        "arm_contact": bool(rec["arm"].any()),
        "duration_s": float(t[-1]) if t.size else 0.0,
        "force_pulse_width_s": pulse_width(t, rec["force_n"]),
        **contact_approach(rec, first_contact_t),
    }
    if first_contact_t is not None:
        after = t >= first_contact_t
        win = after & (t <= first_contact_t + cfg.net_force_window_s)
        out["net_force_n"] = float(rec["force_n"][win].mean())
        # rebound: peak relative speed once the impact transient is over
        reb = t >= first_contact_t + cfg.rebound_delay_s
        if reb.any():
            out["peak_velocity_mm_s"] = float(rec["rel_speed"][reb].max() * 1000.0)
        slow = rec["rel_speed"] < cfg.stabilize_speed_m_s
        # first time after contact from which the object stays slow until the end
        ok = after & np.flip(np.logical_and.accumulate(np.flip(slow)))
        if ok.any():
            out["time_to_stabilize_s"] = float(t[np.argmax(ok)] - first_contact_t)
    return out
