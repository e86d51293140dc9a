"""The paper profile rerun from scratch: a fresh clone, `make setup`, `dvc repro --force`.

    python benchmarks/scratch_rerun.py [--dir DIR]      # clone HEAD into DIR (default: a temp
                                                        # dir), set it up, rerun, summarize
    python benchmarks/scratch_rerun.py --from DIR [--repro-wall-s S]
                                                        # summarize a rerun made by those steps

The rerun starts with no checkpoint (``checkpoints/`` is not in git), so train_rl trains from
the first step, and every later stage runs on what the stages before it wrote.  The setup is
not timed.  Recorded: each stage's wall time (papermill's record in the executed notebooks, as
REPORT.md's table), their sum, the whole ``dvc repro`` when this script ran it, and the measures
of the rerun's ``metrics/`` (the policies' test rows and margins over the base, the dataset's
size and contact speed, Table I's ``baseline``, ``ours`` and ``ours_refined`` rows), to set
beside the committed ones: how long a rerun takes on this machine, and what it gives.
Writes ``benchmarks/results/scratch_rerun.json`` (``--out`` another name).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import tempfile
import time
from datetime import UTC, date, datetime
from pathlib import Path

import pandas as pd

from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT
from kinocatch.report.document import stage_durations
from kinocatch.runtime.fanout import machine_info

OUT = REPO_ROOT / "benchmarks" / "results" / "scratch_rerun.json"
DATASET_KEYS = (
    "n_rollouts",
    "n_success",
    "n_trajectories",
    "median_rel_contact_speed_m_s",
    "median_incoming_speed_m_s",
)
METHODS = ("baseline", "residual_rl", "ours", "ours_refined")
METHOD_KEYS = ("success_rate", "peak_contact_force_n", "rel_contact_speed_m_s")
CONTRAST_KEYS = (
    "success_gap_points",
    "success_gap_points_ci95",
    "force_ratio",
    "force_ratio_ci95",
)


def _git(*args: str, cwd: Path = REPO_ROOT) -> str:
    done = subprocess.run(["git", *args], cwd=cwd, check=True, capture_output=True, text=True)
    return done.stdout


def rerun(workdir: Path) -> float:
    """Clone HEAD into ``workdir``, set it up (untimed), time ``dvc repro --force``."""
    subprocess.run(["git", "clone", "-q", str(REPO_ROOT), str(workdir)], check=True)
    subprocess.run(["make", "setup"], cwd=workdir, check=True)
    bin_dir = workdir / ".venv" / "bin"
    env = {"PATH": f"{bin_dir}:/usr/bin:/bin", "MUJOCO_GL": "egl", "HOME": str(Path.home())}
    t0 = time.perf_counter()
    subprocess.run([str(bin_dir / "dvc"), "repro", "--force"], cwd=workdir, env=env, check=True)
    return time.perf_counter() - t0


def _measures(root: Path, stages) -> dict:
    """The measures of the stages in ``stages`` (those a rerun has run so far)."""
    out = {}
    if "train_rl" in stages:
        train = json.loads((root / "metrics" / "train.json").read_text())
        out["train"] = {k: v for k, v in train.items() if k != "per_variant"}
        val = pd.read_csv(root / "plots" / "train" / "validation.csv").drop_duplicates("step")
        out["train_validation"] = val.to_dict(orient="records")  # the curve selection read
    if "train_residual" in stages:
        res = json.loads((root / "metrics" / "train_residual.json").read_text())
        out["train_residual"] = {k: v for k, v in res.items() if k != "per_variant"}
    if "build_dataset" in stages:
        data = json.loads((root / "metrics" / "dataset.json").read_text())
        out["dataset"] = {k: data[k] for k in DATASET_KEYS}
    if "evaluate" in stages:
        ev = json.loads((root / "metrics" / "eval.json").read_text())
        out["table1"] = {
            m: {k: ev["methods"][m][k] for k in METHOD_KEYS} for m in METHODS if m in ev["methods"]
        }
        if "contrast" in ev:  # ours against the direct policy, paired on the test throws
            out["contrast"] = {k: ev["contrast"]["baseline"][k] for k in CONTRAST_KEYS}
    return out


def rerun_durations(run_dir: Path) -> dict[str, float]:
    """Wall time of each stage the rerun has run: executed notebooks that papermill started
    after the clone was made (the others are the committed ones, from git)."""
    cloned = datetime.fromtimestamp((run_dir / ".git" / "description").stat().st_mtime, UTC)
    return stage_durations(run_dir, started_after=cloned)


def rerun_record(run_dir: Path, repro_wall_s: float | None, note: str | None = None) -> dict:
    dur = rerun_durations(run_dir)
    return {
        "note": note,
        "commit": _git("rev-parse", "HEAD", cwd=run_dir).strip(),
        "date": date.today().isoformat(),
        "machine": machine_info(),
        "stage_wall_s": dur,
        "stages_total_s": sum(dur.values()),
        "repro_wall_s": repro_wall_s,
        "rerun": _measures(run_dir, dur),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--dir", type=Path, help="where to clone (default: a temp dir)")
    ap.add_argument("--from", dest="from_dir", type=Path, help="summarize this rerun only")
    ap.add_argument(
        "--repro-wall-s", type=float, help="with --from: the whole dvc repro's wall time, if timed"
    )
    ap.add_argument("--note", help="what else to record of the run (e.g. what ran beside it)")
    ap.add_argument("--out", type=Path, default=OUT, help=f"the record (default: {OUT.name})")
    args = ap.parse_args()
    if args.from_dir is not None:
        out = rerun_record(args.from_dir, args.repro_wall_s, args.note)
    else:
        workdir = args.dir or Path(tempfile.mkdtemp(prefix="kinocatch-rerun-")) / "repo"
        out = rerun_record(workdir, rerun(workdir), args.note)
    for stage, s in out["stage_wall_s"].items():
        print(f"{stage:<14} {s / 60:6.1f} min")
    print(f"{'stages total':<14} {out['stages_total_s'] / 60:6.1f} min")
    t = out["rerun"].get("train")
    if t is None:
        write_json(args.out, out)
        return
    # the margin over the zero action means something only for a residual policy (whose zero
    # action is its scripted base); a direct policy's zero action holds the arm still
    margin = (
        f", {t['margin_success_points']:+.1f} points from its base"
        if t.get("action_mode") == "residual"
        else ""
    )
    print(
        f"policy ({t.get('action_mode')}): step {t['best_step']}, test "
        f"{t['test_success_rate']:.1%} at {t['test_peak_contact_force_n']:.1f} N{margin} "
        f"({t['env_steps_per_s']:.0f} env steps/s)"
    )
    write_json(args.out, out)


if __name__ == "__main__":
    main()
