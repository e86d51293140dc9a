"""One compiled scene per object variant: model, data, index and the helpers the env steps
with (dynamics randomizer, the substep physics and its readings, slices of the per-step reads and
writes, and views of the data's arrays).
"""

from __future__ import annotations

import mujoco
import numpy as np

from kinocatch.params import Params
from kinocatch.world.assets import SceneIndex, as_slice, build_model
from kinocatch.world.randomization import DynamicsRandomizer
from kinocatch.world.substeps import SubstepPhysics


class DataViews:
    """Views into one ``MjData``'s arrays that the env reads every control step.

    Each attribute of an ``MjData`` builds a new array object on every access; these are built
    once. They alias the data's memory, so they always show its current values (the data's
    buffers never move: resets and steps write into them).
    """

    def __init__(self, data: mujoco.MjData, scene: Scene):
        ix = scene.ix
        oq, od = ix.object_qpos, ix.object_dof
        self.qpos, self.qvel = data.qpos, data.qvel
        self.arm_q, self.arm_v = data.qpos[scene.arm_q], data.qvel[scene.arm_v]
        self.ten_length = data.ten_length[scene.ten]
        self.ten_velocity = data.ten_velocity[scene.ten]
        self.obj_pos, self.obj_vel = data.qpos[oq : oq + 3], data.qvel[od : od + 3]
        self.palm_pos = data.site_xpos[ix.palm_site]
        self.palm_normal = data.site_xmat[ix.palm_site].reshape(3, 3)[:, 2]  # site z axis
        self.tips = data.site_xpos[scene.tips]
        self.arm_torque = data.qfrc_actuator[scene.arm_v]
        self.ctrl = data.ctrl[scene.ctrl]
        self.warnings = data.warning.number


def random_quat(rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


class Scene:
    """Compiled model, data and helpers for one object variant."""

    def __init__(self, params: Params, variant):
        self.variant = variant
        self.model = build_model(params, variant)
        self.data = mujoco.MjData(self.model)
        self.ix = SceneIndex(self.model)
        m, ix = self.model, self.ix
        robot_bodies = [b for b in range(1, m.nbody) if b != ix.object_body]
        robot_dofs = np.concatenate([ix.arm_dof, ix.hand_dof])
        self.dyn = DynamicsRandomizer(
            m, params.randomization.dynamics, robot_bodies, robot_dofs, ix.object_body
        )
        self.physics = SubstepPhysics(m, ix)
        # the per-step reads and writes as slices where the addresses are consecutive
        self.arm_q, self.arm_v = as_slice(ix.arm_qpos), as_slice(ix.arm_dof)
        self.ten, self.tips = as_slice(ix.tendons), as_slice(ix.tip_sites)
        self.ctrl = as_slice(np.concatenate([ix.kp_act, ix.kv_act, ix.hand_act]))
        self.q_lo = np.ascontiguousarray(ix.arm_range[:, 0])
        self.q_hi = np.ascontiguousarray(ix.arm_range[:, 1])
        for name in ("arm_q", "arm_v", "ten", "tips", "ctrl"):
            if not isinstance(getattr(self, name), slice):
                raise ValueError(f"scene '{variant.name}': {name} addresses are not consecutive")
        self.views = DataViews(self.data, self)
