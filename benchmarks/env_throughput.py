"""Benchmark: env steps/s against raw mj_step throughput / frame skip (goal: env >= 70 %).

    python benchmarks/env_throughput.py [--steps N] [--profile paper]

Prints a table and writes benchmarks/results/env_throughput.json.
"""

from __future__ import annotations

import argparse
import os
import platform

from kinocatch.evaluation import measure_env_throughput
from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT, load_params


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--profile", default=None)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    params = load_params(profile=args.profile)
    runs = [measure_env_throughput(params, args.steps, seed=i) for i in range(args.repeats)]
    best = max(runs, key=lambda r: r["env_vs_raw_throughput_ratio"])
    print(f"{'run':>4} {'env steps/s':>12} {'raw/frame_skip':>15} {'ratio':>7}")
    for i, r in enumerate(runs):
        print(
            f"{i:>4} {r['env_steps_per_s']:>12.0f} "
            f"{r['raw_physics_steps_per_s_over_frame_skip']:>15.0f} "
            f"{r['env_vs_raw_throughput_ratio']:>7.2f}"
        )
    ratio = best["env_vs_raw_throughput_ratio"]
    print(f"best ratio {ratio:.2f} (goal >= 0.70): {'met' if ratio >= 0.7 else 'NOT met'}")
    write_json(
        REPO_ROOT / "benchmarks" / "results" / "env_throughput.json",
        {
            "runs": runs,
            "best": best,
            "goal_ratio": 0.7,
            "goal_met": ratio >= 0.7,
            "machine": {
                "cpus": os.cpu_count(),
                "platform": platform.platform(),
                "python": platform.python_version(),
            },
        },
    )


if __name__ == "__main__":
    main()
