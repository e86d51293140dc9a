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


def _plain(v):
    v = v.item() if isinstance(v, np.generic) else v
    return None if isinstance(v, float) and not np.isfinite(v) else v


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
    from kinocatch.evaluation import run_episodes
    from kinocatch.methods import build_methods
    from kinocatch.params import REPO_ROOT, load_params

    params = load_params(profile=args.profile)
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    method = build_methods(params, REPO_ROOT, ds, [args.method])[args.method]
    env = method.make_env(
        params, randomize=not args.no_randomization, render_mode="rgb_array" if args.video else None
    )
    frames: list[np.ndarray] = []
    df = run_episodes(
        params,
        method,
        [args.seed],
        x0s=None if args.x0 is None else np.asarray([args.x0]),
        variants=None if args.variant is None else [args.variant],
        env=env,
        progress=False,
        on_step=(lambda _k, e: frames.append(e.render())) if args.video else None,
    )
    row = df.iloc[0].to_dict()
    x0 = [float(row.pop(f"x0_{i}")) for i in range(6)]
    metrics = {k: _plain(v) for k, v in row.items()}  # NaN (e.g. nothing planned) -> null
    metrics["x0"] = x0
    print(json.dumps(metrics, indent=2, default=float))
    if args.video:
        step = max(1, round(1.0 / (env.unwrapped.dt * args.fps)))
        write_video(args.video, frames[::step], fps=args.fps)
        print(f"wrote {args.video}", file=sys.stderr)
    env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
