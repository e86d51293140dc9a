"""End-to-end smoke run of the real ``dvc repro`` on the ci profile, in a copy of the repo."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from kinocatch.notebook import expand_stages
from kinocatch.params import REPO_ROOT

REQUIRED_METRICS = {  # the metrics files' stable keys
    "metrics/env_check.json": [
        "env_vs_raw_throughput_ratio",
        "scripted_success_rate",
        "throw_speed_m_s",
        "flight_time_s",
    ],
    "metrics/train.json": [
        "test_success_rate",
        "test_peak_contact_force_n",
        "env_steps_per_s",
        "train_wall_s",
        "total_timesteps",
        "zero_action_test_success_rate",
        "zero_action_test_peak_contact_force_n",
    ],
    "metrics/dataset.json": [
        "n_trajectories",
        "policy_success_rate",
        "horizon",
        "n_per_variant",
        "median_rel_contact_speed_m_s",
        "median_incoming_speed_m_s",
        "n_removed_by_filter",
    ],
    "metrics/manifold.json": [
        "rec_rmse_q_rad",
        "rec_rmse_qdot_rad_s",
        "gen_rmse_q_rad",
        "gen_rmse_qdot_rad_s",
        "gen_palm_error_tc_m",
        "limit_violation_rate",
        "no_geo",
    ],
    "metrics/eval.json": ["methods"],
    "metrics/sensitivity.json": ["levels", "methods"],
    "metrics/teachers.json": ["teachers", "paper"],
}
EVAL_KEYS = [
    "success_rate",
    "peak_contact_force_n",
    "net_force_n",
    "peak_velocity_mm_s",
    "rel_contact_speed_m_s",
    "plan_latency_ms",
]
TEACHER_KEYS = [
    "teacher_success",
    "teacher_success_ci95",
    "ours_success",
    "ours_success_ci95",
    "success_gain_pts",
    "success_gain_ci95",
    "teacher_force_n",
    "ours_force_n",
    "force_ratio",
    "force_ratio_ci95",
    "teacher_rel_contact_ratio",
    "ours_rel_contact_ratio",
    "n_rollouts",
    "n_kept",
    "train_steps",
    "wall_s",
]
TEACHERS = yaml.safe_load((REPO_ROOT / "params.yaml").read_text())["teachers"]
IGNORE = shutil.ignore_patterns(
    ".venv",
    ".git",
    "cache",
    "tmp",
    "__pycache__",
    ".pytest_cache",
    ".ruff_cache",
    "runs",
    "checkpoints",
)


def _run(cmd, cwd, env):
    res = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=1500)
    assert res.returncode == 0, (
        f"{' '.join(cmd)} failed:\n{res.stdout[-4000:]}\n{res.stderr[-4000:]}"
    )
    return res.stdout


@pytest.mark.slow
def test_dvc_repro_ci_profile(tmp_path):
    work = tmp_path / "repo"
    shutil.copytree(REPO_ROOT, work, ignore=IGNORE)
    env = dict(os.environ)
    env["KINOCATCH_PROFILE"] = "ci"
    env["PYTHONPATH"] = str(work / "src")  # the copy's package, not the installed checkout
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    env["MUJOCO_GL"] = "egl"
    git = ["git", "-c", "user.email=ci@kinocatch", "-c", "user.name=ci"]
    _run(git + ["init", "-q"], work, env)
    _run(git + ["add", "-A"], work, env)
    _run(git + ["commit", "-qm", "snapshot"], work, env)
    # --force: the committed dvc.lock describes the paper-profile run; the profile comes from
    # the environment, which DVC does not track
    _run(["dvc", "repro", "--force"], work, env)
    # the ci run wrote under runs/ci/: not one tracked output or parameter changed (the paper
    # results stay; dvc.lock records the run's dependencies, which a stale stage changes)
    status = ["status", "--porcelain", "--untracked-files=no", "--", ".", ":!dvc.lock"]
    assert _run(git + status, work, env) == ""
    ci = work / "runs" / "ci"

    stages = expand_stages(yaml.safe_load((work / "dvc.yaml").read_text())["stages"], work)
    for name, st in stages.items():
        for entry in st.get("outs", []) + st.get("metrics", []) + st.get("plots", []):
            path = ci / (next(iter(entry)) if isinstance(entry, dict) else entry)
            assert path.exists() and path.stat().st_size > 0, f"{name}: {path} missing"
            if path.suffix == ".png":
                assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
            if path.suffix == ".pdf":
                assert path.read_bytes()[:4] == b"%PDF"
            if path.suffix == ".ipynb":
                nb = json.loads(path.read_text())
                assert any(c.get("outputs") for c in nb["cells"] if c["cell_type"] == "code")
    for rel, keys in REQUIRED_METRICS.items():
        m = json.loads((ci / rel).read_text())
        assert m["profile"] == "ci"
        for k in keys:
            assert k in m, f"{rel}: missing {k}"
    assert (
        0.0
        <= json.loads((ci / "metrics/env_check.json").read_text())["scripted_success_rate"]
        <= 1.0
    )
    ev = json.loads((ci / "metrics/eval.json").read_text())["methods"]
    for name, r in ev.items():
        for k in EVAL_KEYS:
            assert k in r and f"{k}_ci95" in r, f"eval.json {name}: missing {k}"
    sens = json.loads((ci / "metrics/sensitivity.json").read_text())
    assert set(sens["readings"]) >= set(
        yaml.safe_load((work / "profiles" / "ci.yaml").read_text())["sensitivity"]["readings"]
    )
    for summary in (sens, *sens["readings"].values()):  # every reading of the error
        assert set(summary["methods"]) == set(sens["methods"])
        for r in summary["methods"].values():
            assert len(r["success_mean"]) == len(r["success_std"]) == len(summary["levels"])
    assert len(sens["bound"]["catch_error_m"]) == len(sens["levels"]) and sens["estimator"]
    frontier = json.loads((ci / "metrics/teachers.json").read_text())["teachers"]
    assert set(frontier) == {*TEACHERS["names"], "union"}
    for name, r in frontier.items():
        for k in TEACHER_KEYS:
            assert k in r, f"teachers.json {name}: missing {k}"
    report = (ci / "REPORT.md").read_text()
    assert "## The paper's claims" in report and "## Sensitivity, reading by reading" in report
    # the command-line entry point on the ci artifacts, with a video
    cli = _run(
        [
            sys.executable,
            "-m",
            "kinocatch.cli",
            "--seed",
            "3",
            "--variant",
            "sphere_larger",
            "--video",
            str(work / "catch.gif"),
        ],
        work,
        env,
    )
    assert '"success"' in cli and (work / "catch.gif").stat().st_size > 0
    # a second repro does nothing and the workspace is clean
    out = _run(["dvc", "repro"], work, env)
    assert (
        "didn't change" in out
        or "is up to date" in out
        or "Data and pipelines are up to date" in out
    ), out
    status = _run(["dvc", "status"], work, env)
    assert "up to date" in status, status


def test_train_residual_tracks_every_train_key_but_the_direct_action_mode():
    """dvc.yaml lists train_residual's train keys one by one (DVC cannot leave a key out): every
    key of params.yaml's train section but action_mode, so a new train key cannot go untracked."""
    params = yaml.safe_load((REPO_ROOT / "params.yaml").read_text())
    stage = yaml.safe_load((REPO_ROOT / "dvc.yaml").read_text())["stages"]["train_residual"]
    listed = {p.removeprefix("train.") for p in stage["params"] if p.startswith("train.")}
    assert "train" not in stage["params"]
    assert listed == set(params["train"]) - {"action_mode"}
