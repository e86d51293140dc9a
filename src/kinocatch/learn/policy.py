"""The trained policy on disk and as an evaluation method: :func:`save_policy` writes it
atomically, :class:`PolicyMethod` loads it and acts through the common episode interface
(:func:`kinocatch.world.episodes.run_episodes`), :class:`ZeroActionMethod` is its
non-learned part alone.
"""

from __future__ import annotations

import json
import os
import pickle
import shutil
from pathlib import Path

import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize

from kinocatch.io import write_json
from kinocatch.learn.envs import CONFIG_FILE, POLICY_FILE, VECNORM_FILE, make_env, train_config_hash
from kinocatch.params import Params
from kinocatch.world.fanout import Recipe


def save_policy(model: PPO, venv: VecNormalize, out_dir: Path, params: Params) -> None:
    """Policy + VecNormalize statistics + a small config, written atomically."""
    out_dir = Path(out_dir)
    tmp = out_dir.with_name(out_dir.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    model.save(tmp / POLICY_FILE)
    venv.save(str(tmp / VECNORM_FILE))
    write_json(
        tmp / CONFIG_FILE,
        {
            "format_version": 1,
            "action_mode": params.train.action_mode,
            "num_timesteps": int(model.num_timesteps),
            "config_hash": train_config_hash(params),
        },
    )
    if out_dir.exists():
        shutil.rmtree(out_dir)
    os.replace(tmp, out_dir)


# --------------------------------------------------------------------------------------------
# the trained policy as an evaluation method
# --------------------------------------------------------------------------------------------
class PolicyMethod:
    """The RL policy executed directly (the paper's baseline), deterministic actions.

    ``model`` is a PPO model and ``vecnorm`` the VecNormalize whose observation statistics it
    was trained with (only ``normalize_obs`` is used; the statistics are not updated).
    """

    name = "baseline"
    log_attrs = ("plan_ms",)  # per-episode logs (world.fanout)

    def __init__(
        self, model: PPO, vecnorm: VecNormalize, params: Params, recipe: Recipe | None = None
    ):
        self.model, self.vecnorm, self.params = model, vecnorm, params
        self.plan_ms: list[float] = []  # the policy plans nothing (latency reported as NaN)
        # how a worker rebuilds it (loads the same folder); None: its episodes run here
        self.recipe = recipe

    @classmethod
    def load(cls, policy_dir: str | Path, params: Params) -> PolicyMethod:
        d = Path(policy_dir)
        for f in (POLICY_FILE, VECNORM_FILE, CONFIG_FILE):
            if not (d / f).is_file():
                raise FileNotFoundError(f"policy folder {d} lacks {f}; run the train_rl stage")
        cfg = json.loads((d / CONFIG_FILE).read_text())
        if cfg.get("action_mode") != params.train.action_mode:
            raise ValueError(
                f"policy in {d} uses action mode {cfg.get('action_mode')!r}, params say "
                f"{params.train.action_mode!r}"
            )
        try:
            model = PPO.load(d / POLICY_FILE, device="cpu")
            with open(d / VECNORM_FILE, "rb") as fh:
                vecnorm = pickle.load(fh)
        except Exception as err:  # truncated/corrupted files
            raise ValueError(f"cannot load the policy in {d}: {err}") from err
        return cls(model, vecnorm, params, recipe=Recipe(cls.load, (str(d.resolve()), params)))

    def make_env(self, params: Params, randomize: bool = True, render_mode: str | None = None):
        # the policy's own action interface (a residual policy beside a direct one)
        params = params.model_copy(update={"train": self.params.train})
        return make_env(params, randomize=randomize, render_mode=render_mode)

    def reset(self, env, obs: np.ndarray, info: dict) -> None:
        pass

    def act(self, obs: np.ndarray) -> np.ndarray:
        """The policy's deterministic action for one observation (a fresh array, free to change)."""
        o = self.vecnorm.normalize_obs(obs[None].astype(np.float32))
        action, _ = self.model.predict(o, deterministic=True)
        return action[0]

    def step(self, env, obs: np.ndarray):
        return env.step(self.act(obs))


class ZeroActionMethod(PolicyMethod):
    """The action interface with a zero action: in ``residual`` mode, the base interceptor alone.

    Reported beside the trained policy so the share of the learned correction is visible.
    """

    name = "residual_base"

    log_attrs = ()

    def __init__(self, params: Params):
        self.params = params
        self.recipe = Recipe(ZeroActionMethod, (params,))

    def step(self, env, obs: np.ndarray):
        return env.step(np.zeros(env.action_space.shape, dtype=np.float32))
