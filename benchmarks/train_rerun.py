"""How much does a rerun of train_rl move the policy?  A second run against the committed one.

    python benchmarks/train_rerun.py RUN_DIR [--note TEXT]

``RUN_DIR`` holds what a second ``dvc repro train_rl`` wrote (its ``metrics/train.json`` as
``train.json`` and its ``plots/train/validation.csv``), for instance on another machine: the
training is chaotic, so floating-point differences between machines (the committed policy's
own test episodes reproduce only to about 1e-4 N here) grow into a different policy. This puts
its measures beside the committed run's and writes ``benchmarks/results/train_rerun.json``.
"""

from __future__ import annotations

import argparse
import json
import platform
from pathlib import Path

import pandas as pd

from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT

KEYS = (
    "test_success_rate",
    "test_peak_contact_force_n",
    "zero_action_test_success_rate",
    "zero_action_test_peak_contact_force_n",
    "margin_success_points",
    "margin_success_points_ci95",
    "margin_force_fraction",
    "best_step",
    "best_val_success_rate",
    "env_steps_per_s",
    "train_wall_s",
)


def run_summary(train_json: Path, validation_csv: Path) -> dict:
    m = json.loads(train_json.read_text())
    val = pd.read_csv(validation_csv).drop_duplicates("step")
    out = {k: m[k] for k in KEYS}
    out["val_success_rate_range"] = [
        float(val["val_success_rate"].min()),
        float(val["val_success_rate"].max()),
    ]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--note", default="")
    args = ap.parse_args()
    committed = run_summary(
        REPO_ROOT / "metrics" / "train.json", REPO_ROOT / "plots" / "train" / "validation.csv"
    )
    rerun = run_summary(args.run_dir / "train.json", args.run_dir / "validation.csv")
    out = {
        "committed": committed,
        "rerun": rerun,
        "rerun_machine": {"platform": platform.platform(), "processor": platform.processor()},
        "note": args.note,
    }
    for k in ("test_success_rate", "margin_success_points", "best_step", "env_steps_per_s"):
        print(f"{k:>24}: committed {committed[k]:.4g}, rerun {rerun[k]:.4g}")
    write_json(REPO_ROOT / "benchmarks" / "results" / "train_rerun.json", out)


if __name__ == "__main__":
    main()
