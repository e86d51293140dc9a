"""The pipeline with the residual policy as the dataset's teacher, recorded for comparison.

With ``dataset.teacher: residual`` the manifold learns from the residual policy's catches
(``models/residual_policy``) instead of the direct policy's.  This script copies the results of
such a full run (``dvc repro`` with that teacher: dataset, manifold, evaluate) from an artifact
root into ``studies/results/residual_teacher.json``: the Table I rows of every method, and the
dataset and manifold metrics, so a reader sees what the teacher does to the manifold.

Usage: ``python studies/residual_teacher.py [ROOT] [--commit SHA]``; ROOT defaults to the
repository (a checkout whose committed results were made with the residual teacher).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import harness

from kinocatch.params import REPO_ROOT


def main(root: Path, commit: str | None) -> dict:
    def load(rel: str) -> dict:
        return json.loads((root / rel).read_text())

    data = load("metrics/dataset.json")
    out = {
        "teacher": data.get("teacher", "residual"),
        "commit": commit,
        "dataset": {
            k: data.get(k)
            for k in (
                "n_trajectories",
                "n_rollouts",
                "n_success",
                "n_removed_by_filter",
                "policy_success_rate",
                "median_rel_contact_speed_m_s",
                "median_incoming_speed_m_s",
            )
        },
        "manifold": {k: v for k, v in load("metrics/manifold.json").items() if k != "no_geo"},
        "table1": load("metrics/eval.json")["methods"],
    }
    if "residual_rl" not in out["table1"]:  # a run from before the direct policy existed
        out["table1"]["residual_rl"] = out["table1"].pop("baseline")
        out["note"] = "a run without a direct policy: its baseline row was the residual policy"
    harness.write_results("residual_teacher", out, {})  # explains: the direct teacher stays
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root", nargs="?", default=str(REPO_ROOT))
    ap.add_argument("--commit", default=None)
    a = ap.parse_args()
    main(Path(a.root), a.commit)
