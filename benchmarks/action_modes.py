"""Short-budget comparison of the three action interfaces (docs/design.md).

Trains PPO with each action mode for the same number of env steps (paper-profile settings
otherwise, randomization on) and evaluates the best-by-validation policy on the validation
throws.  Usage: ``python benchmarks/action_modes.py [steps]``; writes
``benchmarks/results/action_modes.json``.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from kinocatch.io import write_json
from kinocatch.learn.training import train
from kinocatch.params import REPO_ROOT, load_params


def main(steps: int = 100_000) -> dict:
    out = {}
    for mode in ("joint", "cartesian", "residual"):
        p = load_params(
            profile="paper",
            overrides={
                "train.action_mode": mode,
                "train.eval_every": steps // 4,
                "train.checkpoint_every": steps,
            },
        )
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            hist, summary = train(
                p, Path(tmp) / "ckpt", Path(tmp) / "policy", steps, progress=False
            )
            wall = time.perf_counter() - t0
        out[mode] = {
            "steps": steps,
            "wall_s": wall,
            "env_steps_per_s": summary["env_steps_per_s"],
            "val_success_curve": [(v["step"], v["val_success_rate"]) for v in hist.val],
            "best_val_success_rate": summary["best_val_success_rate"],
            "n_val_throws": p.train.n_val_throws,
        }
        print(
            f"{mode:10s} best val success {summary['best_val_success_rate']:.3f}  "
            f"{summary['env_steps_per_s']:.0f} steps/s  ({wall:.0f} s)",
            flush=True,
        )
    write_json(REPO_ROOT / "benchmarks" / "results" / "action_modes.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100_000)
