"""Pullback-metric geometry of the decoder: metric, curve lengths, exact geodesics.

All quantities live in the normalized trajectory space with the channel weighting ``W`` of
:func:`kinocatch.manifold.model.channel_weights` (norms divided by sqrt(D), as in the losses).
"""

from __future__ import annotations

import numpy as np
import torch

from kinocatch.manifold.losses import w_sqnorm
from kinocatch.manifold.model import ManifoldModel, channel_weights


def _w(model: ManifoldModel, cfg_w_q: float = 1.0, cfg_w_qd: float = 0.5) -> torch.Tensor:
    c = model.config
    return channel_weights(model.horizon, c.get("w_q", cfg_w_q), c.get("w_qd", cfg_w_qd))


def pullback_metric(model: ManifoldModel, z: torch.Tensor, c: torch.Tensor) -> torch.Tensor:
    """G(z; c) = J^T W J / D for a batch (B, d) of latents and normalized conditions (B, 6)."""
    w = _w(model)
    net = model.net

    def dec(zz, cc):
        return net.decode(zz[None], cc[None])[0][0]

    J = torch.func.vmap(torch.func.jacfwd(dec, argnums=0))(z, c)  # (B, D, d)
    return torch.einsum("bDi,D,bDj->bij", J, w, J) / J.shape[1]


def curve_length(model: ManifoldModel, zs: torch.Tensor, c: torch.Tensor) -> torch.Tensor:
    """Length of the decoded polyline through latents ``zs`` (K+1, d) at condition ``c`` (6,)."""
    xs, _ = model.net.decode(zs, c.expand(zs.shape[0], -1))
    dx = xs[1:] - xs[:-1]
    return torch.sqrt(w_sqnorm(dx, _w(model)) + 1e-12).sum()


def straight_line(z_a: torch.Tensor, z_b: torch.Tensor, n_points: int) -> torch.Tensor:
    s = torch.linspace(0.0, 1.0, n_points, dtype=z_a.dtype)[:, None]
    return z_a[None] + s * (z_b - z_a)[None]


def geodesic(
    model: ManifoldModel,
    z_a: torch.Tensor,
    z_b: torch.Tensor,
    c: torch.Tensor,
    n_points: int = 24,
    iters: int = 150,
) -> dict:
    """Exact discrete geodesic by curve-energy minimization, warm-started from the straight line.

    Interior points are optimized with L-BFGS on the discrete energy
    ``(K) sum_k ||G(z_{k+1}, c) - G(z_k, c)||_W^2``; returns the path, its length, the straight
    line's length and the chord (lower bound).
    """
    with torch.no_grad():
        line = straight_line(z_a, z_b, n_points)
    inner = line[1:-1].clone().requires_grad_(True)
    w = _w(model)
    net = model.net
    for p in net.parameters():
        p.requires_grad_(False)
    cc = c.expand(n_points, -1)
    opt = torch.optim.LBFGS([inner], lr=0.5, max_iter=iters, line_search_fn="strong_wolfe")

    def energy():
        opt.zero_grad()
        zs = torch.cat([z_a[None], inner, z_b[None]])
        xs, _ = net.decode(zs, cc)
        e = (n_points - 1) * w_sqnorm(xs[1:] - xs[:-1], w).sum()
        e.backward()
        return e

    opt.step(energy)
    for p in net.parameters():
        p.requires_grad_(True)
    with torch.no_grad():
        path = torch.cat([z_a[None], inner.detach(), z_b[None]])
        xa, _ = net.decode(z_a[None], c[None])
        xb, _ = net.decode(z_b[None], c[None])
        chord = float(torch.sqrt(w_sqnorm(xb - xa, w))[0])
        return {
            "path": path,
            "length": float(curve_length(model, path, c)),
            "straight_length": float(curve_length(model, line, c)),
            "chord": chord,
            "straight_path": line,
        }


def path_deviation(model: ManifoldModel, za: torch.Tensor, zb: torch.Tensor, c) -> float:
    """Mean W-distance between decoded points of two latent paths (same number of points)."""
    with torch.no_grad():
        xa, _ = model.net.decode(za, c.expand(za.shape[0], -1))
        xb, _ = model.net.decode(zb, c.expand(zb.shape[0], -1))
        return float(torch.sqrt(w_sqnorm(xa - xb, _w(model))).mean())


def geodesic_report(
    model: ManifoldModel,
    xi: np.ndarray,
    cond: np.ndarray,
    pairs: np.ndarray,
    n_points: int,
    iters: int,
) -> dict:
    """Straight-line vs geodesic statistics over neighbor pairs (held-out data).

    For each pair: encode both ends, condition at the midpoint, exact geodesic; report the
    length ratio straight / geodesic (>= 1; 1 means the straight latent line is a geodesic), the
    mean deviation of the decoded straight line from the decoded geodesic, and the chord.
    """
    ratios, devs, lens, chords = [], [], [], []
    f64 = torch.float64
    for a, b in pairs:
        c = model.norm_c(torch.as_tensor((cond[a] + cond[b]) / 2, dtype=f64))
        za = torch.as_tensor(model.encode(xi[a], cond[a])[0], dtype=f64)
        zb = torch.as_tensor(model.encode(xi[b], cond[b])[0], dtype=f64)
        g = geodesic(model, za, zb, c, n_points, iters)
        ratios.append(g["straight_length"] / max(g["length"], 1e-12))
        devs.append(path_deviation(model, g["straight_path"], g["path"], c))
        lens.append(g["length"])
        chords.append(g["chord"])
    return {
        "straight_over_geodesic_length": float(np.mean(ratios)) if ratios else float("nan"),
        "straight_to_geodesic_deviation": float(np.mean(devs)) if devs else float("nan"),
        "geodesic_length": float(np.mean(lens)) if lens else float("nan"),
        "chord_length": float(np.mean(chords)) if chords else float("nan"),
        "n_pairs": len(ratios),
    }
