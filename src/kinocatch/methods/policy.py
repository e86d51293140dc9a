"""The trained policy as a catching method: :class:`PolicyMethod` runs a saved policy
(``baseline``, the paper's direct policy, and ``residual_rl``), :class:`ZeroActionMethod` its
action interface with a zero action (in ``residual`` mode, the scripted base alone)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize

from kinocatch.learn.envs import make_env
from kinocatch.learn.policy import load_policy
from kinocatch.params import Params
from kinocatch.runtime.fanout import Recipe


class PolicyMethod:
    """The RL policy executed directly (the paper's baseline), deterministic actions.

    ``model`` is a PPO model and ``vecnorm`` the VecNormalize whose observation statistics it
    was trained with (only ``normalize_obs`` is used; the statistics are not updated).
    """

    name = "baseline"
    log_attrs = ("plan_ms",)  # per-episode logs (runtime.fanout)

    def __init__(
        self, model: PPO, vecnorm: VecNormalize, params: Params, recipe: Recipe | None = None
    ):
        self.model, self.vecnorm, self.params = model, vecnorm, params
        self.plan_ms: list[float] = []  # the policy plans nothing (latency reported as NaN)
        # how a worker rebuilds it (loads the same folder); None: its episodes run here
        self.recipe = recipe

    @classmethod
    def load(cls, policy_dir: str | Path, params: Params) -> PolicyMethod:
        """The policy saved in ``policy_dir`` (see :func:`~kinocatch.learn.policy.load_policy`)."""
        model, vecnorm = load_policy(policy_dir, params)
        recipe = Recipe(cls.load, (str(Path(policy_dir).resolve()), params))
        return cls(model, vecnorm, params, recipe=recipe)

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
