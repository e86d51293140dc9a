"""Online synthesis: initial object state -> timed reference trajectory, in one call.

:class:`Synthesizer` exports the condition map and decoder of a fitted
:class:`~kinocatch.manifold.model.ManifoldModel` to a plain numpy forward pass (torch's per-call
overhead is larger than the whole network at batch size 1), answers single and batched queries,
rejects NaN/inf and wrong shapes, and flags initial states outside the training distribution
(Mahalanobis distance of ``x_o0`` beyond ``ood_threshold``).  :meth:`Synthesizer.refine`
optionally polishes the latent with natural-gradient steps on the interception error
(differentiable-free: one batched forward over 2d finite-difference points, the palm from the
numpy path of the FK, :meth:`~kinocatch.manifold.fk_torch.ArmFK.positions`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from scipy.special import expit

from kinocatch.manifold.dataset import N_JOINTS, time_grid
from kinocatch.manifold.interception import velocity_frames
from kinocatch.manifold.limits import project_limits, project_limits_time_major
from kinocatch.manifold.model import ManifoldModel
from kinocatch.world.throws import ballistic_states


@dataclass
class Reference:
    """A batch of timed reference trajectories."""

    q: np.ndarray  # (B, H, 7) rad
    qd: np.ndarray  # (B, H, 7) rad/s
    t_c: np.ndarray  # (B,) interception time, s after launch
    times: np.ndarray  # (B, H) sample times, s after launch
    mahalanobis: np.ndarray  # (B,)
    out_of_distribution: np.ndarray  # (B,) bool

    def __getitem__(self, k: int) -> Reference:
        return Reference(
            self.q[k : k + 1],
            self.qd[k : k + 1],
            self.t_c[k : k + 1],
            self.times[k : k + 1],
            self.mahalanobis[k : k + 1],
            self.out_of_distribution[k : k + 1],
        )


BATCH_PRECISIONS = ("float32", "bfloat16")


def _silu_(x: np.ndarray) -> np.ndarray:
    """SiLU in place, ``x * sigmoid(x)``: two ufunc calls (scipy's ``expit`` is one)."""
    return np.multiply(x, expit(x), out=x)


def _export(seq: torch.nn.Sequential, dtype) -> list[list]:
    """``[W (in, out), b (out,), activation]`` per linear layer of a Linear/SiLU stack."""
    mods = list(seq)
    out = []
    for i, m in enumerate(mods):
        if isinstance(m, torch.nn.Linear):
            act = i + 1 < len(mods) and not isinstance(mods[i + 1], torch.nn.Linear)
            if act and not isinstance(mods[i + 1], torch.nn.SiLU):
                raise TypeError(f"only SiLU activations can be exported, got {mods[i + 1]}")
            out.append(
                [
                    m.weight.detach().numpy().T.astype(np.float64).copy(),
                    m.bias.detach().numpy().astype(np.float64).copy(),
                    act,
                ]
            )
    return out


def _forward(layers, h: np.ndarray) -> np.ndarray:
    for W, b, act in layers:
        h = h @ W
        h += b
        if act:
            _silu_(h)
    return h


class Synthesizer:
    """Numpy forward pass of ``xi = G(M(c), c)`` with validation, limits and an OOD flag.

    At export the normalizations are folded into the weights: the condition's mean/std into the
    first layers of M and of the decoder (whose first layer is split into its latent and
    condition parts, so no concatenation at query time), the output's scale/mean into the last
    decoder layer.  The forward pass then is matmuls, bias adds and in-place SiLUs in ``dtype``.
    """

    def __init__(
        self,
        model: ManifoldModel,
        ood_threshold: float,
        dtype=np.float32,
        batch_precision: str = "float32",
        batch_min: int = 64,
    ):
        if batch_precision not in BATCH_PRECISIONS:
            raise ValueError(
                f"batch_precision must be one of {BATCH_PRECISIONS}, got {batch_precision!r}"
            )
        if batch_min < 1:
            raise ValueError(f"batch_min must be >= 1, got {batch_min}")
        self.model = model
        self.dtype = dtype
        self.threshold = float(ood_threshold)
        n = model.norm
        mu, inv = np.asarray(n.c_mean, float), 1.0 / np.asarray(n.c_std, float)
        self.xi_mean = n.xi_mean.astype(dtype)
        self.xi_scale = n.xi_scale.astype(dtype)
        d = model.config["latent_dim"]

        def fold_in(W, b):  # layer on normalized c -> layer on raw c
            return inv[:, None] * W, b - (mu * inv) @ W

        cmap = _export(model.net.cmap, np.float64)
        cmap[0][0], cmap[0][1] = fold_in(cmap[0][0], cmap[0][1])
        dec = _export(model.net.dec, np.float64)
        W0, b0, act0 = dec[0]
        Wc, bc = fold_in(W0[d:], b0)
        sc = np.concatenate([n.xi_scale, [n.tc_std]])
        mean_out = np.concatenate([n.xi_mean, [n.tc_mean]])
        self.batch_precision, self.batch_min = batch_precision, int(batch_min)
        self._batch = self._export_batch(cmap, W0[:d], Wc, bc, dec[1:], sc, mean_out)
        dec[-1][0] = dec[-1][0] * sc[None, :]
        dec[-1][1] = dec[-1][1] * sc + mean_out
        cast = [[W.astype(dtype), b.astype(dtype), a] for W, b, a in cmap]
        self.map_layers = cast
        self.dec_in = (W0[:d].astype(dtype), Wc.astype(dtype), bc.astype(dtype), act0)
        self.dec_layers = [[W.astype(dtype), b.astype(dtype), a] for W, b, a in dec[1:]]
        self._fused = self._export_fused(cmap, W0[:d], Wc, bc, act0)
        self.D = model.config["dim"]
        self.H = model.horizon
        cov = np.asarray(model.config["cond_cov"]) + 1e-9 * np.eye(6)
        self.cond_mean = np.asarray(model.config["cond_mean"])
        # ||x - mean||_P with P = L L^T is ||(x - mean) @ L||: one matmul, no quadratic form
        self._cond_chol = np.linalg.cholesky(np.linalg.inv(cov))
        self.grid_cfg = model.grid
        # time_grid(t_c) = t_c * scale + offset (pre part scales with t_c, post part shifts)
        g0, g1 = (time_grid(t, self.grid_cfg) for t in (0.0, 1.0))
        self._grid_offset, self._grid_scale = g0, g1 - g0

    def _export_fused(self, cmap, Wz, Wc, bc, act0) -> tuple:
        """The single-query form of ``G(M(c), c)``'s first layers, with ``M`` folded in.

        ``M``'s last layer is linear and feeds the decoder's latent weights ``Wz`` only, so the
        two are one matrix; ``M``'s first layer and the decoder's condition weights ``Wc`` both
        read the raw state, so they are one matmul (``W_in``).  Fewer numpy calls per query
        (:meth:`_decode_fused`); the same function up to float rounding.
        """
        *m_act, (W_last, b_last, _) = cmap
        W_zd, b_dec = W_last @ Wz, b_last @ Wz + bc
        if m_act:
            (W_first, b_first, _), *m_hidden = m_act
            W_in = np.hstack([W_first, Wc])
            b_in = np.concatenate([b_first, b_dec])
            n_map = W_first.shape[1]
        else:  # a linear M: the whole first decoder layer reads the state
            W_in, b_in, n_map, m_hidden = Wc + W_zd, b_dec, 0, []
        dt = self.dtype
        return (
            W_in.astype(dt),
            b_in.astype(dt),
            n_map,
            [[W.astype(dt), b.astype(dt), a] for W, b, a in m_hidden],
            W_zd.astype(dt),
            act0,
        )

    def _decode_fused(self, x: np.ndarray) -> np.ndarray:
        """Network output ``[xi, t_c]`` (..., D+1) for validated state(s) ``x`` (6,) or (B, 6)."""
        W_in, b_in, n_map, m_hidden, W_zd, act0 = self._fused
        u = x.astype(self.dtype) @ W_in
        u += b_in
        h = u[..., n_map:]  # the decoder's first layer, condition part (+ all biases)
        if n_map:
            a = _forward(m_hidden, _silu_(u[..., :n_map]))
            h += a @ W_zd
        if act0:
            _silu_(h)
        return _forward(self.dec_layers, h)

    def _export_batch(self, cmap, Wz, Wc, bc, dec, scale, mean) -> dict:
        """Torch tensors of the batched forward pass (see :meth:`_decode_batch`)."""
        hi = torch.float64 if self.dtype == np.float64 else torch.float32
        lo = torch.bfloat16 if self.batch_precision == "bfloat16" else hi

        def t(a, dt=hi):
            return torch.tensor(np.ascontiguousarray(a), dtype=dt)

        W_out, b_out, _ = dec[-1]  # scaled, but without the mean: centred in low precision
        W_out, b_out = W_out * scale[None, :], b_out * scale
        return {
            # the first layer sees the raw state: it stays in ``dtype``, the rest may not
            "map": [
                (t(W, hi if k == 0 else lo), t(b, hi if k == 0 else lo), a)
                for k, (W, b, a) in enumerate(cmap)
            ],
            "Wz": t(Wz),
            "Wc": t(Wc),
            "bc": t(bc),
            "hidden": [(t(W, lo), t(b, lo)) for W, b, _ in dec[:-1]],
            "W_out_T": t(W_out.T, lo),  # (D+1, hidden)
            "b_out": t(b_out[:, None], lo),
            "mean": mean[:, None].astype(self.dtype),
            "low": lo,
            "high": hi,
        }

    def _decode_batch(self, x: np.ndarray) -> np.ndarray:
        """``G(M(c), c)`` for a validated batch ``x`` (B, 6) as time-major ``(D+1, B)`` array.

        Torch (one call per layer, MKL / oneDNN).  The condition map and the decoder's first
        layer run in ``dtype``; the hidden and output layers in ``batch_precision``: bfloat16
        uses the CPU's matrix units where it has them (AMX), at about 3 significant digits.  The
        output layer is applied transposed, so rows are the channels of ``xi`` (time-major) and
        the limit projection runs SIMD over the batch.
        """
        P = self._batch
        F = torch.nn.functional
        with torch.no_grad():
            xt = torch.from_numpy(np.ascontiguousarray(x, dtype=self.dtype))
            h = xt
            for k, (W, b, act) in enumerate(P["map"]):
                h = torch.addmm(b, h, W)
                if act:
                    F.silu(h, inplace=True)
                if k == 0:
                    h = h.to(P["low"])
            h = torch.addmm(P["bc"], xt, P["Wc"]).addmm_(h.to(P["high"]), P["Wz"])
            h = F.silu(h.to(P["low"]), inplace=True)
            for W, b in P["hidden"]:
                h = F.silu(torch.addmm(b, h, W), inplace=True)
            out = torch.addmm(P["b_out"], P["W_out_T"], h.T).to(P["high"]).numpy()  # (D+1, B)
        out += P["mean"]
        return out

    def _synthesize_batch(self, x: np.ndarray) -> Reference:
        out = self._decode_batch(x)
        B, d = x.shape[0], self.H * N_JOINTS
        qt = out[:d].reshape(self.H, N_JOINTS, B)
        qdt = out[d : 2 * d].reshape(self.H, N_JOINTS, B)
        tc, times = self._timing(out[2 * d])
        project_limits_time_major(qt, qdt, times, self.model.lim)
        return self._flagged(x, qt.transpose(2, 0, 1), qdt.transpose(2, 0, 1), tc, times)

    def _timing(self, tc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Decoded t_c (B,) floored at 0.05 s, and the sample times (B, H) on its grid."""
        tc = np.maximum(tc.astype(float), 0.05)
        return tc, tc[:, None] * self._grid_scale + self._grid_offset  # == time_grid, vectorized

    def _flagged(self, x, q, qd, tc, times) -> Reference:
        """The projected trajectories as a :class:`Reference`, with the OOD flags of ``x``."""
        m = self._mahalanobis(x)
        return Reference(q, qd, tc, times, m, m > self.threshold)

    # ---------------------------------------------------------------------------------------
    def _check(self, x0) -> np.ndarray:
        x = np.asarray(x0, dtype=float)
        if x.ndim == 1:
            x = x[None]
        if x.ndim != 2 or x.shape[1] != 6:
            raise ValueError(
                f"initial object state must have shape (6,) or (B, 6), got {np.shape(x0)}"
            )
        if not np.isfinite(x).all():
            raise ValueError("initial object state contains NaN or inf")
        return x

    def _mahalanobis(self, x: np.ndarray) -> np.ndarray:
        y = (x - self.cond_mean) @ self._cond_chol
        y *= y
        return np.sqrt(y.sum(axis=1))

    def mahalanobis(self, x0) -> np.ndarray:
        """Mahalanobis distance (B,) of initial state(s) from the training conditions."""
        return self._mahalanobis(self._check(x0))

    def decode_raw(self, x: np.ndarray, z: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
        """Flat xi (B, D) and t_c (B,) for validated states ``x`` (latent from M unless ``z``)."""
        xf = x.astype(self.dtype)
        if z is None:
            z = _forward(self.map_layers, xf)
        Wz, Wc, bc, act = self.dec_in
        h = z.astype(self.dtype) @ Wz
        h += xf @ Wc
        h += bc
        if act:
            _silu_(h)
        out = _forward(self.dec_layers, h)
        return out[:, : self.D], out[:, self.D], z

    def fast_xi(self, x0: np.ndarray) -> np.ndarray:
        """The bare network for one validated state (6,): the flat xi (D,) only, no checks."""
        return self._decode_fused(x0)[: self.D]

    def _reference(self, x: np.ndarray, xi: np.ndarray, tc: np.ndarray) -> Reference:
        B = x.shape[0]
        d = self.H * N_JOINTS
        # contiguous copies: the projection's passes run ~3x faster than on strided views
        q = np.ascontiguousarray(xi[:, :d]).reshape(B, self.H, N_JOINTS)
        qd = np.ascontiguousarray(xi[:, d:]).reshape(B, self.H, N_JOINTS)
        tc, times = self._timing(tc)
        project_limits(q, qd, times, self.model.lim)
        return self._flagged(x, q, qd, tc, times)

    def synthesize(self, x0, z=None) -> Reference:
        """Reference trajectory (or a batch) for initial object state(s) ``x0`` (6,) / (B, 6).

        The latent is ``M(c)`` unless ``z`` ((d,) or (B, d)) is given, e.g. an encoding
        ``E(xi, c)`` of a stored trajectory (its reconstruction then gets the same projection and
        timing as a synthesized one).  ``q``, ``qd`` come back in ``dtype`` (float32 by default),
        projected onto the joint position, velocity and acceleration limits
        (:func:`kinocatch.manifold.limits.project_limits`).
        """
        x = self._check(x0)
        if z is not None:
            z = self._check_latent(z, x.shape[0])
            xi, tc, _ = self.decode_raw(x, z)
            return self._reference(x, xi, tc)
        B = x.shape[0]
        if B >= self.batch_min:
            return self._synthesize_batch(x)
        out = self._decode_fused(x[0] if B == 1 else x).reshape(B, -1)  # 1-D: numpy's GEMV
        return self._reference(x, out[:, : self.D], out[:, self.D])

    def _check_latent(self, z, batch: int) -> np.ndarray:
        """A latent (d,) or (batch, d) as a finite (batch, d) array, else ``ValueError``."""
        z = np.asarray(z, dtype=float)
        z = z[None] if z.ndim == 1 else z
        d = self.model.config["latent_dim"]
        if z.shape != (batch, d):
            raise ValueError(f"latent must have shape ({d},) or ({batch}, {d}), got {z.shape}")
        if not np.isfinite(z).all():
            raise ValueError("latent contains NaN or inf")
        return z

    # ---------------------------------------------------------------------------------------
    def refine(
        self,
        x0,
        fk,
        g: np.ndarray,
        target_offset: np.ndarray,
        steps: int,
        rho: float,
        lam: float,
        beta: float,
        eps: float,
        impact_weight: float = 0.0,
        halvings: int = 0,
    ) -> Reference:
        """Latent refinement z <- z - t (G(z; c) + lam I)^-1 grad J, one state at a time.

        ``J(z) = ||palm(q(t_c)) - (p_obj(t_c) + F(v_obj) target_offset)||^2 + beta * C_dyn
        + impact_weight * ||v_obj(t_c) - v_palm(t_c)||^2`` with the palm from the FK's numpy path
        ``fk``, ``p_obj`` / ``v_obj`` the ballistic prediction from ``x0`` and ``F`` the frame
        of :func:`velocity_frame` (``target_offset``: the dataset's mean palm offset from the
        object at t_c in that frame); ``C_dyn`` the squared excess over the velocity limit; the
        last term the reference's relative contact speed (the palm's velocity at t_c from the
        decoded joint velocity, by a central difference of the FK along it), which is what sets
        the first impact's peak.  The gradient and the decoder Jacobian (for G = J^T W J) come
        from one batched forward over 2d central differences.

        The step size ``t`` starts at ``rho`` and is halved (at most ``halvings`` times) until
        the step lowers ``J``; a step that lowers it at no size ends the refinement, so the
        latent returned is never worse by ``J`` than ``M(c)``.  (Without the search, ``halvings
        = 0`` takes every full step, as a fixed-step natural gradient does.)
        """
        x = self._check(x0)
        refs = []
        w = np.concatenate(
            [
                np.full(self.H * N_JOINTS, self.model.config.get("w_q", 1.0)),
                np.full(self.H * N_JOINTS, self.model.config.get("w_qd", 0.5)),
            ]
        )
        qd_max = self.model.lim.qd_max
        for row in x:
            cost_args = (row, fk, g, target_offset, beta, qd_max, impact_weight)
            xr = row[None]
            _, _, z = self.decode_raw(xr)
            z = z.astype(float)
            d = z.shape[1]
            for _ in range(steps):
                E = np.concatenate([np.zeros((1, d)), np.eye(d) * eps, -np.eye(d) * eps])
                zs = z + E  # (2d+1, d)
                xi, tc, _ = self.decode_raw(np.repeat(xr, len(zs), 0), zs)
                cost = self._cost(xi, tc, *cost_args)
                grad = (cost[1 : d + 1] - cost[d + 1 :]) / (2 * eps)
                xin = (xi - self.xi_mean) / self.xi_scale
                Jd = (xin[1 : d + 1] - xin[d + 1 :]).T / (2 * eps)  # (D, d)
                Gm = (Jd * w[:, None]).T @ Jd / self.D
                step = np.linalg.solve(Gm + lam * np.eye(d), grad)[None]
                z_new = self._descend(xr, z, step, cost[0], rho, halvings, cost_args)
                if z_new is None:
                    break
                z = z_new
            xi, tc, _ = self.decode_raw(xr, z)
            refs.append(self._reference(xr, xi, tc))
        return Reference(
            *(
                np.concatenate([getattr(r, f) for r in refs])
                for f in ("q", "qd", "t_c", "times", "mahalanobis", "out_of_distribution")
            )
        )

    def _descend(self, xr, z, step, cost0, rho, halvings, cost_args) -> np.ndarray | None:
        """``z - t step`` for the largest ``t = rho / 2^k`` (``k <= halvings``) whose cost is
        below ``cost0``; without halvings the full step, taken unchecked; else ``None``."""
        if halvings == 0:
            return z - rho * step
        ts = rho * 0.5 ** np.arange(halvings + 1)
        zs = z - ts[:, None] * step  # every candidate size in one batched forward
        xi, tc, _ = self.decode_raw(np.repeat(xr, len(zs), 0), zs)
        lower = np.flatnonzero(self._cost(xi, tc, *cost_args) < cost0)
        return zs[lower[0]][None] if len(lower) else None

    def _cost(self, xi, tc, x0, fk, g, offset, beta, qd_max, impact_weight=0.0) -> np.ndarray:
        B = xi.shape[0]
        d = self.H * N_JOINTS
        q = xi[:, :d].reshape(B, self.H, N_JOINTS)
        qd = xi[:, d:].reshape(B, self.H, N_JOINTS)
        q_c = q[:, self.model.h_pre - 1].astype(np.float64)  # the sample at t_c
        palm, v_palm = self._palm_at_catch(q_c, qd, fk, velocity=impact_weight > 0)
        pos, vel = ballistic_states(x0, tc, g)
        target = pos + velocity_frames(vel) @ offset
        err = np.sum((palm - target) ** 2, axis=1)
        dyn = (np.maximum(np.abs(qd) - qd_max, 0.0) ** 2).mean(axis=(1, 2))
        cost = err + beta * dyn
        if impact_weight > 0:
            cost += impact_weight * np.sum((vel - v_palm) ** 2, axis=1)
        return cost

    def _palm_at_catch(self, q_c, qd, fk, velocity: bool, h: float = 1e-3):
        """The palm at the catch sample (B, 3) and, if asked, its velocity (else ``None``).

        The velocity is a central difference of the FK along the decoded joint velocity of the
        catch sample; the three configurations go through the FK in one pass.
        """
        if velocity:
            qd_c = qd[:, self.model.h_pre - 1].astype(np.float64)
            q_c = np.concatenate([q_c, q_c + h * qd_c, q_c - h * qd_c])
        palms = fk.positions(q_c)
        if not velocity:
            return palms, None
        B = len(palms) // 3
        return palms[:B], (palms[B : 2 * B] - palms[2 * B :]) / (2 * h)

    def _contact_speed_sq(self, q_c, qd, tc, x0, fk, g) -> np.ndarray:
        """Squared speed of the predicted object relative to the reference's palm at t_c (B,),
        the refinement's impact term: what sets the first impact's peak."""
        _, v_palm = self._palm_at_catch(q_c, qd, fk, velocity=True)
        _, vel = ballistic_states(x0, tc, g)
        return np.sum((vel - v_palm) ** 2, axis=1)
