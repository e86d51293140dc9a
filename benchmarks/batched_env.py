"""Benchmark: the training envs spread over both cores, against one process and raw physics.

    python benchmarks/batched_env.py [--steps N] [--env-steps K] [--repeats R]

In one run, on the training settings of the ``paper`` profile (``train.n_envs`` envs, residual
action interface, randomization on, random actions, so the throws are caught and contact-rich):

* **env stepping**: vec-env steps/s of ``train.vec_env`` (``block``: the envs in blocks, one per
  core; ``train.vec_local_envs`` of them stepped by the main process itself, the rest by
  worker processes) against the same block env with every block in a worker (``workers``) and
  the same envs in one process (``DummyVecEnv``), for ``--env-steps`` vec steps of identical
  seeded actions;
* **raw physics**: the states those envs visited (full physics state and controls of every
  world before every control step, recorded in a separate untimed pass) rolled forward one
  control period (``env.frame_skip`` substeps) by ``mujoco.rollout`` over all worlds at once,
  on as many threads as cores: the cost of the physics alone, with no Python per world;
* **PPO**: ``model.learn`` steps/s with the training settings, the three vec envs alternating
  ``--repeats`` times (medians), and the process-plus-workers CPU time over wall time;
* the split of one training step into physics, the rest of the env and SB3 (Python), the policy's
  forward pass and the PPO update, and the main process's own CPU time per env step when every
  block is in a worker (SB3's side, during which the workers wait) with the bound it sets on
  PPO even for an env that cost nothing but its physics;
* PPO on the block env with ``--more-envs`` x the envs (``n_steps`` divided by it, so each
  update sees as many samples): how far more worlds per vec step amortize SB3's side;
* the median cost of one training env's steps that re-plan the base, that end the episode
  (with the reset) and of the rest: why blocks stepped in lockstep wait for each other.

Prints a table, writes benchmarks/results/batched_env.json and a figure of the split
(benchmarks/results/batched_env.png / .pdf).
"""

from __future__ import annotations

import argparse
import copy
import os
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import mujoco
import numpy as np
import psutil
import torch
from mujoco import rollout
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import DummyVecEnv

from kinocatch.io import save_figure, write_json
from kinocatch.learn.envs import make_vec_env
from kinocatch.learn.training import build_model, normalized
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.fanout import local_cores, machine_info

SPEC = mujoco.mjtState.mjSTATE_FULLPHYSICS
TODAY_PPO = 913.0  # the reference: PPO env steps/s of the one-process path


WORKERS = "workers"  # the block env with every block in a worker process


def _with_vec(params, kind: str):
    """``params`` with vec env ``kind``: ``train.vec_env``, or :data:`WORKERS`."""
    if kind == WORKERS:
        update = {"vec_env": "block", "vec_local_envs": 0}
    else:
        update = {"vec_env": kind}
    return params.model_copy(update={"train": params.train.model_copy(update=update)})


def _actions(venv, n_steps: int) -> np.ndarray:
    rng = np.random.default_rng(0)
    shape = (n_steps, venv.num_envs, *venv.action_space.shape)
    return rng.uniform(-1.0, 1.0, shape).astype(np.float32)


def time_vec_env(params, kind: str, n_steps: int) -> float:
    """Env steps/s of the ``kind`` vec env over ``n_steps`` seeded random-action steps."""
    venv = make_vec_env(_with_vec(params, kind), seed=params.seed)
    acts = _actions(venv, n_steps)
    venv.reset()
    t0 = time.perf_counter()
    for a in acts:
        venv.step(a)
    wall = time.perf_counter() - t0
    venv.close()
    return n_steps * venv.num_envs / wall


def record_states(params, n_steps: int) -> list[tuple[list, np.ndarray, np.ndarray]]:
    """(models, states, controls) of every world before every control step (untimed pass)."""
    venv = make_vec_env(_with_vec(params, "dummy"), seed=params.seed)
    assert isinstance(venv, DummyVecEnv)
    acts = _actions(venv, n_steps)
    venv.reset()
    worlds = [e.unwrapped for e in venv.envs]
    nstate = mujoco.mj_stateSize(worlds[0].model, SPEC)
    out = []
    for a in acts:
        states = np.empty((len(worlds), nstate))
        ctrls = np.empty((len(worlds), 1, worlds[0].model.nu))
        models = []
        for i, w in enumerate(worlds):
            mujoco.mj_getState(w.model, w.data, states[i], SPEC)
            ctrls[i, 0] = w.data.ctrl
            # a copy: dynamics randomization changes the scene's model at the next reset
            models.append(copy.copy(w.model))
        out.append((models, states, ctrls))
        venv.step(a)
    venv.close()
    return out


def time_raw_physics(recorded, n_substeps: int, nthread: int) -> float:
    """World control steps/s of ``mujoco.rollout`` over the recorded worlds and states."""
    m0 = recorded[0][0][0]
    datas = [mujoco.MjData(m0) for _ in range(nthread)]
    n = 0
    with rollout.Rollout(nthread=nthread) as r:
        t0 = time.perf_counter()
        for models, states, ctrls in recorded:
            r.rollout(models, datas, states, ctrls, nstep=n_substeps)
            n += len(models)
        wall = time.perf_counter() - t0
    return n / wall


def cpu_seconds(proc: psutil.Process) -> float:
    """User and system CPU time of ``proc`` and its live child processes (the workers)."""
    total = 0.0
    for p in [proc, *proc.children(recursive=True)]:
        try:
            t = p.cpu_times()
            total += t.user + t.system
        except psutil.NoSuchProcess:
            pass
    return total


class _PhaseTimer(BaseCallback):
    """Wall time of the rollout phases and of the updates between them."""

    def __init__(self):
        super().__init__()
        self.rollout_s = self.update_s = 0.0
        self.n_updates = 0
        self._t: float | None = None
        self._end: float | None = None

    def _on_rollout_start(self) -> None:
        self._t = time.perf_counter()
        if self._end is not None:
            self.update_s += self._t - self._end
            self.n_updates += 1

    def _on_rollout_end(self) -> None:
        self._end = time.perf_counter()
        self.rollout_s += self._end - self._t

    def _on_step(self) -> bool:
        return True


def time_ppo(params, kind: str, n_steps: int) -> tuple[float, float, dict]:
    """PPO ``learn`` env steps/s, CPU time over wall time (this process and its workers) and
    the ms per env step of its rollout phases, of its updates (the last update, after the
    last rollout, is not timed: the mean of the others stands in for it) and of this process's
    own CPU time (``main``: with the block env, SB3's side of every step, while the workers
    wait for the next actions)."""
    p = _with_vec(params, kind)
    venv = normalized(p, make_vec_env(p, seed=params.seed))
    model = build_model(p, venv, params.seed)
    timer = _PhaseTimer()
    me = psutil.Process()
    c0, t0, m0 = cpu_seconds(me), time.perf_counter(), sum(me.cpu_times()[:2])
    model.learn(total_timesteps=n_steps, progress_bar=False, callback=timer)
    wall = time.perf_counter() - t0
    cpu = cpu_seconds(me) - c0
    main_cpu = sum(me.cpu_times()[:2]) - m0
    n = model.num_timesteps
    venv.close()
    n_rollouts = timer.n_updates + 1
    phases = {
        "rollout": 1e3 * timer.rollout_s / n,
        "update": 1e3 * timer.update_s / max(timer.n_updates, 1) * n_rollouts / n,
        "main": 1e3 * main_cpu / n,
    }
    return n / wall, cpu / wall, phases


def step_costs(params, n_steps: int) -> dict[str, float]:
    """Median ms of one training env's steps (random actions): steps that re-plan the base
    (its IK), steps that end the episode (the reset included) and the rest."""
    from kinocatch.learn.envs import make_env  # noqa: PLC0415

    env = make_env(params)
    rng = np.random.default_rng(1)
    env.reset(seed=params.seed)
    cost: dict[str, list[float]] = {"typical": [], "replan": [], "reset": []}
    for _ in range(n_steps):
        a = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        t0 = time.perf_counter()
        _, _, term, trunc, _ = env.step(a)
        replanned = env.replanned
        if term or trunc:
            env.reset()
        dt = 1e3 * (time.perf_counter() - t0)
        kind = "reset" if term or trunc else "replan" if replanned else "typical"
        cost[kind].append(dt)
    env.close()
    return {k: float(np.median(v)) for k, v in cost.items()}


def policy_forward_ms(params) -> float:
    venv = normalized(params, make_vec_env(_with_vec(params, "dummy"), seed=params.seed))
    model = build_model(params, venv, params.seed)
    obs = venv.reset()
    t0 = time.perf_counter()
    for _ in range(200):
        model.predict(obs, deterministic=False)
    ms = 1e3 * (time.perf_counter() - t0) / 200 / venv.num_envs
    venv.close()
    return ms


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=16384, help="PPO learn steps per run")
    ap.add_argument("--env-steps", type=int, default=400, help="vec-env steps per env run")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--more-envs", type=int, default=2, help="x envs of the last PPO runs")
    args = ap.parse_args()
    torch.set_num_threads(1)
    params = load_params(profile="paper")
    cfg = params.train
    kind = cfg.vec_env
    cores = local_cores()

    kinds = (kind, WORKERS, "dummy")
    env_sps: dict[str, list[float]] = {k: [] for k in kinds}
    ppo_sps: dict[str, list[float]] = {k: [] for k in kinds}
    cpu_wall: dict[str, list[float]] = {k: [] for k in kinds}
    phases: dict[str, list[dict]] = {k: [] for k in kinds}
    for rep in range(args.repeats):
        for k in kinds:
            env_sps[k].append(time_vec_env(params, k, args.env_steps))
            print(f"env stepping, run {rep + 1}, {k}: {env_sps[k][-1]:.0f} env steps/s", flush=True)
    recorded = record_states(params, args.env_steps)
    raw = [time_raw_physics(recorded, params.env.frame_skip, cores) for _ in range(args.repeats)]
    raw_1 = time_raw_physics(recorded, params.env.frame_skip, 1)
    print(f"raw rollout physics: {np.median(raw):.0f} world steps/s ({cores} threads)", flush=True)
    for rep in range(args.repeats):
        for k in kinds:
            sps, cw, ph = time_ppo(params, k, args.steps)
            ppo_sps[k].append(sps)
            cpu_wall[k].append(cw)
            phases[k].append(ph)
            print(f"PPO, run {rep + 1}, {k}: {sps:.0f} env steps/s, cpu/wall {cw:.2f}", flush=True)
    more = params.model_copy(
        update={
            "train": cfg.model_copy(
                update={
                    "n_envs": cfg.n_envs * args.more_envs,
                    "n_steps": cfg.n_steps // args.more_envs,
                    "vec_local_envs": cfg.vec_local_envs * args.more_envs,
                }
            )
        }
    )
    ppo_more = []
    for rep in range(args.repeats):
        ppo_more.append(time_ppo(more, kind, args.steps)[0])
        print(f"PPO, {more.train.n_envs} envs, run {rep + 1}: {ppo_more[-1]:.0f} env steps/s")
    med = {
        name: {k: float(np.median(v)) for k, v in d.items()}
        for name, d in (("env", env_sps), ("ppo", ppo_sps), ("cpu", cpu_wall))
    }
    t_pol = policy_forward_ms(params)
    costs = step_costs(params, 20 * args.env_steps)

    # one training step, split (ms per env step): the rollout phase holds the env steps, the
    # policy's forward pass and SB3's bookkeeping (VecNormalize, buffer); physics is the raw
    # rollout of the worlds' visited states on one thread per world and core
    def split_of(k: str) -> dict[str, float]:
        rollout_ms = float(np.median([ph["rollout"] for ph in phases[k]]))
        update_ms = float(np.median([ph["update"] for ph in phases[k]]))
        physics_ms = 1e3 / (float(np.median(raw)) if k != "dummy" else raw_1)
        return {
            "physics": physics_ms,
            "env_rest_and_sb3": max(rollout_ms - physics_ms - t_pol, 0.0),
            "policy_forward": t_pol,
            "ppo_update": update_ms,
        }

    split = split_of(kind)
    # What the block env leaves on the table: SB3's side of a step (policy, VecNormalize,
    # buffer, pipes, update) runs in the main process while the workers wait (measured with
    # every block in a worker, so the main process does nothing else). Even an env that cost
    # nothing but its physics (spread over the cores) would then train at most at this speed
    # with these settings:
    main_ms = float(np.median([ph["main"] for ph in phases[WORKERS]]))
    bound = 1e3 / (main_ms + split["physics"])
    result = {
        "vec_env": kind,
        "n_envs": cfg.n_envs,
        "vec_local_envs": cfg.vec_local_envs,
        "n_workers": min(cores - (cfg.vec_local_envs > 0), cfg.n_envs - cfg.vec_local_envs),
        "ppo_env_steps_per_s": med["ppo"][kind],
        "ppo_env_steps_per_s_workers_only": med["ppo"][WORKERS],
        "ppo_env_steps_per_s_single": med["ppo"]["dummy"],
        "ppo_speedup": med["ppo"][kind] / med["ppo"]["dummy"],
        "cpu_over_wall": med["cpu"][kind],
        "cpu_over_wall_workers_only": med["cpu"][WORKERS],
        "cpu_over_wall_single": med["cpu"]["dummy"],
        "env_steps_per_s": med["env"][kind],
        "env_steps_per_s_workers_only": med["env"][WORKERS],
        "env_steps_per_s_single": med["env"]["dummy"],
        "raw_physics_steps_per_s": float(np.median(raw)),
        "raw_physics_steps_per_s_1_thread": raw_1,
        "env_over_raw": med["env"][kind] / float(np.median(raw)),
        "env_over_raw_single": med["env"]["dummy"] / float(np.median(raw)),
        "ms_per_env_step": split,
        "ms_per_env_step_workers_only": split_of(WORKERS),
        "ms_per_env_step_single": split_of("dummy"),
        "main_process_ms_per_env_step": main_ms,
        "step_cost_ms": costs,
        "ppo_env_steps_per_s_more_envs": float(np.median(ppo_more)),
        "n_envs_more": more.train.n_envs,
        "ppo_bound_physics_only_env_steps_per_s": bound,
        "targets": {
            "ppo_env_steps_per_s": 3 * TODAY_PPO,
            "train_env_steps_per_s": 2000,
            "env_over_raw": 0.70,
            "cpu_over_wall": 1.6,
        },
        "runs": {
            "env": env_sps,
            "ppo": ppo_sps,
            "ppo_more_envs": ppo_more,
            "cpu_over_wall": cpu_wall,
            "raw": raw,
        },
        "settings": {
            "ppo_steps": args.steps,
            "env_steps": args.env_steps,
            "repeats": args.repeats,
            "more_envs": args.more_envs,
        },
        "machine": machine_info(),
    }
    for key in (
        "ppo_env_steps_per_s",
        "ppo_env_steps_per_s_workers_only",
        "ppo_env_steps_per_s_single",
        "cpu_over_wall",
        "cpu_over_wall_workers_only",
        "env_steps_per_s",
        "env_steps_per_s_single",
        "raw_physics_steps_per_s",
        "env_over_raw",
        "main_process_ms_per_env_step",
        "ppo_bound_physics_only_env_steps_per_s",
        "ppo_env_steps_per_s_more_envs",
    ):
        print(f"{key:>28}: {result[key]:.2f}")
    for key, v in split.items():
        print(f"{'ms/step ' + key:>28}: {v:.3f}")
    for key, v in costs.items():
        print(f"{'ms, one ' + key + ' step':>28}: {v:.3f}")
    out = REPO_ROOT / "benchmarks" / "results"
    write_json(out / "batched_env.json", result)

    fig, ax = plt.subplots(figsize=(6.0, 2.4))
    left = 0.0
    for (name, v), c in zip(split.items(), ("C0", "C1", "C2", "C3"), strict=True):
        ax.barh([0], [v], left=left, color=c, label=name.replace("_", " "))
        left += v
    ax.set_yticks([])
    ax.set_xlabel("ms per env step (PPO training, block vec env)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.35), ncol=2, frameon=False)
    fig.tight_layout()
    save_figure(fig, out / "batched_env")
    plt.close(fig)


if __name__ == "__main__":
    os.environ.setdefault("MUJOCO_GL", "egl")
    main()
