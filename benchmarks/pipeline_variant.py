"""What a whole pipeline run with other settings gave, kept beside the committed one.

    python benchmarks/pipeline_variant.py LABEL DIR [--note TEXT]

``DIR`` holds the metrics of a full ``dvc repro`` with other settings (its ``train.json``,
``dataset.json``, ``manifold.json``, ``eval.json`` and the ``validation_sweep.json`` that
``benchmarks/validation_sweep.py`` wrote on its manifold).  This writes their headline numbers
under ``variants.LABEL`` of ``benchmarks/results/pipeline_variants.json`` (other labels kept),
with the committed pipeline's beside them, so a choice between the two is made on validation
throws (the sweep's best schedule per method) and the test rows are only reported.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT

OUT = REPO_ROOT / "benchmarks" / "results" / "pipeline_variants.json"
TRAIN = ("test_success_rate", "test_peak_contact_force_n", "margin_success_points", "best_step")
DATASET = ("n_trajectories", "median_rel_contact_speed_m_s", "median_incoming_speed_m_s")
MANIFOLD = ("gen_rmse_q_rad", "gen_palm_error_tc_m", "rec_palm_error_tc_m")
METHODS = ("baseline", "ours", "ours_replan")
EVAL = ("success_rate", "peak_contact_force_n", "rel_contact_speed_m_s")


NAMES = ("train", "dataset", "manifold", "eval", "validation_sweep")


def summary(files: dict[str, Path]) -> dict:
    """The headline numbers of one pipeline's files (:data:`NAMES` -> path)."""
    t, d, m, e, s = (json.loads(files[n].read_text()) for n in NAMES)
    return {
        "train": {k: t[k] for k in TRAIN},
        "dataset": {k: d[k] for k in DATASET},
        "manifold": {k: m[k] for k in MANIFOLD},
        "validation_best_success": {
            name: max(r["success_rate"] for r in rows)
            for name, rows in s["success_rate"].items()
            if name in METHODS
        },
        "validation_n_throws": s["n_throws"],
        "test": {n: {k: e["methods"][n][k] for k in EVAL} for n in METHODS},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("label")
    ap.add_argument("dir", type=Path)
    ap.add_argument("--note", default="")
    a = ap.parse_args()
    row = summary({n: a.dir / f"{n}.json" for n in NAMES}) | {"note": a.note}
    own = {n: REPO_ROOT / "metrics" / f"{n}.json" for n in NAMES[:4]}
    own["validation_sweep"] = REPO_ROOT / "benchmarks" / "results" / "validation_sweep.json"
    committed = summary(own)
    prev = json.loads(OUT.read_text()) if OUT.is_file() else {}
    out = {"committed": committed, "variants": prev.get("variants", {}) | {a.label: row}}
    for label, v in out["variants"].items():
        print(label, "validation best:", v["validation_best_success"])
    print("committed validation best:", committed["validation_best_success"])
    write_json(OUT, out)


if __name__ == "__main__":
    main()
