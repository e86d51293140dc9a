"""The interception correction of the ``*_corrected`` methods: the decoded catch pose moved
by IK (MuJoCo Jacobians) onto the predicted interception point, blended in over [0, t_c].
"""

from __future__ import annotations

import mujoco
import numpy as np

from kinocatch.manifold.interception import interception_target
from kinocatch.manifold.limits import project_limits
from kinocatch.manifold.model import ManifoldModel
from kinocatch.manifold.synthesis import Reference
from kinocatch.world.kinematics import solve_ik


class InterceptionCorrection:
    """Moves a reference's catch pose so that the palm meets the predicted object at t_c.

    The decoded catch pose misses the interception point by the manifold's error (a few cm at
    the palm).  IK with MuJoCo's Jacobians (:func:`kinematics.solve_ik`, position only,
    warm-started at and regularized towards the decoded catch pose ``q(t_c)``) finds the nearby
    pose whose palm sits on :func:`interception_target` at the decoded t_c.  The joint offset
    ``dq`` is blended in with a smoothstep ``w(t)`` over ``[0, t_c]`` (zero velocity at both
    ends) and held after t_c; ``qd`` gets ``w'(t) dq``.  The limit projection then runs again.
    ``ix``: the :class:`~kinocatch.world.assets.SceneIndex` of a scene with the arm (its model is
    used for kinematics only); ``model``: the manifold (its limits and catch sample).
    """

    def __init__(
        self,
        ix,
        model: ManifoldModel,
        offset: np.ndarray,
        g,
        iters: int,
        damping: float,
        rest_weight: float,
    ):
        self.mj_model, self.data = ix.model, mujoco.MjData(ix.model)
        self.site, self.qpos_adr, self.dof_adr = ix.palm_site, ix.arm_qpos, ix.arm_dof
        self.q_range, self.offset = ix.arm_range, np.asarray(offset, dtype=float)
        self.g, self.lim, self.k_c = np.asarray(g, dtype=float), model.lim, model.h_pre - 1
        self.iters, self.damping, self.rest_weight = iters, damping, rest_weight

    def __call__(self, ref: Reference, x0) -> Reference:
        x0 = np.asarray(x0, dtype=float).reshape(-1, 6)
        if x0.shape[0] != ref.q.shape[0]:
            raise ValueError(f"{x0.shape[0]} initial states for {ref.q.shape[0]} references")
        q, qd = ref.q.astype(float), ref.qd.astype(float)  # copies
        for b in range(q.shape[0]):
            t_c, times = float(ref.t_c[b]), ref.times[b]
            q_c = q[b, self.k_c].copy()
            target = interception_target(x0[b], t_c, self.g, self.offset)
            q_star, _, _ = solve_ik(
                self.mj_model,
                self.data,
                self.site,
                self.qpos_adr,
                self.dof_adr,
                q_c,
                self.q_range,
                target,
                None,
                iters=self.iters,
                damping=self.damping,
                q_rest=q_c,
                rest_weight=self.rest_weight,
            )
            dq = q_star - q_c
            u = np.clip(times / t_c, 0.0, 1.0)
            q[b] += (u * u * (3.0 - 2.0 * u))[:, None] * dq
            qd[b] += np.where(times < t_c, 6.0 * u * (1.0 - u) / t_c, 0.0)[:, None] * dq
        project_limits(q, qd, ref.times, self.lim)
        return Reference(q, qd, ref.t_c, ref.times, ref.mahalanobis, ref.out_of_distribution)
