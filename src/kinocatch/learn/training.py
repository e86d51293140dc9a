"""PPO training of the catching policy, read top to bottom.

1. :func:`make_vec_env` builds ``n_envs`` seeded, randomized catching environments (action mode
   from :mod:`kinocatch.learn.actions`) under a :class:`VecNormalize` (observation and reward).
2. :func:`train` runs stable-baselines3 PPO with a linearly annealed learning rate.  Every
   ``checkpoint_every`` steps it writes a checkpoint (policy + optimizer, VecNormalize statistics,
   learning-curve history, config hash) into the checkpoint folder; a later call with the same
   config resumes from the newest one.  Every ``eval_every`` steps it evaluates the deterministic
   policy on a fixed validation throw set and keeps the best checkpoint by ``train.select_by``:
   validation success (ties to the higher score), or the validation score, the mean of the
   reward's success bonus (success, worth less the harder the catch).
3. The validation episodes run through the same method as Table I's: the caller passes the
   policy's method class (:class:`kinocatch.methods.policy.PolicyMethod`), which acts through
   the common episode runner (:func:`kinocatch.runtime.episodes.run_episodes`).

Resume is not bit-identical to an uninterrupted run: SB3 checkpoints hold the policy, optimizer,
normalization statistics and step counter, not the mid-episode simulator states or the worker
RNG streams, so the resumed run re-starts its episodes (see docs/design.md).
"""

from __future__ import annotations

import json
import os
import shutil
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import VecEnv, VecNormalize
from tqdm.auto import tqdm

from kinocatch.io import atomic_dir, write_json
from kinocatch.learn.envs import (
    CONFIG_FILE,
    POLICY_FILE,
    VECNORM_FILE,
    behaviour_fingerprint,
    make_vec_env,
    train_config_hash,
)
from kinocatch.learn.policy import save_policy
from kinocatch.params import Params
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.runtime.fanout import Recipe
from kinocatch.world.reward import gentle_fraction

REWARD_GROUPS = ("s1", "s2", "s3", "pen", "success")  # prefixes of the reward term names


def _linear(start: float, end_fraction: float):
    def schedule(progress_remaining: float) -> float:
        return start * (end_fraction + (1.0 - end_fraction) * progress_remaining)

    return schedule


# --------------------------------------------------------------------------------------------
# learning curves and checkpoints
# --------------------------------------------------------------------------------------------
@dataclass
class History:
    """Learning-curve rows (per rollout) and validation rows (per evaluation)."""

    train: list[dict] = field(default_factory=list)
    val: list[dict] = field(default_factory=list)
    best_val_success: float = -1.0  # validation success of the kept checkpoint
    best_step: int = -1
    best_val_score: float = -1.0
    wall_s: float = 0.0
    env_steps_s: float = 0.0  # wall time spent in rollout collection

    def to_json(self) -> dict:
        return self.__dict__.copy()

    @classmethod
    def from_json(cls, d: dict) -> History:
        return cls(**d)


def validation_score(episodes, cfg) -> float:
    """Mean success bonus of the reward over episodes, per unit weight, in [0, 1].

    A catch counts 1 when it is soft (peak force at or below ``cfg.gentle_force_n[0]``) and
    ``1 - cfg.success_impact_share`` when it is hard; a miss counts 0.
    """
    if len(episodes) == 0:
        return 0.0
    g = [gentle_fraction(f, *cfg.gentle_force_n) for f in episodes["peak_contact_force_n"]]
    bonus = 1.0 - cfg.success_impact_share * (1.0 - np.asarray(g))
    return float(np.mean(episodes["success"].to_numpy(dtype=float) * bonus))


def improves(
    select_by: str, success: float, score: float, best_success: float, best_score: float
) -> bool:
    """Whether a checkpoint with validation ``success`` and ``score`` replaces the kept one.

    ``select_by="success"``: higher success wins, equal success goes to the higher score;
    ``"score"``: higher score wins.  Ties with the kept checkpoint keep the earlier one.
    """
    if select_by == "success":
        return (success, score) > (best_success, best_score)
    if select_by == "score":
        return score > best_score
    raise ValueError(f"train.select_by must be 'success' or 'score', got {select_by!r}")


def _episode_row(infos: list[dict]) -> dict | None:
    eps = [i for i in infos if "metrics" in i and "episode" in i]
    if not eps:
        return None
    shares = {k: [] for k in REWARD_GROUPS}
    for i in eps:
        terms = i.get("reward_terms", {})
        for k in REWARD_GROUPS:
            shares[k].append(sum(v for n, v in terms.items() if n.split("_")[0] == k))
    return {
        "episodes": len(eps),
        "ep_return": float(np.mean([i["episode"]["r"] for i in eps])),
        "success_rate": float(np.mean([bool(i.get("is_success", False)) for i in eps])),
        "peak_force_n": float(np.mean([i["metrics"]["peak_contact_force_n"] for i in eps])),
        "unstable_episodes": int(sum(bool(i["metrics"]["unstable"]) for i in eps)),
        **{f"reward_{k}": float(np.mean(v)) for k, v in shares.items()},
    }


class ProgressCallback(BaseCallback):
    """A progress bar over the env steps of one ``learn`` call, redrawn at most every
    ``mininterval_s`` seconds.

    Used instead of SB3's ``progress_bar=True``, whose rich bar sends a display update to the
    notebook several times a second for the whole run: over an hour of training that much
    output can leave papermill waiting for a cell that has already finished.  It touches no
    random state, so training is the same with or without it (tested).
    """

    def __init__(self, mininterval_s: float = 5.0):
        super().__init__()
        self.mininterval_s = mininterval_s
        self.bar: tqdm | None = None

    def _on_training_start(self) -> None:
        left = self.locals["total_timesteps"] - self.model.num_timesteps
        self.bar = tqdm(total=left, desc="PPO", unit="step", mininterval=self.mininterval_s)

    def _on_step(self) -> bool:
        self.bar.update(self.training_env.num_envs)
        return True

    def _on_training_end(self) -> None:
        self.bar.close()


class TrainingCallback(BaseCallback):
    """Learning curves, periodic validation (best checkpoint), checkpoints, progress."""

    def __init__(
        self,
        params: Params,
        ckpt_dir: Path,
        history: History,
        cfg_hash: str,
        fingerprint: str | None = None,
        *,
        policy_method: type,
    ):
        super().__init__()
        self.fingerprint = fingerprint
        self.policy_method = policy_method
        self.params, self.ckpt_dir, self.history, self.cfg_hash = (
            params,
            ckpt_dir,
            history,
            cfg_hash,
        )
        self.cfg = params.train
        self._ep_infos: list[dict] = []
        self._t_last = time.perf_counter()
        self._t_rollout = 0.0
        self._next_ckpt = self._next_eval = 0

    def _on_training_start(self) -> None:
        n = self.num_timesteps
        self._next_ckpt = (n // self.cfg.checkpoint_every + 1) * self.cfg.checkpoint_every
        self._next_eval = (n // self.cfg.eval_every + 1) * self.cfg.eval_every
        self._t_last = time.perf_counter()

    def _on_rollout_start(self) -> None:
        self._t_rollout = time.perf_counter()

    def _on_step(self) -> bool:
        for info, done in zip(self.locals["infos"], self.locals["dones"], strict=True):
            if done:
                self._ep_infos.append(info)
        return True

    def _on_rollout_end(self) -> None:
        self.history.env_steps_s += time.perf_counter() - self._t_rollout
        row = _episode_row(self._ep_infos)
        self._ep_infos = []
        now = time.perf_counter()
        self.history.wall_s += now - self._t_last
        self._t_last = now
        if row is not None:
            row["step"] = int(self.num_timesteps)
            row["wall_s"] = round(self.history.wall_s, 2)
            self.history.train.append(row)
        if self.num_timesteps >= self._next_eval:
            self._next_eval += self.cfg.eval_every
            self._validate()
        if self.num_timesteps >= self._next_ckpt:
            self._next_ckpt += self.cfg.checkpoint_every
            save_checkpoint(
                self.model, self.ckpt_dir, self.history, self.cfg_hash, self.fingerprint
            )

    def validation_episodes(self, cand: Path):
        """Save the policy being trained to ``cand`` and run it on the validation throws.

        The candidate goes to disk and its recipe points there, so its episodes fan out to the
        workers (the env processes wait meanwhile).  Only the workers load it: loading a PPO
        model here would re-seed torch's global generator, which the training samples its
        actions from.  A folder per step, so no worker reuses an earlier candidate.
        """
        save_policy(self.model, self.model.get_env(), cand, self.params)
        cls = self.policy_method
        recipe = Recipe(cls.load, (str(cand.resolve()), self.params))
        method = cls(self.model, self.model.get_env(), self.params, recipe=recipe)
        seeds = episode_seeds(self.cfg.n_val_throws, self.cfg.val_seed)
        return run_episodes(self.params, method, seeds, progress=False)

    def _validate(self) -> None:
        cand = self.ckpt_dir / f"val_{int(self.num_timesteps):09d}"
        df = self.validation_episodes(cand)
        sr = float(df["success"].mean())
        score = validation_score(df, self.params.reward)
        self.history.val.append(
            {
                "step": int(self.num_timesteps),
                "val_success_rate": sr,
                "val_score": score,
                "val_peak_force_n": float(df["peak_contact_force_n"].median()),
            }
        )
        h = self.history
        if improves(self.cfg.select_by, sr, score, h.best_val_success, h.best_val_score):
            self.history.best_val_score, self.history.best_step = score, int(self.num_timesteps)
            self.history.best_val_success = sr
            shutil.rmtree(self.ckpt_dir / "best", ignore_errors=True)
            os.replace(cand, self.ckpt_dir / "best")
        else:
            shutil.rmtree(cand)
        if self.verbose:
            print(f"[val] step {self.num_timesteps}: success {sr:.3f}")
        self._t_last = time.perf_counter()  # validation time is not training time


def save_checkpoint(
    model: PPO, ckpt_dir: Path, history: History, cfg_hash: str, fingerprint: str | None = None
) -> Path:
    """Checkpoint ``step_<n>`` (policy, optimizer, statistics, history); newest kept + best.

    ``fingerprint``: :func:`behaviour_fingerprint` of the code that trains on from it.
    """
    name = f"step_{model.num_timesteps:09d}"
    cfg = {"config_hash": cfg_hash, "num_timesteps": model.num_timesteps}
    if fingerprint is not None:
        cfg["behaviour_fingerprint"] = fingerprint
    with atomic_dir(ckpt_dir / name) as tmp:
        model.save(tmp / POLICY_FILE)
        model.get_env().save(str(tmp / VECNORM_FILE))
        write_json(tmp / "history.json", history.to_json())
        write_json(tmp / CONFIG_FILE, cfg)
    for old in sorted(ckpt_dir.glob("step_*")):
        if old.name != name:
            shutil.rmtree(old)
    return ckpt_dir / name


def latest_checkpoint(ckpt_dir: Path, cfg_hash: str) -> Path | None:
    """Newest complete checkpoint written with the same config, else None."""
    for c in sorted(Path(ckpt_dir).glob("step_*"), reverse=True):
        if c.name.endswith(".tmp") or not (c / CONFIG_FILE).exists():
            continue
        if json.loads((c / CONFIG_FILE).read_text()).get("config_hash") == cfg_hash:
            return c
    return None


# --------------------------------------------------------------------------------------------
# training
# --------------------------------------------------------------------------------------------
def normalized(params: Params, venv: VecEnv) -> VecNormalize:
    """``venv`` behind the training stage's VecNormalize (observations and rewards)."""
    cfg = params.train
    return VecNormalize(
        venv, norm_obs=True, norm_reward=cfg.norm_reward, clip_obs=cfg.clip_obs, gamma=cfg.gamma
    )


def build_model(params: Params, venv: VecEnv, seed: int) -> PPO:
    cfg = params.train
    return PPO(
        "MlpPolicy",
        venv,
        learning_rate=_linear(cfg.learning_rate, cfg.lr_final_fraction),
        n_steps=cfg.n_steps,
        batch_size=cfg.batch_size,
        n_epochs=cfg.n_epochs,
        gamma=cfg.gamma,
        gae_lambda=cfg.gae_lambda,
        clip_range=cfg.clip_range,
        ent_coef=cfg.ent_coef,
        vf_coef=cfg.vf_coef,
        max_grad_norm=cfg.max_grad_norm,
        policy_kwargs={"net_arch": list(cfg.net_arch), "log_std_init": cfg.log_std_init},
        seed=seed,
        device="cpu",
        verbose=0,
    )


def train(
    params: Params,
    ckpt_dir: str | Path,
    out_dir: str | Path,
    total_timesteps: int | None = None,
    progress: bool = True,
    resume: bool = True,
    verbose: int = 1,
    *,
    policy_method: type,
) -> tuple[History, dict[str, Any]]:
    """Train (or resume) PPO; write the best-by-validation policy to ``out_dir``.

    ``policy_method``: the class that runs a policy as a catching method
    (:class:`kinocatch.methods.policy.PolicyMethod`); the validation episodes run through it,
    as Table I's do (built as ``cls(model, vecnorm, params, recipe)``, rebuilt on a worker by
    ``cls.load(folder, params)``).  Returns the learning history and a summary (timesteps,
    wall time, env steps/s).
    """
    cfg = params.train
    total = int(total_timesteps or cfg.total_timesteps)
    ckpt_dir, out_dir = Path(ckpt_dir), Path(out_dir)
    cfg_hash = train_config_hash(params) + f"-{total}"
    torch.set_num_threads(1)
    torch.manual_seed(params.seed)
    venv_raw = make_vec_env(params, seed=params.seed)
    ckpt = latest_checkpoint(ckpt_dir, cfg_hash) if resume else None
    fingerprint = behaviour_fingerprint(params)
    if ckpt is not None and not _same_behaviour(ckpt, fingerprint, verbose):
        ckpt = None
    if ckpt is None:
        if ckpt_dir.exists():  # stale checkpoints of another config
            shutil.rmtree(ckpt_dir)
        venv = normalized(params, venv_raw)
        model = build_model(params, venv, params.seed)
        history = History()
    else:
        venv = VecNormalize.load(str(ckpt / VECNORM_FILE), venv_raw)
        venv.training = True
        model = PPO.load(ckpt / POLICY_FILE, env=venv, device="cpu")
        history = History.from_json(json.loads((ckpt / "history.json").read_text()))
        if verbose:
            print(f"resuming from {ckpt.name} ({model.num_timesteps} steps)")
    # SB3's default logger makes an empty /tmp/SB3-<time> folder per learn() call; the learning
    # curve is the History this module writes, so the model logs nowhere
    model.set_logger(Logger(folder=None, output_formats=[]))
    cb = TrainingCallback(
        params, ckpt_dir, history, cfg_hash, fingerprint, policy_method=policy_method
    )
    cb.verbose = verbose
    remaining = total - model.num_timesteps
    if remaining > 0:
        model.learn(
            total_timesteps=remaining,
            callback=[cb, ProgressCallback()] if progress else cb,
            reset_num_timesteps=ckpt is None,
        )
    if not history.val or history.val[-1]["step"] != model.num_timesteps:
        cb._validate()  # final policy is a candidate too
    save_checkpoint(model, ckpt_dir, history, cfg_hash, fingerprint)
    venv.close()
    _publish(ckpt_dir / "best", out_dir)
    summary = {
        "total_timesteps": int(model.num_timesteps),
        "train_wall_s": history.wall_s,
        "env_steps_per_s": model.num_timesteps / max(history.wall_s, 1e-9),
        "rollout_steps_per_s": model.num_timesteps / max(history.env_steps_s, 1e-9),
        "best_step": history.best_step,
        "best_val_success_rate": history.best_val_success,
    }
    return history, summary


def _same_behaviour(ckpt: Path, fingerprint: str, verbose: int) -> bool:
    """Whether checkpoint ``ckpt`` was written by an env that behaves as today's does."""
    stored = json.loads((ckpt / CONFIG_FILE).read_text()).get("behaviour_fingerprint")
    if stored is None:
        warnings.warn(
            f"checkpoint {ckpt} records no behaviour fingerprint (written before it was "
            "kept): resuming without checking that the env code is unchanged; delete "
            f"{ckpt.parent} to retrain",
            stacklevel=3,
        )
        return True
    if stored != fingerprint and verbose:
        print(f"the training env behaves differently from {ckpt.name}'s: training anew")
    return stored == fingerprint


def _publish(best: Path, out_dir: Path) -> None:
    """Copy the kept checkpoint ``best`` to ``out_dir`` (whole or not at all)."""
    if not best.exists():
        raise RuntimeError(f"no validated policy in {best}")
    with atomic_dir(out_dir) as tmp:
        shutil.copytree(best, tmp, dirs_exist_ok=True)
