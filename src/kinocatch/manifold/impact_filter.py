"""Dataset filtering: keep the successful episodes that are also impact-aware (SPEC 5).

The raw policy's successes include hard catches (the palm nearly at rest when it is hit).
The manifold should learn the soft ones, so before resampling, each successful episode must
pass every criterion of ``dataset.filter``:

* ``max_rel_contact_ratio``: relative contact speed (object to palm, at the substep before first
  contact) at most this fraction of the object's own speed then (the palm gives);
* ``max_peak_force_n``: peak contact force at most this.

The thresholds are chosen on validation throws (``benchmarks/dataset_filter.py``), never on the
test throws.  :func:`impact_filter` returns the mask and how many episodes each criterion
removed; :func:`check_enough` stops the stage when too few remain for the manifold.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from kinocatch.params import DatasetFilterParams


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


def impact_filter(episodes: pd.DataFrame, cfg: DatasetFilterParams) -> FilterResult:
    """Successful episodes that meet every impact criterion of ``cfg`` (NaN fails a criterion)."""
    for col in ("success", "rel_contact_speed_m_s", "incoming_speed_m_s", "peak_contact_force_n"):
        if col not in episodes:
            raise KeyError(f"episode rows lack the column '{col}' the dataset filter needs")
    success = episodes["success"].to_numpy(dtype=bool)
    ratio = contact_ratio(episodes)
    force = episodes["peak_contact_force_n"].to_numpy(dtype=float)
    with np.errstate(invalid="ignore"):
        passes = {
            "rel_contact_ratio": ratio <= cfg.max_rel_contact_ratio,
            "peak_force": force <= cfg.max_peak_force_n,
        }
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


def check_enough(result: FilterResult, cfg: DatasetFilterParams) -> None:
    """Raise when the filter leaves fewer trajectories than ``cfg.min_trajectories``."""
    if result.n_kept < cfg.min_trajectories:
        raise ValueError(
            f"the dataset filter keeps {result.n_kept} of {result.n_success} successful episodes, "
            f"fewer than dataset.filter.min_trajectories = {cfg.min_trajectories}: loosen "
            f"dataset.filter (removed: {result.removed}) or roll out more throws "
            "(dataset.n_throws)"
        )
