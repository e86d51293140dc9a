"""Stability check: many random-action and scripted episodes with randomization on.

    python benchmarks/stability.py [--random N] [--scripted N]

Counts episodes with NaN state or MuJoCo warnings; writes benchmarks/results/stability.json.
"""

from __future__ import annotations

import argparse

import numpy as np
from tqdm import tqdm

from kinocatch.control.interceptor import run_scripted_episode
from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.world.env import CatchEnv


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--random", type=int, default=1000)
    ap.add_argument("--scripted", type=int, default=500)
    args = ap.parse_args()
    params = load_params()
    env = CatchEnv(params, randomize=True)
    rng = np.random.default_rng(0)
    unstable_random = 0
    for s in tqdm(range(args.random), desc="random-action episodes"):
        env.reset(seed=100_000 + s)
        done = False
        while not done:
            _, _, te, tr, info = env.step(rng.uniform(-1, 1, 8))
            done = te or tr
        unstable_random += bool(info["metrics"]["unstable"])
    unstable_scripted = 0
    for s in tqdm(range(args.scripted), desc="scripted episodes"):
        info = run_scripted_episode(env, params.scripted, seed=200_000 + s)
        unstable_scripted += bool(info["metrics"]["unstable"])
    res = {
        "random_episodes": args.random,
        "random_unstable": unstable_random,
        "scripted_episodes": args.scripted,
        "scripted_unstable": unstable_scripted,
    }
    print(res)
    write_json(REPO_ROOT / "benchmarks" / "results" / "stability.json", res)


if __name__ == "__main__":
    main()
