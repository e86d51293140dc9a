"""The online-optimization baseline (``online_opt``): a direct-transcription catch planner.

Given the estimated initial object state, the interception instant ``t_c`` is where the ballistic
path passes closest to a nominal catch point; CasADi + IPOPT then solve for joint positions and
velocities at ``n_nodes`` nodes over ``[0, t_c]`` (trapezoidal integration, joint position,
velocity and acceleration limits, start at the current state) minimizing squared accelerations
plus terminal costs: palm position at the object (offset by its radius along the incoming
direction), palm normal against the incoming velocity, and palm velocity matched to a fraction
of the object's.  After ``t_c`` the reference keeps moving with the object and decelerates to
rest (cushioning).  The forward kinematics is the same MuJoCo-derived chain as
:class:`kinocatch.manifold.fk_torch.ArmFK`, written symbolically.  The previous solution
warm-starts the next solve of the same episode; :meth:`OnlineOptPlanner.reset` (called at every
episode start) makes the first solve start from rest at the current joint state, so an episode
never depends on the ones before it.  The solve time is recorded per plan.
"""

from __future__ import annotations

import time

import casadi as ca
import numpy as np

from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.synthesis import Reference
from kinocatch.params import OnlineOptParams
from kinocatch.world.throws import ballistic_positions, ballistic_state


def _rot(axis: np.ndarray, angle):
    k = [float(a) for a in axis]
    K = ca.DM([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return ca.DM.eye(3) + ca.sin(angle) * K + (1 - ca.cos(angle)) * (K @ K)


def casadi_fk(fk: ArmFK) -> ca.Function:
    """Symbolic palm position, rotation and position Jacobian from the torch FK's chain."""
    q = ca.SX.sym("q", 7)
    R = ca.SX.eye(3)
    p = ca.SX.zeros(3)
    off, rots = fk.offsets.numpy(), fk.rots.numpy()
    axes, anchors = fk.axes.numpy(), fk.anchors.numpy()
    for i, j in enumerate(fk.jidx):
        p = p + R @ ca.DM(off[i])
        R = R @ ca.DM(rots[i])
        if j >= 0:
            Rj = _rot(axes[i], q[j])
            a = ca.DM(anchors[i])
            p = p + R @ (a - Rj @ a)
            R = R @ Rj
    p = p + R @ ca.DM(fk.site_pos.numpy())
    R = R @ ca.DM(fk.site_rot.numpy())
    return ca.Function("palm_fk", [q], [p, R, ca.jacobian(p, q)])


class OnlineOptPlanner:
    """Direct transcription with IPOPT; ``plan(x0, q0, radius)`` -> Reference, solve time."""

    def __init__(
        self,
        cfg: OnlineOptParams,
        fk: ArmFK,
        q_range: np.ndarray,
        vmax: float,
        amax: float,
        g,
        nominal_catch_point,
        min_catch_time: float,
        max_time: float,
    ):
        self.cfg, self.g = cfg, np.asarray(g, dtype=float)
        self.nominal = np.asarray(nominal_catch_point, dtype=float)
        self.t_window = (min_catch_time, max_time)
        N = cfg.n_nodes
        f = casadi_fk(fk)
        opti = ca.Opti()
        Q = opti.variable(7, N + 1)
        V = opti.variable(7, N + 1)
        self.p_q0, self.p_v0 = opti.parameter(7), opti.parameter(7)
        self.p_target, self.p_normal = opti.parameter(3), opti.parameter(3)
        self.p_vobj, self.p_dt = opti.parameter(3), opti.parameter()
        opti.subject_to(Q[:, 0] == self.p_q0)
        opti.subject_to(V[:, 0] == self.p_v0)
        cost = 0
        for k in range(N):
            opti.subject_to(Q[:, k + 1] == Q[:, k] + 0.5 * self.p_dt * (V[:, k] + V[:, k + 1]))
            acc = (V[:, k + 1] - V[:, k]) / self.p_dt
            opti.subject_to(opti.bounded(-amax, acc, amax))
            cost += cfg.w_acc * ca.sumsqr(acc) * self.p_dt
        opti.subject_to(opti.bounded(-vmax, ca.vec(V), vmax))
        for j in range(7):
            opti.subject_to(opti.bounded(q_range[j, 0], Q[j, :], q_range[j, 1]))
        pN, RN, Jp = f(Q[:, N])
        cost += cfg.w_pos * ca.sumsqr(pN - self.p_target)
        cost += cfg.w_normal * ca.sumsqr(RN[:, 2] - self.p_normal)
        cost += cfg.w_vel * ca.sumsqr(Jp @ V[:, N] - cfg.velocity_match * self.p_vobj)
        opti.minimize(cost)
        opti.solver(
            "ipopt",
            {"print_time": False},
            {
                "print_level": 0,
                "max_iter": cfg.max_iter,
                "sb": "yes",
                "tol": cfg.tol,
                "acceptable_tol": 10 * cfg.tol,
            },
        )
        self.opti, self.Q, self.V = opti, Q, V
        self._warm: tuple[np.ndarray, np.ndarray] | None = None
        self.solve_times_ms: list[float] = []

    def reset(self) -> None:
        """Forget the previous solution: the next solve starts from rest at ``q0``."""
        self._warm = None

    def interception(self, x0: np.ndarray) -> float:
        t = np.linspace(*self.t_window, 200)
        p = ballistic_positions(x0, t, self.g)
        return float(t[int(np.argmin(np.linalg.norm(p - self.nominal, axis=1)))])

    def plan(self, x0, q0: np.ndarray, radius: float, t_now: float = 0.0):
        """Reference from time ``t_now`` (at rest at ``q0``) through t_c; returns (ref, ms)."""
        x0 = np.asarray(x0, dtype=float)
        if x0.shape != (6,) or not np.all(np.isfinite(x0)):
            raise ValueError(f"initial object state must be 6 finite numbers, got {x0}")
        cfg, N = self.cfg, self.cfg.n_nodes
        t_c = max(self.interception(x0), t_now + 0.1)
        xc = ballistic_state(x0, t_c, self.g)
        v_hat = xc[3:] / np.linalg.norm(xc[3:])
        o = self.opti
        o.set_value(self.p_q0, q0)
        o.set_value(self.p_v0, np.zeros(7))
        o.set_value(self.p_target, xc[:3] + v_hat * (radius + cfg.standoff_m))
        o.set_value(self.p_normal, -v_hat)
        o.set_value(self.p_vobj, xc[3:])
        o.set_value(self.p_dt, (t_c - t_now) / N)
        if self._warm is not None:
            o.set_initial(self.Q, self._warm[0])
            o.set_initial(self.V, self._warm[1])
        else:
            o.set_initial(self.Q, np.repeat(q0[:, None], N + 1, axis=1))
            o.set_initial(self.V, 0.0)
        t0 = time.perf_counter()
        try:
            sol = o.solve()
            Qs, Vs = np.asarray(sol.value(self.Q)), np.asarray(sol.value(self.V))
        except RuntimeError:  # not converged: use the last iterate (still a valid reference)
            Qs, Vs = np.asarray(o.debug.value(self.Q)), np.asarray(o.debug.value(self.V))
        ms = (time.perf_counter() - t0) * 1e3
        self.solve_times_ms.append(ms)
        self._warm = (Qs, Vs)
        # after t_c: keep moving with the object and brake to rest over post_time_s
        n_post = cfg.n_post
        tp = np.linspace(0, cfg.post_time_s, n_post + 1)[1:]
        decay = np.clip(1 - tp / cfg.post_time_s, 0, 1)
        vN = Vs[:, -1]
        q_post = Qs[:, -1][None] + vN[None] * (tp - 0.5 * tp**2 / cfg.post_time_s)[:, None]
        times = np.concatenate([np.linspace(t_now, t_c, N + 1), t_c + tp])
        q = np.concatenate([Qs.T, q_post])
        qd = np.concatenate([Vs.T, vN[None] * decay[:, None]])
        ref = Reference(
            q[None],
            qd[None],
            np.array([t_c]),
            times[None],
            np.full(1, np.nan),
            np.zeros(1, dtype=bool),
        )
        return ref, ms
