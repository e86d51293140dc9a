"""Benchmark: env steps/s against raw mj_step throughput / frame skip (goal: env >= 70 %).

    python benchmarks/env_throughput.py [--steps N] [--profile paper] [--top K]

The raw loop replays the env's own episodes (same model draws, controls and substeps), episode
by episode in turn with the env loop (:func:`kinocatch.world.throughput.measure_env_throughput`).
Prints a table and writes benchmarks/results/env_throughput.json.  ``--top K`` (default 12)
also profiles one run with cProfile and records the K functions with the most own time per env
step (the profiler inflates small calls, so read it as a ranking, not as absolute times) and
the number of Python-level calls per step: where the time above raw physics goes.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
from pathlib import Path

import numpy as np

from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.fanout import machine_info
from kinocatch.world.env import CatchEnv
from kinocatch.world.throughput import measure_env_throughput


def step_profile(params, n_steps: int, top: int) -> dict:
    """cProfile of the env loop alone (random actions, as measured above): Python-level calls
    per env step and the ``top`` functions by own time per step."""
    env = CatchEnv(params, randomize=True)
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    prof = cProfile.Profile()
    prof.enable()
    for _ in range(n_steps):
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 8))
        if term or trunc:
            env.reset(seed=int(rng.integers(1 << 30)))
    prof.disable()
    env.close()
    rows = [
        (tt, nc, f"{Path(file).name}:{line}({func})")
        for (file, line, func), (_, nc, tt, _, _) in pstats.Stats(prof).stats.items()
    ]
    rows.sort(reverse=True)
    return {
        "env_steps": n_steps,
        "python_calls_per_env_step": sum(r[1] for r in rows) / n_steps,
        "top_own_time_us_per_env_step": [
            {"function": name, "us": 1e6 * tt / n_steps, "calls_per_step": nc / n_steps}
            for tt, nc, name in rows[:top]
        ],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--profile", default=None)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--top", type=int, default=12)
    args = ap.parse_args()
    params = load_params(profile=args.profile)
    runs = [measure_env_throughput(params, args.steps, seed=i) for i in range(args.repeats)]
    best = max(runs, key=lambda r: r["env_vs_raw_throughput_ratio"])
    # each run times the env loop, then the raw loop: machine noise in either moves one run's
    # ratio, so the median over runs is the number to compare with the goal
    median = float(np.median([r["env_vs_raw_throughput_ratio"] for r in runs]))
    print(f"{'run':>4} {'env steps/s':>12} {'raw/frame_skip':>15} {'ratio':>7}")
    for i, r in enumerate(runs):
        print(
            f"{i:>4} {r['env_steps_per_s']:>12.0f} "
            f"{r['raw_physics_steps_per_s_over_frame_skip']:>15.0f} "
            f"{r['env_vs_raw_throughput_ratio']:>7.2f}"
        )
    ratio = median
    print(
        f"median ratio {ratio:.2f} (best {best['env_vs_raw_throughput_ratio']:.2f}; goal >= 0.70): "
        f"{'met' if ratio >= 0.7 else 'NOT met'}"
    )
    prof = step_profile(params, min(args.steps, 3000), args.top) if args.top > 0 else None
    if prof:
        print(
            f"Python calls per env step: {prof['python_calls_per_env_step']:.0f}; "
            "most own time per step (profiled, inflated):"
        )
        for r in prof["top_own_time_us_per_env_step"]:
            print(f"  {r['us']:7.1f} us  {r['calls_per_step']:5.1f} calls  {r['function']}")
    write_json(
        REPO_ROOT / "benchmarks" / "results" / "env_throughput.json",
        {
            "runs": runs,
            "best": best,
            "median_ratio": median,
            "goal_ratio": 0.7,
            "goal_met": ratio >= 0.7,
            "step_profile": prof,
            "machine": machine_info(),
        },
    )


if __name__ == "__main__":
    main()
