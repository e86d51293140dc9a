"""Env overhead benchmark: env steps/s against raw ``mj_step`` on the same physics.

Used by the env_check stage (``metrics/env_check.json``) and by
``benchmarks/env_throughput.py`` (median of several runs plus a profile).
"""

from __future__ import annotations

import time

import mujoco
import numpy as np

from kinocatch.params import Params
from kinocatch.world.env import CatchEnv


def measure_env_throughput(params: Params, n_steps: int, seed: int = 0) -> dict[str, float]:
    """Env steps/s (random actions) vs raw ``mj_step`` rate / frame skip on the same physics.

    Episodes alternate between the two loops.  The env loop runs an episode with random actions
    (its reset included) and records the controls it wrote and the substeps it took in every
    control step; the raw loop then resets the episode again with its seed (same model draw and
    initial state, not timed) and replays exactly that physics, timing only the ``mj_step``
    calls.  So both loops simulate the same motions and contacts under the same machine load,
    and the ratio measures what the env adds on top of the physics (control, randomization,
    metrics, reward, observation).  Episodes run until ``n_steps`` control steps are done.
    """
    env = CatchEnv(params, randomize=True)
    rng = np.random.default_rng(seed)
    controls: list = []
    draw_substeps = env.ctrl_rand.n_substeps

    def recorded_substeps() -> int:  # called once per control step, after the controls are set
        k = draw_substeps()
        controls.append((env.data.ctrl.copy(), k))
        return k

    env.ctrl_rand.n_substeps = recorded_substeps
    env_wall = raw_wall = 0.0
    steps = n_raw = 0
    while steps < n_steps:
        s = int(rng.integers(1 << 30))
        controls.clear()
        t0 = time.perf_counter()
        env.reset(seed=s)
        done = False
        while not done and steps < n_steps:
            _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 8))
            steps += 1
            done = term or trunc
        env_wall += time.perf_counter() - t0

        env.reset(seed=s)
        m, d = env.model, env.data
        t0 = time.perf_counter()
        for ctrl, k in controls:
            d.ctrl[:] = ctrl
            for _ in range(k):
                mujoco.mj_step(m, d)
        raw_wall += time.perf_counter() - t0
        n_raw += sum(k for _, k in controls)
    env.ctrl_rand.n_substeps = draw_substeps
    env.close()
    env_rate = n_steps / env_wall
    raw_rate = n_raw / raw_wall / params.env.frame_skip
    return {
        "env_steps_per_s": env_rate,
        "raw_physics_steps_per_s_over_frame_skip": raw_rate,
        "env_vs_raw_throughput_ratio": env_rate / raw_rate,
        "n_steps": n_steps,
        "n_substeps": n_raw,
    }
