"""Helpers for the pipeline notebooks: setup in a notebook, and the papermill runner.

In a notebook::

    P, ROOT = setup(profile)      # chdir to the repo root, headless GL, torch threads, params

From the command line (what ``dvc.yaml`` runs)::

    python -m kinocatch.notebook notebooks/00_env_check.ipynb

executes the notebook with papermill (kernel ``python3``) into ``notebooks/executed/`` and
never over the source.  The parameter profile comes from ``KINOCATCH_PROFILE`` (default: the
``paper`` profile of ``params.yaml``); papermill ``-p`` values given after the notebook path
(``-p profile ci``) override the notebook's parameters cell.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from kinocatch.params import REPO_ROOT, Params, load_params


def setup(profile: str | None = None, torch_threads: int | None = None) -> tuple[Params, Path]:
    """Prepare a notebook kernel: repo-root cwd, ``MUJOCO_GL=egl``, torch threads, params."""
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
    return load_params(profile=profile), REPO_ROOT


def run(notebook: str, extra: list[str]) -> None:
    import papermill as pm

    src = REPO_ROOT / notebook
    if not src.exists():
        raise FileNotFoundError(f"notebook not found: {src}")
    out = REPO_ROOT / "notebooks" / "executed" / src.name
    out.parent.mkdir(parents=True, exist_ok=True)
    params = {}
    it = iter(extra)
    for flag in it:
        if flag not in ("-p", "--parameters"):
            raise SystemExit(f"unexpected argument {flag!r}; use -p NAME VALUE")
        name, value = next(it), next(it)
        params[name] = value
    tmp = out.with_name(f".{out.name}.tmp.ipynb")
    try:
        pm.execute_notebook(
            str(src),
            str(tmp),
            parameters=params,
            kernel_name="python3",
            cwd=str(REPO_ROOT),
            progress_bar=False,
            log_output=True,
        )
        os.replace(tmp, out)
    finally:
        tmp.unlink(missing_ok=True)


def main(argv: list[str] | None = None) -> None:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv:
        raise SystemExit("usage: python -m kinocatch.notebook NOTEBOOK [-p NAME VALUE ...]")
    run(argv[0], argv[1:])


if __name__ == "__main__":
    main()
