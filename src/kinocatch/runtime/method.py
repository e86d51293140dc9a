"""The interface every catching method implements (the methods are in :mod:`kinocatch.methods`).

The episode runner (:func:`kinocatch.runtime.episodes.run_episodes`) drives a method through it:
``make_env`` once per worker, then per episode ``reset`` and ``step`` until the env ends it.
A method sees only what a real robot would: the env's observation (noisy, delayed readings)
and the hand's sensors (:meth:`kinocatch.world.env.CatchEnv.sensed_touch`), never the
simulator's state.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import gymnasium as gym
import numpy as np

from kinocatch.params import Params
from kinocatch.runtime.fanout import Recipe

StepResult = tuple[np.ndarray, float, bool, bool, dict[str, Any]]


@runtime_checkable
class CatchMethod(Protocol):
    """A catching method, as Table I runs it.

    Attributes:
        name: the method's name in Table I and the metrics (``baseline``, ``ours``, ...).
        recipe: how a Ray worker rebuilds the method (``Recipe(fn, args)``, ``fn``
            importable by name); ``None`` runs its episodes in this process.
        log_attrs: names of per-episode lists the method appends to (e.g. ``plan_ms``, the
            latency log of its planning queries, one entry per episode that planned); the
            fan-out gathers them back from the workers in episode order.
    """

    name: str
    recipe: Recipe | None
    log_attrs: tuple[str, ...]

    def make_env(
        self, params: Params, randomize: bool = True, render_mode: str | None = None
    ) -> gym.Env:
        """The env the method runs in (a learned policy's wraps :class:`CatchEnv` in its action
        interface)."""
        ...

    def reset(self, env: gym.Env, obs: np.ndarray, info: dict[str, Any]) -> None:
        """Start an episode from the env's first observation (``info`` as ``env.reset``'s)."""
        ...

    def step(self, env: gym.Env, obs: np.ndarray) -> StepResult:
        """Act on the last observation: one control step of ``env``, its step tuple."""
        ...
