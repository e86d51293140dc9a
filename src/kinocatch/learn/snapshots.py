"""Teacher policies from one training run: its validated snapshots, and the rule that picks them.

The teacher frontier asks whether the manifold beats the policy it was distilled from at every
teacher quality, so it needs policies of chosen quality.  The direct run is deterministic:
:func:`snapshot_train` trains it again from scratch with the same seed and settings (its
learning-rate schedule still spans ``train.total_timesteps``), validates it every
``val_every`` steps on the validation throws (``train.val_seed``, never the test throws), keeps
each validated policy as a snapshot and stops once ``stop_step`` is passed.  An env wrapper
(:mod:`kinocatch.learn.give`) trains a variant of the run under a changed reward the same way.

:func:`pick_nearest` chooses, for a target validation success, the snapshot whose validation
success is nearest to it (the earlier one on a tie); :func:`pick_best` the most successful one
among those that meet a condition.  Snapshots live in a git-ignored folder; a finished run
whose config matches is reused, so a stage that stops after training picks up from there.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import time
from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv

from kinocatch.io import atomic_dir, write_json
from kinocatch.learn.envs import (
    POLICY_FILE,
    behaviour_fingerprint,
    make_env,
    make_vec_env,
    train_config_hash,
)
from kinocatch.learn.training import (
    History,
    ProgressCallback,
    TrainingCallback,
    build_model,
    normalized,
)
from kinocatch.learn.vec import BlockVecEnv
from kinocatch.params import Params
from kinocatch.runtime.fanout import local_cores

DONE_FILE = "snapshots.json"


def contact_ratio(df) -> np.ndarray:
    """Relative contact speed over the incoming speed per episode (NaN without contact)."""
    rel = df["rel_contact_speed_m_s"].to_numpy(dtype=float)
    inc = df["incoming_speed_m_s"].to_numpy(dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return rel / inc


def validation_row(df, step: int) -> dict:
    """One snapshot's validation summary: success, median peak force, median contact ratio."""
    ratio = contact_ratio(df)
    ratio = ratio[np.isfinite(ratio)]
    return {
        "step": int(step),
        "val_success_rate": float(df["success"].mean()),
        "val_peak_force_n": float(df["peak_contact_force_n"].median()),
        "val_rel_contact_ratio": float(np.median(ratio)) if len(ratio) else float("nan"),
    }


class SnapshotCallback(TrainingCallback):
    """The training run's callback, keeping every validated policy and stopping at a step."""

    def __init__(self, *args, snap_dir: Path, stop_step: int, **kwargs):
        super().__init__(*args, **kwargs)
        self.snap_dir, self.stop_step = Path(snap_dir), int(stop_step)
        self.rows: list[dict] = []
        self._stop = False

    def _on_step(self) -> bool:
        super()._on_step()
        return not self._stop

    def _on_rollout_end(self) -> None:
        super()._on_rollout_end()
        if self.num_timesteps >= self.stop_step:
            self._stop = True

    def _validate(self) -> None:
        step = int(self.num_timesteps)
        df = self.validation_episodes(self.snap_dir / f"step_{step:09d}")  # kept: a snapshot
        row = validation_row(df, step)
        self.rows.append(row)
        if self.verbose:
            print(
                f"[val] step {step}: success {row['val_success_rate']:.3f}, "
                f"contact ratio {row['val_rel_contact_ratio']:.2f}"
            )
        self._t_last = time.perf_counter()


def _wrapped_factory(params: Params, wrap: Callable[[gym.Env], gym.Env]):
    def _init():
        torch.set_num_threads(1)  # simulation workers: one thread each
        return Monitor(wrap(make_env(params, randomize=True)), info_keywords=("is_success",))

    return _init


def make_wrapped_vec_env(
    params: Params, seed: int, wrap: Callable[[gym.Env], gym.Env] | None
) -> VecEnv:
    """:func:`~kinocatch.learn.envs.make_vec_env`, each env inside ``wrap`` (None: as it is)."""
    if wrap is None:
        return make_vec_env(params, seed)
    cfg = params.train
    fns = [_wrapped_factory(params, wrap) for _ in range(cfg.n_envs)]
    if cfg.vec_env == "block" and cfg.n_envs > 1 and local_cores() > 1:
        local = min(cfg.vec_local_envs, cfg.n_envs - 1)
        venv = BlockVecEnv(fns, n_workers=local_cores() - (local > 0), local_envs=local)
    else:
        venv = DummyVecEnv(fns)
    venv.seed(seed)
    return venv


def run_hash(params: Params, stop_step: int, val_every: int, tag: str) -> str:
    """What a snapshot run depends on: training params, env behaviour, schedule, wrapper tag."""
    blob = json.dumps(
        [train_config_hash(params), behaviour_fingerprint(params), stop_step, val_every, tag]
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def snapshot_train(
    params: Params,
    snap_dir: str | Path,
    *,
    stop_step: int,
    val_every: int,
    policy_method: type,
    wrap: Callable[[gym.Env], gym.Env] | None = None,
    tag: str = "plain",
    progress: bool = True,
    verbose: int = 1,
) -> dict:
    """Train the run of ``params`` from scratch, keeping a validated snapshot every
    ``val_every`` steps until ``stop_step``; returns ``{"rows": [...], "wall_s", "hash"}``.

    ``wrap`` wraps each training env (a changed reward); ``tag`` names that change in the run's
    hash.  A finished run with the same hash in ``snap_dir`` is returned as it is.
    """
    snap_dir = Path(snap_dir)
    h = run_hash(params, stop_step, val_every, tag)
    done = snap_dir / DONE_FILE
    if done.exists():
        record = json.loads(done.read_text())
        if record.get("hash") == h and all(
            (snap_dir / f"step_{r['step']:09d}").exists() for r in record["rows"]
        ):
            if verbose:
                print(f"snapshots of this run found in {snap_dir}: not training again")
            return record
    if snap_dir.exists():
        shutil.rmtree(snap_dir)
    snap_dir.mkdir(parents=True)
    ckpt_dir = snap_dir / "scratch"
    t0 = time.perf_counter()
    # the same order of seeding and construction as kinocatch.learn.training.train
    torch.set_num_threads(1)
    torch.manual_seed(params.seed)
    venv = normalized(params, make_wrapped_vec_env(params, params.seed, wrap))
    model = build_model(params, venv, params.seed)
    model.set_logger(Logger(folder=None, output_formats=[]))
    train_cfg = params.train.model_copy(update={"eval_every": val_every})
    cb_params = params.model_copy(update={"train": train_cfg})
    cb = SnapshotCallback(
        cb_params,
        ckpt_dir,
        History(),
        h,
        policy_method=policy_method,
        snap_dir=snap_dir,
        stop_step=stop_step,
    )
    cb.verbose = verbose
    model.learn(
        total_timesteps=params.train.total_timesteps,
        callback=[cb, ProgressCallback()] if progress else cb,
    )
    venv.close()
    shutil.rmtree(ckpt_dir, ignore_errors=True)
    record = {"hash": h, "rows": cb.rows, "wall_s": time.perf_counter() - t0, "tag": tag}
    write_json(done, record)
    return record


def pick_nearest(rows: list[dict], target: float) -> dict:
    """The row whose validation success is nearest ``target`` (the earlier step on a tie)."""
    if not rows:
        raise ValueError("no validated snapshots to pick from")
    return min(rows, key=lambda r: (abs(r["val_success_rate"] - target), r["step"]))


def pick_best(rows: list[dict], max_ratio: float | None = None) -> dict:
    """The most successful row (the earlier step on a tie), among those whose median contact
    ratio is at most ``max_ratio`` if any is; else among all rows."""
    if not rows:
        raise ValueError("no validated snapshots to pick from")
    pool = rows
    if max_ratio is not None:
        giving = [r for r in rows if r["val_rel_contact_ratio"] <= max_ratio]
        pool = giving or rows
    return min(pool, key=lambda r: (-r["val_success_rate"], r["step"]))


def publish_snapshot(snap_dir: str | Path, step: int, out_dir: str | Path) -> None:
    """Copy snapshot ``step`` of ``snap_dir`` to ``out_dir`` (whole or not at all), without
    the optimizer's moments: a teacher is only executed, and they are two thirds of the file.
    The weights and the observation statistics are the snapshot's, bit for bit."""
    src = Path(snap_dir) / f"step_{int(step):09d}"
    if not src.exists():
        raise FileNotFoundError(f"snapshot {src} is missing: run the teacher stage again")
    model = PPO.load(src / POLICY_FILE, device="cpu")
    pol = model.policy
    pol.optimizer = pol.optimizer_class(
        pol.parameters(), lr=model.lr_schedule(1.0), **pol.optimizer_kwargs
    )
    with atomic_dir(Path(out_dir)) as tmp:
        shutil.copytree(src, tmp, dirs_exist_ok=True)
        model.save(tmp / POLICY_FILE)
