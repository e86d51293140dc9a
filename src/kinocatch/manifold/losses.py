"""The terms of the manifold's training loss: weighted reconstruction, smoothness,
kinodynamic violations, and the two geometry terms (pullback length of straight latent
segments against trajectory distance, and the tangent term by forward-mode JVPs).
"""

from __future__ import annotations

import torch

from kinocatch.manifold.model import CondAutoencoder, Limits


# --------------------------------------------------------------------------------------------
# losses (all on normalized tensors; W is the diagonal channel weighting)
# --------------------------------------------------------------------------------------------
def w_sqnorm(x: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
    """||x||_W^2 / D per row."""
    return (x * x * w).sum(-1) / x.shape[-1]


def loss_rec(xi: torch.Tensor, xi_hat: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
    """L_rec = mean ||xi - xi_hat||_W^2 (per-dimension average)."""
    return w_sqnorm(xi - xi_hat, w).mean()


def loss_smooth(q_hat: torch.Tensor) -> torch.Tensor:
    """L_smooth: mean squared second difference of decoded positions (B, H, 7)."""
    return (q_hat[:, 2:] - 2 * q_hat[:, 1:-1] + q_hat[:, :-2]).pow(2).mean()


def loss_dyn(
    q: torch.Tensor, qd: torch.Tensor, dt: torch.Tensor, lim: Limits, qd_scale: float = 1.0
) -> torch.Tensor:
    """L_dyn on raw-unit trajectories ``q``, ``qd`` (B, H, 7) with sample spacing ``dt`` (B, H-1).

    Velocity / position consistency (finite-differenced ``q`` against the trapezoid mean of
    ``qd``), and squared excess over the position, velocity and acceleration limits.  Zero on a
    consistent trajectory inside all limits.
    """
    dtt = dt[..., None]
    fd = (q[:, 1:] - q[:, :-1]) / dtt
    consistency = (fd - 0.5 * (qd[:, 1:] + qd[:, :-1])).pow(2).mean() / qd_scale**2
    lo = torch.as_tensor(lim.q_lo, dtype=q.dtype)
    hi = torch.as_tensor(lim.q_hi, dtype=q.dtype)
    pos = (torch.relu(q - hi) + torch.relu(lo - q)).pow(2).mean()
    vel = torch.relu(qd.abs() - lim.qd_max).pow(2).mean() / qd_scale**2
    acc = (qd[:, 1:] - qd[:, :-1]) / dtt
    acc_pen = torch.relu(acc.abs() - lim.qdd_max).pow(2).mean() / lim.qdd_max**2
    return consistency + pos + vel + acc_pen


def segment_length(
    model: CondAutoencoder,
    z_a: torch.Tensor,
    z_b: torch.Tensor,
    c: torch.Tensor,
    w: torch.Tensor,
    K: int,
) -> torch.Tensor:
    """Pullback length of the straight latent segment z_a -> z_b (B,), K segments, no Jacobian.

    sum_k ||G(z_{k+1}, c) - G(z_k, c)||_W (the decoded ``xi`` part; norms divided by sqrt(D)).
    An upper bound on the geodesic distance; the chord ||G(z_b) - G(z_a)||_W is the lower bound.
    """
    s = torch.linspace(0.0, 1.0, K + 1, dtype=z_a.dtype)
    zs = z_a[:, None] + s[None, :, None] * (z_b - z_a)[:, None]  # (B, K+1, d)
    cs = c[:, None].expand(-1, K + 1, -1)
    xs, _ = model.decode(zs, cs)
    dx = xs[:, 1:] - xs[:, :-1]
    return torch.sqrt(w_sqnorm(dx, w) + 1e-12).sum(-1)


def loss_geo(model: CondAutoencoder, xi_i, c_i, xi_j, c_j, w: torch.Tensor, K: int) -> torch.Tensor:
    """L_geo: (d_M(z_i, z_j) - ||xi_i - xi_j||_W)^2 over neighbor pairs, c at the midpoint."""
    z_i, z_j = model.encode(xi_i, c_i), model.encode(xi_j, c_j)
    d_m = segment_length(model, z_i, z_j, 0.5 * (c_i + c_j), w, K)
    d_x = torch.sqrt(w_sqnorm(xi_i - xi_j, w) + 1e-12)
    return (d_m - d_x).pow(2).mean()


def loss_tan(model: CondAutoencoder, xi_i, c_i, xi_j, c_j, w: torch.Tensor) -> torch.Tensor:
    """L_tan: ||(xi_j - xi_i) - J(z_i, c_i)(z_j - z_i)||_W^2, one forward-mode JVP per pair.

    The decoder acts row by row, so one ``torch.func.jvp`` over the batch of pairs gives each
    pair's Jacobian-vector product without ever forming a Jacobian.
    """
    z_i, z_j = model.encode(xi_i, c_i), model.encode(xi_j, c_j)
    _, jz = torch.func.jvp(lambda z: model.decode(z, c_i)[0], (z_i,), (z_j - z_i,))
    return w_sqnorm((xi_j - xi_i) - jz, w).mean()


def loss_palm(fk, q: torch.Tensor, palm: torch.Tensor, ks: torch.Tensor, scale: float):
    """L_palm: mean squared palm-position error at samples ``ks``, in units of ``scale`` (m).

    ``q`` (B, H, 7) raw-unit decoded joint positions, ``palm`` (B, len(ks), 3) the data's palm
    positions at the same samples, ``fk`` the differentiable arm kinematics
    (:class:`~kinocatch.manifold.fk_torch.ArmFK`).  Joint-space errors that cancel at the palm
    cost nothing here; the few centimetres a joint-space fit leaves at the catch are what the
    term removes.
    """
    p, _ = fk(q[:, ks])
    return ((p - palm) / scale).pow(2).sum(-1).mean()
