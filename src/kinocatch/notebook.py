"""Helpers for the pipeline notebooks: setup in a notebook, and the papermill runner.

In a notebook::

    P, ROOT = setup(profile)      # chdir to the repo root, headless GL, torch threads, params

``ROOT`` is the profile's artifact root (:func:`kinocatch.params.artifact_root`): the
repository itself for the ``paper`` profile, ``runs/<profile>/`` for any other, so a ``ci``
run never touches the committed paper results.

From the command line (what ``dvc.yaml`` runs)::

    python -m kinocatch.notebook notebooks/00_env_check.ipynb

validates the parameters (a bad ``params.yaml`` ends here, with one line naming the dotted key
and exit code 2), checks the artifacts the stage reads, keeps a copy of the outputs the stage
declares in ``dvc.yaml``, executes the notebook with papermill (kernel ``python3``) into
``<ROOT>/notebooks/executed/`` and never over the source.  If the notebook fails or is
interrupted, the outputs are put back as they were, the executed notebook with its traceback is
kept in ``runs/failed/`` and the reason is one line on stderr (exit code 1).  The profile comes
from ``KINOCATCH_PROFILE`` (default: the ``paper`` profile of ``params.yaml``); papermill ``-p``
values given after the notebook path (``-p profile ci``) override the notebook's parameters cell.
"""

from __future__ import annotations

import os
import shutil
import signal
import sys
import tempfile
import uuid
from pathlib import Path

import yaml

from kinocatch.artifacts import check_inputs
from kinocatch.io import put_back
from kinocatch.params import REPO_ROOT, RUNS_DIR, Params, ParamsError, artifact_root, load_params


def setup(profile: str | None = None, torch_threads: int | None = None) -> tuple[Params, Path]:
    """Prepare a notebook kernel: repo-root cwd, ``MUJOCO_GL=egl``, torch threads, params.

    Returns the params and the profile's artifact root.
    """
    os.environ.setdefault("MUJOCO_GL", "egl")
    os.chdir(REPO_ROOT)
    try:
        import torch

        torch.set_num_threads(torch_threads or max(1, (os.cpu_count() or 1)))
    except ImportError:  # pragma: no cover - torch is a dependency
        pass
    import matplotlib

    if "ipykernel" not in sys.modules:
        matplotlib.use("Agg")
    params = load_params(profile=profile)
    return params, artifact_root(params.profile)


# --------------------------------------------------------------------------------------------
# the stage's outputs, kept while it runs
# --------------------------------------------------------------------------------------------
def stage_of(
    notebook: str | Path,
    params: dict[str, str] | None = None,
    dvc_file: Path = REPO_ROOT / "dvc.yaml",
) -> tuple[str, dict]:
    """The ``dvc.yaml`` stage whose command runs ``notebook`` with these papermill ``params``
    (``profile`` aside): (name, stage dict)."""
    rel = Path(notebook).as_posix()
    want = {k: v for k, v in (params or {}).items() if k != "profile"}
    stages = expand_stages(yaml.safe_load(dvc_file.read_text())["stages"], dvc_file.parent)
    for name, st in stages.items():
        words = str(st.get("cmd", "")).split()
        if rel in words:
            given = words[words.index(rel) + 1 :]
            if dict(zip(given[1::3], given[2::3], strict=True)) == want:
                return name, st
    raise KeyError(f"no stage of {dvc_file.name} runs {rel} with parameters {want}")


def _substitute(node, item: str):
    if isinstance(node, str):
        return node.replace("${item}", item)
    if isinstance(node, list):
        return [_substitute(x, item) for x in node]
    if isinstance(node, dict):
        return {_substitute(k, item): _substitute(v, item) for k, v in node.items()}
    return node


def expand_stages(stages: dict, root: Path = REPO_ROOT) -> dict:
    """``dvc.yaml``'s stages with each ``foreach`` expanded as DVC does (``name@item``); a
    ``${dotted.key}`` list is read from ``params.yaml`` beside it."""
    out = {}
    for name, st in stages.items():
        if "foreach" not in st:
            out[name] = st
            continue
        items = st["foreach"]
        if isinstance(items, str):
            key = items.strip().removeprefix("${").removesuffix("}")
            items = yaml.safe_load((root / "params.yaml").read_text())
            for k in key.split("."):
                items = items[k]
        for item in items:
            out[f"{name}@{item}"] = _substitute(st["do"], str(item))
    return out


def _paths(entries: list) -> list[str]:
    return [next(iter(e)) if isinstance(e, dict) else str(e) for e in entries or []]


def stage_outputs(stage: dict) -> list[str]:
    """Every path a stage declares as an output (outs, metrics, plots), repo-relative."""
    return [p for k in ("outs", "metrics", "plots") for p in _paths(stage.get(k))]


class OutputGuard:
    """Keeps a copy of a stage's outputs under ``root`` and puts it back if the stage fails.

    The copy lives in ``runs/.backup/<profile>/<stage>/``; a copy left there by a run that was
    killed outright (no chance to clean up) is restored when the next run of the stage starts.
    """

    def __init__(self, root: Path, outputs: list[str], backup: Path):
        self.root, self.outputs, self.backup = Path(root), list(outputs), Path(backup)

    def _copy(self, src: Path, dst: Path) -> None:
        dst.parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, dst, symlinks=True)
        else:
            shutil.copy2(src, dst)

    def keep(self) -> None:
        """Copy the outputs that exist now (restoring a killed run's copy first)."""
        if (self.backup / ".complete").exists():
            self.restore()
        shutil.rmtree(self.backup, ignore_errors=True)
        self.backup.mkdir(parents=True)
        for rel in self.outputs:
            if (self.root / rel).exists():
                self._copy(self.root / rel, self.backup / "files" / rel)
        (self.backup / ".complete").write_text("\n".join(self.outputs) + "\n")

    def restore(self) -> None:
        """Put every output back as it was kept (outputs that did not exist are removed)."""
        listed = (self.backup / ".complete").read_text().split()
        for rel in listed:
            kept = self.backup / "files" / rel
            put_back(self.root / rel, kept if kept.exists() else None)
        self.discard()

    def discard(self) -> None:
        shutil.rmtree(self.backup, ignore_errors=True)


# --------------------------------------------------------------------------------------------
# the runner
# --------------------------------------------------------------------------------------------
def _fail(msg: str, code: int) -> SystemExit:
    print(f"kinocatch: error: {msg}", file=sys.stderr)
    return SystemExit(code)


def _parse(extra: list[str]) -> dict[str, str]:
    params = {}
    it = iter(extra)
    for flag in it:
        if flag not in ("-p", "--parameters"):
            raise _fail(f"unexpected argument {flag!r}; use -p NAME VALUE", 2)
        try:
            name, value = next(it), next(it)
        except StopIteration:
            raise _fail(f"{flag} needs a NAME and a VALUE", 2) from None
        params[name] = value
    return params


def _dotted(d: dict, prefix: str = "") -> dict[str, object]:
    out = {}
    for k, v in d.items():
        if isinstance(v, dict) and v:
            out |= _dotted(v, f"{prefix}{k}.")
        else:
            out[f"{prefix}{k}"] = v
    return out


def _undo_bad_override(message: str) -> str:
    """Under ``dvc exp run -S``, put back a ``params.yaml`` that only the rejected keys changed.

    DVC writes ``-S`` values into ``params.yaml`` before the stage runs and leaves them there
    when it fails.  If every key that differs from the experiment's baseline commit is named in
    the validation error, the baseline's file is written back byte for byte (comments kept);
    any other edit of the user's is left alone.  Returns a note for the error line.
    """
    import subprocess

    rev = os.environ.get("DVC_EXP_BASELINE_REV")
    path = REPO_ROOT / "params.yaml"
    if not rev:
        return ""
    try:
        base = subprocess.run(
            ["git", "show", f"{rev}:params.yaml"],
            cwd=REPO_ROOT,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        now, then = _dotted(yaml.safe_load(path.read_text())), _dotted(yaml.safe_load(base))
    except (OSError, subprocess.CalledProcessError, yaml.YAMLError):
        return ""
    changed = {k for k in now.keys() | then.keys() if now.get(k) != then.get(k)}
    if not changed or not all(k in message for k in changed):
        return ""
    put_back(path, base.encode())
    return f" (params.yaml put back as it was: {', '.join(sorted(changed))})"


def _ipc_kernel_manager(folder: Path):
    """A kernel manager whose kernel talks over local IPC sockets in ``folder``: no TCP port,
    and no "running over TCP without encryption" warning on every stage."""
    from jupyter_client.manager import KernelManager

    class IPCKernelManager(KernelManager):
        def __init__(self, **kwargs):
            kwargs.setdefault("transport", "ipc")
            kwargs.setdefault("ip", str(folder / "kernel"))
            # time for the kernel's exit handlers (Ray's shutdown) before it is sent SIGTERM,
            # which makes Ray's processes print a stack dump
            kwargs.setdefault("shutdown_wait_time", 60.0)
            super().__init__(**kwargs)

    return IPCKernelManager


# --------------------------------------------------------------------------------------------
# stopping: Ctrl-C, SIGTERM, and the death of the dvc process that started the stage
# --------------------------------------------------------------------------------------------
RUN_TAG = "KINOCATCH_RUN"  # in the environment of every process a stage starts


def run_processes(tag: str) -> list:
    """Every process but this one whose environment carries ``RUN_TAG=tag``: the kernel and
    whatever it started (Ray's raylet, workers and agents, which inherit the environment
    even after they leave the kernel's process group)."""
    import psutil

    out = []
    for p in psutil.process_iter():
        if p.pid == os.getpid():
            continue
        try:
            if p.environ().get(RUN_TAG) == tag:
                out.append(p)
        except (psutil.NoSuchProcess, psutil.AccessDenied, psutil.ZombieProcess):
            continue
    return out


def reap(tag: str, timeout_s: float = 5.0) -> int:
    """SIGKILL every process of the run ``tag`` (nothing in them needs saving: the outputs
    are put back from the runner's copy); returns how many there were."""
    import psutil

    procs = run_processes(tag)
    for p in procs:
        try:
            p.kill()
        except psutil.NoSuchProcess:
            pass
    psutil.wait_procs(procs, timeout=timeout_s)
    return len(procs)


def _stop_handler(tag: str, stage: str, guard: OutputGuard, tmp: Path):
    """What SIGINT and SIGTERM do during a stage: kill every process of the run, put the
    outputs back, remove the partial notebook and exit ``128 + signal`` at once.  All of it
    happens in the handler: an exception raised from it could be swallowed by the event loop
    papermill waits in, which would then wait forever on the killed kernel."""

    def handler(signum, frame):
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)  # a second Ctrl-C cannot stop the restore
        reap(tag)
        guard.restore()
        tmp.unlink(missing_ok=True)
        name = signal.Signals(signum).name
        print(
            f"kinocatch: stage {stage} stopped by {name}; its outputs are as they were",
            file=sys.stderr,
            flush=True,
        )
        os._exit(128 + signum)

    return handler


SHELLS = {"sh", "dash", "bash", "zsh", "ksh", "mksh", "fish"}


def _ppid(pid: int) -> int | None:
    """The parent of ``pid`` from ``/proc`` (None when it is gone or there is no ``/proc``)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    return int(stat.rsplit(")", 1)[1].split()[1])


def _name(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/comm").read_text().strip()
    except OSError:
        return ""


def _watch_starter(shell: int, starter: int, period_s: float = 0.25) -> None:
    """SIGTERM this process once ``shell`` (our parent) no longer has ``starter`` as its
    parent: the starter died and the shell was handed to init."""
    import threading
    import time

    def watch() -> None:
        while _ppid(shell) == starter:
            time.sleep(period_s)
        os.kill(os.getpid(), signal.SIGTERM)

    threading.Thread(target=watch, name="kinocatch-watch-starter", daemon=True).start()


def _die_with_parent() -> None:
    """SIGTERM this process when the one that started it (dvc) dies, even by SIGKILL.

    DVC runs each command through ``$SHELL -c``.  bash replaces itself with the command, so
    dvc is our parent and the kernel's death signal covers it; dash (``/bin/sh`` on Debian)
    stays in between and outlives dvc, so a thread watches the shell's parent as well."""
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # not Linux: Ctrl-C and SIGTERM still stop the run
        return
    parent = os.getppid()
    if parent == 1:  # the parent died before the call
        os.kill(os.getpid(), signal.SIGTERM)
        return
    if _name(parent) in SHELLS:
        starter = _ppid(parent)
        if starter is not None and starter > 1:
            _watch_starter(parent, starter)


def _one_line(err: BaseException) -> str:
    ename = getattr(err, "ename", None) or type(err).__name__
    evalue = str(getattr(err, "evalue", None) or err).strip().splitlines()
    return f"{ename}: {evalue[-1] if evalue else ''}".strip()


def run(notebook: str, extra: list[str]) -> None:
    """Execute one pipeline notebook (see the module docstring)."""
    import papermill as pm

    src = REPO_ROOT / notebook
    if not src.is_file():
        raise _fail(f"notebook not found: {src}", 2)
    params = _parse(extra)
    try:
        P = load_params(profile=params.get("profile"))
    except ParamsError as err:
        raise _fail(str(err) + _undo_bad_override(str(err)), 2) from None
    try:
        stage, st = stage_of(src.relative_to(REPO_ROOT), params)
    except (KeyError, ValueError) as err:
        raise _fail(str(err.args[0]), 2) from None
    root = artifact_root(P.profile)
    try:
        check_inputs(stage, P, root)
    except (FileNotFoundError, ValueError) as err:
        raise _fail(str(err), 2) from None
    guard = OutputGuard(root, stage_outputs(st), RUNS_DIR / ".backup" / P.profile / stage)
    # named by the stage: one notebook may run as two stages (01 as train_rl and train_residual)
    out = root / "notebooks" / "executed" / f"{src.stem.split('_')[0]}_{stage}.ipynb"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp.ipynb")
    tag = f"{os.getpid()}-{uuid.uuid4().hex[:12]}"
    os.environ[RUN_TAG] = tag  # the kernel and everything it starts inherit it
    guard.keep()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, _stop_handler(tag, stage, guard, tmp))
    _die_with_parent()
    try:
        with tempfile.TemporaryDirectory(prefix="kinocatch-kernel-") as sock:
            pm.execute_notebook(
                str(src),
                str(tmp),
                parameters=params,
                kernel_name="python3",
                cwd=str(REPO_ROOT),
                progress_bar=False,
                log_output=True,
                kernel_manager_class=_ipc_kernel_manager(Path(sock)),
            )
        os.replace(tmp, out)
        guard.discard()
    except (Exception, KeyboardInterrupt) as err:
        guard.restore()
        failed, where = RUNS_DIR / "failed" / out.name, ""
        if tmp.exists():
            failed.parent.mkdir(parents=True, exist_ok=True)
            os.replace(tmp, failed)
            where = f"; traceback in {failed}"
        raise _fail(
            f"stage {stage} failed ({_one_line(err)}); its outputs are as they were{where}", 1
        ) from None
    finally:
        tmp.unlink(missing_ok=True)
        reap(tag)  # what the kernel's exit left running (Ray's agents ignore SIGTERM)


def main(argv: list[str] | None = None) -> None:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv:
        raise _fail("usage: python -m kinocatch.notebook NOTEBOOK [-p NAME VALUE ...]", 2)
    run(argv[0], argv[1:])


if __name__ == "__main__":
    main()
