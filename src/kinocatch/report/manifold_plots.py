"""Figures of the fit_manifold stage: latent space, reconstructions, geodesic vs linear paths.

(Kept apart from :mod:`kinocatch.report.plotting`, whose figures belong to the earlier stages,
so that DVC's per-file dependencies do not re-run RL training when a manifold figure changes.)
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import torch

from kinocatch.manifold import geometry
from kinocatch.manifold.dataset import Dataset, time_grid
from kinocatch.manifold.model import ManifoldModel


def latent_space_figure(model: ManifoldModel, ds: Dataset, idx: np.ndarray):
    """Encoded latents (first two principal axes) colored by launch y, v_z and t_c."""
    z = model.encode(ds.xi[idx].astype(np.float64), ds.cond[idx])
    zc = z - z.mean(0)
    _, _, vt = np.linalg.svd(zc, full_matrices=False)
    p = zc @ vt[:2].T
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for a, (vals, lab) in zip(
        ax,
        [
            (ds.cond[idx, 1], "launch y (m)"),
            (ds.cond[idx, 5], "launch v_z (m/s)"),
            (ds.t_c[idx], "t_c (s)"),
        ],
        strict=True,
    ):
        sc = a.scatter(p[:, 0], p[:, 1], c=vals, s=5, cmap="viridis")
        fig.colorbar(sc, ax=a, label=lab)
        a.set(xlabel="latent PC 1", ylabel="latent PC 2")
    fig.suptitle(f"latent space (d = {z.shape[1]}), {len(idx)} trajectories")
    fig.tight_layout()
    return fig


def reconstruction_figure(model: ManifoldModel, ds: Dataset, idx: np.ndarray, joints=(0, 1, 3)):
    """Data vs reconstruction G(E(xi, c), c) vs generation G(M(c), c) for a few test samples."""
    k = idx[: min(3, len(idx))]
    xi, cond = ds.xi[k].astype(np.float64), ds.cond[k]
    rec, tc_r = model.reconstruct(xi, cond)
    gen, tc_g = model.generate(cond)
    q, qd = (a.numpy() for a in model.split(torch.as_tensor(xi)))
    qr, _ = (a.numpy() for a in model.split(torch.as_tensor(rec)))
    qg, _ = (a.numpy() for a in model.split(torch.as_tensor(gen)))
    cfg = model.grid
    fig, ax = plt.subplots(
        len(k), len(joints), figsize=(4 * len(joints), 2.6 * len(k)), squeeze=False
    )
    for r in range(len(k)):
        t = time_grid(ds.t_c[k[r]], cfg)
        for cidx, j in enumerate(joints):
            a = ax[r, cidx]
            a.plot(t, q[r, :, j], "k-", lw=2, label="data")
            a.plot(time_grid(max(tc_r[r], 0.05), cfg), qr[r, :, j], "--", label="reconstruction")
            a.plot(time_grid(max(tc_g[r], 0.05), cfg), qg[r, :, j], ":", lw=2, label="from M(c)")
            a.axvline(ds.t_c[k[r]], color="0.6", lw=0.8)
            a.set(title=f"sample {k[r]}, joint {j + 1}", xlabel="t (s)", ylabel="q (rad)")
    ax[0, 0].legend(fontsize=7)
    fig.tight_layout()
    return fig


def interpolation_figure(
    model: ManifoldModel, ds: Dataset, a: int, b: int, n_points: int, iters: int, joints=(0, 1, 3)
):
    """Geodesic vs straight-line latent interpolation between two trajectories, in joint space."""
    f64 = torch.float64
    c = model.norm_c(torch.as_tensor((ds.cond[a] + ds.cond[b]) / 2, dtype=f64))
    za = torch.as_tensor(model.encode(ds.xi[a].astype(np.float64), ds.cond[a])[0], dtype=f64)
    zb = torch.as_tensor(model.encode(ds.xi[b].astype(np.float64), ds.cond[b])[0], dtype=f64)
    g = geometry.geodesic(model, za, zb, c, n_points, iters)
    with torch.no_grad():
        xs_g, _ = model.net.decode(g["path"], c.expand(n_points, -1))
        xs_l, _ = model.net.decode(g["straight_path"], c.expand(n_points, -1))
        qg, _ = model.split(model.denorm_xi(xs_g))
        ql, _ = model.split(model.denorm_xi(xs_l))
    qg, ql = qg.numpy(), ql.numpy()
    fig, ax = plt.subplots(
        1, len(joints) + 1, figsize=(4 * (len(joints) + 1), 3.6), layout="constrained"
    )
    fig.suptitle("Latent interpolation between two catches: geodesic (solid) vs linear (dashed)")
    s = np.linspace(0, 1, n_points)
    h = model.h_pre - 1  # the sample at t_c
    for cidx, j in enumerate(joints):
        for r in range(0, n_points, max(1, n_points // 5)):
            col = plt.cm.coolwarm(s[r])
            ax[cidx].plot(qg[r, :, j], color=col, lw=1.2)
            ax[cidx].plot(ql[r, :, j], color=col, lw=1.0, ls="--")
        ax[cidx].set(title=f"joint {j + 1}", xlabel="sample", ylabel="q (rad)")
    ax[-1].plot(s, qg[:, h, joints[0]], label=f"geodesic, joint {joints[0] + 1} at t_c")
    ax[-1].plot(s, ql[:, h, joints[0]], "--", label="linear")
    ax[-1].set(
        xlabel="interpolation parameter",
        ylabel=f"q{joints[0] + 1} at t_c (rad)",
        title=f"length: geodesic {g['length']:.3f}, linear {g['straight_length']:.3f}",
    )
    ax[-1].legend(fontsize=7)
    sm = plt.cm.ScalarMappable(cmap=plt.cm.coolwarm, norm=plt.Normalize(0.0, 1.0))
    fig.colorbar(sm, ax=ax[len(joints) - 1], label="interpolation parameter")
    return fig, g
