"""Reference-trajectory baselines fitted on the same dataset as the manifold.

* :class:`NearestTrajectory`: the stored trajectory whose condition ``x_o0`` is nearest
  (Mahalanobis distance under the training conditions' covariance).
* :class:`ConditionalProMP`: a ProMP (radial-basis weights of every joint's position and velocity
  over the sample index, plus t_c) with a joint Gaussian over [weights; condition]; the
  reference is the conditional mean given ``x_o0`` (Gaussian conditioning; one-component GMR).

Both answer ``synthesize(x0)`` with the same :class:`~kinocatch.manifold.synthesis.Reference` as the
manifold, so the methods share one controller and one evaluation path.
"""

from __future__ import annotations

import numpy as np

from kinocatch.manifold.dataset import N_JOINTS, Dataset, time_grid
from kinocatch.manifold.synthesis import Reference
from kinocatch.params import DatasetParams


def _safe_cov(cond: np.ndarray) -> np.ndarray:
    """Condition covariance, regularized (diagonal fallback for very few samples)."""
    if len(cond) > cond.shape[1]:
        cov = np.cov(cond.T)
    else:
        cov = np.diag(np.maximum(cond.var(axis=0), 1e-6))
    return cov + 1e-6 * (np.trace(cov) / cov.shape[0] + 1e-12) * np.eye(cov.shape[0])


def _check(x0) -> np.ndarray:
    x = np.atleast_2d(np.asarray(x0, dtype=float))
    if x.shape[1:] != (6,) or x.ndim != 2:
        raise ValueError(f"initial object state must have shape (6,) or (B, 6), got {np.shape(x0)}")
    if not np.all(np.isfinite(x)):
        raise ValueError("initial object state contains NaN or inf")
    return x


class NearestTrajectory:
    """kNN (k = 1) lookup of the stored trajectory with the nearest condition."""

    def __init__(self, ds: Dataset, idx: np.ndarray | None = None):
        idx = np.arange(len(ds)) if idx is None else np.asarray(idx)
        self.xi = ds.xi[idx].astype(np.float64)
        self.t_c = ds.t_c[idx].astype(np.float64)
        cond = ds.cond[idx]
        if len(idx) == 0:
            raise ValueError("NearestTrajectory needs at least one stored trajectory")
        self.mean = cond.mean(0)
        cov = _safe_cov(cond)
        self.L = np.linalg.cholesky(np.linalg.inv(cov))  # whitening: |L^T (c - mean)|
        self.keys = (cond - self.mean) @ self.L
        self.key_sq = (self.keys**2).sum(1)
        self.H = ds.horizon
        self.grid = ds.grid

    def lookup(self, x: np.ndarray) -> np.ndarray:
        k = (x - self.mean) @ self.L
        d2 = self.key_sq[None] - 2 * k @ self.keys.T
        return np.argmin(d2, axis=1)

    def synthesize(self, x0) -> Reference:
        x = _check(x0)
        j = self.lookup(x)
        return _reference(self.xi[j], self.t_c[j], self.H, self.grid)


class ConditionalProMP:
    """ProMP weights + Gaussian conditioning on the initial object state."""

    def __init__(self, ds: Dataset, n_basis: int, ridge: float, idx: np.ndarray | None = None):
        idx = np.arange(len(ds)) if idx is None else np.asarray(idx)
        H = ds.horizon
        s = np.linspace(0, 1, H)
        centers = np.linspace(0, 1, n_basis)
        width = 1.0 / (n_basis - 1) if n_basis > 1 else 1.0
        Phi = np.exp(-0.5 * ((s[:, None] - centers[None]) / width) ** 2)
        self.Phi = Phi / Phi.sum(1, keepdims=True)  # (H, n_b), normalized RBFs
        self.n_basis, self.H, self.grid = n_basis, H, ds.grid
        xi = ds.xi[idx].astype(np.float64)
        Y = xi.reshape(len(idx), 2, H, N_JOINTS)  # [q | qd] blocks
        pinv = np.linalg.solve(self.Phi.T @ self.Phi + ridge * np.eye(n_basis), self.Phi.T)
        W = np.einsum("bh,nchj->ncbj", pinv, Y).reshape(len(idx), -1)  # (N, 2 n_b 7)
        feats = np.concatenate([W, ds.t_c[idx, None]], axis=1)
        cond = ds.cond[idx]
        self.mu_w, self.mu_c = feats.mean(0), cond.mean(0)
        Fw, Fc = feats - self.mu_w, cond - self.mu_c
        n = max(len(idx) - 1, 1)
        S_wc = Fw.T @ Fc / n
        S_cc = Fc.T @ Fc / n + ridge * np.eye(6)
        self.gain = S_wc @ np.linalg.inv(S_cc)  # (n_w + 1, 6)

    def weights(self, x: np.ndarray) -> np.ndarray:
        return self.mu_w + (x - self.mu_c) @ self.gain.T

    def synthesize(self, x0) -> Reference:
        x = _check(x0)
        w = self.weights(x)
        B = x.shape[0]
        Wb = w[:, :-1].reshape(B, 2, self.n_basis, N_JOINTS)
        Y = np.einsum("hb,ncbj->nchj", self.Phi, Wb)  # (B, 2, H, 7)
        return _reference(Y.reshape(B, -1), w[:, -1], self.H, self.grid)


def _reference(xi: np.ndarray, t_c: np.ndarray, H: int, grid: DatasetParams) -> Reference:
    B = xi.shape[0]
    d = H * N_JOINTS
    tc = np.maximum(np.asarray(t_c, dtype=float), 0.05)
    return Reference(
        q=xi[:, :d].reshape(B, H, N_JOINTS),
        qd=xi[:, d:].reshape(B, H, N_JOINTS),
        t_c=tc,
        times=np.stack([time_grid(t, grid) for t in tc]),
        mahalanobis=np.full(B, np.nan),
        out_of_distribution=np.zeros(B, dtype=bool),
    )
