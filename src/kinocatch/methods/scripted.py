"""The scripted catcher as a catching method: it plans from the true launch state (the world's
oracle check, and the residual policy's base)."""

from __future__ import annotations

import numpy as np

from kinocatch.control.interceptor import ScriptedCatcher
from kinocatch.params import Params
from kinocatch.runtime.fanout import Recipe
from kinocatch.world.env import CatchEnv


class ScriptedMethod:
    """The scripted catcher (perfect launch state) behind the common method interface."""

    name = "scripted"
    log_attrs = ()

    def __init__(self, params: Params):
        self.catcher = ScriptedCatcher(params.scripted)
        self.recipe = Recipe(ScriptedMethod, (params,))

    def make_env(self, params: Params, randomize: bool = True, render_mode: str | None = None):
        return CatchEnv(params, randomize=randomize, render_mode=render_mode)

    def reset(self, env, obs: np.ndarray, info: dict) -> None:
        self.catcher.reset(env.unwrapped, info["x0"])

    def step(self, env, obs: np.ndarray):
        q, syn, qd = self.catcher.command(env.unwrapped)
        return env.unwrapped.step_command(q, syn, qd)
