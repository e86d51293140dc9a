"""One-at-a-time variations of the compliant controller's parameters, on validation throws.

Runs ``ours`` and ``ours_replan`` with the committed artifacts, changing one ``control`` parameter
at a time (closing distance and lead, pre-shape, soft-zone and contact stiffness scales), on
validation throws with their own seed (never the test throws).  Prints success and the median
peak contact force per variation.  Usage: ``python benchmarks/controller_sweep.py [n_throws]``;
writes ``benchmarks/results/controller_sweep.json``.
"""

from __future__ import annotations

import sys

import torch
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes

SEED = VALIDATION_SEED
METHODS = ["ours", "ours_replan"]
VARIATIONS = [
    {},
    {"close_distance_m": 0.08},
    {"close_distance_m": 0.16},
    {"close_lead_s": 0.0},
    {"close_lead_s": 0.05},
    {"preshape_synergy": 0.6},
    {"preshape_synergy": 1.8},
    {"soft_scale": 0.7},
    {"contact_scale": 0.5},
]


def main(n: int = 100) -> dict:
    torch.set_num_threads(1)
    p0 = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = episode_seeds(n, SEED)
    rows = []
    for change in VARIATIONS:
        p = p0.model_copy(update={"control": p0.control.model_copy(update=change)})
        row = {"change": change}
        for name, meth in build_methods(p, REPO_ROOT, ds, METHODS).items():
            df = run_episodes(p, meth, seeds, progress=False)
            row[name] = {
                "success_rate": float(df["success"].mean()),
                "peak_contact_force_n_median": float(df["peak_contact_force_n"].median()),
            }
        rows.append(row)
        print(
            f"{str(change or 'params.yaml'):<32}",
            "  ".join(
                f"{m} {100 * row[m]['success_rate']:5.1f}% "
                f"{row[m]['peak_contact_force_n_median']:5.1f} N"
                for m in METHODS
            ),
            flush=True,
        )
    out = {"n_throws": n, "seed": SEED, "runs": rows}
    write_json(REPO_ROOT / "benchmarks" / "results" / "controller_sweep.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100)
