"""Sensitivity to errors in the estimated initial object state.

A shared level ``s`` in [0, 1] scales a bounded uniform perturbation
``delta = [U(-s p_max, s p_max)^3, U(-s v_max, s v_max)^3]`` of the launch state.  It is injected
into the perception: every object estimate the method receives is shifted by the ballistic
propagation of ``delta`` (``delta_p + delta_v t``, ``delta_v``), i.e. the estimator believes the
object was launched from ``x_o0 + delta``.  One mechanism for every method: the RL policy's
observation features, the launch-state fit of the planning methods and the re-planning fits all
see the same biased estimate.  ``delta`` is drawn from the episode seed and the level, so every
method gets the same perturbations.

Two ways the error can last (both are run by the sensitivity stage):

* ``persistent`` (the paper's analysis, ``bias_steps=None``): the estimator keeps the wrong launch
  state for the whole episode, like a calibration error: no later observation corrects it;
* ``transient`` (``bias_steps=k``): only the first ``k`` + 1 object estimates (the launch
  observation and the next ``k`` control steps, i.e. every estimate the plan-once methods use
  when ``k`` is the last of ``evaluate.plan_steps``) are wrong; later ones are the
  ordinary noisy estimates.  A method that keeps observing can recover, one that plans once from
  the window cannot.
"""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
import pandas as pd

from kinocatch.evaluation.statistics import method_summary
from kinocatch.params import Params
from kinocatch.runtime.episodes import EpisodeJob, episode_seeds, run_episode_jobs


class PerturbedPerception(gym.Wrapper):
    """Draws a per-episode launch-state error and hands it to the env's perception (see module).

    The error goes through :meth:`kinocatch.world.env.CatchEnv.set_estimate_bias`, so every object
    estimate of the episode (the first observation included) carries it; with ``bias_steps``
    only the first ``bias_steps`` + 1 do (the env counts them, so it does not matter that the
    methods step the unwrapped env directly).
    """

    def __init__(
        self,
        env: gym.Env,
        level: float,
        pos_max_m: float,
        vel_max_m_s: float,
        salt: int,
        bias_steps: int | None = None,
    ):
        super().__init__(env)
        self.level, self.pos_max, self.vel_max, self.salt = level, pos_max_m, vel_max_m_s, salt
        if bias_steps is not None and bias_steps < 0:
            raise ValueError(f"bias_steps must be >= 0 or None, got {bias_steps}")
        self.bias_steps = bias_steps
        self.delta = np.zeros(6)

    def reset(self, *, seed=None, options=None):
        rng = np.random.default_rng([int(seed or 0), self.salt])
        u = rng.uniform(-1.0, 1.0, 6)
        self.delta = self.level * u * np.r_[[self.pos_max] * 3, [self.vel_max] * 3]
        self.env.unwrapped.set_estimate_bias(self.delta, steps=self.bias_steps)
        return self.env.reset(seed=seed, options=options)


def transient_steps(params: Params) -> int:
    """``bias_steps`` of the transient analysis: the launch-estimation window, i.e. the last of
    ``evaluate.plan_steps`` (every estimate a plan-once method with that schedule uses)."""
    return int(params.evaluate.plan_steps[-1])


def run_sensitivity(
    params: Params, methods: dict, progress: bool = True, bias_steps: int | None = None
) -> pd.DataFrame:
    """Success rate per (method, level, evaluation seed); one row each.

    ``bias_steps``: None for the persistent error, else the length of a transient one (module
    docstring); the rows' ``mode`` column says which.
    """
    c = params.sensitivity
    levels = np.linspace(0.0, 1.0, c.n_levels)
    mode = "persistent" if bias_steps is None else "transient"
    keys = [(li, k) for li in range(len(levels)) for k in range(c.n_eval_seeds)]
    jobs = [
        EpisodeJob(
            episode_seeds(c.n_throws, c.seed + k),
            wrap=functools.partial(
                PerturbedPerception,
                level=float(levels[li]),
                pos_max_m=c.pos_max_m,
                vel_max_m_s=c.vel_max_m_s,
                salt=1000 + li,
                bias_steps=bias_steps,
            ),
        )
        for li, k in keys
    ]
    rows = []
    for name, meth in methods.items():
        tables = run_episode_jobs(params, meth, jobs, progress=progress, desc=f"{name} {mode}")
        for (li, k), df in zip(keys, tables, strict=True):
            rows.append(
                {
                    "mode": mode,
                    "method": name,
                    "level": float(levels[li]),
                    "eval_seed": k,
                    **_cell(df),
                    "n": int(len(df)),
                }
            )
    return pd.DataFrame(rows)


def _cell(df: pd.DataFrame) -> dict:
    """One cell's success rate and peak contact force (the one summary, point estimates)."""
    (row,) = method_summary(df, n_boot=0, seed=0).values()
    return {k: row[k] for k in ("success_rate", "peak_contact_force_n")}


def summarize(df: pd.DataFrame) -> dict:
    """``levels`` and per method ``success_mean`` / ``success_std`` lists (the keys of
    metrics/sensitivity.json), one mode."""
    if "mode" in df and df["mode"].nunique() > 1:
        raise ValueError(f"summarize one mode at a time, got {sorted(df['mode'].unique())}")
    levels = sorted(df["level"].unique().tolist())
    out = {"levels": levels, "methods": {}}
    for name, g in df.groupby("method", sort=False):
        agg = g.groupby("level")["success_rate"]
        out["methods"][str(name)] = {
            "success_mean": [float(agg.mean()[lv]) for lv in levels],
            "success_std": [float(agg.std(ddof=0)[lv]) for lv in levels],
        }
    return out


def sensitivity_figure(summaries: dict, pos_max: float, vel_max: float):
    """One panel per mode: ``summaries`` maps a title to a :func:`summarize` result."""
    import matplotlib.pyplot as plt

    n = len(summaries)
    fig, axes = plt.subplots(1, n, figsize=(6.5 * n, 4), squeeze=False)
    for ax, (title, summary) in zip(axes[0], summaries.items(), strict=True):
        x = np.asarray(summary["levels"])
        for name, r in summary["methods"].items():
            mu, sd = np.asarray(r["success_mean"]), np.asarray(r["success_std"])
            ax.plot(x, 100 * mu, "o-", label=name)
            ax.fill_between(x, 100 * (mu - sd), 100 * (mu + sd), alpha=0.15)
        ax.axhline(70, color="0.5", ls=":", lw=1, label="paper's claim: > 70 %")
        ax.set(
            xlabel=f"level s (position error up to {pos_max} m, velocity up to {vel_max} m/s)",
            ylabel="success (%)",
            ylim=(0, 100),
            title=title,
        )
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig
