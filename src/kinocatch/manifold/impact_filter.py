"""Dataset filtering: keep the successful episodes that are also impact-aware.

The raw policy's successes include hard catches (the palm nearly at rest when it is hit).
The manifold should learn the soft ones, so before resampling, each successful episode must
pass every criterion of ``dataset.filter``:

* ``max_rel_contact_ratio``: relative contact speed (object to palm, at the substep before first
  contact) at most this fraction of the object's own speed then (the palm gives);
* ``max_peak_force_n``: peak contact force at most this;
* ``local_ratio_quantile``: the ratio judged among similar throws. How much a palm can give
  depends on the throw (a flat, fast throw leaves less room than a lob), so one threshold for
  all throws removes the hard throws' catches wholesale and leaves the manifold without data
  where it needs them most. This criterion keeps a success when at most this fraction of its
  ``local_neighbours`` nearest successes in launch-state space gave more (a smaller ratio):
  the gentler catches of every kind of throw.
* ``local_force_quantile``: the peak force judged the same way (kept when at most this fraction
  of those neighbours caught with less force). When the palm barely gives, as the direct
  policy's does, the ratio hardly varies between catches and the force is what tells a gentle
  catch of a throw from a hard one.

Each criterion is off when its param is ``None``.  The thresholds are chosen on validation
throws (``studies/dataset_filter.py``, ``studies/filter_sweep.py``,
``studies/force_filter.py``), never on the test throws.  :func:`impact_filter` returns the
mask and how many episodes each criterion removed; :func:`check_enough` stops the stage when
too few remain for the manifold.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

from kinocatch.params import DatasetFilterParams

LAUNCH_COLUMNS = [f"x0_{i}" for i in range(6)]  # the launch state [p, v] of an episode row


@dataclass
class FilterResult:
    """Which episodes pass, and the counts behind it."""

    keep: np.ndarray  # bool per episode row: successful and impact-aware
    n_success: int
    removed: dict[str, int]  # per criterion, among the successes (an episode may fail several)
    n_removed: int  # successes removed by any criterion

    @property
    def n_kept(self) -> int:
        return int(self.keep.sum())


def contact_ratio(episodes: pd.DataFrame) -> np.ndarray:
    """Relative contact speed over the incoming speed per episode (NaN without contact)."""
    rel = episodes["rel_contact_speed_m_s"].to_numpy(dtype=float)
    inc = episodes["incoming_speed_m_s"].to_numpy(dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return rel / inc


def local_rank(points: np.ndarray, values: np.ndarray, k: int) -> np.ndarray:
    """Per point, the fraction of its ``k`` nearest other points with a smaller value.

    Distances are Euclidean after scaling each coordinate by its standard deviation over the
    points (a coordinate that does not vary is left as it is); with fewer than ``k + 1``
    points, all the others are the neighbours.  Ties do not count as smaller.
    """
    x = np.asarray(points, dtype=float)
    v = np.asarray(values, dtype=float)
    n = len(x)
    if x.ndim != 2 or v.shape != (n,):
        raise ValueError(f"need points (n, d) and values (n,), got {x.shape} and {v.shape}")
    if n < 2:
        return np.zeros(n)
    sd = x.std(axis=0)
    x = (x - x.mean(axis=0)) / np.where(sd > 0, sd, 1.0)
    k = min(k, n - 1)
    _, nb = cKDTree(x).query(x, k=k + 1)
    # drop each point itself (or the farthest hit when duplicates pushed it out of the k + 1)
    keep = nb != np.arange(n)[:, None]
    keep[keep.all(axis=1), -1] = False
    others = nb[keep].reshape(n, k)
    return (v[others] < v[:, None]).mean(axis=1)


def impact_filter(episodes: pd.DataFrame, cfg: DatasetFilterParams) -> FilterResult:
    """Successful episodes that meet every impact criterion of ``cfg`` (NaN fails a criterion).

    A local criterion ranks each success among the other successes with a finite value of its
    measure (contact ratio or peak force).
    """
    need = ["success", "rel_contact_speed_m_s", "incoming_speed_m_s", "peak_contact_force_n"]
    any_local = cfg.local_ratio_quantile is not None or cfg.local_force_quantile is not None
    if any_local:
        need += LAUNCH_COLUMNS
    for col in need:
        if col not in episodes:
            raise KeyError(f"episode rows lack the column '{col}' the dataset filter needs")
    success = episodes["success"].to_numpy(dtype=bool)
    ratio = contact_ratio(episodes)
    force = episodes["peak_contact_force_n"].to_numpy(dtype=float)
    passes = {}
    with np.errstate(invalid="ignore"):
        if cfg.max_rel_contact_ratio is not None:
            passes["rel_contact_ratio"] = ratio <= cfg.max_rel_contact_ratio
        if cfg.max_peak_force_n is not None:
            passes["peak_force"] = force <= cfg.max_peak_force_n
    launch = episodes[LAUNCH_COLUMNS].to_numpy(dtype=float) if any_local else None
    for name, q, value in (
        ("local_rel_contact_ratio", cfg.local_ratio_quantile, ratio),
        ("local_peak_force", cfg.local_force_quantile, force),
    ):
        if q is None:
            continue
        ranked = np.flatnonzero(success & np.isfinite(value))
        local = np.zeros(len(episodes), dtype=bool)
        local[ranked] = local_rank(launch[ranked], value[ranked], cfg.local_neighbours) <= q
        passes[name] = local
    ok = np.ones(len(episodes), dtype=bool)
    for p in passes.values():
        ok &= p
    keep = success & ok
    return FilterResult(
        keep=keep,
        n_success=int(success.sum()),
        removed={k: int((success & ~p).sum()) for k, p in passes.items()},
        n_removed=int((success & ~ok).sum()),
    )


def kept_speeds(episodes: pd.DataFrame, result: FilterResult) -> tuple[float, float] | None:
    """Median relative contact speed and median incoming speed (m/s) of the kept episodes,
    ``None`` when none is kept: their ratio is the dataset's impact measure."""
    if not result.n_kept:
        return None
    return (
        float(np.nanmedian(episodes["rel_contact_speed_m_s"][result.keep])),
        float(np.nanmedian(episodes["incoming_speed_m_s"][result.keep])),
    )


def rollouts_needed(n_kept: int, n_rollouts: int, wanted: int) -> int | None:
    """Rollouts that would keep ``wanted`` trajectories at the rate seen (None: none kept)."""
    if n_kept <= 0:
        return None
    return int(np.ceil(wanted * n_rollouts / n_kept))


def check_enough(
    result: FilterResult, cfg: DatasetFilterParams, n_rollouts: int | None = None
) -> None:
    """Raise (one line) when the filter leaves fewer trajectories than ``cfg.min_trajectories``,
    with the number of rollouts (``dataset.n_throws``) that would keep enough at this rate."""
    if result.n_kept < cfg.min_trajectories:
        need = (
            None
            if n_rollouts is None
            else rollouts_needed(result.n_kept, n_rollouts, cfg.min_trajectories)
        )
        hint = (
            "roll out more throws (dataset.n_throws)"
            if need is None
            else f"it would take about {need} rollouts (dataset.n_throws; now {n_rollouts})"
        )
        raise ValueError(
            f"the dataset filter keeps {result.n_kept} of {result.n_success} successful episodes, "
            f"fewer than dataset.filter.min_trajectories = {cfg.min_trajectories}: {hint}, or "
            f"loosen dataset.filter (removed: {result.removed})"
        )


def quantile_bins(reference: np.ndarray, x: np.ndarray, n_bins: int = 4):
    """Bins of equal counts of ``reference`` (its quantiles; the last bin closed), as
    ``(lo, hi, mask over x)`` per bin."""
    if n_bins < 1:
        raise ValueError(f"n_bins must be >= 1, got {n_bins}")
    edges = np.quantile(reference, np.linspace(0.0, 1.0, n_bins + 1))
    out = []
    for i in range(n_bins):
        lo, hi = edges[i], edges[i + 1]
        out.append((float(lo), float(hi), (x >= lo) & ((x < hi) if i < n_bins - 1 else (x <= hi))))
    return out


def kept_by_quantile_bin(
    episodes: pd.DataFrame, result: FilterResult, column: str = "x0_5", n_bins: int = 4
) -> list[dict]:
    """How many successes and kept episodes fall in each quantile bin of ``column`` (bins of
    equal counts of successes; default: the launch's vertical speed, flat to steep throws):
    where in the throw space the filter takes its trajectories from."""
    if n_bins < 1:
        raise ValueError(f"n_bins must be >= 1, got {n_bins}")
    success = episodes["success"].to_numpy(dtype=bool)
    x = episodes[column].to_numpy(dtype=float)
    if not success.any():
        return []
    return [
        {
            "lo": lo,
            "hi": hi,
            "n_success": int((success & inside).sum()),
            "n_kept": int((result.keep & inside).sum()),
        }
        for lo, hi, inside in quantile_bins(x[success], x, n_bins)
    ]
