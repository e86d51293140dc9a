"""Choosing the dataset filter's thresholds on validation throws (never the test throws).

Rolls the trained policy (``models/direct_policy``) out on validation throws, as the build_dataset
stage does on its own throws, and takes the impact measures of the successful episodes: the
relative contact speed over the incoming speed, and the peak contact force.  The rule: a
quantile of each among the successes (the ratio's rounded up to 0.01, the force's up to 1 N);
the pair of quantiles is the one ``studies/filter_sweep.py`` chose by what ``ours`` does with
the filtered data (without its results: the gentler three quarters by ratio, and the hardest
tenth by force cut).  A quantile the sweep left out turns its criterion off (``None``); the
sweep's local quantile (the ratio judged among similar throws, ranked within the stage's own
successes) is carried over as it is.  ``params.yaml``'s ``dataset.filter`` holds these values
(a test checks it).  Usage:
``python studies/dataset_filter.py [n_throws]``; writes
``studies/results/dataset_filter.json``.
"""

from __future__ import annotations

import json
import sys

import harness
import numpy as np
import torch
from harness import VALIDATION_SEED, thresholds

from kinocatch.manifold.impact_filter import contact_ratio, impact_filter
from kinocatch.methods.policy import PolicyMethod
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes

DEFAULT_QUANTILES = {"ratio_quantile": 0.75, "force_quantile": 0.90}
SWEEP = REPO_ROOT / "benchmarks" / "results" / "filter_sweep.json"


def main(n: int = 300) -> dict:
    torch.set_num_threads(1)
    params = load_params(profile="paper")
    policy = PolicyMethod.load(REPO_ROOT / "models" / "direct_policy", params)
    df = run_episodes(params, policy, episode_seeds(n, VALIDATION_SEED), desc="validation")
    ok = df["success"].to_numpy(dtype=bool)
    ratio = contact_ratio(df)[ok]
    force = df["peak_contact_force_n"].to_numpy(dtype=float)[ok]
    q = json.loads(SWEEP.read_text())["best"] if SWEEP.is_file() else DEFAULT_QUANTILES
    if q is None:
        raise SystemExit(f"{SWEEP} chose no pair of quantiles: extend the sweep (its docstring)")
    chosen = {
        **thresholds(ratio, force, q["ratio_quantile"], q["force_quantile"]),
        "local_ratio_quantile": q.get("local_quantile"),
    }
    cfg = params.dataset.filter.model_copy(update=chosen)
    res = impact_filter(df, cfg)
    out = {
        "n_throws": n,
        "seed": VALIDATION_SEED,
        "policy_success_rate": harness.table1_metrics(df)["success_rate"],
        "ratio_quantile": q["ratio_quantile"],
        "force_quantile": q["force_quantile"],
        "local_quantile": q.get("local_quantile"),
        "chosen": chosen,
        "kept_fraction_of_successes": res.n_kept / max(res.n_success, 1),
        "removed_by_criterion": res.removed,
        "successes": {
            "rel_over_incoming_quantiles_10_50_90": np.nanquantile(ratio, [0.1, 0.5, 0.9]).tolist(),
            "peak_force_n_quantiles_10_50_90": np.nanquantile(force, [0.1, 0.5, 0.9]).tolist(),
        },
    }
    print(out)
    harness.write_results(
        "dataset_filter", out, {f"dataset.filter.{k}": v for k, v in chosen.items()}
    )
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 300)
