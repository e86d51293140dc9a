"""Which impact filter lets `ours` catch more gently than the direct policy it is distilled from?

The direct policy's palm does not give: its successes meet the object at about its incoming
speed, with little spread, so the ratio filter alone (``dataset.filter.local_ratio_quantile``,
chosen by ``studies/filter_sweep.py`` when the residual policy was the teacher) hardly makes the
data gentler. What varies between its catches of similar throws is the peak force. This study
filters the build_dataset stage's own rollouts (the committed direct policy on
``dataset.n_throws`` throws of ``dataset.seed``, rolled out again here) with each setting of
:data:`SETTINGS`, fits the ``ours`` manifold on what is kept (fit_manifold's settings, split and
seed), and runs ``ours`` (its committed query schedule) and the direct policy on the same
validation throws (never the test throws), paired (``evaluation.statistics.contrast``).
One setting filters each object variant's rollouts on its own (:func:`filter_rows`): the
variants differ in force, and the local criteria judge neighbours by launch state alone, so
ranked together a light object's catch passes for being lighter than its neighbours.

The rule, fixed before the run: among the settings that keep at least
``dataset.filter.min_trajectories``, the one whose ``ours`` has the lowest mean peak force on
validation throws while catching at least as often as the params' own setting's ``ours`` less
:data:`SUCCESS_SLACK` (a share, not points); the params' setting when none is lower.

    python studies/force_filter.py [n_val_throws [setting names]]

writes ``studies/results/force_filter.json``.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import harness
import numpy as np
import pandas as pd
import torch

from kinocatch.evaluation.statistics import contrast
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.impact_filter import (
    FilterResult,
    contact_ratio,
    impact_filter,
    kept_by_quantile_bin,
)
from kinocatch.methods.policy import PolicyMethod
from kinocatch.params import REPO_ROOT, load_params, policy_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes

# each setting: dataset.filter keys over the params' own (the first is the params' setting)
BY_VARIANT = "by_variant"  # not a dataset.filter key: the study filters each variant on its own
OFF = {"local_ratio_quantile": None, "local_force_quantile": None}
SETTINGS = {
    "params": {},
    "successes_only": OFF,
    "local_force_0.45": {**OFF, "local_force_quantile": 0.45},
    "local_ratio_0.6_force_0.7": {"local_ratio_quantile": 0.6, "local_force_quantile": 0.7},
    # ranked only among the same object variant's successes (BY_VARIANT)
    "local_force_0.45_by_variant": {**OFF, "local_force_quantile": 0.45, BY_VARIANT: True},
}
SUCCESS_SLACK = 0.02
N_BOOT = 1000


def filter_rows(episodes: pd.DataFrame, cfg, by_variant: bool = False) -> FilterResult:
    """``impact_filter`` over all episodes, or over each object variant's episodes on its own
    (a local criterion then ranks a success only among its variant's successes)."""
    if not by_variant:
        return impact_filter(episodes, cfg)
    keep = np.zeros(len(episodes), dtype=bool)
    n_success, removed, n_removed = 0, {}, 0
    for _, rows in episodes.groupby("variant", sort=True):
        part = impact_filter(rows, cfg)
        keep[episodes.index.get_indexer(rows.index)] = part.keep
        n_success += part.n_success
        n_removed += part.n_removed
        for k, v in part.removed.items():
            removed[k] = removed.get(k, 0) + v
    return FilterResult(keep=keep, n_success=n_success, removed=removed, n_removed=n_removed)


def choose(rows: list[dict], min_trajectories: int) -> dict:
    """The rule of the module docstring; ``rows[0]`` is the params' setting."""
    floor = rows[0]["ours"]["success_rate"] - SUCCESS_SLACK
    return harness.best_row(  # the gentlest of the settings that catch enough
        rows,
        score=lambda r: -r["ours"]["peak_contact_force_n"],
        force=lambda r: r["ours"]["peak_contact_force_n"],
        allowed=lambda r: (
            "ours" in r
            and r["n_trajectories"] >= min_trajectories
            and r["ours"]["success_rate"] >= floor
        ),
    )


def main(n: int = 300, names: list[str] | None = None) -> dict:
    names = list(SETTINGS) if names is None else names
    if names[0] != "params":
        names = ["params", *[k for k in names if k != "params"]]
    p = load_params(profile="paper")
    D = p.dataset
    torch.set_num_threads(1)
    policy = PolicyMethod.load(
        REPO_ROOT / "models" / f"{D.teacher}_policy", policy_params(p, D.teacher)
    )
    seeds = harness.validation_seeds(n)
    direct = run_episodes(p, policy, seeds, desc="direct policy (validation)")
    rec = kd.CommandRecorder(policy)
    episodes = run_episodes(p, rec, episode_seeds(D.n_throws, D.seed), desc="dataset rollouts")
    trajs = rec.arrays()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            setting = dict(SETTINGS[name])
            by_variant = bool(setting.pop(BY_VARIANT, False))
            cfg = D.filter.model_copy(update=setting)
            flt = filter_rows(episodes, cfg, by_variant)
            kept = episodes[flt.keep]
            row = {
                "setting": name,
                "filter": cfg.model_dump(),
                BY_VARIANT: by_variant,
                "n_trajectories": flt.n_kept,
                "removed": flt.removed,
                "kept_by_launch_vz": kept_by_quantile_bin(episodes, flt),
                "dataset_median_peak_force_n": float(np.nanmedian(kept["peak_contact_force_n"])),
                "dataset_mean_peak_force_n": float(np.nanmean(kept["peak_contact_force_n"])),
                "dataset_median_rel_over_incoming": float(np.nanmedian(contact_ratio(kept))),
            }
            if flt.n_kept < max(D.filter.min_trajectories, 2):  # the stage would stop
                rows.append(row)
                continue
            df, held = harness.ours_on_rollouts(
                p, episodes, trajs, flt.keep, Path(tmp) / name, seeds, desc=f"ours, filter {name}"
            )
            row |= {
                "gen_rmse_q_rad": held["gen_rmse_q_rad"],
                "gen_palm_error_tc_m": held["gen_palm_error_tc_m"],
                "ours": harness.table1_metrics(df, N_BOOT),
                "contrast": contrast(
                    pd.concat([df.assign(method="ours"), direct.assign(method="direct")]),
                    "ours",
                    "direct",
                    N_BOOT,
                    0,
                ),
            }
            print(
                name,
                {k: row[k] for k in ("n_trajectories", "dataset_mean_peak_force_n")},
                {k: row["ours"][k] for k in ("success_rate", "peak_contact_force_n")},
                flush=True,
            )
            rows.append(row)
    best = choose(rows, D.filter.min_trajectories)
    out = {
        "n_val_throws": n,
        "seed": harness.VALIDATION_SEED,
        "n_rollouts": D.n_throws,
        "teacher": D.teacher,
        "success_slack": SUCCESS_SLACK,
        "direct_policy": harness.table1_metrics(direct, N_BOOT),
        "settings": rows,
        "best": best["setting"],
    }
    chose = {f"dataset.filter.{k}": v for k, v in best["filter"].items() if k.startswith("local")}
    if best[BY_VARIANT]:  # a new dataset.filter key would have to carry it into the stage
        chose["dataset.filter.local_by_variant"] = True
    harness.write_results("force_filter", out, chose)
    print("best:", best["setting"], chose)
    return out


if __name__ == "__main__":
    main(
        int(sys.argv[1]) if len(sys.argv) > 1 else 300,
        sys.argv[2].split(",") if len(sys.argv) > 2 else None,
    )
