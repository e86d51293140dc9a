"""Running methods on seeded throws and measuring the simulator (shared by the stages)."""

from __future__ import annotations

import time

import mujoco
import numpy as np
import pandas as pd
from tqdm.auto import tqdm

from kinocatch.env import CatchEnv
from kinocatch.params import Params
from kinocatch.scripted import run_scripted_episode
from kinocatch.throws import sample_throws


def episode_seeds(n: int, seed: int) -> np.ndarray:
    """``n`` episode seeds derived from one seed (the same seed gives the same list)."""
    return np.random.default_rng(seed).integers(0, 2**31 - 1, size=n)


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


def measure_env_throughput(params: Params, n_steps: int, seed: int = 0) -> dict[str, float]:
    """Env steps/s (random actions) vs raw ``mj_step`` rate / frame skip on the same model.

    Both are measured in this process, one after the other, on the same compiled model; the
    raw loop replays the same kind of motion (arm moving, object flying, contacts) by stepping
    the env's data with the controls it last used.
    """
    env = CatchEnv(params, randomize=True)
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    steps = 0
    t0 = time.perf_counter()
    while steps < n_steps:
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 8))
        steps += 1
        if term or trunc:
            env.reset(seed=int(rng.integers(1 << 30)))
    env_wall = time.perf_counter() - t0

    m = env.model
    d = mujoco.MjData(m)
    env.reset(seed=seed)
    d.qpos[:] = env.data.qpos
    d.qvel[:] = env.data.qvel
    d.ctrl[:] = env.data.ctrl
    n_raw = n_steps * params.env.frame_skip
    t0 = time.perf_counter()
    for k in range(n_raw):
        mujoco.mj_step(m, d)
        if (k + 1) % (params.env.frame_skip * env.max_steps) == 0:
            d.qpos[:] = env.data.qpos
            d.qvel[:] = env.data.qvel
    raw_wall = time.perf_counter() - t0
    env.close()
    env_rate = n_steps / env_wall
    raw_rate = n_raw / raw_wall / params.env.frame_skip
    return {
        "env_steps_per_s": env_rate,
        "raw_physics_steps_per_s_over_frame_skip": raw_rate,
        "env_vs_raw_throughput_ratio": env_rate / raw_rate,
        "n_steps": n_steps,
    }
