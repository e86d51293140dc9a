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

import math
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch

from kinocatch.control.impedance import CompliantController
from kinocatch.evaluation.statistics import method_summary
from kinocatch.io import write_json
from kinocatch.learn.training import train
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.fit import StageFit
from kinocatch.manifold.synthesis import Reference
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


# ---- shared by several studies -----------------------------------------------------------
PRESHAPES = [1.2, 1.6, 2.0, 2.4, 2.8]  # the hand pre-shapes the hand studies sweep
# one query after a window of k steps, and starts at launch with later refinements
SCHEDULES = [
    [0],
    [3],
    [5],
    [8],
    [12],
    [0, 8],
    [0, 12],
    [0, 8, 16],
    [0, 8, 16, 24],
    [0, 4, 8, 12, 16],
    [0, 4, 8, 12, 16, 20, 24],
    [0, 4, 8, 12, 16, 20, 24, 28],
    list(range(0, 25, 2)),
]


def success_of(row: dict) -> float:
    return row["success_rate"]


def force_of(row: dict) -> float:
    return row["peak_contact_force_n"]


def best_row(
    rows: list[dict],
    score: Callable[[dict], float] = success_of,
    force: Callable[[dict], float] | None = force_of,
    allowed: Callable[[dict], bool] | None = None,
) -> dict | None:
    """The one rule every study chooses by: among the ``allowed`` rows (all by default), the
    one with the highest ``score`` (validation success by default); on a tie the lower mean
    peak ``force``; then the first listed.  None when no row is allowed.

    A study that wants the gentlest setting among those that catch enough scores by the
    negative force and allows the rows above its success floor."""
    ok = [r for r in rows if allowed is None or allowed(r)]
    if not ok:
        return None

    def key(i_row):
        i, row = i_row
        f = force(row) if force is not None else 0.0
        f = math.inf if f is None or not math.isfinite(f) else f
        return (-score(row), f, i)

    return min(enumerate(ok), key=key)[1]


def thresholds(
    ratio: np.ndarray, force: np.ndarray, rq: float | None, fq: float | None
) -> dict[str, float | None]:
    """The filter's thresholds: quantile ``rq`` of the successes' ratios, ``fq`` of their forces.

    A quantile of ``None`` leaves that criterion out (its threshold is ``None``: off).
    """
    out: dict[str, float | None] = {"max_rel_contact_ratio": None, "max_peak_force_n": None}
    if rq is not None:
        out["max_rel_contact_ratio"] = math.ceil(np.nanquantile(ratio, rq) * 100) / 100
    if fq is not None:
        out["max_peak_force_n"] = float(math.ceil(np.nanquantile(force, fq)))
    return out


def key_of(x0) -> tuple:
    """An episode's launch state as a dictionary key (rounded to 1e-9)."""
    return tuple(np.round(np.asarray(x0, dtype=float), 9))


class StepRecorder(kd.CommandRecorder):
    """:class:`~kinocatch.manifold.dataset.CommandRecorder` that also keeps every control
    step's joint-target velocity and synergy command, keyed by the episode's launch state."""

    def __init__(self, method):
        super().__init__(method)
        self.recipe = None  # in this process: the hook below lives on this env
        self.steps: dict[tuple, list] = {}

    def reset(self, env, obs, info) -> None:
        base = env.unwrapped
        if not getattr(base, "_study_hooked", False):
            simulate = base._simulate

            def hooked(qd_new, synergy):
                self._log.append((np.array(qd_new, dtype=float), np.array(synergy, dtype=float)))
                return simulate(qd_new, synergy)

            base._simulate, base._study_hooked = hooked, True
        self._log = self.steps.setdefault(key_of(info["x0"]), [])
        self._log.clear()
        super().reset(env, obs, info)


class ExactReplay:
    """Plays back recorded step commands open loop; given ``refs`` (the stored references,
    for the controller's t_c) the compliant controller sets the servo gains (``gains``) and
    the synergy (``hand``) as its ``step`` does, in place of the recorded ones."""

    def __init__(self, name, params, steps: dict, refs=None, gains=True, hand=True):
        self.name, self.params, self.steps, self.refs = name, params, steps, refs
        self.ctrl = CompliantController(params.control) if refs is not None else None
        self.gains, self.hand = gains, hand

    def make_env(self, params, randomize: bool = True, render_mode: str | None = None):
        return CatchEnv(params, randomize=randomize, render_mode=render_mode)

    def reset(self, env, obs, info) -> None:
        key = key_of(info["x0"])
        self._cmds, self._k = self.steps[key], 0
        if self.ctrl is not None:
            r = self.refs[key]
            self.ctrl.reset(env.unwrapped, r.times[0], r.q[0], r.qd[0], r.t_c[0])

    def step(self, env, obs):
        base = env.unwrapped
        qd, syn = self._cmds[min(self._k, len(self._cmds) - 1)]
        self._k += 1
        if self.ctrl is not None:  # CompliantController.step, with the recorded arm command
            ctrl_syn = self.ctrl.adapt(base, obs, gains=self.gains)
            if self.hand:
                syn = ctrl_syn
        return base._advance(qd, syn)


def stored_references(ds: kd.Dataset, q: np.ndarray, qd: np.ndarray, tc: np.ndarray) -> dict:
    """One :class:`Reference` per dataset row (arrays (N, H, 7), t_c (N,)), keyed by its
    condition (the true launch state)."""
    g = ds.grid
    out = {}
    for k in range(len(ds)):
        out[key_of(ds.cond[k])] = Reference(
            q[k : k + 1].astype(np.float64),
            qd[k : k + 1].astype(np.float64),
            np.array([tc[k]]),
            kd.time_grid(float(tc[k]), g)[None],
            np.zeros(1),
            np.zeros(1, dtype=bool),
        )
    return out
