"""How far `ours` really is from the baseline (the policy executed directly), on many throws.

Issue 16 asks for the paper's comparison on the 300 test throws: `ours`' peak-force interval
entirely below the baseline's, with `ours`' success not below the baseline's interval.  This
runs both methods on the same ``n_throws`` validation throws (seed ``VALIDATION_SEED``, never the
test throws; `ours` with its committed query schedule) and gives the paired differences with
bootstrap intervals, and, from the measured force difference and spreads, about how many throws
per method the two force intervals would need to come apart.

The same comparison is made for the other methods named (default ``ours_refined``, the latent
search with the impact term), keyed ``<method>_minus_baseline``.

Usage: ``python benchmarks/ours_vs_baseline.py [n_throws [methods]]``; writes
``benchmarks/results/ours_vs_baseline.json``.  Uses the committed paper-profile artifacts.
"""

from __future__ import annotations

import json
import sys

import numpy as np
import torch
from filter_sweep import success_by_quartile
from validation import VALIDATION_SEED

from kinocatch.evaluation.statistics import check_same_throws, contact_forces, paired_difference
from kinocatch.io import write_json
from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes

N_BOOT = 2000
BOOT_SEED = 7
Z95 = 1.96


def throws_to_separate(f_a: np.ndarray, f_b: np.ndarray) -> float:
    """Throws per method at which two 95 % intervals of the mean force (normal approximation)
    stop overlapping, for the measured difference and spreads; inf when the means are equal."""
    d = abs(np.nanmean(f_a) - np.nanmean(f_b))
    s = np.nanstd(f_a) + np.nanstd(f_b)
    return float("inf") if d == 0 else float((Z95 * s / d) ** 2)


def main(n_throws: int, others: list[str]) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = episode_seeds(n_throws, VALIDATION_SEED)
    methods = build_methods(p, REPO_ROOT, ds, ["baseline", "ours", *others])
    rows = {n: run_episodes(p, m, seeds, desc=n) for n, m in methods.items()}
    base = rows["baseline"]
    f_b = contact_forces(base)
    s_b = base["success"].to_numpy(dtype=float)
    res = {
        "n_throws": n_throws,
        "seed": VALIDATION_SEED,
        "success_rate": {"baseline": float(s_b.mean())},
        "peak_contact_force_n": {"baseline": float(np.nanmean(f_b))},
        "success_by_launch_vz": {"baseline": success_by_quartile(base, "x0_5")},
        "n_test_throws": p.evaluate.n_test_throws,
    }
    for name in ["ours", *others]:
        df = rows[name]
        check_same_throws(df, base)
        f, s = contact_forces(df), df["success"].to_numpy(dtype=float)
        d_s = paired_difference(s, s_b, N_BOOT, BOOT_SEED)
        d_f = paired_difference(f, f_b, N_BOOT, BOOT_SEED)
        res["success_rate"][name] = float(s.mean())
        res["peak_contact_force_n"][name] = float(np.nanmean(f))
        res[f"{name}_minus_baseline"] = {
            "success_points": 100 * d_s[0],
            "success_points_ci95": [100 * d_s[1], 100 * d_s[2]],
            "force_n": d_f[0],
            "force_n_ci95": list(d_f[1:]),
            "throws_for_force_intervals_apart": throws_to_separate(f, f_b),
        }
        # where the two differ: flat (small launch v_z) to steep throws
        res["success_by_launch_vz"][name] = success_by_quartile(df, "x0_5")
    print(json.dumps(res, indent=1))
    write_json(REPO_ROOT / "benchmarks" / "results" / "ours_vs_baseline.json", res)
    return res


if __name__ == "__main__":
    main(
        int(sys.argv[1]) if len(sys.argv) > 1 else 2000,
        sys.argv[2].split(",") if len(sys.argv) > 2 else ["ours_refined"],
    )
