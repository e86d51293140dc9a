"""How strict should the dataset's impact-aware filter be?  Chosen by what `ours` does with it.

``studies/dataset_filter.py`` turns a pair of quantiles into the filter's thresholds: among
the policy's successful catches on validation throws, the contact-speed ratio's and the peak
force's quantiles.  A setting may instead (or also) hold a local quantile: the ratio judged among
the most similar throws (``dataset.filter.local_ratio_quantile``; the stage's own successes are
ranked, no threshold is carried over).  This sweeps such settings.  For each, it filters the
build_dataset stage's own rollouts (the committed policy on ``dataset.n_throws`` throws of
``dataset.seed``, rolled out again here), fits the ``ours`` manifold on what is kept (the
fit_manifold stage's settings, split and seed), and runs ``ours`` (its committed query
schedule) on validation throws (their
own seed, never the test throws).  The choice: among the settings whose kept data are impact-aware
(median relative contact speed at most :data:`MAX_DATASET_RATIO` of the median incoming speed)
and many enough (``dataset.filter.min_trajectories``), rolled out on the params'
``dataset.n_throws`` and measured on as many validation throws as this run, the one with the
highest validation success (the earliest listed on ties); the others are measured and
reported.  Usage: ``python studies/filter_sweep.py [n_throws [settings]]`` with
``settings`` like ``0.75/0.9,none/0.75,none/none/0.6`` (ratio quantile / force quantile
[/ local ratio quantile]; default: :data:`SETTINGS`); rows of other settings, rollout or
validation counts already in ``studies/results/filter_sweep.json`` are kept, so the sweep
can be extended.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

import harness
import numpy as np
import torch
from harness import VALIDATION_SEED, thresholds

from kinocatch.manifold import dataset as kd
from kinocatch.manifold.impact_filter import (
    contact_ratio,
    impact_filter,
    kept_by_quantile_bin,
    kept_speeds,
    quantile_bins,
)
from kinocatch.methods.policy import PolicyMethod
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes

SEED = VALIDATION_SEED
# (ratio quantile, force quantile, local ratio quantile), None: that criterion left out
SETTINGS = [(0.6, 0.9, None), (None, None, 0.5), (None, None, 0.6)]
MAX_DATASET_RATIO = 0.7  # the dataset's median relative contact speed / median incoming speed
OUT = REPO_ROOT / "benchmarks" / "results" / "filter_sweep.json"


def allowed(row: dict, n_rollouts: int, n_val: int) -> bool:
    """A setting may be chosen: enough impact-aware trajectories from the stage's rollout
    count, measured on ``n_val`` validation throws (rates on fewer throws do not compete)."""
    return (
        row["n_rollouts"] == n_rollouts
        and row.get("n_val_throws") == n_val
        and row["enough"]
        and row["dataset_rel_over_incoming"] <= MAX_DATASET_RATIO
    )


def best_setting(rows: list[dict], n_rollouts: int, n_val: int) -> dict | None:
    """The allowed setting :func:`harness.best_row` keeps (the most validation catches)."""
    row = harness.best_row(rows, allowed=lambda r: allowed(r, n_rollouts, n_val))
    if row is None:
        return None
    return {k: row.get(k) for k in ("ratio_quantile", "force_quantile", "local_quantile")}


def success_by_quartile(df, column: str) -> list[dict]:
    """Success rate in each quartile of ``column`` over the episodes (flat to steep throws for
    the launch's vertical speed ``x0_5``)."""
    x = df[column].to_numpy(dtype=float)
    ok = df["success"].to_numpy(dtype=bool)
    return [
        {"lo": lo, "hi": hi, "n": int(inside.sum()), "success_rate": float(ok[inside].mean())}
        for lo, hi, inside in quantile_bins(x, x, 4)
    ]


def parse_settings(text: str) -> list[tuple[float | None, float | None, float | None]]:
    """``"0.75/0.9,none/none/0.6"`` -> ``[(0.75, 0.9, None), (None, None, 0.6)]``."""
    q = lambda v: None if v.strip().lower() == "none" else float(v)  # noqa: E731
    out = []
    for item in text.split(","):
        vals = [q(v) for v in item.split("/")]
        if len(vals) not in (2, 3):
            raise ValueError(f"a setting is ratio/force[/local] quantiles, got {item!r}")
        out.append((*vals, None) if len(vals) == 2 else tuple(vals))
    return out


def main(n: int = 200, settings=None) -> dict:
    settings = SETTINGS if settings is None else settings
    p = load_params(profile="paper")
    D = p.dataset
    torch.set_num_threads(1)
    policy = PolicyMethod.load(REPO_ROOT / "models" / "direct_policy", p)
    val = run_episodes(p, policy, episode_seeds(300, SEED), desc="validation (thresholds)")
    ok = val["success"].to_numpy(dtype=bool)
    ratio_ok = contact_ratio(val)[ok]
    force_ok = val["peak_contact_force_n"].to_numpy(dtype=float)[ok]
    rec = kd.CommandRecorder(policy)
    episodes = run_episodes(p, rec, episode_seeds(D.n_throws, D.seed), desc="dataset rollouts")
    trajs = rec.arrays()
    seeds = episode_seeds(n, SEED)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (rq, fq, lq) in enumerate(settings):
            chosen = {**thresholds(ratio_ok, force_ok, rq, fq), "local_ratio_quantile": lq}
            flt = impact_filter(episodes, D.filter.model_copy(update=chosen))
            df, held = harness.ours_on_rollouts(
                p,
                episodes,
                trajs,
                flt.keep,
                Path(tmp) / f"setting_{k}",
                seeds,
                desc=f"ours, filter quantiles {rq}/{fq}/{lq}",
            )
            kept = episodes[flt.keep]
            rel, inc = kept_speeds(episodes, flt) or (np.nan, np.nan)
            summary = harness.table1_metrics(df)
            row = {
                "ratio_quantile": rq,
                "force_quantile": fq,
                "local_quantile": lq,
                "n_rollouts": D.n_throws,
                "n_val_throws": n,
                "thresholds": chosen,
                "n_trajectories": flt.n_kept,
                "kept_by_launch_vz": kept_by_quantile_bin(episodes, flt),
                "enough": flt.n_kept >= D.filter.min_trajectories,
                "dataset_median_rel_contact_speed_m_s": rel,
                "dataset_median_incoming_speed_m_s": inc,
                "dataset_rel_over_incoming": rel / inc,
                "dataset_median_peak_force_n": float(np.nanmedian(kept["peak_contact_force_n"])),
                "gen_rmse_q_rad": held["gen_rmse_q_rad"],
                "gen_palm_error_tc_m": held["gen_palm_error_tc_m"],
                **{k: summary[k] for k in ("success_rate", "contact_rate", "peak_contact_force_n")},
                "success_by_launch_vz": success_by_quartile(df, "x0_5"),
            }
            print(row, flush=True)
            rows.append(row)

    def key(r):
        q = (r["ratio_quantile"], r["force_quantile"], r.get("local_quantile"))
        return (r["n_rollouts"], r["n_val_throws"], *q)

    new = {key(r) for r in rows}
    prev = json.loads(OUT.read_text()) if OUT.is_file() else {"settings": []}
    old = [r for r in prev["settings"] if "n_rollouts" in r]
    for r in old:  # rows from before the count was kept per row: the run's own count
        r.setdefault("n_val_throws", prev.get("n_throws"))
        r.setdefault("local_quantile", None)
    rows = [r for r in old if key(r) not in new] + rows
    out = {"n_throws": n, "seed": SEED, "method": "ours", "settings": rows}
    out["max_dataset_rel_over_incoming"] = MAX_DATASET_RATIO
    out["best"] = best_setting(rows, D.n_throws, n)
    print("best:", out["best"])
    best = out["best"] or {}
    chose = {f"dataset.filter.{k}": v for k, v in best.get("thresholds", {}).items()}
    harness.write_results("filter_sweep", out, chose)
    return out


if __name__ == "__main__":
    main(
        int(sys.argv[1]) if len(sys.argv) > 1 else 200,
        parse_settings(sys.argv[2]) if len(sys.argv) > 2 else None,
    )
