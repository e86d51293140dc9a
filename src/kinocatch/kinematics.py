"""Independent forward kinematics of the xArm7 from its standard DH table (SPEC 3.1).

Used to check the hand-written MJCF (tests) and by the scripted catcher's bookkeeping; the
simulation itself uses MuJoCo's kinematics.
"""

from __future__ import annotations

import numpy as np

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
