"""Compliant tracking of a timed reference trajectory.

The arm's joint servos are MuJoCo position + velocity actuators with gravity compensation
(``actuatorgravcomp``), torque-limited by ``actfrcrange``; MuJoCo evaluates
``tau = K (q_ref - q) + D (qdot_ref - qdot) + g(q)`` at every physics substep.  This controller
feeds them the reference at the control rate and schedules K and D by the perceived object-palm
distance and by contact.

Tracking: the reference is a function of the env's control clock (seconds since launch, one
control period per step; :attr:`kinocatch.world.env.CatchEnv.command_time`).  Each step commands
the reference's motion over the next period as feed-forward plus a correction of the current
joint-target error, both through the env's velocity/acceleration limiter
(:meth:`kinocatch.world.env.CatchEnv.step_command`): on a feasible reference the joint target
follows it exactly, and a target that starts behind (planning after a few observations) catches
up as fast as the limits allow.  The stiffness schedule:

* stiff (K = nominal) while the object is far;
* from ``soft_outer_m`` to ``soft_inner_m`` the stiffness ramps down to ``soft_scale`` x nominal,
  and after the first contact it is ``contact_scale`` x nominal, so the arm gives way and moves
  with the object while it decelerates it; ``recover_s`` after contact it ramps back to stiff;
* damping follows sqrt(K) (a constant damping ratio).

Contact is *sensed*: the controller's contact time is the first substep at which the hand's
tactile sensor reads more than ``touch_threshold_n``
(:meth:`kinocatch.world.env.CatchEnv.sensed_touch`), never the simulator's contact record.

The hand pre-shapes during the approach and closes compliantly (low-stiffness finger servos)
once the object is within ``close_distance_m`` of the palm, at ``t_c - close_lead_s`` of the
reference, or on contact, whichever comes first.  ``stiff=True`` disables the schedule
(the ``ours_stiff`` ablation).
"""

from __future__ import annotations

import numpy as np

from kinocatch.params import ControlParams


class CompliantController:
    """Tracks a reference (times (H,), q (H, 7), qd (H, 7), t_c) on a ``CatchEnv``."""

    def __init__(self, cfg: ControlParams, stiff: bool = False):
        self.cfg = cfg
        self.stiff = stiff
        self.t_touch: float | None = None

    # ------------------------------------------------------------------------------------
    def reset(self, env, times: np.ndarray, q: np.ndarray, qd: np.ndarray, t_c: float) -> None:
        """Start tracking; call right after ``env.reset`` (captures the episode's servo gains)."""
        self.set_reference(times, q, qd, t_c)
        m, ix = env.model, env.scene.ix
        self._kp_gain = m.actuator_gainprm[ix.kp_act, 0].copy()
        self._kp_bias = m.actuator_biasprm[ix.kp_act, 1].copy()
        self._kv_gain = m.actuator_gainprm[ix.kv_act, 0].copy()
        self._kv_bias = m.actuator_biasprm[ix.kv_act, 2].copy()
        self.scale_log: list[float] = []
        self.t_touch: float | None = None  # first sensed touch of the episode

    def sense(self, env) -> float | None:
        """The episode's first sensed touch time so far (reads the last control step's
        substeps; call once per step, before commanding)."""
        if self.t_touch is None:
            self.t_touch = env.sensed_touch(self.cfg.touch_threshold_n)
        return self.t_touch

    def set_reference(self, times, q, qd, t_c) -> None:
        self.times = np.asarray(times, dtype=float)
        self.q = np.asarray(q, dtype=float)
        self.qd = np.asarray(qd, dtype=float)
        self.t_c = float(t_c)

    def reference_at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Reference (q, qd) at time ``t`` (cubic Hermite; held at the ends)."""
        ts = self.times
        if t <= ts[0]:
            return self.q[0].copy(), np.zeros(7)
        if t >= ts[-1]:
            return self.q[-1].copy(), np.zeros(7)
        k = int(np.searchsorted(ts, t) - 1)
        h = ts[k + 1] - ts[k]
        s = (t - ts[k]) / h
        h00, h10 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s
        h01, h11 = -2 * s**3 + 3 * s**2, s**3 - s**2
        q = h00 * self.q[k] + h10 * h * self.qd[k] + h01 * self.q[k + 1] + h11 * h * self.qd[k + 1]
        qd = self.qd[k] + s * (self.qd[k + 1] - self.qd[k])
        return q, qd

    def stiffness_scale(self, dist: float, t: float, t_contact: float | None) -> float:
        """K multiplier from the perceived palm-object distance and the contact time."""
        c = self.cfg
        if self.stiff:
            return 1.0
        if t_contact is not None:
            since = t - t_contact
            if since <= c.recover_s:
                return c.contact_scale
            ramp = min(1.0, (since - c.recover_s) / c.recover_ramp_s)
            return c.contact_scale + ramp * (1.0 - c.contact_scale)
        if dist >= c.soft_outer_m:
            return 1.0
        if dist <= c.soft_inner_m:
            return c.soft_scale
        u = (dist - c.soft_inner_m) / (c.soft_outer_m - c.soft_inner_m)
        return c.soft_scale + u * (1.0 - c.soft_scale)

    def _apply_gains(self, env, s: float) -> None:
        m, ix = env.model, env.scene.ix
        d = np.sqrt(s)
        m.actuator_gainprm[ix.kp_act, 0] = self._kp_gain * s
        m.actuator_biasprm[ix.kp_act, 1] = self._kp_bias * s
        m.actuator_gainprm[ix.kv_act, 0] = self._kv_gain * d
        m.actuator_biasprm[ix.kv_act, 2] = self._kv_bias * d

    def synergy(self, env, dist: float, t: float, t_contact: float | None) -> float:
        """Finger synergy target; ``t`` on the reference's (control) clock."""
        c, h = self.cfg, env.params.env.hand
        close = t_contact is not None or dist < c.close_distance_m or t >= self.t_c - c.close_lead_s
        return h.closed_synergy if close else c.preshape_synergy

    def adapt(self, env, obj_est: np.ndarray, gains: bool = True) -> float:
        """The step's compliance, before commanding: sense contact, set the servo gains from the
        perceived palm-object distance (unless ``gains`` is false) and return the finger
        synergy target.  :meth:`step` starts with it; a replay of recorded arm commands can
        call it alone."""
        palm, _ = env.palm_pose()
        dist = float(np.linalg.norm(np.asarray(obj_est[:3], dtype=float) - palm))
        t_contact = self.sense(env)
        if gains:
            s = self.stiffness_scale(dist, env.data.time, t_contact)
            self._apply_gains(env, s)
            self.scale_log.append(s)
        return self.synergy(env, dist, env.command_time, t_contact)

    def step(self, env, obj_est: np.ndarray):
        """One control step; ``obj_est`` is the perceived object state (obs[:6])."""
        syn = self.adapt(env, obj_est)
        tc = env.command_time
        q_now, _ = self.reference_at(tc)
        q_next, _ = self.reference_at(tc + env.dt)
        return env.step_command(q_now, syn, (q_next - q_now) / env.dt)
