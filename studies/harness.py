"""The harness every study uses: validation throws, methods run on them, the one metrics
summary, and a results file that records what the study chose.

A study answers a question that sets a params value (or explains a result the report states).
It runs the named methods on the validation throws (:data:`VALIDATION_SEED`, never the test
throws of Table I, ``evaluate.test_seed``), summarizes each run with
:func:`kinocatch.evaluation.statistics.method_summary` (the summary Table I uses) and writes
``studies/results/<name>.json`` with the params it chose under ``"chose"``.  The studies run
as scripts from this folder (``python studies/<name>.py``) and import this module as
``import harness``.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch

from kinocatch.evaluation.statistics import method_summary
from kinocatch.io import write_json
from kinocatch.learn.training import train
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.fit import StageFit
from kinocatch.methods.policy import PolicyMethod
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, Params, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.runtime.fanout import machine_info
from kinocatch.world.env import CatchEnv
from kinocatch.world.objects import make_variants

VALIDATION_SEED = 4242  # the studies' throws: not train.val_seed, not evaluate.test_seed
RESULTS = REPO_ROOT / "studies" / "results"
# the throws of train.val_seed that pick a short trial's checkpoint: fixed here, so the trials
# keep their design when the full run's train.n_val_throws changes
N_SELECT = 150


def floats(arg: str) -> list[float]:
    """A comma-separated command-line list of numbers (``"1.2,1.6"``)."""
    return [float(v) for v in arg.split(",")]


def validation_seeds(n: int) -> np.ndarray:
    """The first ``n`` validation throws of the studies."""
    return episode_seeds(n, VALIDATION_SEED)


def table1_metrics(df: pd.DataFrame | list[dict], n_boot: int = 0, seed: int = 0) -> dict[str, Any]:
    """One run's episode rows (a DataFrame of ``run_episodes``, or the ``info["metrics"]`` of
    episodes a study stepped itself, with ``success``) summarized as Table I's; ``n_boot`` > 0
    adds 95 % intervals."""
    df = pd.DataFrame(df)
    if df.empty:
        raise ValueError("no episode rows to summarize")
    (row,) = method_summary(df.assign(method="run"), n_boot, seed).values()
    return row


def run(params: Params, method, seeds, **kwargs) -> dict[str, Any]:
    """``method`` on the throws ``seeds``, summarized (:func:`table1_metrics`)."""
    return table1_metrics(run_episodes(params, method, seeds, **kwargs))


def short_trial(overrides: dict, steps: int, seeds, **kwargs) -> dict[str, Any]:
    """Train PPO for ``steps`` with ``overrides`` (paper profile otherwise), keep the checkpoint
    that does best on :data:`N_SELECT` throws of ``train.val_seed``, and summarize it on
    ``seeds``; plus the kept step and the wall time."""
    p = load_params(
        profile="paper",
        overrides={
            **overrides,
            "train.eval_every": 50_000,
            "train.checkpoint_every": steps,
            "train.n_val_throws": N_SELECT,
        },
    )
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        ckpt, out = Path(tmp) / "ckpt", Path(tmp) / "policy"
        hist, _ = train(p, ckpt, out, steps, progress=False, policy_method=PolicyMethod)
        policy = PolicyMethod.load(Path(tmp) / "policy", p)
        res = run(p, policy, seeds, progress=False, **kwargs)
    return res | {"best_step": int(hist.best_step), "wall_s": time.perf_counter() - t0}


def write_results(name: str, results: dict[str, Any], chose: dict[str, Any]) -> Path:
    """``studies/results/<name>.json``: the study's results, the params values it chose
    (dotted keys; empty when it only explains) and the machine it ran on."""
    path = RESULTS / f"{name}.json"
    write_json(path, {**results, "chose": chose, "machine": machine_info()})
    return path


def ours_on_rollouts(
    params: Params, episodes: pd.DataFrame, trajs, keep: np.ndarray, root: Path, seeds, desc: str
) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Fit the ``ours`` manifold as the fit_manifold stage does (its settings, split and seed)
    on the rollouts ``keep`` selects (``episodes`` and ``trajs`` of a ``CommandRecorder``),
    save it under ``root``, and run ``ours`` on ``seeds``: the episode rows and the held-out
    metrics of the fit."""
    ds = kd.build(episodes, trajs, params.dataset, list(make_variants(params.objects)), keep=keep)
    stage = StageFit.of(ds, params, CatchEnv(params, variants=None).scene.ix)
    torch.set_num_threads(params.manifold.torch_threads)
    model, _ = stage.fit(ds)
    held = stage.heldout(model, ds)
    model.save(Path(root) / "models" / "manifold" / "ours")  # `ours` reads only its manifold
    torch.set_num_threads(1)
    ours = build_methods(params, Path(root), ds, ["ours"])["ours"]
    return run_episodes(params, ours, seeds, desc=desc), held
