"""A scripted catcher: ballistic prediction + IK + velocity matching + finger closing.

It shows that the throw distribution is catchable by this robot and hand, and it is a reference
for the learned methods.  It sees the perfect initial object state (no perception), plans once at
launch and then runs open loop:

1. choose the interception instant t_c where the predicted flight path passes closest to a
   nominal catch point in front of the robot;
2. solve IK (MuJoCo Jacobians) for a palm pose that faces the incoming object (normal blended
   towards up), thumb side down so the thumb closes the cup from below;
3. drive the arm there as fast as the velocity/acceleration limits allow;
4. from first contact (or t_c), retreat the palm along the incoming direction by
   ``cushion_distance_m`` over ``cushion_time_s`` (impact absorption);
5. pre-shape the fingers, and close them once the object is within ``close_distance_m``.
"""

from __future__ import annotations

import mujoco
import numpy as np

from kinocatch.env import CatchEnv
from kinocatch.kinematics import site_rotation_target, solve_ik
from kinocatch.params import ScriptedParams
from kinocatch.throws import ballistic_positions, ballistic_state


def plan_catch(
    env: CatchEnv, x0: np.ndarray, cfg: ScriptedParams, warm: dict | None = None
) -> dict:
    """Plan interception time, palm targets and joint targets for initial state ``x0``.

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
    palm_cushion = palm_c + v_hat * cfg.cushion_distance_m
    palm_pre = palm_c - v_hat * cfg.approach_distance_m
    m = env.model
    scratch = getattr(env.scene, "ik_scratch", None)
    if scratch is None:
        scratch = env.scene.ik_scratch = mujoco.MjData(m)
    ix = env.scene.ix
    home = env.home_q

    def ik(target: np.ndarray, q_start: np.ndarray, q_rest: np.ndarray):
        return solve_ik(
            m,
            scratch,
            ix.palm_site,
            ix.arm_qpos,
            ix.arm_dof,
            q_start,
            ix.arm_range,
            target,
            R,
            iters=cfg.ik_iters,
            damping=cfg.ik_damping,
            q_rest=q_rest,
        )

    w = warm or {}
    q_c, e_p, e_r = ik(palm_c, w.get("q_c", home), home)
    q_cush, _, _ = ik(palm_cushion, w.get("q_cushion", q_c), q_c)
    q_pre, _, _ = ik(palm_pre, w.get("q_pre", q_c), q_c)
    return {
        "t_c": t_c,
        "q_pre": q_pre,
        "q_c": q_c,
        "q_cushion": q_cush,
        "ik_pos_err": e_p,
        "ik_rot_err": e_r,
        "palm_c": palm_c,
        "normal": normal,
    }


class ScriptedCatcher:
    """Open-loop scripted catching; call :meth:`reset` after ``env.reset`` then :meth:`act`."""

    def __init__(self, cfg: ScriptedParams):
        self.cfg = cfg

    def reset(self, env: CatchEnv, x0: np.ndarray, warm: dict | None = None) -> dict:
        self.plan = plan_catch(env, np.asarray(x0, dtype=float), self.cfg, warm)
        self.t_start_cushion = None
        return self.plan

    def command(self, env: CatchEnv, obj: np.ndarray | None = None):
        """Absolute joint target, finger synergy and feed-forward velocity (or None).

        ``obj`` is the object state used for the closing trigger (default: the true state).
        """
        c, plan = self.cfg, self.plan
        t = env.data.time
        if self.t_start_cushion is None and (
            env.rec.first_contact_t is not None or t >= plan["t_c"]
        ):
            self.t_start_cushion = t
        t_app = plan["t_c"] - c.approach_time_s
        if self.t_start_cushion is None:
            if t < t_app:
                q = plan["q_pre"]
            else:  # constant-velocity approach along the incoming direction, through q_c
                s = (t + env.dt - t_app) / c.approach_time_s
                q = plan["q_pre"] + s * (plan["q_c"] - plan["q_pre"])
                return q, self._synergy(env, obj), (plan["q_c"] - plan["q_pre"]) / c.approach_time_s
        else:
            s = min(1.0, (t - self.t_start_cushion) / c.cushion_time_s)
            s = 0.5 - 0.5 * np.cos(np.pi * s)  # smooth deceleration profile
            q = (1 - s) * plan["q_c"] + s * plan["q_cushion"]
        return q, self._synergy(env, obj), None

    def _synergy(self, env: CatchEnv, obj: np.ndarray | None = None) -> float:
        c, h = self.cfg, env.params.env.hand
        obj = env.object_state() if obj is None else obj
        palm, _ = env.palm_pose()
        near = (
            np.linalg.norm(obj[:3] - palm) < c.close_distance_m
            or env.rec.first_contact_t is not None
        )
        return h.closed_synergy if near else c.preshape_synergy


def run_scripted_episode(env: CatchEnv, cfg: ScriptedParams, seed: int, options=None, frames=None):
    """One scripted episode; returns the final ``info`` (with ``metrics``).

    ``frames`` (a list) receives rendered frames if the env renders.
    """
    _, info0 = env.reset(seed=seed, options=options)
    catcher = ScriptedCatcher(cfg)
    plan = catcher.reset(env, info0["x0"])
    done = False
    info = {}
    while not done:
        q, syn, qd = catcher.command(env)
        _, _, term, trunc, info = env.step_command(q, syn, qd)
        if frames is not None:
            frames.append(env.render())
        done = term or trunc
    info["plan"] = plan
    return info
