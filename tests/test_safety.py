"""Nothing a user does loses the committed results, and every bad input is one line.

Unit tests of the runner's output guard, the artifact checks and the file modes, plus one slow
test in a throwaway copy of the repository: a bad ``dvc exp run -S`` and a failing stage leave
every tracked file byte-identical.
"""

import os
import shutil
import stat
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from kinocatch import cli, io
from kinocatch.artifacts import ARTIFACTS, check_artifact, check_inputs
from kinocatch.notebook import OutputGuard, expand_stages, stage_of, stage_outputs
from kinocatch.params import REPO_ROOT, artifact_root, policy_params


# ---- the output guard ------------------------------------------------------------------------
def _tree(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()
    }


def _stage_files(root: Path) -> None:
    (root / "figures").mkdir(parents=True)
    (root / "figures" / "a.png").write_bytes(b"png")
    (root / "models" / "direct_policy").mkdir(parents=True)
    (root / "models" / "direct_policy" / "policy.zip").write_bytes(b"zip")


OUTS = ["figures/a.png", "models/direct_policy", "metrics/new.json"]


def test_guard_puts_back_what_a_failing_stage_changed(tmp_path):
    root = tmp_path / "root"
    _stage_files(root)
    before = _tree(root)
    guard = OutputGuard(root, OUTS, tmp_path / "backup")
    guard.keep()
    (root / "figures" / "a.png").write_bytes(b"half-written")
    shutil.rmtree(root / "models" / "direct_policy")  # deleted, as DVC does without persist
    (root / "metrics").mkdir()
    (root / "metrics" / "new.json").write_text("{}")  # an output that did not exist
    guard.restore()
    assert _tree(root) == before
    assert not (tmp_path / "backup").exists()


def test_guard_restores_a_killed_runs_copy_first(tmp_path):
    root = tmp_path / "root"
    _stage_files(root)
    before = _tree(root)
    OutputGuard(root, OUTS, tmp_path / "backup").keep()
    (root / "figures" / "a.png").write_bytes(b"killed mid-write")  # no restore: SIGKILL
    guard = OutputGuard(root, OUTS, tmp_path / "backup")
    guard.keep()  # the next run starts from the last complete outputs
    assert _tree(root) == before
    guard.discard()


def test_put_back_restores_files_folders_bytes_and_absence(tmp_path):
    kept = tmp_path / "kept"
    (kept / "sub").mkdir(parents=True)
    (kept / "sub" / "a.txt").write_text("a")
    (tmp_path / "one.txt").write_text("kept file")
    target = tmp_path / "out"
    target.write_text("a file where the folder was")
    io.put_back(target, kept)
    assert (target / "sub" / "a.txt").read_text() == "a" and not list(tmp_path.glob("*.tmp"))
    io.put_back(target, tmp_path / "one.txt")
    assert target.read_text() == "kept file"
    io.put_back(target, b"bytes")
    assert target.read_bytes() == b"bytes"
    io.put_back(target, None)
    assert not target.exists()
    io.put_back(target, None)  # nothing there, nothing kept: nothing to do


def test_every_stage_output_is_persistent_and_found_by_the_runner():
    import yaml

    stages = expand_stages(yaml.safe_load((REPO_ROOT / "dvc.yaml").read_text())["stages"])
    assert "teacher@direct_55" in stages  # the foreach over teachers.names, expanded
    for name, st in stages.items():
        for key in ("outs", "metrics", "plots"):
            for entry in st.get(key, []):
                ((path, opts),) = entry.items()
                assert opts.get("persist") is True, f"{name}: {path} is not persist"
        words = st["cmd"].split()
        nb = next((w for w in words if w.endswith(".ipynb")), None)
        if nb:
            extra = words[words.index(nb) + 1 :]
            found, _ = stage_of(nb, dict(zip(extra[1::3], extra[2::3], strict=True)))
            assert found == name
    assert "models/residual_policy" in stage_outputs(stages["train_residual"])


def test_profiles_other_than_paper_write_under_runs():
    assert artifact_root("paper") == REPO_ROOT
    assert artifact_root("ci") == REPO_ROOT / "runs" / "ci"


# ---- file modes ----------------------------------------------------------------------------
def test_atomic_writes_get_an_ordinary_file_mode(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    fig = plt.figure()
    paths = [
        io.write_json(tmp_path / "m.json", {"a": 1}),
        io.write_text(tmp_path / "t.md", "x"),
        io.write_csv(tmp_path / "c.csv", pd.DataFrame({"a": [1]})),
        *io.save_figure(fig, tmp_path / "f"),
    ]
    plt.close(fig)
    for p in paths:
        assert stat.S_IMODE(p.stat().st_mode) == io.file_mode(), p
    assert io.file_mode() & 0o044  # group and others can read at the usual umask


# ---- artifacts: missing, truncated, mismatched -----------------------------------------------
def _policy(root: Path, mode: str, folder: str = "models/direct_policy") -> Path:
    d = root / folder
    d.mkdir(parents=True)
    with zipfile.ZipFile(d / "policy.zip", "w") as z:
        z.writestr("data", "x" * 1000)
    (d / "vecnormalize.pkl").write_bytes(b"\x80\x04.")
    (d / "config.json").write_text(f'{{"action_mode": "{mode}"}}')
    return d


def test_a_whole_policy_passes(tmp_path, params):
    _policy(tmp_path, params.train.action_mode)
    assert check_artifact("policy", params, tmp_path) == tmp_path / "models" / "direct_policy"


def test_missing_policy_names_the_stage(tmp_path, params):
    with pytest.raises(FileNotFoundError, match="run the train_rl stage"):
        check_artifact("policy", params, tmp_path)


def test_truncated_policy_names_the_stage(tmp_path, params):
    d = _policy(tmp_path, params.train.action_mode)
    data = (d / "policy.zip").read_bytes()
    (d / "policy.zip").write_bytes(data[: len(data) // 2])
    with pytest.raises(ValueError, match=r"policy.zip .*rerun the train_rl stage"):
        check_artifact("policy", params, tmp_path)


def test_policy_of_another_action_mode_is_refused(tmp_path, params):
    _policy(tmp_path, "joint", "models/residual_policy")
    with pytest.raises(ValueError, match="action mode 'joint'.*'residual'.*train_residual"):
        check_artifact("residual_policy", params, tmp_path)


def test_truncated_dataset_and_model_name_their_stages(tmp_path, params):
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "dataset.npz").write_bytes(b"PK\x03\x04 not really")
    with pytest.raises(ValueError, match="rerun the build_dataset stage"):
        check_artifact("dataset", params, tmp_path)
    d = tmp_path / ARTIFACTS["manifold"].path
    d.mkdir(parents=True)
    (d / "model.pt").write_bytes(b"")
    (d / "config.json").write_text("{}")
    with pytest.raises(ValueError, match="empty; rerun the fit_manifold stage"):
        check_artifact("manifold", params, tmp_path)


def test_build_dataset_checks_the_teachers_policy(tmp_path, params):
    residual = params.model_copy(
        update={"dataset": params.dataset.model_copy(update={"teacher": "residual"})}
    )
    with pytest.raises(FileNotFoundError, match="train_residual"):
        check_inputs("build_dataset", residual, tmp_path)
    with pytest.raises(FileNotFoundError, match="train_rl"):
        check_inputs("build_dataset", params, tmp_path)


def test_residual_params_change_only_the_train_section(params):
    res = policy_params(params, "residual")
    assert res.train.action_mode == "residual"
    for k, v in params.train_residual.items():
        assert getattr(res.train, k) == v
    assert res.env == params.env and policy_params(params, "direct") is params
    with pytest.raises(ValueError, match="unknown policy"):
        policy_params(params, "scripted")


# ---- the command line and the runner: one line, exit code 2, no work ------------------------
def test_cli_refuses_a_missing_model_before_loading(tmp_path, monkeypatch, capsys):
    import kinocatch.params as kp

    monkeypatch.setattr(kp, "artifact_root", lambda profile: tmp_path)
    with pytest.raises(SystemExit) as e:
        cli.parse_args(["--method", "baseline"])
    assert e.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "run the" in err[0] and "stage" in err[0]


@pytest.mark.parametrize(
    "args,names",
    [(["--video", "no/such/folder/c.gif"], "does not exist"), (["--video", "c.webm"], "--video")],
)
def test_cli_refuses_an_unwritable_video(args, names, tmp_path):
    r = subprocess.run(
        [sys.executable, "-m", "kinocatch", *args], capture_output=True, text=True, cwd=tmp_path
    )
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and names in lines[0], r.stderr


def _runner(args, env_extra=None, cwd=REPO_ROOT):
    env = dict(os.environ, **(env_extra or {}))
    return subprocess.run(
        [sys.executable, "-m", "kinocatch.notebook", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
        timeout=60,
    )


def test_runner_refuses_a_bad_profile_in_one_line():
    r = _runner(["notebooks/00_env_check.ipynb"], {"KINOCATCH_PROFILE": "bogus"})
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and "unknown profile 'bogus'" in lines[0]


def test_runner_refuses_an_unknown_stage_in_one_line():
    r = _runner(["notebooks/01_train_rl.ipynb", "-p", "policy", "scripted"])
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and "no stage" in lines[0]


# ---- a throwaway copy: bad -S, failing stage, ci profile ----------------------------------------
IGNORE = shutil.ignore_patterns(".venv", ".git", "runs", "checkpoints", "__pycache__", "*_cache")


@pytest.mark.slow
def test_bad_override_and_failing_stage_keep_every_tracked_file(tmp_path):
    work = tmp_path / "repo"
    shutil.copytree(REPO_ROOT, work, ignore=IGNORE)
    env = dict(os.environ, PYTHONPATH=str(work / "src"), MUJOCO_GL="egl")
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    env.pop("KINOCATCH_PROFILE", None)
    git = ["git", "-c", "user.email=ci@kinocatch", "-c", "user.name=ci"]

    def run(cmd, extra=None):
        return subprocess.run(
            cmd, cwd=work, env=dict(env, **(extra or {})), capture_output=True, text=True
        )

    run(git + ["init", "-q"])
    run(git + ["add", "-A"])
    run(git + ["commit", "-qm", "snapshot"])
    r = run(["dvc", "exp", "run", "-S", "train.total_timesteps=-1"])
    assert r.returncode != 0 and "train.total_timesteps" in r.stdout + r.stderr
    for bad, key in (
        ("evaluate.methods=[nope]", "evaluate.methods"),
        ("teachers.names=[direct_final,nope]", "teachers.names"),
    ):
        r = run(["dvc", "exp", "run", "-S", bad])  # type-valid, an unknown name
        assert r.returncode != 0 and key in r.stdout + r.stderr, r.stdout + r.stderr
        assert run(git + ["diff", "--stat", "params.yaml"]).stdout == ""
    r = run(["dvc", "repro", "env_check", "--force"], {"KINOCATCH_PROFILE": "bogus"})
    assert r.returncode != 0 and "unknown profile" in r.stdout + r.stderr
    status = run(git + ["status", "--porcelain", "--untracked-files=no"]).stdout
    assert status == "", status  # params.yaml and every output as committed
