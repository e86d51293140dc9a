"""Benchmark: PPO training throughput (goal: >= 1500 env steps/s on 2 cores).

    python benchmarks/ppo_throughput.py [--steps N] [--profile paper]
        [--modes joint cartesian residual]

For each action mode, in one run (modes alternating, ``--rounds`` times, medians kept): runs
``model.learn`` for ``--steps`` env steps with the training stage's settings (same vec env,
VecNormalize, PPO hyper-parameters; the residual mode with ``train_residual``'s keys) from a
fresh model, and splits one control step of the training env into its parts, each timed alone
in this process:

* the training env's control step (``train.action_mode`` wrapper, zero actions), split into the
  base env's step (timed inside the wrapper) and the action interface's own work (for
  ``residual`` the scripted base with its launch-state fits and IK re-plans),
* the policy's forward pass per env step (batch = ``n_envs``), and
* the PPO update, as the remainder of ``learn``'s wall time.

``--configs`` also times ``learn`` alone in the pipeline's mode for each vec-env configuration
given (``dummy``, ``subproc``, ``block+<local envs>``, each optionally ``@<torch threads>``,
e.g. ``block+4@2``), the same rounds alternating: every kind trains the same envs on the same
seeds, so the choice changes the speed only (``configurations``).

Prints a table and writes benchmarks/results/ppo_throughput.json: ``modes.<mode>`` per mode,
``direct_over_residual`` (the direct policy's learn speed over the residual's, same run), and
at the top level the pipeline's own mode (``train.action_mode``).
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import time
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.logger import Logger

from kinocatch.io import write_json
from kinocatch.learn.envs import make_env, make_vec_env
from kinocatch.learn.training import build_model, normalized
from kinocatch.params import REPO_ROOT, load_params, policy_params
from kinocatch.runtime.fanout import machine_info


def _time_env(env, n_steps: int, action_fn) -> float:
    """Seconds per control step over ``n_steps`` (resets included)."""
    env.reset(seed=0)
    k = 0
    t0 = time.perf_counter()
    for _ in range(n_steps):
        _, _, term, trunc, _ = env.step(action_fn())
        if term or trunc:
            k += 1
            env.reset(seed=k)
    return (time.perf_counter() - t0) / n_steps


def measure(params, steps: int, env_steps: int, top: int) -> dict:
    """One mode's learn speed and the split of its env step (see the module docstring)."""
    cfg = params.train
    wrapped = make_env(params)
    base = wrapped.unwrapped
    inner = {"s": 0.0}
    step, step_command = base.step, base.step_command

    def timed(fn):
        def call(*a, **k):
            t0 = time.perf_counter()
            out = fn(*a, **k)
            inner["s"] += time.perf_counter() - t0
            return out

        return call

    base.step, base.step_command = timed(step), timed(step_command)
    zero = lambda: np.zeros(wrapped.action_space.shape, dtype=np.float32)  # noqa: E731
    t_wrapped = _time_env(wrapped, env_steps, zero)
    t_base = inner["s"] / env_steps
    base.step, base.step_command = step, step_command

    # where the training env step spends its time (profiled separately: cProfile inflates)
    n_prof = min(env_steps, 1500)
    prof = cProfile.Profile()
    prof.enable()
    _time_env(wrapped, n_prof, zero)
    prof.disable()
    stats = pstats.Stats(prof)
    rows = sorted(
        (
            (ct, nc, f"{Path(f).name}:{line}({fn})")
            for (f, line, fn), (_, nc, _, ct, _) in stats.stats.items()
        ),
        reverse=True,
    )

    # as in training.train (validation and checkpoints are not timed)
    venv = normalized(params, make_vec_env(params, seed=params.seed))
    model = build_model(params, venv, params.seed)
    model.set_logger(Logger(folder=None, output_formats=[]))  # as training.train: no log folder
    obs = venv.reset()
    t0 = time.perf_counter()
    for _ in range(200):
        model.predict(obs, deterministic=False)
    t_policy = (time.perf_counter() - t0) / 200 / cfg.n_envs

    t0 = time.perf_counter()
    model.learn(total_timesteps=steps, progress_bar=False)
    learn_wall = time.perf_counter() - t0
    n = model.num_timesteps
    venv.close()
    per_step = learn_wall / n
    t_update = max(per_step - t_wrapped - t_policy, 0.0)  # rollout buffer, VecNormalize, update
    return {
        "action_mode": cfg.action_mode,
        "n_envs": cfg.n_envs,
        "vec_env": cfg.vec_env,
        "learn_steps": n,
        "learn_env_steps_per_s": n / learn_wall,
        "ms_per_env_step": {
            "learn_total": 1e3 * per_step,
            "training_env_step": 1e3 * t_wrapped,
            "of_which_base_env_step": 1e3 * t_base,
            "of_which_action_interface": 1e3 * (t_wrapped - t_base),
            "policy_forward": 1e3 * t_policy,
            "ppo_update_and_rest": 1e3 * t_update,
        },
        "training_env_step_top_cumulative_ms": [
            {"function": name, "ms": 1e3 * ct / n_prof, "calls_per_step": nc / n_prof}
            for ct, nc, name in rows[:top]
        ],
    }


def _learn_speed(params, steps: int) -> float:
    """Env steps/s of ``model.learn`` from a fresh model, as in training.train."""
    venv = normalized(params, make_vec_env(params, seed=params.seed))
    model = build_model(params, venv, params.seed)
    model.set_logger(Logger(folder=None, output_formats=[]))
    t0 = time.perf_counter()
    model.learn(total_timesteps=steps, progress_bar=False)
    wall = time.perf_counter() - t0
    venv.close()
    return model.num_timesteps / wall


def _configured(params, config: str):
    """``params`` with the vec env of ``config`` (``kind[+local][@threads]``) and its threads."""
    spec, _, threads = config.partition("@")
    kind, _, local = spec.partition("+")
    if kind not in ("dummy", "subproc", "block"):
        raise ValueError(f"unknown vec-env kind in configuration '{config}'")
    update = {"vec_env": kind}
    if local:
        update["vec_local_envs"] = int(local)
    return params.model_copy(update={"train": params.train.model_copy(update=update)}), int(
        threads or 1
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=16384)
    ap.add_argument("--env-steps", type=int, default=3000)
    ap.add_argument("--profile", default=None)
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("--modes", nargs="+", default=["joint", "cartesian", "residual"])
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--configs", nargs="*", default=[])
    args = ap.parse_args()
    params = load_params(profile=args.profile)
    torch.set_num_threads(1)
    runs: dict[str, list[dict]] = {m: [] for m in args.modes}
    for _ in range(args.rounds):  # alternating, so every mode sees the same machine load
        for mode in args.modes:
            if mode == "residual":
                p = policy_params(params, "residual")
            else:
                p = policy_params(params, "direct")
                p = p.model_copy(update={"train": p.train.model_copy(update={"action_mode": mode})})
            runs[mode].append(measure(p, args.steps, args.env_steps, args.top))
    direct = policy_params(params, "direct")
    tried: dict[str, list[float]] = {c: [] for c in args.configs}
    for _ in range(args.rounds if args.configs else 0):
        for c in args.configs:
            p, threads = _configured(direct, c)
            torch.set_num_threads(threads)
            tried[c].append(_learn_speed(p, args.steps))
    torch.set_num_threads(1)
    configurations = {
        c: {"learn_env_steps_per_s": float(np.median(v)), "runs": v} for c, v in tried.items()
    }
    for c, r in configurations.items():
        print(f"{c:14s} PPO learn {r['learn_env_steps_per_s']:.0f} env steps/s")
    modes = {}
    for mode, rs in runs.items():
        speeds = [r["learn_env_steps_per_s"] for r in rs]
        keep = rs[int(np.argsort(speeds)[len(speeds) // 2])]  # the median run
        modes[mode] = {**keep, "learn_env_steps_per_s_runs": speeds}
    own = params.train.action_mode
    out = {
        "machine": machine_info(),
        "goal_env_steps_per_s": 1500,
        "rounds": args.rounds,
        "modes": modes,
        **(modes.get(own) or {}),
    }
    if configurations:
        out["configurations"] = configurations
    if "residual" in modes and own in modes and own != "residual":
        out["direct_over_residual"] = (
            modes[own]["learn_env_steps_per_s"] / modes["residual"]["learn_env_steps_per_s"]
        )
    for mode, r in modes.items():
        print(f"{mode}: PPO learn {r['learn_env_steps_per_s']:.0f} env steps/s (goal >= 1500)")
        for k, v in r["ms_per_env_step"].items():
            print(f"  {k:22s} {v:7.3f} ms / env step")
    if "direct_over_residual" in out:
        print(f"direct / residual: {out['direct_over_residual']:.2f} (goal >= 1.5)")
    write_json(REPO_ROOT / "benchmarks" / "results" / "ppo_throughput.json", out)


if __name__ == "__main__":
    main()
