"""Stopping a stage: Ctrl-C, SIGTERM and a killed dvc, on a real ``dvc repro`` in a throwaway
copy (ci profile).  Each stops the stage within 10 s, puts the outputs back and leaves no
process of the run: no kernel, no vectorized-env worker, no Ray process."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest
import yaml

from kinocatch.params import REPO_ROOT

IGNORE = shutil.ignore_patterns(".venv", ".git", "runs", "checkpoints", "__pycache__", "*_cache")
MARKER = b'{"marker": "the committed output"}\n'


def _of_run(work: Path) -> list[psutil.Process]:
    """Processes started for the copy: DVC gives every stage command DVC_ROOT."""
    out = []
    for p in psutil.process_iter():
        try:
            if p.environ().get("DVC_ROOT") == str(work):
                out.append(p)
        except (psutil.NoSuchProcess, psutil.AccessDenied, psutil.ZombieProcess):
            continue
    return out


def _ray_up(work: Path) -> bool:
    for p in _of_run(work):
        try:
            if "raylet" in " ".join(p.cmdline()):
                return True
        except (psutil.NoSuchProcess, psutil.ZombieProcess):
            continue
    return False


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    """A copy whose ci train_rl runs long enough to be stopped, with Ray on (every episode
    call fans out) and a 'committed' output in place."""
    work = tmp_path_factory.mktemp("interrupt") / "repo"
    shutil.copytree(REPO_ROOT, work, ignore=IGNORE)
    prof = yaml.safe_load((work / "profiles" / "ci.yaml").read_text())
    prof["train"]["total_timesteps"] = 200000
    prof["compute"]["min_episodes"] = 1
    (work / "profiles" / "ci.yaml").write_text(yaml.safe_dump(prof))
    git = ["git", "-c", "user.email=ci@kinocatch", "-c", "user.name=ci"]
    for cmd in (["init", "-q"], ["add", "-A"], ["commit", "-qm", "snapshot"]):
        subprocess.run(git + cmd, cwd=work, check=True, capture_output=True)
    return work


def _stage(dvc: subprocess.Popen) -> list[psutil.Process]:
    """The runner and, where the shell stays in between (dash), the shell."""
    return [
        p
        for p in psutil.Process(dvc.pid).children(recursive=True)
        if "kinocatch.notebook" in " ".join(p.cmdline())
    ]


# DVC runs a stage's command through $SHELL -c: bash execs the command (the runner is dvc's
# child), dash (/bin/sh on Debian, and what dvc uses when SHELL is unset) stays in between.
@pytest.mark.slow
@pytest.mark.parametrize(
    "sig, to_group, shell",
    [
        (signal.SIGINT, True, "/bin/sh"),
        (signal.SIGINT, True, "/bin/bash"),
        (signal.SIGTERM, False, "/bin/sh"),
        (signal.SIGKILL, False, "/bin/sh"),
        (signal.SIGKILL, False, "/bin/bash"),
    ],
    ids=[
        "ctrl-c-sh",
        "ctrl-c-bash",
        "sigterm-dvc-sh",
        "sigkill-dvc-sh",
        "sigkill-dvc-bash",
    ],
)
def test_a_stopped_stage_exits_restores_and_leaves_no_process(work, sig, to_group, shell):
    out = work / "runs" / "ci" / "metrics" / "train.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(MARKER)
    env = dict(os.environ, PYTHONPATH=str(work / "src"), MUJOCO_GL="egl", KINOCATCH_PROFILE="ci")
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    env["SHELL"] = shell
    dvc = subprocess.Popen(
        ["dvc", "repro", "-s", "--force", "train_rl"],
        cwd=work,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        start_new_session=True,  # its own process group, as a terminal's foreground job
    )
    deadline = time.monotonic() + 120
    while not _ray_up(work):
        assert dvc.poll() is None, dvc.stdout.read().decode()[-3000:]
        assert time.monotonic() < deadline, "Ray never started"
        time.sleep(0.5)
    time.sleep(2.0)  # mid-stage
    stage = _stage(dvc)
    assert stage, "no stage process under dvc"
    t0 = time.monotonic()
    if to_group:
        os.killpg(dvc.pid, sig)
    else:
        dvc.send_signal(sig)
    psutil.wait_procs(stage, timeout=10)  # the stage is gone within 10 s ...
    assert time.monotonic() - t0 < 10, [p.cmdline() for p in stage if p.is_running()]
    text = dvc.communicate(timeout=30)[0].decode()
    if sig == signal.SIGINT:  # ... and dvc (ignoring SIGINT) reports how: the runner's 130, or
        # dash, which got the SIGINT too, re-raising it on itself once the runner exits (-2)
        assert dvc.returncode != 0, text[-3000:]
        assert "exited with 130" in text or "exited with -2" in text, text[-3000:]
        assert "stopped by SIGINT; its outputs are as they were" in text, text[-3000:]
    deadline = time.monotonic() + 10
    while (left := _of_run(work)) and time.monotonic() < deadline:
        time.sleep(0.5)
    assert not left, [" ".join(p.cmdline())[:120] for p in left]
    assert out.read_bytes() == MARKER  # the output as it was
    assert not list((work / "runs" / "ci").rglob("*.tmp*"))  # no partial file
