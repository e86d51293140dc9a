"""The kinodynamic trajectory manifold: a conditional autoencoder, in torch.

* Encoder ``z = E(xi, c)``, decoder ``(xi_hat, t_c_hat) = G(z, c)``, condition-to-latent map
  ``z = M(c)``; ``c`` is the initial object state ``x_o0``.
* Everything the networks see is normalized with statistics stored beside the weights
  (:class:`Normalizer`): ``xi`` by a per-sample-point mean and one scale per channel (each joint's
  position and velocity), ``c`` and ``t_c`` by mean / std.  In the normalized space the channel
  weighting ``W`` is diagonal with ``w_q`` on positions and ``w_qd`` on velocities.
* :class:`ManifoldModel` saves/loads as weights + a small versioned JSON config (no training
  state needed to load).
* The losses live in :mod:`kinocatch.manifold.losses` (reconstruction, smoothness, dynamics,
  the K-segment pullback length and the tangent term by ``torch.func.jvp``), the training
  loop in :mod:`kinocatch.manifold.fit`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn

from kinocatch.io import atomic_dir
from kinocatch.manifold.dataset import N_JOINTS, Dataset, grid_params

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

    @classmethod
    def of_arm(cls, ix, params) -> Limits:
        """The arm's joint range (a scene's ``SceneIndex``), the velocity limit of
        ``env.arm`` and the acceleration limit the manifold is fit with
        (``manifold.acc_limit_rad_s2``)."""
        return cls(
            ix.arm_range[:, 0].copy(),
            ix.arm_range[:, 1].copy(),
            params.env.arm.vel_limit_rad_s,
            params.manifold.acc_limit_rad_s2,
        )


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
        cfg = dict(self.config)
        cfg["format_version"] = FORMAT_VERSION
        cfg["normalizer"] = self.norm.to_json()
        cfg["limits"] = {
            "q_lo": self.lim.q_lo.tolist(),
            "q_hi": self.lim.q_hi.tolist(),
            "qd_max": self.lim.qd_max,
            "qdd_max": self.lim.qdd_max,
        }
        with atomic_dir(out_dir) as tmp:
            torch.save(self.net.state_dict(), tmp / WEIGHTS_FILE)
            (tmp / CONFIG_FILE).write_text(json.dumps(cfg, indent=1))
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
