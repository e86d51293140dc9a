"""Contact probes of the hand: the arm holds the palm facing up, an object rests or drops on it.

The hand's contact parameters (``env.contact``) must hold a caught object without letting it
sink into the palm or fingers (the world's target: less than 2 mm in a closed hand), and they
set the first impact's force.  These probes measure both on one object at a time, without a throw:
the unit tests check the world against that target with them (a retired study, ``contact_pad``
at commit ``4a67338c0a`` of the history, measured what softer pads would do).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from kinocatch.params import Params
from kinocatch.world.assets import SceneIndex, build_model
from kinocatch.world.kinematics import site_rotation_target, solve_ik
from kinocatch.world.metrics import ContactMonitor
from kinocatch.world.objects import ObjectVariant


def palm_up_scene(
    params: Params, variant: ObjectVariant, palm_pos=(0.45, 0.0, 0.45)
) -> tuple[mujoco.MjModel, mujoco.MjData, SceneIndex]:
    """Model + data with the arm holding the palm facing straight up (servo targets set)."""
    m = build_model(params, variant)
    d = mujoco.MjData(m)
    ix = SceneIndex(m)
    R = site_rotation_target([0.0, 0.0, 1.0], fingers_down=False)
    q, e_p, e_r = solve_ik(
        m,
        mujoco.MjData(m),
        ix.palm_site,
        ix.arm_qpos,
        ix.arm_dof,
        np.array(params.env.arm.home_q),
        ix.arm_range,
        np.array(palm_pos),
        R,
        iters=150,
    )
    if not (e_p < 1e-3 and e_r < 1e-2):
        raise RuntimeError(f"palm-up pose not reached: {e_p:.4f} m, {e_r:.4f} rad off")
    d.qpos[ix.arm_qpos] = q
    d.ctrl[ix.kp_act] = q
    mujoco.mj_forward(m, d)
    return m, d, ix


@dataclass
class PalmProbe:
    """Per physics step of a probe: the robot's force on the object (N, world frame) and the
    object's deepest penetration into anything it touches (m, 0 without contact)."""

    force: np.ndarray  # (steps, 3)
    penetration: np.ndarray  # (steps,)
    model: mujoco.MjModel
    data: mujoco.MjData
    ix: SceneIndex


def settle_in_palm(
    params: Params,
    variant: ObjectVariant,
    closed: bool,
    steps: int = 1500,
    drop_height: float | None = None,
    close_at_step: int = 150,
) -> PalmProbe:
    """Drop ``variant`` onto the upturned palm (2 cm towards the fingers) and step the world.

    ``drop_height``: gap between the object's bounding sphere and the palm at release (m;
    default 2 mm, a gentle placement).  ``closed``: the fingers close at ``close_at_step``.
    """
    m, d, ix = palm_up_scene(params, variant)
    mon = ContactMonitor(m, ix.geom_class, ix.object_geom)
    palm = d.site_xpos[ix.palm_site].copy()
    R = d.site_xmat[ix.palm_site].reshape(3, 3)
    qa = ix.object_qpos
    h = variant.bounding_radius + (0.002 if drop_height is None else drop_height)
    d.qpos[qa : qa + 3] = palm + R[:, 2] * h - R[:, 1] * 0.02  # a bit towards the fingers
    d.qpos[qa + 3 : qa + 7] = [1, 0, 0, 0]
    mujoco.mj_forward(m, d)
    forces, pens = np.zeros((steps, 3)), np.zeros(steps)
    og = ix.object_geom
    for k in range(steps):
        if closed and k == close_at_step:
            d.ctrl[ix.hand_act] = params.env.hand.closed_synergy
        mujoco.mj_step(m, d)
        forces[k] = mon.sample(d).force_robot
        ds = [d.contact.dist[i] for i in range(d.ncon) if og in d.contact.geom[i]]
        pens[k] = -min(ds) if ds else 0.0
    return PalmProbe(forces, pens, m, d, ix)
