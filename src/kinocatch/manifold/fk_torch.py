"""Differentiable forward kinematics of the arm in torch, read off the compiled MuJoCo model.

The kinematic chain from the world to a site (the palm) is taken from ``MjModel`` itself (body
offsets, body orientations, hinge axes and anchors), so it matches the MJCF by construction; a
test checks it against ``mj_kinematics`` to 1e-6 m over random joint configurations.  Only the
arm's hinge joints move; everything else (the base, the hand's fixed mount) is a constant offset.
:meth:`ArmFK.positions` walks the same chain in numpy, for callers that need no gradient and make
many small calls (the latent search), where torch's per-operation overhead would dominate.
"""

from __future__ import annotations

import mujoco
import numpy as np
import torch


def _quat_to_mat(q: np.ndarray) -> np.ndarray:
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, np.asarray(q, dtype=float))
    return m.reshape(3, 3)


_NUMPY_CONSTANTS = ("offsets", "rots", "anchors", "cross", "cross_sq", "site_pos")


class ArmFK(torch.nn.Module):
    """``forward(q) -> (pos, rot)`` of one site for joint angles ``q`` (..., 7), float64."""

    def __init__(self, model: mujoco.MjModel, site_id: int, qpos_adr: np.ndarray):
        super().__init__()
        chain = []
        b = int(model.site_bodyid[site_id])
        while b > 0:
            chain.append(b)
            b = int(model.body_parentid[b])
        chain.reverse()
        adr = [int(a) for a in qpos_adr]
        offsets, rots, axes, anchors, jidx = [], [], [], [], []
        for body in chain:
            offsets.append(model.body_pos[body])
            rots.append(_quat_to_mat(model.body_quat[body]))
            j0, nj = int(model.body_jntadr[body]), int(model.body_jntnum[body])
            j_ids = list(range(j0, j0 + nj)) if nj > 0 else []
            if len(j_ids) > 1:
                raise ValueError(f"body {model.body(body).name} has several joints")
            if j_ids:
                j = j_ids[0]
                if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                    raise ValueError(f"joint {model.joint(j).name} is not a hinge")
                if int(model.jnt_qposadr[j]) not in adr:
                    raise ValueError(f"joint {model.joint(j).name} is not one of the arm joints")
                jidx.append(adr.index(int(model.jnt_qposadr[j])))
                axes.append(model.jnt_axis[j])
                anchors.append(model.jnt_pos[j])
            else:
                jidx.append(-1)
                axes.append(np.zeros(3))
                anchors.append(np.zeros(3))
        f64 = torch.float64
        self.register_buffer("offsets", torch.tensor(np.array(offsets), dtype=f64))
        self.register_buffer("rots", torch.tensor(np.array(rots), dtype=f64))
        self.register_buffer("axes", torch.tensor(np.array(axes), dtype=f64))
        self.register_buffer("anchors", torch.tensor(np.array(anchors), dtype=f64))
        self.jidx = jidx
        # each hinge's cross-product matrix K and K @ K, for Rodrigues' formula (constants)
        K = torch.stack([self._cross_matrix(a) for a in self.axes])
        self.register_buffer("cross", K)
        self.register_buffer("cross_sq", K @ K)
        self.register_buffer("eye3", torch.eye(3, dtype=f64))
        self.register_buffer("site_pos", torch.tensor(model.site_pos[site_id], dtype=f64))
        self.register_buffer(
            "site_rot", torch.tensor(_quat_to_mat(model.site_quat[site_id]), dtype=f64)
        )
        # the same constants as numpy arrays, for positions()
        self._np = {k: getattr(self, k).numpy().copy() for k in _NUMPY_CONSTANTS}

    @classmethod
    def palm(cls, ix) -> ArmFK:
        """The palm site's kinematics for a scene's :class:`~kinocatch.world.assets.SceneIndex`."""
        return cls(ix.model, ix.palm_site, ix.arm_qpos)

    @staticmethod
    def _cross_matrix(k: torch.Tensor) -> torch.Tensor:
        """``K`` with ``K @ v == k x v`` for an axis ``k`` (3,)."""
        return torch.stack(
            [
                torch.stack([torch.zeros_like(k[0]), -k[2], k[1]]),
                torch.stack([k[2], torch.zeros_like(k[0]), -k[0]]),
                torch.stack([-k[1], k[0], torch.zeros_like(k[0])]),
            ]
        )

    def _axis_rot(self, i: int, angle: torch.Tensor) -> torch.Tensor:
        """Rodrigues rotation about the unit axis of chain body ``i`` by ``angle`` (...)."""
        s, c = torch.sin(angle)[..., None, None], torch.cos(angle)[..., None, None]
        return self.eye3 + s * self.cross[i] + (1 - c) * self.cross_sq[i]

    def forward(self, q: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        q = torch.as_tensor(q, dtype=torch.float64)
        lead = q.shape[:-1]
        R = torch.eye(3, dtype=q.dtype).expand(*lead, 3, 3)
        p = torch.zeros(*lead, 3, dtype=q.dtype)
        for i, j in enumerate(self.jidx):
            p = p + (R @ self.offsets[i][:, None])[..., 0]
            R = R @ self.rots[i]
            if j >= 0:
                a = self.anchors[i]
                Rj = self._axis_rot(i, q[..., j])
                # rotation about the anchor: p += R (a - Rj a)
                p = p + (R @ (a - (Rj @ a[:, None])[..., 0])[..., None])[..., 0]
                R = R @ Rj
        p = p + (R @ self.site_pos[:, None])[..., 0]
        return p, R @ self.site_rot

    def positions(self, q: np.ndarray) -> np.ndarray:
        """The site's position (..., 3) for joint angles ``q`` (..., 7), in numpy (float64).

        The chain of :meth:`forward` without torch: equal to its positions up to the rounding of
        a different summation order (a few 1e-16 m), and several times faster on the small
        batches of the latent search.  No gradient.
        """
        c = self._np
        q = np.asarray(q, dtype=np.float64)
        lead = q.shape[:-1]
        eye = np.eye(3)
        R = np.broadcast_to(eye, (*lead, 3, 3))
        p = np.zeros((*lead, 3))
        for i, j in enumerate(self.jidx):
            p = p + R @ c["offsets"][i]
            R = R @ c["rots"][i]
            if j >= 0:
                a = c["anchors"][i]
                s, co = np.sin(q[..., j])[..., None, None], np.cos(q[..., j])[..., None, None]
                Rj = eye + s * c["cross"][i] + (1 - co) * c["cross_sq"][i]
                p = p + (R @ (a - Rj @ a)[..., None])[..., 0]
                R = R @ Rj
        return p + R @ c["site_pos"]
