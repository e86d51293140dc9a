"""How much does a rerun of train_residual move the residual policy?  Other runs against the
committed one.

    python studies/train_rerun.py [LABEL=RUN_DIR ...] [--note LABEL=TEXT] [--scale LABEL=RAD]

Each ``RUN_DIR`` holds what another train_residual run wrote (its
``metrics/train_residual.json`` as ``train.json`` and its ``plots/train_residual/validation.csv``
as ``validation.csv``): on another machine, where the training's
chaos grows floating-point differences (the committed policy's own test episodes reproduce only
to about 1e-4 N there) into a different policy, or with another ``seed``. This puts their
measures beside the committed run's and writes ``studies/results/train_rerun.json``
(``reruns.LABEL``), rows of earlier labels kept; ``--scale LABEL=RAD`` records a run's
``train.residual_scale_rad`` (the joint corrections' scale; default: params.yaml's).
"""

from __future__ import annotations

import argparse
import json
import platform
from pathlib import Path

import harness
import pandas as pd

from kinocatch.params import REPO_ROOT, load_params, policy_params

OUT = REPO_ROOT / "studies" / "results" / "train_rerun.json"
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


def run_row(train_json: Path, validation_csv: Path) -> dict:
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
    ap.add_argument("runs", nargs="*", help="LABEL=RUN_DIR")
    ap.add_argument("--note", action="append", default=[], help="LABEL=TEXT")
    ap.add_argument(
        "--scale",
        action="append",
        default=[],
        help="LABEL=RAD: the run's train.residual_scale_rad (default: params.yaml's); "
        "also sets it on a kept row",
    )
    args = ap.parse_args()
    notes = dict(n.split("=", 1) for n in args.note)
    scales = {k: float(v) for k, v in (s.split("=", 1) for s in args.scale)}
    own_scale = policy_params(load_params(profile="paper"), "residual").train.residual_scale_rad
    committed = run_row(
        REPO_ROOT / "metrics" / "train_residual.json",
        REPO_ROOT / "plots" / "train_residual" / "validation.csv",
    )
    committed["residual_scale_rad"] = own_scale
    prev = json.loads(OUT.read_text()) if OUT.is_file() else {}
    reruns = prev.get("reruns", {})
    machine = {"platform": platform.platform(), "processor": platform.processor()}
    for item in args.runs:
        label, _, path = item.partition("=")
        if not path:
            raise SystemExit(f"a run is LABEL=RUN_DIR, got {item!r}")
        d = Path(path)
        row = run_row(d / "train.json", d / "validation.csv")
        note = notes.get(label, "")
        reruns[label] = {**row, "machine": machine, "note": note, "residual_scale_rad": own_scale}
    for label, scale in scales.items():  # a given run's or a kept row's setting
        if label not in reruns:
            raise SystemExit(f"--scale names {label!r}, which is neither given nor kept")
        reruns[label]["residual_scale_rad"] = scale
    out = {"committed": committed, "reruns": reruns}
    keys = ("test_success_rate", "margin_success_points", "best_step", "env_steps_per_s")
    for label, row in reruns.items():
        print(label, ", ".join(f"{k} {committed[k]:.4g} -> {row[k]:.4g}" for k in keys))
    harness.write_results("train_rerun", out, {})  # explains a REPORT row


if __name__ == "__main__":
    main()
