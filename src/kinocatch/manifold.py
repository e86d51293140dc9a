"""The kinodynamic trajectory manifold: a conditional autoencoder (SPEC 6), in torch.

* Encoder ``z = E(xi, c)``, decoder ``(xi_hat, t_c_hat) = G(z, c)``, condition-to-latent map
  ``z = M(c)``; ``c`` is the initial object state ``x_o0``.
* Everything the networks see is normalized with statistics stored beside the weights
  (:class:`Normalizer`): ``xi`` by a per-sample-point mean and one scale per channel (each joint's
  position and velocity), ``c`` and ``t_c`` by mean / std.  In the normalized space the channel
  weighting ``W`` is diagonal with ``w_q`` on positions and ``w_qd`` on velocities.
* Losses, each its own function: :func:`loss_rec`, :func:`loss_smooth`, :func:`loss_dyn`,
  :func:`loss_geo` (K-segment pullback length over neighbor pairs), :func:`loss_tan` (one
  forward-mode JVP per pair, ``torch.func.jvp`` on the batch).
* :func:`fit` trains with Adam; :class:`ManifoldModel` saves/loads as weights + a small versioned
  JSON config (no training state needed to load).
"""

from __future__ import annotations

import json
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn
from tqdm.auto import tqdm

from kinocatch.dataset import N_JOINTS, Dataset, grid_params, time_grid
from kinocatch.params import ManifoldParams

FORMAT_VERSION = 1
WEIGHTS_FILE = "model.pt"
CONFIG_FILE = "config.json"


# --------------------------------------------------------------------------------------------
# normalization and limits
# --------------------------------------------------------------------------------------------
@dataclass
class Normalizer:
    """Affine normalization of xi, c and t_c (numpy arrays; float64)."""

    xi_mean: np.ndarray  # (D,)
    xi_scale: np.ndarray  # (D,) one value per channel, repeated over the horizon
    c_mean: np.ndarray  # (6,)
    c_std: np.ndarray  # (6,)
    tc_mean: float
    tc_std: float

    @classmethod
    def fit(cls, ds: Dataset, idx: np.ndarray) -> Normalizer:
        H = ds.horizon
        xi = ds.xi[idx].astype(np.float64)
        q, qd = xi[:, : H * N_JOINTS], xi[:, H * N_JOINTS :]
        sq = q.reshape(-1, H, N_JOINTS).std(axis=(0, 1)) + 1e-3
        sqd = qd.reshape(-1, H, N_JOINTS).std(axis=(0, 1)) + 1e-3
        scale = np.concatenate([np.tile(sq, H), np.tile(sqd, H)])
        c = ds.cond[idx]
        return cls(
            xi_mean=xi.mean(axis=0),
            xi_scale=scale,
            c_mean=c.mean(axis=0),
            c_std=c.std(axis=0) + 1e-6,
            tc_mean=float(ds.t_c[idx].mean()),
            tc_std=float(ds.t_c[idx].std() + 1e-6),
        )

    def to_json(self) -> dict:
        return {k: np.asarray(v).tolist() for k, v in self.__dict__.items()}

    @classmethod
    def from_json(cls, d: dict) -> Normalizer:
        return cls(
            xi_mean=np.asarray(d["xi_mean"]),
            xi_scale=np.asarray(d["xi_scale"]),
            c_mean=np.asarray(d["c_mean"]),
            c_std=np.asarray(d["c_std"]),
            tc_mean=float(d["tc_mean"]),
            tc_std=float(d["tc_std"]),
        )


@dataclass
class Limits:
    """Joint limits the decoded trajectories must respect (L_dyn and the violation rate)."""

    q_lo: np.ndarray
    q_hi: np.ndarray
    qd_max: float
    qdd_max: float


def channel_weights(horizon: int, w_q: float, w_qd: float) -> torch.Tensor:
    """Diagonal of W in the normalized space (D,)."""
    d = horizon * N_JOINTS
    return torch.cat([torch.full((d,), w_q), torch.full((d,), w_qd)]).double()


def time_steps(t_c: torch.Tensor, h_pre: int, h_post: int, post_window: float) -> torch.Tensor:
    """Sample spacing (B, H-1) of the dataset's time grid for interception times ``t_c`` (B,)."""
    pre = (t_c / (h_pre - 1))[:, None].expand(-1, h_pre - 1)
    post = torch.full((t_c.shape[0], h_post), post_window / h_post, dtype=t_c.dtype)
    return torch.cat([pre, post], dim=1)


# --------------------------------------------------------------------------------------------
# networks
# --------------------------------------------------------------------------------------------
def mlp(sizes: list[int], linear_tail: int = 1) -> nn.Sequential:
    """Linear layers through ``sizes`` with SiLU after each but the last ``linear_tail``."""
    layers: list[nn.Module] = []
    n = len(sizes) - 1
    for i in range(n):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < n - linear_tail:
            layers.append(nn.SiLU())
    return nn.Sequential(*layers)


class CondAutoencoder(nn.Module):
    """E(xi, c), G(z, c) (xi and t_c, normalized), M(c).

    ``out_rank`` > 0 factors the decoder's output layer through a linear rank-``out_rank``
    bottleneck (hidden -> out_rank -> dim + 1, no activation in between): smooth joint
    trajectories are low-rank, and it cuts the decoder's cost about threefold (synthesis latency).
    """

    def __init__(
        self,
        dim: int,
        latent: int,
        enc: list[int],
        dec: list[int],
        cmap: list[int],
        out_rank: int = 0,
    ):
        super().__init__()
        self.dim, self.latent = dim, latent
        self.enc = mlp([dim + 6, *enc, latent])
        if out_rank > 0:
            self.dec = mlp([latent + 6, *dec, out_rank, dim + 1], linear_tail=2)
        else:
            self.dec = mlp([latent + 6, *dec, dim + 1])
        self.cmap = mlp([6, *cmap, latent])
        self.double()

    def encode(self, xi: torch.Tensor, c: torch.Tensor) -> torch.Tensor:
        return self.enc(torch.cat([xi, c], dim=-1))

    def decode_full(self, z: torch.Tensor, c: torch.Tensor) -> torch.Tensor:
        return self.dec(torch.cat([z, c], dim=-1))

    def decode(self, z: torch.Tensor, c: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        out = self.decode_full(z, c)
        return out[..., : self.dim], out[..., self.dim]

    def condition_map(self, c: torch.Tensor) -> torch.Tensor:
        return self.cmap(c)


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


# --------------------------------------------------------------------------------------------
# the saved model
# --------------------------------------------------------------------------------------------
class ManifoldModel:
    """Network + normalization + limits + config; the unit that is saved, loaded and queried."""

    def __init__(self, net: CondAutoencoder, norm: Normalizer, lim: Limits, config: dict):
        self.net, self.norm, self.lim, self.config = net, norm, lim, config
        self.h_pre, self.h_post = config["horizon_pre"], config["horizon_post"]
        self.horizon = self.h_pre + self.h_post
        self.post_window = config["post_window_s"]
        # the training data's grid and interpolation (models saved before it was stored: hermite)
        self.grid = grid_params(
            self.h_pre, self.h_post, self.post_window, config.get("interpolation", "hermite")
        )
        self._t = {
            k: torch.as_tensor(np.asarray(v), dtype=torch.float64) for k, v in norm.__dict__.items()
        }

    # -- normalization helpers (torch) --
    def norm_c(self, c: torch.Tensor) -> torch.Tensor:
        return (c - self._t["c_mean"]) / self._t["c_std"]

    def norm_xi(self, xi: torch.Tensor) -> torch.Tensor:
        return (xi - self._t["xi_mean"]) / self._t["xi_scale"]

    def denorm_xi(self, xin: torch.Tensor) -> torch.Tensor:
        return xin * self._t["xi_scale"] + self._t["xi_mean"]

    def split(self, xi: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        d = self.horizon * N_JOINTS
        lead = xi.shape[:-1]
        return (
            xi[..., :d].reshape(*lead, self.horizon, N_JOINTS),
            xi[..., d:].reshape(*lead, self.horizon, N_JOINTS),
        )

    @torch.no_grad()
    def generate(self, cond: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """xi (B, D) and t_c (B,) from the condition alone: G(M(c), c), raw units."""
        c = self.norm_c(torch.as_tensor(np.atleast_2d(cond), dtype=torch.float64))
        xin, tcn = self.net.decode(self.net.condition_map(c), c)
        return self.denorm_xi(xin).numpy(), (tcn * self.norm.tc_std + self.norm.tc_mean).numpy()

    @torch.no_grad()
    def reconstruct(self, xi: np.ndarray, cond: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """G(E(xi, c), c), raw units."""
        c = self.norm_c(torch.as_tensor(np.atleast_2d(cond), dtype=torch.float64))
        x = self.norm_xi(torch.as_tensor(np.atleast_2d(xi), dtype=torch.float64))
        xin, tcn = self.net.decode(self.net.encode(x, c), c)
        return self.denorm_xi(xin).numpy(), (tcn * self.norm.tc_std + self.norm.tc_mean).numpy()

    @torch.no_grad()
    def encode(self, xi: np.ndarray, cond: np.ndarray) -> np.ndarray:
        c = self.norm_c(torch.as_tensor(np.atleast_2d(cond), dtype=torch.float64))
        x = self.norm_xi(torch.as_tensor(np.atleast_2d(xi), dtype=torch.float64))
        return self.net.encode(x, c).numpy()

    def save(self, out_dir: str | Path) -> Path:
        """Weights + JSON config (normalization and limits inside), written atomically."""
        out_dir = Path(out_dir)
        tmp = out_dir.with_name(out_dir.name + ".tmp")
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        torch.save(self.net.state_dict(), tmp / WEIGHTS_FILE)
        cfg = dict(self.config)
        cfg["format_version"] = FORMAT_VERSION
        cfg["normalizer"] = self.norm.to_json()
        cfg["limits"] = {
            "q_lo": self.lim.q_lo.tolist(),
            "q_hi": self.lim.q_hi.tolist(),
            "qd_max": self.lim.qd_max,
            "qdd_max": self.lim.qdd_max,
        }
        (tmp / CONFIG_FILE).write_text(json.dumps(cfg, indent=1))
        if out_dir.exists():
            shutil.rmtree(out_dir)
        os.replace(tmp, out_dir)
        return out_dir

    @classmethod
    def load(cls, path: str | Path) -> ManifoldModel:
        """Load a saved model; a missing, truncated or mismatched file raises a clear error."""
        path = Path(path)
        for f in (WEIGHTS_FILE, CONFIG_FILE):
            if not (path / f).is_file():
                raise FileNotFoundError(f"manifold model {path} lacks {f}; run fit_manifold")
        try:
            cfg = json.loads((path / CONFIG_FILE).read_text())
            if cfg.get("format_version") != FORMAT_VERSION:
                raise ValueError(f"format_version {cfg.get('format_version')} != {FORMAT_VERSION}")
            net = CondAutoencoder(
                cfg["dim"],
                cfg["latent_dim"],
                cfg["enc_hidden"],
                cfg["dec_hidden"],
                cfg["map_hidden"],
                cfg.get("out_rank", 0),
            )
            net.load_state_dict(torch.load(path / WEIGHTS_FILE, weights_only=True))
        except Exception as err:
            raise ValueError(f"cannot load manifold model {path}: {err}") from err
        net.eval()
        li = cfg["limits"]
        lim = Limits(np.asarray(li["q_lo"]), np.asarray(li["q_hi"]), li["qd_max"], li["qdd_max"])
        return cls(net, Normalizer.from_json(cfg["normalizer"]), lim, cfg)


# --------------------------------------------------------------------------------------------
# splits, neighbors, fitting
# --------------------------------------------------------------------------------------------
def split_indices(n: int, val_fraction: float, test_fraction: float, seed: int):
    """Seeded train / validation / test index split."""
    perm = np.random.default_rng(seed).permutation(n)
    n_te, n_va = int(round(n * test_fraction)), int(round(n * val_fraction))
    return perm[n_te + n_va :], perm[n_te : n_te + n_va], perm[:n_te]


def knn_pairs(xin: np.ndarray, cn: np.ndarray, k: int) -> np.ndarray:
    """(i, j) pairs of each sample with its k nearest neighbors in (xi, c), normalized."""
    feats = np.concatenate([xin / np.sqrt(xin.shape[1]), cn / np.sqrt(cn.shape[1])], axis=1)
    sq = (feats**2).sum(1)
    d2 = sq[:, None] + sq[None, :] - 2 * feats @ feats.T
    np.fill_diagonal(d2, np.inf)
    k = min(k, len(feats) - 1)
    if k <= 0:
        return np.zeros((0, 2), dtype=np.int64)
    nn_idx = np.argpartition(d2, k - 1, axis=1)[:, :k]
    i = np.repeat(np.arange(len(feats)), k)
    return np.stack([i, nn_idx.reshape(-1)], axis=1)


def fit(
    ds: Dataset,
    cfg: ManifoldParams,
    lim: Limits,
    train_idx: np.ndarray,
    val_idx: np.ndarray,
    use_geo: bool,
    seed: int,
    progress: bool = True,
) -> tuple[ManifoldModel, list[dict]]:
    """Fit the conditional autoencoder; ``use_geo=False`` is the ``no_geo`` ablation (l3=l4=0).

    Keeps the weights with the lowest validation generation loss.  Returns the model and the
    per-epoch history.
    """
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    norm = Normalizer.fit(ds, train_idx)
    config = {
        "dim": int(ds.xi.shape[1]),
        "latent_dim": cfg.latent_dim,
        "enc_hidden": list(cfg.enc_hidden),
        "dec_hidden": list(cfg.dec_hidden),
        "map_hidden": list(cfg.map_hidden),
        "out_rank": cfg.out_rank,
        "horizon_pre": ds.horizon_pre,
        "horizon_post": ds.horizon_post,
        "post_window_s": ds.post_window_s,
        "interpolation": ds.interpolation,  # how the trajectories were resampled (ds.grid)
        "use_geo": use_geo,
        "variants": ds.variants,
        "w_q": cfg.w_q,
        "w_qd": cfg.w_qd,
        # training-condition statistics: out-of-distribution flag of the synthesis API
        "cond_mean": ds.cond[train_idx].mean(axis=0).tolist(),
        "cond_cov": np.cov(ds.cond[train_idx].T).tolist()
        if len(train_idx) > 6
        else np.eye(6).tolist(),
    }
    net = CondAutoencoder(
        config["dim"],
        cfg.latent_dim,
        list(cfg.enc_hidden),
        list(cfg.dec_hidden),
        list(cfg.map_hidden),
        cfg.out_rank,
    )
    model = ManifoldModel(net, norm, lim, config)
    w = channel_weights(ds.horizon, cfg.w_q, cfg.w_qd)
    f64 = torch.float64
    X = model.norm_xi(torch.as_tensor(ds.xi.astype(np.float64)))
    C = model.norm_c(torch.as_tensor(ds.cond, dtype=f64))
    TC = torch.as_tensor(ds.t_c, dtype=f64)
    TCn = (TC - norm.tc_mean) / norm.tc_std
    pairs = knn_pairs(X[train_idx].numpy(), C[train_idx].numpy(), cfg.n_neighbors)
    pairs = train_idx[pairs] if len(pairs) else pairs
    l3 = cfg.l_geo if use_geo else 0.0
    l4 = cfg.l_tan if use_geo else 0.0
    opt = torch.optim.Adam(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    n_batches = max(1, int(np.ceil(len(train_idx) / cfg.batch_size)))
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=cfg.epochs * n_batches)
    qd_scale = lim.qd_max

    def terms(idx: np.ndarray, pair_idx: np.ndarray | None) -> dict[str, torch.Tensor]:
        xi, c, tcn = X[idx], C[idx], TCn[idx]
        z = net.encode(xi, c)
        xi_hat, tc_hat = net.decode(z, c)
        zm = net.condition_map(c)
        xi_gen, tc_gen = net.decode(zm, c)
        out = {
            "rec": loss_rec(xi, xi_hat, w) + cfg.w_tc * (tc_hat - tcn).pow(2).mean(),
            "gen": loss_rec(xi, xi_gen, w) + cfg.w_tc * (tc_gen - tcn).pow(2).mean(),
            "map": (zm - z.detach()).pow(2).mean(),
            "latent": z.pow(2).mean(),
        }
        q_r, qd_r = model.split(model.denorm_xi(torch.cat([xi_hat, xi_gen])))
        dt = time_steps(
            torch.cat([TC[idx], TC[idx]]), ds.horizon_pre, ds.horizon_post, ds.post_window_s
        )
        out["smooth"] = loss_smooth(model.split(torch.cat([xi_hat, xi_gen]))[0])
        out["dyn"] = loss_dyn(q_r, qd_r, dt, lim, qd_scale)
        if pair_idx is not None and len(pair_idx) and (l3 > 0 or l4 > 0):
            a, b = pair_idx[:, 0], pair_idx[:, 1]
            if l3 > 0:
                out["geo"] = loss_geo(net, X[a], C[a], X[b], C[b], w, cfg.geo_segments)
            if l4 > 0:
                out["tan"] = loss_tan(net, X[a], C[a], X[b], C[b], w)
        return out

    def total(t: dict[str, torch.Tensor]) -> torch.Tensor:
        return (
            t["rec"]
            + cfg.w_gen * t["gen"]
            + cfg.w_map * t["map"]
            + cfg.w_latent * t["latent"]
            + cfg.l_smooth * t["smooth"]
            + cfg.l_dyn * t["dyn"]
            + l3 * t.get("geo", torch.zeros((), dtype=f64))
            + l4 * t.get("tan", torch.zeros((), dtype=f64))
        )

    history: list[dict] = []
    best, best_state = np.inf, None
    bar = tqdm(
        range(cfg.epochs),
        desc=f"fit manifold ({'ours' if use_geo else 'no_geo'})",
        disable=not progress,
    )
    for epoch in bar:
        net.train()
        perm = rng.permutation(train_idx)
        sums: dict[str, float] = {}
        for b in range(n_batches):
            idx = perm[b * cfg.batch_size : (b + 1) * cfg.batch_size]
            pi = pairs[rng.integers(len(pairs), size=cfg.pairs_per_batch)] if len(pairs) else None
            t = terms(idx, pi)
            loss = total(t)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            for k, v in t.items():
                sums[k] = sums.get(k, 0.0) + float(v.detach()) / n_batches
        net.eval()
        with torch.no_grad():
            vt = terms(val_idx if len(val_idx) else train_idx, None)
        row = {"epoch": epoch, **{f"train_{k}": v for k, v in sums.items()}}
        row.update({f"val_{k}": float(v) for k, v in vt.items()})
        history.append(row)
        score = row["val_gen"] + row["val_rec"]
        if score < best:
            best = score
            best_state = {k: v.clone() for k, v in net.state_dict().items()}
        bar.set_postfix(rec=f"{row['val_rec']:.4f}", gen=f"{row['val_gen']:.4f}")
    if best_state is not None:
        net.load_state_dict(best_state)
    net.eval()
    return model, history


# --------------------------------------------------------------------------------------------
# held-out evaluation
# --------------------------------------------------------------------------------------------
def _accel_bounds(times: np.ndarray, qdd_max: float, dtype) -> np.ndarray:
    """Largest velocity increment per sample interval, (H-1, B) in ``dtype``."""
    amax = np.subtract(times[:, 1:], times[:, :-1]).T  # cheaper than np.diff
    amax *= qdd_max
    return amax.astype(dtype, copy=False)


def project_limits(
    q: np.ndarray, qd: np.ndarray, times: np.ndarray, lim: Limits
) -> tuple[np.ndarray, np.ndarray]:
    """Project decoded trajectories onto the limits, in place; returns ``(q, qd)``.

    Positions are clipped into the joint range; velocity increments between samples are clipped
    to ``qdd_max * dt`` and re-accumulated from the first sample, then velocities clipped to
    ``+-qd_max`` (clipping is 1-Lipschitz, so the acceleration bound survives it).  ``q``, ``qd``
    (B, H, 7), ``times`` (B, H).  Vectorized: a few passes over the arrays, no loop over time.

    The bounds are cast to the arrays' dtype first.  That gives exactly what clipping against
    the float64 bounds and rounding would (rounding to nearest is monotonic), without numpy's
    mixed-dtype loop.  Batches of 16 or more are copied to the time-major layout of
    :func:`project_limits_time_major` and back: numpy's inner loops there run over the batch,
    not over 7 joints.  Both paths do the same arithmetic in the same order (tested bit for bit).
    """
    if q.shape[0] >= 16:
        qt = np.ascontiguousarray(q.transpose(1, 2, 0))
        vt = np.ascontiguousarray(qd.transpose(1, 2, 0))
        project_limits_time_major(qt, vt, times, lim)
        q[...] = qt.transpose(2, 0, 1)
        qd[...] = vt.transpose(2, 0, 1)
        return q, qd
    lo, hi = lim.q_lo.astype(q.dtype), lim.q_hi.astype(q.dtype)
    np.minimum(q, hi, out=q)
    np.maximum(q, lo, out=q)
    qd_t = qd.transpose(1, 0, 2)  # time-major view: one (B, 7) slab per sample
    dv = np.subtract(qd_t[1:], qd_t[:-1])  # (H-1, B, 7), C-contiguous
    amax = _accel_bounds(times, lim.qdd_max, qd.dtype)[..., None]
    np.minimum(dv, amax, out=dv)
    np.negative(amax, out=amax)
    np.maximum(dv, amax, out=dv)
    np.add.accumulate(dv, axis=0, out=dv)  # np.cumsum without its Python wrapper
    np.add(dv, qd_t[:1], out=qd_t[1:])
    np.minimum(qd, lim.qd_max, out=qd)
    np.maximum(qd, -lim.qd_max, out=qd)
    return q, qd


def project_limits_time_major(
    qt: np.ndarray, qdt: np.ndarray, times: np.ndarray, lim: Limits
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`project_limits` for C-contiguous time-major arrays ``qt``, ``qdt`` (H, 7, B).

    The batch is the innermost axis, so every pass is SIMD over the batch; the running sum of
    the velocity increments goes slab by slab over time (``np.cumsum`` along a leading axis is
    a scalar loop).  ``times`` (B, H).  In place; returns ``(qt, qdt)``.
    """
    H = qt.shape[0]
    hi = lim.q_hi.astype(qt.dtype)[:, None]
    lo = lim.q_lo.astype(qt.dtype)[:, None]
    np.minimum(qt, hi, out=qt)
    np.maximum(qt, lo, out=qt)
    dv = np.subtract(qdt[1:], qdt[:-1])  # (H-1, 7, B)
    amax = _accel_bounds(times, lim.qdd_max, qdt.dtype)[:, None, :]  # (H-1, 1, B)
    np.minimum(dv, amax, out=dv)
    np.negative(amax, out=amax)
    np.maximum(dv, amax, out=dv)
    for k in range(1, H - 1):
        dv[k] += dv[k - 1]
    np.add(dv, qdt[0], out=qdt[1:])
    np.minimum(qdt, lim.qd_max, out=qdt)
    np.maximum(qdt, -lim.qd_max, out=qdt)
    return qt, qdt


def limit_violations(
    q: np.ndarray, qd: np.ndarray, times: np.ndarray, lim: Limits, tol: float = 1e-3
) -> dict[str, np.ndarray]:
    """Per-trajectory flags (B,) of position, velocity and acceleration limit violations.

    ``q``, ``qd`` (B, H, 7) raw units, ``times`` (B, H).  ``tol`` is a relative tolerance.
    """
    dt = np.diff(times, axis=1)[..., None]
    acc = np.diff(qd, axis=1) / dt
    pos = np.any((q < lim.q_lo - tol) | (q > lim.q_hi + tol), axis=(1, 2))
    vel = np.any(np.abs(qd) > lim.qd_max * (1 + tol), axis=(1, 2))
    accv = np.any(np.abs(acc) > lim.qdd_max * (1 + tol), axis=(1, 2))
    return {"position": pos, "velocity": vel, "acceleration": accv, "any": pos | vel | accv}


def heldout_metrics(model: ManifoldModel, ds: Dataset, idx: np.ndarray) -> dict:
    """Reconstruction and generation RMSE per channel, t_c error and limit-violation rates."""
    xi, cond = ds.xi[idx].astype(np.float64), ds.cond[idx]
    q, qd = model.split(torch.as_tensor(xi))
    q, qd = q.numpy(), qd.numpy()
    grid_cfg = model.grid
    out: dict = {"n": int(len(idx))}
    for name, (xh, tch) in (
        ("rec", model.reconstruct(xi, cond)),
        ("gen", model.generate(cond)),
    ):
        qh, qdh = (a.numpy() for a in model.split(torch.as_tensor(xh)))
        out[f"{name}_rmse_q_rad"] = float(np.sqrt(np.mean((qh - q) ** 2)))
        out[f"{name}_rmse_qdot_rad_s"] = float(np.sqrt(np.mean((qdh - qd) ** 2)))
        out[f"{name}_rmse_q_rad_per_joint"] = np.sqrt(np.mean((qh - q) ** 2, axis=(0, 1))).tolist()
        out[f"{name}_rmse_qdot_rad_s_per_joint"] = np.sqrt(
            np.mean((qdh - qd) ** 2, axis=(0, 1))
        ).tolist()
        out[f"{name}_tc_mae_s"] = float(np.mean(np.abs(tch - ds.t_c[idx])))
        times = np.stack([time_grid(max(t, 0.05), grid_cfg) for t in tch])
        v = limit_violations(qh, qdh, times, model.lim)
        out[f"{name}_raw_limit_violation_rate"] = float(v["any"].mean()) if len(idx) else 0.0
        out[f"{name}_raw_violations_by_kind"] = {
            k: float(a.mean()) for k, a in v.items() if len(idx)
        }
        # what the synthesis API returns: projected onto the position/velocity/acceleration limits
        qp, qdp = project_limits(qh.copy(), qdh.copy(), times, model.lim)
        vp = limit_violations(qp, qdp, times, model.lim)
        out[f"{name}_limit_violation_rate"] = float(vp["any"].mean()) if len(idx) else 0.0
        out[f"{name}_violations_by_kind"] = {k: float(a.mean()) for k, a in vp.items() if len(idx)}
    times = np.stack([time_grid(t, grid_cfg) for t in ds.t_c[idx]])
    v = limit_violations(q, qd, times, model.lim)
    out["data_limit_violation_rate"] = float(v["any"].mean()) if len(idx) else 0.0
    return out
