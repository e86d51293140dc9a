"""One compiled scene per object variant: model, data, index and the helpers the env steps
with (dynamics randomizer, the substep physics and its readings, slices of the per-step reads and
writes).
"""

from __future__ import annotations

import mujoco
import numpy as np

from kinocatch.params import Params
from kinocatch.world.assets import SceneIndex, as_slice, build_model
from kinocatch.world.randomization import DynamicsRandomizer
from kinocatch.world.substeps import SubstepPhysics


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
