"""A teacher's dataset for the teacher frontier: the same keep rule for every teacher.

Every teacher rolls out the same throws; its successful catches are ranked by how gentle they
are *for their throw* and the ``n_kept`` gentlest are kept, so every teacher hands the manifold
the same number of trajectories.  Gentle is judged locally, as the dataset filter does
(:func:`kinocatch.manifold.impact_filter.local_rank`): a catch's contact ratio (relative contact
speed over incoming speed) or peak force is ranked among the successes of the most similar
throws, so a throw that is hard to catch softly is not crowded out of the dataset.  Ties keep
the earlier rollout.  :func:`union` pools teachers' datasets; :func:`save_compact` stores a
fitted manifold in single precision (the model is rounded to it first, so the stored model is
the evaluated one).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import torch

from kinocatch.io import atomic_file
from kinocatch.manifold.dataset import Dataset
from kinocatch.manifold.impact_filter import LAUNCH_COLUMNS, contact_ratio, local_rank
from kinocatch.manifold.model import WEIGHTS_FILE, ManifoldModel

MEASURES = {
    "contact_ratio": contact_ratio,
    "peak_force": lambda df: df["peak_contact_force_n"].to_numpy(dtype=float),
}


def keep_gentlest(episodes: pd.DataFrame, n_kept: int, by: str, neighbours: int) -> np.ndarray:
    """Boolean mask of the ``n_kept`` gentlest successful episodes (all, if fewer succeed).

    ``by``: ``contact_ratio`` or ``peak_force``; each success is ranked among its
    ``neighbours`` nearest successes in launch state; a success without a finite measure
    ranks last.
    """
    if by not in MEASURES:
        raise ValueError(f"unknown keep measure {by!r}; known: {sorted(MEASURES)}")
    success = episodes["success"].to_numpy(dtype=bool)
    value = MEASURES[by](episodes)
    idx = np.flatnonzero(success)
    keep = np.zeros(len(episodes), dtype=bool)
    if len(idx) == 0:
        return keep
    finite = np.isfinite(value[idx])
    rank = np.full(len(idx), np.inf)
    if finite.sum() > 1:
        launch = episodes[LAUNCH_COLUMNS].to_numpy(dtype=float)[idx[finite]]
        rank[finite] = local_rank(launch, value[idx[finite]], neighbours)
    elif finite.sum() == 1:
        rank[finite] = 0.0
    order = np.lexsort((idx, rank))  # by rank, then the earlier rollout
    keep[idx[order[:n_kept]]] = True
    return keep


def union(datasets: list[Dataset]) -> Dataset:
    """One dataset holding every trajectory of ``datasets`` (same grid and variants)."""
    if not datasets:
        raise ValueError("no datasets to pool")
    first = datasets[0]
    for d in datasets[1:]:
        if d.variants != first.variants or d.grid != first.grid:
            raise ValueError("datasets of different variants or time grids cannot be pooled")
    cat = {
        f: np.concatenate([getattr(d, f) for d in datasets])
        for f in ("xi", "cond", "t_c", "variant_id", "mass_kg", "seed")
    }
    return replace(first, **cat, source=None)


def save_compact(model: ManifoldModel, out_dir: str | Path) -> Path:
    """Round ``model``'s weights to single precision, then save it with float32 weights."""
    with torch.no_grad():
        for p in model.net.parameters():
            p.copy_(p.float().to(p.dtype))
    out = model.save(out_dir)
    weights = {k: v.float() for k, v in model.net.state_dict().items()}
    with atomic_file(out / WEIGHTS_FILE) as tmp:
        torch.save(weights, tmp)
    return out
