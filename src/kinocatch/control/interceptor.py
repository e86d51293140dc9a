"""A scripted catcher that gives: ballistic prediction + IK + a palm moving with the object.

It shows that the throw distribution is catchable by this robot and hand, it is the base that
the learned residual policy corrects (:mod:`kinocatch.learn.actions`), and it is a reference for the
learned methods.  It sees the initial object state it is given, plans once and runs open loop:

1. choose the interception instant t_c where the predicted flight path passes closest to a
   nominal catch point in front of the robot;
2. solve IK (MuJoCo Jacobians) for a palm pose at the interception point that faces the
   incoming object, thumb side down so the thumb closes the cup from below;
3. give: at t_c the palm moves along the object's direction at ``contact_palm_speed_m_s``, so
   the object meets a palm that runs away from it (relative contact speed below the incoming
   speed; the first impact peak scales with it).  The joint velocity at the catch pose comes
   from the palm's position Jacobian by damped least squares, with joints that would exceed the
   velocity limit saturated and the rest re-solved (the palm's orientation is left free);
4. the approach is a cubic Hermite segment in joint space from wherever the joint target is
   ``approach_time_s`` before t_c to the give's joint velocity ``give_lead_s`` before t_c; from
   there the target moves at that velocity through (q_c, qdot_c) at t_c, so the palm is at full
   speed when contact comes early.  The whole reference is commanded ``servo_lead_s`` ahead of
   the control clock, which makes up for the servos' tracking lag;
5. from first contact (or t_c) a second Hermite segment brings the arm to rest over
   ``cushion_time_s``, the cushion: the palm decelerates the object over about
   ``contact_palm_speed_m_s * cushion_time_s / 2``.  :attr:`ScriptedCatcher.speed` (default
   ``contact_palm_speed_m_s``) scales the give; the residual policy sets it step by step;
6. pre-shape the fingers, and close them once the object is within ``close_distance_m``.

The joint targets go through the env's velocity/acceleration limiter
(:meth:`kinocatch.world.env.CatchEnv.step_command`) with the segment's velocity as feed-forward.
"""

from __future__ import annotations

import mujoco
import numpy as np

from kinocatch.params import ScriptedParams
from kinocatch.world.env import CatchEnv
from kinocatch.world.kinematics import site_rotation_target, solve_ik
from kinocatch.world.throws import ballistic_positions, ballistic_state


def hermite(t: float, t0: float, t1: float, q0, v0, q1, v1) -> np.ndarray:
    """Cubic Hermite point at ``t`` between (q0, v0) at t0 and (q1, v1) at t1 (held outside)."""
    h = t1 - t0
    s = min(1.0, max(0.0, (t - t0) / h))
    s2, s3 = s * s, s * s * s
    return (
        (2 * s3 - 3 * s2 + 1) * q0
        + (s3 - 2 * s2 + s) * h * v0
        + (-2 * s3 + 3 * s2) * q1
        + (s3 - s2) * h * v1
    )


def saturated_dls(J: np.ndarray, target: np.ndarray, limit: float, damping: float) -> np.ndarray:
    """Joint velocities for Cartesian velocity ``target`` within +-``limit`` per joint.

    Damped least squares; joints beyond the limit are fixed at it and the others re-solved for
    what is left (saturation in the null space), so one fast joint does not scale the whole
    motion down.
    """
    n = J.shape[1]
    qd = np.zeros(n)
    free = np.ones(n, dtype=bool)
    eye = damping**2 * np.eye(J.shape[0])
    for _ in range(n):
        Jf = J[:, free]
        rest = target - J[:, ~free] @ qd[~free]
        qd[free] = Jf.T @ np.linalg.solve(Jf @ Jf.T + eye, rest)
        over = free & (np.abs(qd) > limit)
        if not over.any():
            break
        qd[over] = np.sign(qd[over]) * limit
        free &= ~over
    return np.clip(qd, -limit, limit)


def plan_catch(
    env: CatchEnv, x0: np.ndarray, cfg: ScriptedParams, warm: dict | None = None
) -> dict:
    """Plan interception time, catch pose and the palm-speed joint velocity for state ``x0``.

    ``warm`` (a previous plan of the same episode) warm-starts the IK, which then converges in
    a few iterations: re-planning from a refined state estimate is cheap.
    """
    g = env.g
    t = np.linspace(cfg.min_catch_time_s, env.params.env.max_episode_s - 0.4, 200)
    p = ballistic_positions(x0, t, g)
    k = int(np.argmin(np.linalg.norm(p - np.asarray(cfg.nominal_catch_point), axis=1)))
    t_c = float(t[k])
    xc = ballistic_state(x0, t_c, g)
    v_hat = xc[3:] / np.linalg.norm(xc[3:])
    normal = (1 - cfg.normal_up_blend) * -v_hat + cfg.normal_up_blend * np.array([0.0, 0.0, 1.0])
    normal /= np.linalg.norm(normal)
    R = site_rotation_target(normal, fingers_down=cfg.fingers_down)
    r = env.scene.variant.bounding_radius
    # aim the object a little distal of the palm center (towards the finger roots), away from
    # the wrist: the palm site's -y axis is the finger direction
    fingers = -R[:, 1]
    palm_c = xc[:3] - normal * (r + cfg.object_standoff_m) - fingers * cfg.aim_offset_m
    m = env.model
    scratch = getattr(env.scene, "ik_scratch", None)
    if scratch is None:
        scratch = env.scene.ik_scratch = mujoco.MjData(m)
    ix = env.scene.ix
    home = env.home_q
    w = warm or {}
    q_c, e_p, e_r = solve_ik(
        m,
        scratch,
        ix.palm_site,
        ix.arm_qpos,
        ix.arm_dof,
        w.get("q_c", home),
        ix.arm_range,
        palm_c,
        R,
        iters=cfg.ik_iters,
        damping=cfg.ik_damping,
        q_rest=home,
    )
    # joint velocity that moves the palm along the object's direction at the catch pose
    scratch.qpos[ix.arm_qpos] = q_c
    mujoco.mj_kinematics(m, scratch)
    mujoco.mj_comPos(m, scratch)
    jacp = np.zeros((3, m.nv))
    mujoco.mj_jacSite(m, scratch, jacp, None, ix.palm_site)
    vmax = cfg.joint_speed_fraction * env.params.env.arm.vel_limit_rad_s
    speed = cfg.contact_palm_speed_m_s
    qd_c = saturated_dls(jacp[:, ix.arm_dof], speed * v_hat, vmax, cfg.give_damping)
    lo, hi = ix.arm_range[:, 0], ix.arm_range[:, 1]
    return {
        "t_c": t_c,
        "q_c": q_c,
        "qd_c": qd_c,
        # per m/s of palm speed (the direction that speed's saturation gives), to scale the give
        "qd_unit": qd_c / speed if speed > 0 else np.zeros(7),
        "qd_max": vmax,
        # where the approach starts, to first order (mean speed x time); the cushion's end
        # follows the give speed (ScriptedCatcher._reference)
        "q_pre": np.clip(q_c - 0.5 * cfg.approach_time_s * qd_c, lo, hi),
        "ik_pos_err": e_p,
        "ik_rot_err": e_r,
        "palm_c": palm_c,
        "normal": normal,
        "palm_speed_planned_m_s": float((jacp[:, ix.arm_dof] @ qd_c) @ v_hat),
    }


class ScriptedCatcher:
    """Open-loop scripted catching; call :meth:`reset` after ``env.reset`` then :meth:`command`."""

    def __init__(self, cfg: ScriptedParams):
        self.cfg = cfg

    def reset(self, env: CatchEnv, x0: np.ndarray, warm: dict | None = None) -> dict:
        self.plan = plan_catch(env, np.asarray(x0, dtype=float), self.cfg, warm)
        # palm speed of the give (m/s); a residual policy may change it step by step
        self.speed = self.cfg.contact_palm_speed_m_s
        self.t_start_cushion = None
        # (t0, q0, qd0) where the approach / cushion segment starts, fixed when it starts
        self._approach_start = None
        self._cushion_start = None
        return self.plan

    def _reference(self, env: CatchEnv, t: float) -> tuple[np.ndarray, np.ndarray]:
        c, plan = self.cfg, self.plan
        t = t + c.servo_lead_s  # the servos lag their target: command it that much ahead
        if self.t_start_cushion is None:
            t_c = plan["t_c"]
            t1 = t_c - c.give_lead_s  # from here the target moves at the give's velocity
            if t < t_c - c.approach_time_s:
                return plan["q_pre"], np.zeros(7)
            v = self.give_velocity()
            if t >= t1:
                return plan["q_c"] + (t - t_c) * v, v
            if self._approach_start is None:
                # start from the joint target as it is now (on time or late), at least a few
                # control steps before the give
                t0 = min(t, t1 - 2 * env.dt)
                self._approach_start = (t0, env.q_target.copy(), env.qd_ref.copy())
            t0, q0, v0 = self._approach_start
            end = (t1, plan["q_c"] - c.give_lead_s * v, v)
        else:
            if self._cushion_start is None:
                q_rest = plan["q_c"] + 0.5 * c.cushion_time_s * self.give_velocity()
                lo, hi = env.scene.ix.arm_range[:, 0], env.scene.ix.arm_range[:, 1]
                self._cushion_start = (
                    t,
                    env.q_target.copy(),
                    env.qd_ref.copy(),
                    q_rest.clip(lo, hi),
                )
            t0, q0, v0, q_rest = self._cushion_start
            end = (t0 + c.cushion_time_s, q_rest, np.zeros(7))
        q = hermite(t, t0, end[0], q0, v0, end[1], end[2])
        q_next = hermite(t + env.dt, t0, end[0], q0, v0, end[1], end[2])
        return q, (q_next - q) / env.dt

    def give_velocity(self) -> np.ndarray:
        """Joint velocity at t_c for the current palm speed of the give (within the limits)."""
        if self.speed == self.cfg.contact_palm_speed_m_s:
            return self.plan["qd_c"]
        vmax = self.plan["qd_max"]
        return np.clip(self.plan["qd_unit"] * self.speed, -vmax, vmax)

    def command(self, env: CatchEnv, obj: np.ndarray | None = None):
        """Joint target, finger synergy and feed-forward joint velocity for this control step.

        ``obj`` is the object state used for the closing trigger (default: the true state).
        """
        t = env.command_time
        if self.t_start_cushion is None and (
            env.rec.first_contact_t is not None or t >= self.plan["t_c"]
        ):
            self.t_start_cushion = t
        q, qd = self._reference(env, t)
        return q, self._synergy(env, obj), qd

    def _synergy(self, env: CatchEnv, obj: np.ndarray | None = None) -> float:
        c, h = self.cfg, env.params.env.hand
        obj = env.object_state() if obj is None else obj
        palm, _ = env.palm_pose()
        near = (
            np.linalg.norm(obj[:3] - palm) < c.close_distance_m
            or env.rec.first_contact_t is not None
        )
        return h.closed_synergy if near else c.preshape_synergy


def run_scripted_episode(
    env: CatchEnv, cfg: ScriptedParams, seed: int, options=None, frames=None, film_steps=None
):
    """One scripted episode; returns the final ``info`` (with ``metrics``, and ``n_steps``, its
    control steps).

    ``frames`` (a list) receives rendered frames if the env renders: of every control step, or
    of the (0-based) control steps in ``film_steps`` only.
    """
    _, info0 = env.reset(seed=seed, options=options)
    catcher = ScriptedCatcher(cfg)
    plan = catcher.reset(env, info0["x0"])
    done = False
    info = {}
    k = 0
    while not done:
        q, syn, qd = catcher.command(env)
        _, _, term, trunc, info = env.step_command(q, syn, qd)
        if frames is not None and (film_steps is None or k in film_steps):
            frames.append(env.render())
        k += 1
        done = term or trunc
    info["plan"] = plan
    info["n_steps"] = k
    return info
