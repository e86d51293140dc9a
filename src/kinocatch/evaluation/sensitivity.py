"""Sensitivity to errors in the estimated initial object state, read in named ways.

A shared level ``s`` in [0, 1] scales a bounded uniform perturbation
``delta = [U(-s p_max, s p_max)^3, U(-s v_max, s v_max)^3]`` of the launch state, injected into
the perception of every method alike: an object reading carrying it is shifted by the ballistic
propagation of ``delta`` (``delta_p + delta_v t``, ``delta_v``), as if the object had been
launched from ``x_o0 + delta``.  ``delta`` is drawn from the episode seed and the level, so every
method gets the same perturbations.  How long the error lasts is the reading
(``sensitivity.readings``), each its own curve:

* ``launch``: only the launch reading carries it (the one a plan-once synthesis is conditioned
  on); every later reading is clean but for the ordinary observation randomization;
* ``window_<k>``: the launch reading and the next ``k`` carry it (``window_24``: about 0.5 s,
  most of the flight; ``window_0`` is ``launch``);
* ``window_all``: every reading carries it, like a calibration error nothing corrects;
* ``per_reading``: no launch-state error; instead bounded uniform noise at the same bounds,
  drawn afresh on every reading.

:func:`catch_point_error` is the open-loop bound: the catch-point error a launch-state error
causes for a method that plans once and never looks again.
"""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
import pandas as pd

from kinocatch.evaluation.statistics import method_summary
from kinocatch.params import Params
from kinocatch.params.stages import error_steps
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
        per_reading: bool = False,
    ):
        super().__init__(env)
        self.level, self.pos_max, self.vel_max, self.salt = level, pos_max_m, vel_max_m_s, salt
        if bias_steps is not None and bias_steps < 0:
            raise ValueError(f"bias_steps must be >= 0 or None, got {bias_steps}")
        self.bias_steps, self.per_reading = bias_steps, per_reading
        self.delta = np.zeros(6)

    def reset(self, *, seed=None, options=None):
        rng = np.random.default_rng([int(seed or 0), self.salt])
        u = rng.uniform(-1.0, 1.0, 6)
        bound = self.level * np.r_[[self.pos_max] * 3, [self.vel_max] * 3]
        base = self.env.unwrapped
        if self.per_reading:  # fresh noise on every reading, no launch-state error
            self.delta = np.zeros(6)
            base.set_estimate_bias(self.delta)
            base.set_reading_noise(bound, seed=[int(seed or 0), self.salt, 1])
        else:
            self.delta = u * bound
            base.set_estimate_bias(self.delta, steps=self.bias_steps)
            base.set_reading_noise(np.zeros(6), seed=0)
        return self.env.reset(seed=seed, options=options)


def levels_of(params: Params, reading: str) -> np.ndarray:
    """The levels a reading is run at: all ``sensitivity.n_levels`` for the readings in
    ``sensitivity.full_levels``, else level 1 alone (the duration figure's point)."""
    c = params.sensitivity
    all_levels = np.linspace(0.0, 1.0, c.n_levels)
    return all_levels if reading in c.full_levels else all_levels[-1:]


def run_sensitivity(
    params: Params, methods: dict, reading: str, progress: bool = True
) -> pd.DataFrame:
    """Success rate per (method, level, evaluation seed) under ``reading`` (module
    docstring); one row each, its ``reading`` column naming it."""
    c = params.sensitivity
    levels = levels_of(params, reading)
    all_levels = np.linspace(0.0, 1.0, c.n_levels).tolist()
    per_reading = reading == "per_reading"
    bias_steps = None if per_reading else c.bias_steps(reading)
    keys = [(li, k) for li in range(len(levels)) for k in range(c.n_eval_seeds)]
    jobs = [
        EpisodeJob(
            episode_seeds(c.n_throws, c.seed + k),
            wrap=functools.partial(
                PerturbedPerception,
                level=float(levels[li]),
                pos_max_m=c.pos_max_m,
                vel_max_m_s=c.vel_max_m_s,
                salt=1000 + all_levels.index(float(levels[li])),  # the same error per level
                bias_steps=bias_steps,
                per_reading=per_reading,
            ),
        )
        for li, k in keys
    ]
    rows = []
    for name, meth in methods.items():
        tables = run_episode_jobs(params, meth, jobs, progress=progress, desc=f"{name} {reading}")
        for (li, k), df in zip(keys, tables, strict=True):
            rows.append(
                {
                    "reading": reading,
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
    metrics/sensitivity.json), one reading."""
    if "reading" in df and df["reading"].nunique() > 1:
        raise ValueError(f"summarize one reading at a time, got {sorted(df['reading'].unique())}")
    levels = sorted(df["level"].unique().tolist())
    out = {"levels": levels, "methods": {}}
    for name, g in df.groupby("method", sort=False):
        agg = g.groupby("level")["success_rate"]
        out["methods"][str(name)] = {
            "success_mean": [float(agg.mean()[lv]) for lv in levels],
            "success_std": [float(agg.std(ddof=0)[lv]) for lv in levels],
        }
    return out


def catch_point_error(
    levels, flight_times_s, pos_max_m: float, vel_max_m_s: float, n: int = 2000, seed: int = 0
) -> dict:
    """The open-loop bound: for a method that plans once from a launch state off by ``delta``
    (drawn as the analysis draws it) and never looks again, the catch point moves by
    ``|delta_p + delta_v T|`` over a flight of ``T`` s.  Per level, its median and 90th
    percentile over ``n`` errors and the measured ``flight_times_s``."""
    rng = np.random.default_rng(seed)
    u = rng.uniform(-1.0, 1.0, (n, 6))
    T = rng.choice(np.asarray(flight_times_s, dtype=float), size=n)
    med, p90 = [], []
    for s in levels:
        dp, dv = s * pos_max_m * u[:, :3], s * vel_max_m_s * u[:, 3:]
        err = np.linalg.norm(dp + dv * T[:, None], axis=1)
        med.append(float(np.median(err)))
        p90.append(float(np.quantile(err, 0.9)))
    return {"levels": [float(v) for v in levels], "catch_error_m": med, "catch_error_p90_m": p90}


def capture_tolerance(levels, success, bound: dict) -> float | None:
    """The catch-point error a plan-once method survives: the bound's median error at the
    level where its success (under ``launch``) has fallen to half its error-free value,
    interpolated; None if it never falls that far."""
    x, y = np.asarray(levels, float), np.asarray(success, float)
    half = 0.5 * y[0]
    below = np.flatnonzero(y <= half)
    if len(below) == 0 or below[0] == 0:
        return None
    j = below[0]
    lv = x[j - 1] + (half - y[j - 1]) * (x[j] - x[j - 1]) / (y[j] - y[j - 1])
    return float(np.interp(lv, bound["levels"], bound["catch_error_m"]))


def sensitivity_figure(summaries: dict, pos_max: float, vel_max: float, bound: dict | None = None):
    """One panel per reading (``summaries``: title -> :func:`summarize` result), the 70 % line,
    and on a second axis the open-loop bound's median catch-point error."""
    import matplotlib.pyplot as plt

    n = len(summaries)
    cols = min(n, 3)
    rows_n = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows_n, cols, figsize=(6.0 * cols, 3.8 * rows_n), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax, (title, summary) in zip(axes.flat, summaries.items(), strict=False):
        x = np.asarray(summary["levels"])
        for name, r in summary["methods"].items():
            mu, sd = np.asarray(r["success_mean"]), np.asarray(r["success_std"])
            ax.plot(x, 100 * mu, "o-", label=name, ms=3)
            ax.fill_between(x, 100 * (mu - sd), 100 * (mu + sd), alpha=0.12)
        ax.axhline(70, color="0.5", ls=":", lw=1, label="paper: > 70 %")
        ax.set(
            xlabel=f"level s (up to {pos_max} m, {vel_max} m/s)",
            ylabel="success (%)",
            ylim=(0, 100),
            title=title,
        )
        ax.grid(alpha=0.3)
        if bound is not None:
            ax2 = ax.twinx()
            ax2.plot(bound["levels"], 100 * np.asarray(bound["catch_error_m"]), "k--", lw=1)
            ax2.set_ylabel("plan-once catch-point error (cm), dashed", fontsize=8)
            ax2.set_ylim(0, 100 * max(bound["catch_error_m"]) * 1.1 + 1e-9)
    axes.flat[0].legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig


def duration_figure(readings: dict, order: list[str]):
    """Success at level 1 against how many readings after launch carry the error
    (``launch`` = 0, ``window_<k>`` = k, ``window_all`` at the right end), per method."""
    import matplotlib.pyplot as plt

    names = [r for r in order if r != "window_all"]
    ks = [error_steps(r) for r in names]
    fig, ax = plt.subplots(figsize=(7, 4))
    methods = next(iter(readings.values()))["methods"].keys()
    x_all = max(ks) + 8
    for m in methods:
        y = [100 * readings[r]["methods"][m]["success_mean"][-1] for r in names]
        e = [100 * readings[r]["methods"][m]["success_std"][-1] for r in names]
        line = ax.errorbar(ks, y, yerr=e, fmt="o-", capsize=3, label=m, ms=4)
        if "window_all" in readings:
            r = readings["window_all"]["methods"][m]
            ax.errorbar(
                [x_all],
                [100 * r["success_mean"][-1]],
                yerr=[100 * r["success_std"][-1]],
                fmt="s",
                color=line[0].get_color(),
                capsize=3,
            )
    ax.axhline(70, color="0.5", ls=":", lw=1)
    ax.set_xticks([*ks, x_all], [*map(str, ks), "all"])
    ax.set(
        xlabel="readings after launch that carry the error (k)",
        ylabel="success at level 1 (%)",
        ylim=(0, 100),
        title="how long the launch-state error lasts",
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig
