"""Running a catching method (:class:`kinocatch.runtime.method.CatchMethod`) on seeded throws:
one row of episode metrics per throw, in this process or fanned out over Ray workers."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd
from tqdm.auto import tqdm

from kinocatch.control.interceptor import run_scripted_episode
from kinocatch.params import Params
from kinocatch.runtime.fanout import (
    chunk_size,
    map_chunks,
    resolve_workers,
    single_threaded,
)
from kinocatch.world.env import CatchEnv
from kinocatch.world.throws import sample_throws


def episode_seeds(n: int, seed: int) -> np.ndarray:
    """``n`` episode seeds derived from one seed (the same seed gives the same list)."""
    return np.random.default_rng(seed).integers(0, 2**31 - 1, size=n)


@dataclass
class EpisodeJob:
    """Episodes that share an env wrapper, for :func:`run_episode_jobs`.

    ``seeds`` (n,), optional ``x0s`` (n, 6) and ``variants`` (n names) as in
    :func:`run_episodes`; ``wrap(env) -> env`` (picklable, e.g. a ``functools.partial`` of a
    ``gymnasium.Wrapper``) is applied to the method's env before the episodes.
    """

    seeds: np.ndarray
    x0s: np.ndarray | None = None
    variants: list[str] | None = None
    wrap: Callable | None = None

    def __post_init__(self):
        self.seeds = np.asarray(self.seeds, dtype=np.int64).reshape(-1)
        n = self.seeds.size
        if self.x0s is not None:
            self.x0s = np.asarray(self.x0s, dtype=float)
            if self.x0s.shape != (n, 6) or not np.all(np.isfinite(self.x0s)):
                raise ValueError(f"x0s must be finite with shape ({n}, 6), got {self.x0s.shape}")
        if self.variants is not None and len(self.variants) != n:
            raise ValueError(f"variants must have {n} entries, got {len(self.variants)}")

    def part(self, a: int, b: int) -> EpisodeJob:
        return EpisodeJob(
            self.seeds[a:b],
            None if self.x0s is None else self.x0s[a:b],
            None if self.variants is None else self.variants[a:b],
            self.wrap,
        )


def run_episodes(
    params: Params,
    method,
    seeds,
    x0s: np.ndarray | None = None,
    variants: list[str] | None = None,
    randomize: bool = True,
    record: bool = False,
    progress: bool = True,
    env=None,
    desc: str | None = None,
    on_step: Callable[[int, object], None] | None = None,
    workers: int | None = None,
):
    """Run ``method`` on seeded episodes; one row of episode metrics per episode
    (:mod:`kinocatch.world.metrics`).

    ``seeds`` fix each episode's throw, variant, mass and randomization draws; ``x0s`` (n, 6)
    and ``variants`` (n names), when given, override the throw and variant of each episode (the
    randomization draws still come from the seed).  ``method`` implements ``make_env(params,
    randomize)``, ``reset(env, obs, info)`` and ``step(env, obs) -> gymnasium step tuple``
    (:class:`~kinocatch.runtime.method.CatchMethod`; the methods are in :mod:`kinocatch.methods`).
    Planning latency
    per episode: a method that keeps a ``plan_ms`` list reports its own planning query there
    (NaN for an episode that added none, e.g. the policy); otherwise ``reset`` is timed.
    With ``record`` the arm's measured ``q``/``qdot`` per control step are returned too, as a
    list of dicts.  ``on_step(k, env)``, when given, is called after episode k's reset and after
    each of its steps (rendering frames, logging); an env passed as ``env`` is left open, so
    ``env.unwrapped.rec`` still holds the last episode's substep record afterwards.

    The episodes fan out over Ray workers (:mod:`kinocatch.runtime.fanout`) when the method has a
    ``recipe``, neither ``env`` nor ``on_step`` is given, there are ``compute.min_episodes``
    or more and ``workers`` (default ``compute.workers``) is above 1; the rows are the same
    either way.
    """
    job = EpisodeJob(seeds, x0s, variants)
    name = getattr(method, "name", type(method).__name__)
    if env is not None or on_step is not None:
        rows, trajs = episode_rows(
            method, params, job, randomize, record, progress, desc or name, env, on_step
        )
    else:
        ((rows, trajs),) = _run_jobs(
            params, method, [job], randomize, record, progress, desc, workers
        )
    df = pd.DataFrame(rows)
    return (df, trajs) if record else df


def run_episode_jobs(
    params: Params,
    method,
    jobs: list[EpisodeJob],
    randomize: bool = True,
    progress: bool = True,
    desc: str | None = None,
    workers: int | None = None,
) -> list[pd.DataFrame]:
    """:func:`run_episodes` of several jobs at once (one table each), fanned out together."""
    out = _run_jobs(params, method, jobs, randomize, False, progress, desc, workers)
    return [pd.DataFrame(rows) for rows, _ in out]


def _run_jobs(params, method, jobs, randomize, record, progress, desc, workers):
    """(rows, trajs) per job: in process, or chunked over the Ray workers."""
    name = getattr(method, "name", type(method).__name__)
    desc = desc or name
    total = sum(j.seeds.size for j in jobs)
    recipe = getattr(method, "recipe", None)
    n = 1
    if recipe is not None and total >= params.compute.min_episodes:
        n = resolve_workers(params.compute) if workers is None else int(workers)
    if n <= 1:
        return [_chunk_rows(method, params, j, randomize, record, progress, desc) for j in jobs]
    size = chunk_size(total, n)
    chunks, owner = [], []
    for ji, j in enumerate(jobs):
        for a in range(0, j.seeds.size, size):
            chunks.append(
                {
                    "params": params,
                    "job": j.part(a, a + size),
                    "randomize": randomize,
                    "record": record,
                }
            )
            owner.append(ji)
    sizes = [c["job"].seeds.size for c in chunks]
    restarts = params.compute.worker_restarts
    results = map_chunks(method, recipe, _chunk_rows, chunks, sizes, n, progress, desc, restarts)
    out = [([], []) for _ in jobs]
    for ji, (rows, trajs) in zip(owner, results, strict=True):
        out[ji][0].extend(rows)
        out[ji][1].extend(trajs)
    return out


def _chunk_rows(method, params, job, randomize, record, progress=False, desc=""):
    """One job's (or chunk's) rows and trajectories, in its own env (what a worker runs)."""
    env = None if job.wrap is None else job.wrap(method.make_env(params, randomize=randomize))
    try:
        return episode_rows(method, params, job, randomize, record, progress, desc, env)
    finally:
        if env is not None:
            env.close()


@single_threaded()  # as on the Ray workers
def episode_rows(
    method,
    params: Params,
    job: EpisodeJob,
    randomize: bool,
    record: bool,
    progress: bool,
    desc: str,
    env=None,
    on_step: Callable[[int, object], None] | None = None,
) -> tuple[list[dict], list[dict]]:
    """The episode loop in this process: rows (and recorded trajectories) of ``job``."""
    seeds, x0s, variants = job.seeds, job.x0s, job.variants
    n = seeds.size
    own_env = env is None
    env = env if env is not None else method.make_env(params, randomize=randomize)
    base = env.unwrapped
    rows, trajs = [], []
    name = getattr(method, "name", type(method).__name__)
    for k in tqdm(range(n), desc=desc, disable=not progress):
        options = {}
        if variants is not None:
            options["variant"] = variants[k]
        if x0s is not None:
            options["x0"] = x0s[k]
        obs, info0 = env.reset(seed=int(seeds[k]), options=options)
        plans = getattr(method, "plan_ms", None)
        n_plans = len(plans) if plans is not None else 0
        t0 = time.perf_counter()
        method.reset(env, obs, info0)
        plan_ms = (time.perf_counter() - t0) * 1e3
        ix = base.scene.ix
        ts, qs, qds = [], [], []
        done, info = False, {}
        while True:  # observe the state after the reset and after every step
            if record:
                ts.append(base.data.time)
                qs.append(base.data.qpos[ix.arm_qpos].copy())
                qds.append(base.data.qvel[ix.arm_dof].copy())
            if on_step is not None:
                on_step(k, env)
            if done:
                break
            obs, _, term, trunc, info = method.step(env, obs)
            done = term or trunc
        if plans is not None:  # the method timed its own planning query (if any this episode)
            plan_ms = plans[-1] if len(plans) > n_plans else float("nan")
        row = dict(info["metrics"])
        row["success"] = bool(info["is_success"])
        row.update(
            method=name,
            seed=int(seeds[k]),
            mass_kg=base.mass,
            plan_latency_ms=plan_ms,
            throw_speed_m_s=float(np.linalg.norm(info0["x0"][3:])),
            **{f"x0_{i}": float(v) for i, v in enumerate(info0["x0"])},
        )
        rows.append(row)
        if record:
            trajs.append({"t": np.asarray(ts), "q": np.asarray(qs), "qd": np.asarray(qds)})
    if own_env:
        env.close()
    return rows, trajs


def evaluate_scripted(
    params: Params, n: int, seed: int, randomize: bool = True, progress: bool = True
) -> pd.DataFrame:
    """Scripted catcher on ``n`` seeded episodes across all variants; one row per episode."""
    env = CatchEnv(params, randomize=randomize)
    rows = []
    for s in tqdm(episode_seeds(n, seed), desc="scripted catcher", disable=not progress):
        info = run_scripted_episode(env, params.scripted, seed=int(s))
        row = dict(info["metrics"])
        row["seed"] = int(s)
        row["throw_speed_m_s"] = float(np.linalg.norm(env.throw.v0))
        rows.append(row)
    env.close()
    return pd.DataFrame(rows)


def throw_statistics(params: Params, n: int, seed: int) -> pd.DataFrame:
    """Speed, flight time, launch and target points of ``n`` sampled throws."""
    throws = sample_throws(n, seed, params.throws, params.env.gravity)
    return pd.DataFrame(
        {
            "speed_m_s": [t.speed for t in throws],
            "flight_time_s": [t.flight_time for t in throws],
            **{f"p0_{a}": [t.p0[i] for t in throws] for i, a in enumerate("xyz")},
            **{f"target_{a}": [t.target[i] for t in throws] for i, a in enumerate("xyz")},
            **{f"v0_{a}": [t.v0[i] for t in throws] for i, a in enumerate("xyz")},
        }
    )


def per_variant_table(df: pd.DataFrame) -> pd.DataFrame:
    """Success rate, peak contact force (mean, median) and episode count per object variant."""
    g = df.groupby("variant")
    return pd.DataFrame(
        {
            "n": g["success"].size(),
            "success_rate": g["success"].mean(),
            "peak_contact_force_n": g["peak_contact_force_n"].mean(),
            "peak_contact_force_n_median": g["peak_contact_force_n"].median(),
        }
    )
