"""Independent forward kinematics of the xArm7 from its standard DH table.

Used to check the hand-written MJCF (tests) and by the scripted catcher's bookkeeping; the
simulation itself uses MuJoCo's kinematics.
"""

from __future__ import annotations

import math

import numpy as np

from kinocatch.world.assets import as_slice

#: standard DH rows (d, alpha, a) in metres / radians
XARM7_DH = (
    (0.267, -np.pi / 2, 0.0),
    (0.0, np.pi / 2, 0.0),
    (0.293, np.pi / 2, 0.0525),
    (0.0, np.pi / 2, 0.0775),
    (0.3425, np.pi / 2, 0.0),
    (0.0, -np.pi / 2, 0.076),
    (0.097, 0.0, 0.0),
)
#: height of the arm's base frame above the floor (pedestal)
BASE_HEIGHT = 0.12


def dh_transform(d: float, alpha: float, a: float, theta: float) -> np.ndarray:
    """Homogeneous transform Rz(theta) Tz(d) Tx(a) Rx(alpha)."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def dh_fk(q, base_height: float = BASE_HEIGHT) -> list[np.ndarray]:
    """World transforms of DH frames 1..7 for joint angles ``q`` (7,)."""
    q = np.asarray(q, dtype=float)
    if q.shape != (7,):
        raise ValueError(f"q must have shape (7,), got {q.shape}")
    T = np.eye(4)
    T[2, 3] = base_height
    out = []
    for (d, alpha, a), th in zip(XARM7_DH, q, strict=True):
        T = T @ dh_transform(d, alpha, a, th)
        out.append(T.copy())
    return out


def site_rotation_target(
    normal: np.ndarray, down_hint: np.ndarray | None = None, fingers_down: bool = True
) -> np.ndarray:
    """Palm-site rotation whose z column is ``normal`` and whose "down" side follows ``down_hint``.

    The palm site's z axis is the palm normal, its x axis the thumb side and its -y axis the
    finger direction.  ``fingers_down``: fingers point along ``down_hint`` (world -z by default),
    so curled fingers form a hook under the object; otherwise the thumb side points down.
    """
    z = np.asarray(normal, dtype=float)
    z = z / np.linalg.norm(z)
    hint = np.array([0.0, 0.0, -1.0]) if down_hint is None else np.asarray(down_hint, dtype=float)
    x = hint - np.dot(hint, z) * z
    if np.linalg.norm(x) < 1e-6:  # normal parallel to the hint: any perpendicular axis
        x = np.cross(z, [1.0, 0.0, 0.0])
        if np.linalg.norm(x) < 1e-6:
            x = np.cross(z, [0.0, 1.0, 0.0])
    x = x / np.linalg.norm(x)
    if fingers_down:  # x was the finger direction: site y = -fingers, site x = y cross z
        y = -x
        x = np.cross(y, z)
    else:
        y = np.cross(z, x)
    return np.stack([x, y, z], axis=1)


def _orientation_error(R: np.ndarray, target: np.ndarray) -> np.ndarray:
    """``0.5 * sum_i R[:, i] x target[:, i]``, the three cross products in one pass.

    The same arithmetic as ``sum(np.cross(...))`` (each component a difference of two rounded
    products, the columns added left to right from 0), so the same bits, without ``np.cross``'s
    per-call overhead, which was most of the IK's time.
    """
    a0, a1, a2 = R
    b0, b1, b2 = target
    c = np.empty((3, 3))  # c[:, i] = R[:, i] x target[:, i]
    np.subtract(a1 * b2, a2 * b1, out=c[0])
    np.subtract(a2 * b0, a0 * b2, out=c[1])
    np.subtract(a0 * b1, a1 * b0, out=c[2])
    return 0.5 * (((0 + c[:, 0]) + c[:, 1]) + c[:, 2])


def solve_ik(
    model,
    data,
    site_id: int,
    qpos_adr: np.ndarray,
    dof_adr: np.ndarray,
    q_init: np.ndarray,
    q_range: np.ndarray,
    target_pos: np.ndarray,
    target_rot: np.ndarray | None,
    iters: int = 60,
    damping: float = 0.05,
    rot_weight: float = 0.3,
    q_rest: np.ndarray | None = None,
    rest_weight: float = 0.02,
    pos_tol: float = 1e-3,
    rot_tol: float = 1e-2,
) -> tuple[np.ndarray, float, float]:
    """Damped least-squares IK of one site with MuJoCo's Jacobians (``mj_jacSite``).

    Stops once the position error is below ``pos_tol`` (m) and the orientation error below
    ``rot_tol`` (rad).  Works on a scratch ``data`` (its qpos is overwritten).  Returns
    (q, position error m, orientation error rad).
    """
    import mujoco

    q = np.array(q_init, dtype=float)
    jacp = np.zeros((3, model.nv))
    jacr = np.zeros((3, model.nv))
    q_rest = q if q_rest is None else np.asarray(q_rest, dtype=float)
    qpos_adr = as_slice(qpos_adr)  # (dof_adr stays an index array: J's memory layout, and so
    # the BLAS path of J @ J.T and its last bits, depend on it)
    q_lo, q_hi = q_range[:, 0], q_range[:, 1]
    if target_rot is not None:
        target_rot = np.asarray(target_rot, dtype=float)
    ridge = damping**2 * np.eye(3 if target_rot is None else 6)
    eye_q = np.eye(len(q))
    pos_err = rot_err = np.inf
    for _ in range(iters):
        data.qpos[qpos_adr] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        p = data.site_xpos[site_id]
        e_p = target_pos - p
        pos_err = math.sqrt(e_p.dot(e_p))  # == np.linalg.norm
        if target_rot is not None:
            R = data.site_xmat[site_id].reshape(3, 3)
            # axis-angle error (small-angle form): 0.5 * sum_i r_i x r*_i
            e_r = _orientation_error(R, target_rot)
            rot_err = float(np.arcsin(min(1.0, math.sqrt(e_r.dot(e_r)))))
        mujoco.mj_jacSite(model, data, jacp, jacr, site_id)
        Jp = jacp[:, dof_adr]
        if target_rot is not None:
            J = np.vstack([Jp, rot_weight * jacr[:, dof_adr]])
            e = np.concatenate([e_p, rot_weight * e_r])
        else:
            J, e = Jp, e_p
        if pos_err < pos_tol and (target_rot is None or rot_err < rot_tol):
            break
        JJt = J @ J.T + ridge
        dq = J.T @ np.linalg.solve(JJt, e)
        # secondary task: stay near the rest posture (null-space projection)
        N = eye_q - J.T @ np.linalg.solve(JJt, J)
        dq += N @ (rest_weight * (q_rest - q))
        n = math.sqrt(dq.dot(dq))
        if n > 0.3:
            dq *= 0.3 / n
        q = np.minimum(np.maximum(q + dq, q_lo), q_hi)  # == np.clip
    return q, pos_err, rot_err
