"""The teacher frontier's numbers: ``ours`` distilled from a teacher against that teacher.

For one teacher, :func:`teacher_row` takes the paired test rows of the teacher executed
directly and of ``ours`` distilled from it (the same throws, the same randomization draws) and
returns each side's success and median peak contact force (over the episodes with contact) and
median contact ratio (relative contact speed over incoming speed), each with a bootstrap
interval, and the paper's contrast (:func:`kinocatch.evaluation.statistics.contrast`): the
success gain in points and the ratio of mean peak forces, each with a paired bootstrap
interval.  :func:`frontier` collects the rows with the paper's own point (its 54.7 % teacher,
beaten by +30.4 points at 0.27 x the force).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from kinocatch.evaluation.statistics import (
    PAPER_CONTRAST,
    PAPER_TABLE1,
    bootstrap_ci,
    contact_forces,
    contrast,
)

PAPER_POINT = {
    "teacher_success": PAPER_TABLE1["baseline"]["success_rate"],
    "success_gain_pts": PAPER_CONTRAST["success_gap_points"],
    "force_ratio": PAPER_CONTRAST["force_ratio"],
}


def _ratio(df: pd.DataFrame) -> np.ndarray:
    rel = df["rel_contact_speed_m_s"].to_numpy(dtype=float)
    inc = df["incoming_speed_m_s"].to_numpy(dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return rel / inc


def _side(df: pd.DataFrame, prefix: str, n_boot: int, seed: int) -> dict:
    out = {}
    for key, x, stat in (
        ("success", df["success"].to_numpy(dtype=float), np.mean),
        ("force_n", contact_forces(df), np.median),
        ("rel_contact_ratio", _ratio(df), np.median),
    ):
        est, lo, hi = bootstrap_ci(x, n_boot, seed, stat=stat)
        out[f"{prefix}_{key}"], out[f"{prefix}_{key}_ci95"] = est, [lo, hi]
    return out


def teacher_row(episodes: pd.DataFrame, teacher: str, ours: str, n_boot: int, seed: int) -> dict:
    """The frontier row of one teacher from its paired test rows (column ``method``)."""
    dt = episodes[episodes["method"] == teacher].reset_index(drop=True)
    do = episodes[episodes["method"] == ours].reset_index(drop=True)
    if dt.empty or do.empty:
        raise ValueError(f"no test rows for {teacher!r} or {ours!r}")
    c = contrast(episodes, ours, teacher, n_boot, seed)
    return {
        **_side(dt, "teacher", n_boot, seed),
        **_side(do, "ours", n_boot, seed),
        "success_gain_pts": c["success_gap_points"],
        "success_gain_ci95": c["success_gap_points_ci95"],
        "force_ratio": c["force_ratio"],
        "force_ratio_ci95": c["force_ratio_ci95"],
        "n_test_throws": int(len(dt)),
    }


def teacher_only_row(episodes: pd.DataFrame, teacher: str, n_boot: int, seed: int) -> dict:
    """The row of a teacher whose ``ours`` could not be distilled (too few catches kept)."""
    dt = episodes[episodes["method"] == teacher].reset_index(drop=True)
    nan2 = [float("nan"), float("nan")]
    row = {**_side(dt, "teacher", n_boot, seed), "n_test_throws": int(len(dt))}
    for k in (
        "ours_success",
        "ours_force_n",
        "ours_rel_contact_ratio",
        "success_gain_pts",
        "force_ratio",
    ):
        row[k] = float("nan")
    for k in (
        "ours_success_ci95",
        "ours_force_n_ci95",
        "ours_rel_contact_ratio_ci95",
        "success_gain_ci95",
        "force_ratio_ci95",
    ):
        row[k] = nan2
    return row


def frontier(rows: dict[str, dict]) -> dict:
    """``metrics/teachers.json``: every teacher's row, ordered by the teacher's success, and
    the paper's point."""

    def key(n: str) -> tuple:
        v = rows[n].get("teacher_success")
        return (2.0 if v is None or not np.isfinite(v) else float(v), n)

    order = sorted(rows, key=key)
    return {"teachers": {n: rows[n] for n in order}, "paper": PAPER_POINT}
