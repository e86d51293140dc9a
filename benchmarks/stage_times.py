"""Benchmark: each DVC stage's wall time on one profile (goal: the paper profile <= 90 min).

    python benchmarks/stage_times.py [--profile paper] [--last-runs]

By default it copies the repository's tracked files into a throwaway directory, runs the whole
pipeline there from scratch (``dvc repro --force``, the profile's every stage) and reads each
stage's wall time from papermill's record in the copy's executed notebooks; the committed
results are never touched.  ``--last-runs`` reads the repository's own executed notebooks
instead: each stage's last run, which need not come from one run nor from this machine.

Writes benchmarks/results/stage_times.json (for another profile stage_times_<profile>.json):
minutes per stage, the total, whether they come from one full run, and the machine that ran
it (for ``--last-runs``, the machine that read them).  The README's run-time line is synced
from it (``python -m kinocatch.report --sync-readme``).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from kinocatch.io import write_json
from kinocatch.params import PROFILE_ENV, REPO_ROOT, artifact_root
from kinocatch.report.document import stage_times
from kinocatch.runtime.fanout import machine_info

GOAL_MIN = 90.0


def copy_tracked(dest: Path) -> None:
    """The repository's tracked and unignored files, copied to ``dest`` as a fresh git repo."""
    files = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "-z"],
        cwd=REPO_ROOT,
        check=True,
        capture_output=True,
    ).stdout.split(b"\0")
    for rel in filter(None, (f.decode() for f in files)):
        src = REPO_ROOT / rel
        if src.is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)
    who = ["-c", "user.name=stage-times", "-c", "user.email=stage-times@localhost"]
    for cmd in (["init", "-q"], ["add", "-A"], [*who, "commit", "-qm", "copy"]):
        subprocess.run(["git", *cmd], cwd=dest, check=True, capture_output=True)


def full_run(profile: str) -> tuple[dict[str, float], float]:
    """Stage wall times (s) of one from-scratch ``dvc repro --force`` in a copy, and its wall."""
    with tempfile.TemporaryDirectory(prefix="kinocatch-stage-times-") as tmp:
        repo = Path(tmp) / "repo"
        repo.mkdir()
        copy_tracked(repo)
        print(f"running the {profile} profile's pipeline in {repo}", flush=True)
        # the copy's package, not the installed checkout's (whose root is the repository's),
        # and this interpreter's environment first on the PATH (the stages run ``python``)
        env = {
            **os.environ,
            PROFILE_ENV: profile,
            "PYTHONPATH": str(repo / "src"),
            "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}",
        }
        t0 = time.perf_counter()
        subprocess.run(["dvc", "repro", "--force"], cwd=repo, env=env, check=True)
        wall = time.perf_counter() - t0
        root = repo if profile == "paper" else repo / artifact_root(profile).relative_to(REPO_ROOT)
        return stage_times(root), wall


def out_name(profile: str) -> str:
    """The results file: the paper profile's is the one the README reads."""
    return "stage_times.json" if profile == "paper" else f"stage_times_{profile}.json"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--profile", default="paper")
    ap.add_argument("--last-runs", action="store_true")
    args = ap.parse_args()
    if args.last_runs:
        if args.profile != "paper":
            raise SystemExit("--last-runs reads the committed (paper profile) notebooks only")
        seconds, wall, source = stage_times(REPO_ROOT), None, "last run of each stage"
    else:
        seconds, wall = full_run(args.profile)
        source = "one full dvc repro --force from scratch"
    total = sum(seconds.values()) / 60
    print(f"{'stage':24s} {'min':>6}")
    for k, v in seconds.items():
        print(f"{k:24s} {v / 60:6.1f}")
    verdict = "met" if total <= GOAL_MIN else "NOT met"
    print(f"{'total':24s} {total:6.1f}  (goal <= {GOAL_MIN:.0f}: {verdict})")
    write_json(
        REPO_ROOT / "benchmarks" / "results" / out_name(args.profile),
        {
            "profile": args.profile,
            "source": source,
            "one_full_run": not args.last_runs,
            "stages_min": {k: v / 60 for k, v in seconds.items()},
            "total_min": total,
            "repro_wall_min": None if wall is None else wall / 60,
            "goal_min": GOAL_MIN,
            "goal_met": total <= GOAL_MIN,
            "machine": machine_info(),
        },
    )


if __name__ == "__main__":
    main()
