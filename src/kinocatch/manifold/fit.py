"""Fitting the conditional autoencoder on the dataset: train/validation/test split,
neighbour pairs for the geometry terms, the training loop, held-out metrics.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from tqdm.auto import tqdm

from kinocatch.manifold.dataset import Dataset, time_grid
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.limits import limit_violations, project_limits
from kinocatch.manifold.losses import (
    loss_dyn,
    loss_geo,
    loss_palm,
    loss_rec,
    loss_smooth,
    loss_tan,
)
from kinocatch.manifold.model import (
    CondAutoencoder,
    Limits,
    ManifoldModel,
    Normalizer,
    channel_weights,
    time_steps,
)
from kinocatch.params import ManifoldParams, Params


# --------------------------------------------------------------------------------------------
# splits, neighbors, fitting
# --------------------------------------------------------------------------------------------
def split_indices(n: int, val_fraction: float, test_fraction: float, seed: int):
    """Seeded train / validation / test index split."""
    perm = np.random.default_rng(seed).permutation(n)
    n_te, n_va = int(round(n * test_fraction)), int(round(n * val_fraction))
    return perm[n_te + n_va :], perm[n_te : n_te + n_va], perm[:n_te]


def stage_split(n: int, cfg: ManifoldParams):
    """The fit_manifold stage's split of ``n`` trajectories (``manifold.val_fraction``,
    ``test_fraction``, ``split_seed``): train, validation and test indices."""
    return split_indices(n, cfg.val_fraction, cfg.test_fraction, cfg.split_seed)


@dataclass(frozen=True)
class StageFit:
    """How the fit_manifold stage fits a dataset: its split, the palm kinematics of the palm
    term and the arm's limits.  The stage's notebook and the studies that refit the manifold on
    other data both fit through :meth:`fit`, so they cannot drift apart."""

    params: Params
    train: np.ndarray
    val: np.ndarray
    test: np.ndarray
    fk: ArmFK
    limits: Limits

    @classmethod
    def of(cls, ds: Dataset, params: Params, ix) -> StageFit:
        """The stage's setup for ``ds``; ``ix`` is the scene index (``CatchEnv.scene.ix``)."""
        tr, va, te = stage_split(len(ds), params.manifold)
        return cls(params, tr, va, te, ArmFK.palm(ix), Limits.of_arm(ix, params))

    def fit(self, ds: Dataset, use_geo: bool = True) -> tuple[ManifoldModel, list[dict]]:
        """Fit one variant (``ours``: ``use_geo``; ``no_geo``: without l3, l4) on the train split,
        validated on the validation split, seeded by ``params.seed``."""
        p = self.params
        return fit(
            ds,
            p.manifold,
            self.limits,
            self.train,
            self.val,
            use_geo=use_geo,
            seed=p.seed,
            fk=self.fk,
        )

    def heldout(self, model: ManifoldModel, ds: Dataset) -> dict:
        """:func:`heldout_metrics` of ``model`` on the test split."""
        return heldout_metrics(model, ds, self.test, fk=self.fk)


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


def palm_targets(ds: Dataset, cfg: ManifoldParams, fk) -> tuple[torch.Tensor, torch.Tensor] | None:
    """The samples of the palm term (``cfg.palm_window`` around the catch sample) and the data's
    palm positions there (N, W, 3); ``None`` when the term is off (``w_palm`` = 0).
    """
    if cfg.w_palm == 0:
        return None
    lo, hi = cfg.palm_window
    k_c = ds.horizon_pre - 1
    if not (0 <= k_c + lo and k_c + hi < ds.horizon):
        raise ValueError(
            f"manifold.palm_window {list(cfg.palm_window)} reaches outside the {ds.horizon} "
            f"samples of a trajectory (catch sample {k_c})"
        )
    if fk is None:
        raise ValueError("manifold.w_palm > 0 needs the arm kinematics: pass fit(..., fk=ArmFK)")
    ks = torch.arange(k_c + lo, k_c + hi + 1)
    q, _ = ds.q_qd()
    with torch.no_grad():
        palm, _ = fk(torch.as_tensor(q[:, ks.numpy()].astype(np.float64)))
    return ks, palm


def model_config(ds: Dataset, cfg: ManifoldParams, train_idx: np.ndarray, use_geo: bool) -> dict:
    """The JSON config saved beside the weights (network sizes, time base, condition stats)."""
    return {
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


class Objective:
    """The manifold's loss terms on the normalized dataset, and their weighted sum.

    ``terms(idx, pair_idx)`` evaluates every term on the samples ``idx`` (the geometry terms on
    the neighbour pairs ``pair_idx``, when given and switched on); ``total`` weights them with
    the ``manifold`` params (``l_geo``/``l_tan`` are 0 in the ``no_geo`` ablation).
    """

    def __init__(self, model: ManifoldModel, ds: Dataset, cfg: ManifoldParams, use_geo: bool, fk):
        self.model, self.net, self.ds, self.cfg, self.fk = model, model.net, ds, cfg, fk
        norm = model.norm
        self.w = channel_weights(ds.horizon, cfg.w_q, cfg.w_qd)
        self.X = model.norm_xi(torch.as_tensor(ds.xi.astype(np.float64)))
        self.C = model.norm_c(torch.as_tensor(ds.cond, dtype=torch.float64))
        self.TC = torch.as_tensor(ds.t_c, dtype=torch.float64)
        self.TCn = (self.TC - norm.tc_mean) / norm.tc_std
        self.l3 = cfg.l_geo if use_geo else 0.0
        self.l4 = cfg.l_tan if use_geo else 0.0
        self.palm = palm_targets(ds, cfg, fk)

    def terms(self, idx: np.ndarray, pair_idx: np.ndarray | None) -> dict[str, torch.Tensor]:
        net, model, cfg, ds, w = self.net, self.model, self.cfg, self.ds, self.w
        xi, c, tcn = self.X[idx], self.C[idx], self.TCn[idx]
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
        tc2 = torch.cat([self.TC[idx], self.TC[idx]])
        dt = time_steps(tc2, ds.horizon_pre, ds.horizon_post, ds.post_window_s)
        out["smooth"] = loss_smooth(model.split(torch.cat([xi_hat, xi_gen]))[0])
        out["dyn"] = loss_dyn(q_r, qd_r, dt, model.lim, model.lim.qd_max)
        if self.palm is not None:
            ks, p_data = self.palm[0], self.palm[1][idx]  # rec and gen rows against the same data
            p2 = torch.cat([p_data, p_data])
            out["palm"] = loss_palm(self.fk, q_r, p2, ks, cfg.palm_scale_m)
        if pair_idx is not None and len(pair_idx) and (self.l3 > 0 or self.l4 > 0):
            a, b = pair_idx[:, 0], pair_idx[:, 1]
            X, C = self.X, self.C
            if self.l3 > 0:
                out["geo"] = loss_geo(net, X[a], C[a], X[b], C[b], w, cfg.geo_segments)
            if self.l4 > 0:
                out["tan"] = loss_tan(net, X[a], C[a], X[b], C[b], w)
        return out

    def total(self, t: dict[str, torch.Tensor]) -> torch.Tensor:
        cfg, zero = self.cfg, torch.zeros((), dtype=torch.float64)
        return (
            t["rec"]
            + cfg.w_gen * t["gen"]
            + cfg.w_map * t["map"]
            + cfg.w_latent * t["latent"]
            + cfg.l_smooth * t["smooth"]
            + cfg.l_dyn * t["dyn"]
            + self.l3 * t.get("geo", zero)
            + self.l4 * t.get("tan", zero)
            + cfg.w_palm * t.get("palm", zero)
        )


def fit(
    ds: Dataset,
    cfg: ManifoldParams,
    lim: Limits,
    train_idx: np.ndarray,
    val_idx: np.ndarray,
    use_geo: bool,
    seed: int,
    progress: bool = True,
    fk=None,
) -> tuple[ManifoldModel, list[dict]]:
    """Fit the conditional autoencoder; ``use_geo=False`` is the ``no_geo`` ablation (l3=l4=0).

    ``fk``: the arm's differentiable kinematics (:class:`~kinocatch.manifold.fk_torch.ArmFK`),
    needed when ``cfg.w_palm`` > 0 (the palm-position term near the catch).  Keeps the weights
    with the lowest validation score (generation + reconstruction + weighted palm term).
    Returns the model and the per-epoch history.
    """
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    norm = Normalizer.fit(ds, train_idx)
    config = model_config(ds, cfg, train_idx, use_geo)
    net = CondAutoencoder(
        config["dim"],
        cfg.latent_dim,
        list(cfg.enc_hidden),
        list(cfg.dec_hidden),
        list(cfg.map_hidden),
        cfg.out_rank,
    )
    model = ManifoldModel(net, norm, lim, config)
    obj = Objective(model, ds, cfg, use_geo, fk)
    pairs = knn_pairs(obj.X[train_idx].numpy(), obj.C[train_idx].numpy(), cfg.n_neighbors)
    pairs = train_idx[pairs] if len(pairs) else pairs
    opt = torch.optim.Adam(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    n_batches = max(1, int(np.ceil(len(train_idx) / cfg.batch_size)))
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=cfg.epochs * n_batches)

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
            t = obj.terms(idx, pi)
            loss = obj.total(t)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            for k, v in t.items():
                sums[k] = sums.get(k, 0.0) + float(v.detach()) / n_batches
        net.eval()
        with torch.no_grad():
            vt = obj.terms(val_idx if len(val_idx) else train_idx, None)
        row = {"epoch": epoch, **{f"train_{k}": v for k, v in sums.items()}}
        row.update({f"val_{k}": float(v) for k, v in vt.items()})
        history.append(row)
        score = row["val_gen"] + row["val_rec"] + cfg.w_palm * row.get("val_palm", 0.0)
        if score < best:
            best = score
            best_state = {k: v.clone() for k, v in net.state_dict().items()}
        bar.set_postfix(rec=f"{row['val_rec']:.4f}", gen=f"{row['val_gen']:.4f}")
    if best_state is not None:
        net.load_state_dict(best_state)
    net.eval()
    return model, history


def heldout_metrics(model: ManifoldModel, ds: Dataset, idx: np.ndarray, fk=None) -> dict:
    """Reconstruction and generation RMSE per channel, t_c error and limit-violation rates;
    with the arm kinematics ``fk``, also the mean palm-position error at the catch sample (m).
    """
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
        if fk is not None and len(idx):
            k_c = ds.horizon_pre - 1
            with torch.no_grad():
                p_hat, _ = fk(torch.as_tensor(qh[:, k_c]))
                p_dat, _ = fk(torch.as_tensor(q[:, k_c]))
            out[f"{name}_palm_error_tc_m"] = float((p_hat - p_dat).norm(dim=-1).mean())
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
