"""Command line: synthesize and run one catch, print its metrics, optionally write a video.

Examples::

    kinocatch --seed 3 --variant sphere_larger
    kinocatch --x0 2.4 0.1 1.1 -3.6 -0.1 1.9 --variant box_smaller --method ours_replan \\
        --video catch.gif

It uses the committed artifacts (``models/policy``, ``models/manifold``, ``data/dataset.npz``)
of the chosen profile; run ``dvc repro`` first on a fresh profile.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np


def write_video(path, frames: list[np.ndarray], fps: int = 25) -> Path:
    """Write frames as .gif or .mp4 (imageio) atomically."""
    import imageio.v3 as iio

    path = Path(path)
    if path.suffix not in (".gif", ".mp4"):
        raise ValueError(f"video must be .gif or .mp4, got {path.suffix!r}")
    tmp = path.with_name(f".{path.name}.tmp{path.suffix}")
    try:
        if path.suffix == ".gif":
            iio.imwrite(tmp, np.stack(frames), extension=".gif", duration=1000 / fps, loop=0)
        else:
            iio.imwrite(tmp, np.stack(frames), extension=".mp4", fps=fps)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="kinocatch", description=__doc__.split("\n")[0])
    ap.add_argument("--method", default="ours", help="ours, baseline, ours_replan, ... (SPEC 8)")
    ap.add_argument("--seed", type=int, default=0, help="episode seed (throw, mass, randomization)")
    ap.add_argument(
        "--x0",
        type=float,
        nargs=6,
        metavar=("PX", "PY", "PZ", "VX", "VY", "VZ"),
        help="initial object state (overrides the seed's throw)",
    )
    ap.add_argument("--variant", default=None, help="object variant, e.g. sphere_larger")
    ap.add_argument("--no-randomization", action="store_true")
    ap.add_argument("--profile", default=None, help="parameter profile (default: paper)")
    ap.add_argument("--video", default=None, help="write an .mp4 or .gif of the catch")
    ap.add_argument("--fps", type=int, default=25)
    args = ap.parse_args(argv)
    os.environ.setdefault("MUJOCO_GL", "egl")

    from kinocatch import dataset as kd
    from kinocatch.methods import build_methods
    from kinocatch.params import REPO_ROOT, load_params

    params = load_params(profile=args.profile)
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    method = build_methods(params, REPO_ROOT, ds, [args.method])[args.method]
    env = method.make_env(
        params, randomize=not args.no_randomization, render_mode="rgb_array" if args.video else None
    )
    options = {}
    if args.variant:
        options["variant"] = args.variant
    if args.x0 is not None:
        options["x0"] = np.asarray(args.x0)
    obs, info0 = env.reset(seed=args.seed, options=options)
    method.reset(env, obs, info0)
    frames, done, info = [], False, {}
    while not done:
        obs, _, term, trunc, info = method.step(env, obs)
        done = term or trunc
        if args.video:
            frames.append(env.render())
    metrics = dict(info["metrics"])
    metrics["success"] = bool(info["is_success"])
    metrics["method"] = args.method
    metrics["x0"] = [float(v) for v in info0["x0"]]
    plan = getattr(method, "plan_ms", None)
    metrics["plan_latency_ms"] = plan[-1] if plan else None
    print(json.dumps(metrics, indent=2, default=float))
    if args.video:
        step = max(1, round(1.0 / (env.unwrapped.dt * args.fps)))
        write_video(args.video, frames[::step], fps=args.fps)
        print(f"wrote {args.video}", file=sys.stderr)
    env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
