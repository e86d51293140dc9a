"""Table I and friends: bootstrap intervals, method tables (md / csv / tex), paper numbers.

Every number in a table comes from the per-episode DataFrame of
:func:`kinocatch.runtime.episodes.run_episodes`; nothing is typed by hand except the paper's own
reported values (:data:`PAPER_TABLE1`), shown beside ours.
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd

# the paper's Table I (peak v is reported in mm/s: the paper's m/s label cannot hold for its values)
PAPER_TABLE1 = {
    "baseline": {
        "success_rate": 0.547,
        "peak_contact_force_n": 120.7,
        "net_force_n": 9.85,
        "peak_velocity_mm_s": 187.3,
    },
    "ours": {
        "success_rate": 0.851,
        "peak_contact_force_n": 32.1,
        "net_force_n": 4.3,
        "peak_velocity_mm_s": 83.1,
    },
}
METRICS = (
    "success_rate",
    "peak_contact_force_n",
    "net_force_n",
    "peak_velocity_mm_s",
    "rel_contact_speed_m_s",
)
PAPER_METRICS = METRICS[:4]  # the paper reports no contact speed


def bootstrap_ci(
    x: np.ndarray, n_boot: int, seed: int, stat=np.mean, level: float = 0.95
) -> tuple[float, float, float]:
    """Point estimate and percentile bootstrap interval of ``stat`` over the finite values
    (``n_boot`` = 0: the point estimate alone, the interval NaN)."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return float("nan"), float("nan"), float("nan")
    if n_boot == 0:
        return float(stat(x)), float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, x.size, size=(n_boot, x.size))
    boots = stat(x[idx], axis=1)
    a = (1 - level) / 2
    return float(stat(x)), float(np.quantile(boots, a)), float(np.quantile(boots, 1 - a))


def contact_forces(df: pd.DataFrame) -> np.ndarray:
    """Peak contact force per episode, NaN where the object touched nothing (Table I's force
    is over the episodes with contact)."""
    touched = np.isfinite(df["first_contact_time_s"].to_numpy(dtype=float))
    return np.where(touched, df["peak_contact_force_n"].to_numpy(dtype=float), np.nan)


def check_same_throws(a: pd.DataFrame, b: pd.DataFrame) -> None:
    """Raise unless two methods' episode rows are the same seeded throws in the same order."""
    if len(a) != len(b) or not (a["seed"].to_numpy() == b["seed"].to_numpy()).all():
        raise ValueError("the two methods' rows are not the same throws in the same order")


def paired_difference(
    a: np.ndarray,
    b: np.ndarray,
    n_boot: int,
    seed: int,
    relative: bool = False,
    level: float = 0.95,
) -> tuple[float, float, float]:
    """``mean(a) - mean(b)`` over paired rows (two methods on the same throws), or with
    ``relative`` ``mean(a) / mean(b) - 1``, with a percentile bootstrap interval that resamples
    the pairs together.  A NaN is left out of its own method's mean only."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape or a.ndim != 1:
        raise ValueError(
            f"paired rows must be two 1-D arrays of one length, got {a.shape} and {b.shape}"
        )
    if a.size == 0:
        return float("nan"), float("nan"), float("nan")

    def stat(ia, ib):
        with warnings.catch_warnings():  # a resample of only NaNs has no mean: NaN, left out
            warnings.simplefilter("ignore", RuntimeWarning)
            ma, mb = np.nanmean(ia, axis=-1), np.nanmean(ib, axis=-1)
        return ma / mb - 1.0 if relative else ma - mb

    rng = np.random.default_rng(seed)
    idx = rng.integers(0, a.size, size=(n_boot, a.size))
    boots = stat(a[idx], b[idx])
    q = (1 - level) / 2
    return float(stat(a, b)), float(np.nanquantile(boots, q)), float(np.nanquantile(boots, 1 - q))


def method_summary(df: pd.DataFrame, n_boot: int, seed: int) -> dict:
    """Per method: each Table-I metric with its 95 % bootstrap interval, plus latency.

    The one summary of episode rows (:func:`kinocatch.runtime.episodes.run_episodes`'s):
    Table I, train_rl's test numbers, the sensitivity cells and the studies all use it, so the
    same method on the same throws gives the same numbers everywhere.  ``n_boot`` = 0 gives
    the point estimates alone (intervals NaN).

    Success is over all episodes (an unstable episode is a failure).  Peak and net contact
    force are over the episodes with contact, the peak (rebound) velocity over the successful
    catches: after a miss it measures the object falling past the hand, not the impact.
    Episodes flagged unstable (MuJoCo bad-velocity warning) are left out of the force and
    velocity statistics; their count is reported.  Also: the share of episodes with contact
    and with a drop, and the median contact speed and give (:func:`_contact_shares`).
    """
    out = {}
    for name, g in df.groupby("method", sort=False):
        row: dict = {"n_episodes": int(len(g))}
        succ = g["success"].to_numpy(dtype=float)
        row["success_rate"], *ci = bootstrap_ci(succ, n_boot, seed)
        row["success_rate_ci95"] = ci
        unstable = g["unstable"].to_numpy(dtype=bool) if "unstable" in g else np.zeros(len(g), bool)
        row["n_unstable"] = int(unstable.sum())
        stable = g[~unstable]
        touched = stable[np.isfinite(stable["first_contact_time_s"])]
        caught = stable[stable["success"].astype(bool)]
        for m in METRICS[1:]:
            src = caught if m == "peak_velocity_mm_s" else touched
            if m not in src:  # rows of an older run lack the newer columns
                row[m], row[f"{m}_ci95"] = float("nan"), [float("nan"), float("nan")]
                continue
            row[m], *ci = bootstrap_ci(src[m].to_numpy(), n_boot, seed)
            row[f"{m}_ci95"] = ci
        # episodes a study steps itself time no planning query
        lat = g["plan_latency_ms"].to_numpy() if "plan_latency_ms" in g else np.full(len(g), np.nan)
        row["plan_latency_ms"], *ci = bootstrap_ci(lat, n_boot, seed, stat=np.median)
        row["plan_latency_ms_ci95"] = ci
        row.update(_contact_shares(g, touched))
        out[str(name)] = row
    return out


def _contact_shares(g: pd.DataFrame, touched: pd.DataFrame) -> dict:
    """How often the object was touched and dropped, and how gently it was met (medians over
    the episodes with contact; the give is the contact speed over the incoming speed)."""
    out = {
        "contact_rate": len(touched) / len(g) if len(g) else float("nan"),
        "floor_rate": float(g["floor_contact"].mean()) if "floor_contact" in g else float("nan"),
    }
    for key, x in (
        ("rel_contact_speed_m_s_median", touched.get("rel_contact_speed_m_s")),
        (
            "rel_over_incoming_median",
            touched["rel_contact_speed_m_s"] / touched["incoming_speed_m_s"]
            if {"rel_contact_speed_m_s", "incoming_speed_m_s"} <= set(touched)
            else None,
        ),
    ):
        vals = np.asarray([] if x is None else x, dtype=float)
        vals = vals[np.isfinite(vals)]
        out[key] = float(np.median(vals)) if vals.size else float("nan")
    return out


PAPER_CONTRAST = {  # the paper's Table I: ours against the direct policy executed directly
    "success_gap_points": 100
    * (PAPER_TABLE1["ours"]["success_rate"] - PAPER_TABLE1["baseline"]["success_rate"]),
    "force_ratio": PAPER_TABLE1["ours"]["peak_contact_force_n"]
    / PAPER_TABLE1["baseline"]["peak_contact_force_n"],
}


def contrast(episodes: pd.DataFrame, a: str, b: str, n_boot: int, seed: int) -> dict:
    """The paper's contrast of method ``a`` against ``b`` on the same throws, paired: the
    success gap in points and the ratio of mean peak contact forces (over each method's
    episodes with contact), each with a paired bootstrap interval."""
    da, db = (episodes[episodes["method"] == m].reset_index(drop=True) for m in (a, b))
    check_same_throws(da, db)
    gap = paired_difference(
        da["success"].to_numpy(float), db["success"].to_numpy(float), n_boot, seed
    )
    rel = paired_difference(contact_forces(da), contact_forces(db), n_boot, seed, relative=True)
    return {
        "methods": [a, b],
        "success_gap_points": 100 * gap[0],
        "success_gap_points_ci95": [100 * gap[1], 100 * gap[2]],
        "force_ratio": 1.0 + rel[0],
        "force_ratio_ci95": [1.0 + rel[1], 1.0 + rel[2]],
        "paper": PAPER_CONTRAST,
    }
