"""Command line: synthesize and run one catch, print its metrics, optionally write a video.

Examples::

    kinocatch --seed 3 --variant sphere_larger
    kinocatch --x0 2.4 0.1 1.1 -3.6 -0.1 1.9 --variant box_smaller --method ours_replan \\
        --video catch.gif
    python -m kinocatch --help

It uses the artifacts (``models/direct_policy``, ``models/residual_policy``, ``models/manifold``,
``data/dataset.npz``) of the chosen profile: the committed ones for ``paper``, those under
``runs/<profile>/`` for any other (run ``dvc repro`` with that profile first).  Every argument
is checked before anything is loaded or simulated: a bad one ends the command with one line on
stderr and exit code 2.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import sys
from pathlib import Path

import numpy as np

from kinocatch.io import VIDEO_SUFFIXES, write_video


def _plain(v):
    v = v.item() if isinstance(v, np.generic) else v
    return None if isinstance(v, float) and not np.isfinite(v) else v


class _Parser(argparse.ArgumentParser):
    """argparse, but an error is one line on stderr (no usage block) and exit code 2."""

    def error(self, message: str):  # noqa: D102 (argparse's own)
        self.exit(2, f"{self.prog}: error: {message}\n")


def method_names() -> list[str]:
    """Every method the command can run (the registry's, without loading anything)."""
    from kinocatch.params import METHODS

    return list(METHODS)


def profile_names() -> list[str]:
    """The parameter profiles: ``paper`` (params.yaml) and every ``profiles/<name>.yaml``."""
    from kinocatch.params import REPO_ROOT

    return ["paper", *sorted(p.stem for p in (REPO_ROOT / "profiles").glob("*.yaml"))]


def variant_names(params) -> list[str]:
    """Object variant names of ``params`` (``<shape>_<scale>``), as the env builds them."""
    return [
        f"{shape}_{scale}" for scale in params.objects.scales for shape in params.objects.shapes
    ]


def parse_args(argv: list[str] | None = None) -> tuple[argparse.Namespace, object]:
    """Parse and check every argument; returns them and the loaded params.

    Exits with code 2 and one line on stderr on any bad argument, before any model is loaded.
    """
    from kinocatch.params import ParamsError, load_params

    methods, profiles = method_names(), profile_names()
    try:  # the variants of the default profile, for --help
        known = ", ".join(variant_names(load_params(profile="paper")))
    except ParamsError:
        known = "see params.yaml objects"
    ap = _Parser(
        prog="kinocatch",
        description=__doc__.split("\n")[0],
        epilog=f"Variants (<shape>_<scale>): {known}.",
    )
    ap.add_argument(
        "--method",
        default="ours",
        choices=methods,
        metavar="METHOD",
        help="one of: " + ", ".join(methods) + " (default: ours)",
    )
    ap.add_argument("--seed", type=int, default=0, help="episode seed >= 0 (throw, mass, noise)")
    ap.add_argument(
        "--x0",
        type=float,
        nargs=6,
        metavar=("PX", "PY", "PZ", "VX", "VY", "VZ"),
        help="initial object state, 6 finite numbers (overrides the seed's throw)",
    )
    ap.add_argument("--variant", default=None, help="object variant, e.g. sphere_larger")
    ap.add_argument("--no-randomization", action="store_true")
    ap.add_argument(
        "--profile",
        default=None,
        metavar="PROFILE",
        help="parameter profile: "
        + ", ".join(profiles)
        + " (default: $KINOCATCH_PROFILE or paper)",
    )
    ap.add_argument("--video", default=None, help="write a .gif or .mp4 of the catch")
    ap.add_argument("--fps", type=int, default=25, help="video frame rate (> 0)")
    args = ap.parse_args(argv)
    if args.seed < 0:
        ap.error(f"--seed must be >= 0, got {args.seed}")
    if args.x0 is not None and not all(math.isfinite(v) for v in args.x0):
        ap.error(f"--x0 must be 6 finite numbers, got {' '.join(map(str, args.x0))}")
    if args.video is not None:
        video = Path(args.video)
        if video.suffix not in VIDEO_SUFFIXES:
            ap.error(f"--video must end in .gif or .mp4, got {args.video!r}")
        if not video.parent.resolve().is_dir():
            ap.error(f"--video: folder {str(video.parent)!r} does not exist")
        if video.suffix == ".mp4" and importlib.util.find_spec("imageio_ffmpeg") is None:
            ap.error("--video .mp4 needs the imageio-ffmpeg package (make setup installs it)")
    if args.fps <= 0:
        ap.error(f"--fps must be > 0, got {args.fps}")
    profile = args.profile or os.environ.get("KINOCATCH_PROFILE") or None
    if profile is not None and profile not in profiles:
        ap.error(f"unknown --profile {profile!r}; known: {', '.join(profiles)}")

    try:
        params = load_params(profile=profile)
    except ParamsError as err:
        ap.error(str(err))
    variants = variant_names(params)
    if args.variant is not None and args.variant not in variants:
        ap.error(f"unknown --variant {args.variant!r}; known: {', '.join(variants)}")
    from kinocatch.artifacts import check_inputs
    from kinocatch.params import artifact_root

    try:  # the artifacts the method reads, whole and of the right kind
        check_inputs("cli", params, artifact_root(params.profile), method_inputs(args.method))
    except (FileNotFoundError, ValueError) as err:
        ap.error(str(err))
    return args, params


def method_inputs(method: str) -> tuple[str, ...]:
    """The artifacts (:data:`kinocatch.artifacts.ARTIFACTS`) the command reads for ``method``."""
    if method == "baseline":
        return ("dataset", "policy")
    if method == "residual_rl":
        return ("dataset", "residual_policy")
    return ("dataset", "manifold_no_geo" if method == "ours_no_geo" else "manifold")


def main(argv: list[str] | None = None) -> int:
    args, params = parse_args(argv)
    os.environ.setdefault("MUJOCO_GL", "egl")

    from kinocatch.manifold import dataset as kd
    from kinocatch.methods.registry import build_methods
    from kinocatch.params import artifact_root
    from kinocatch.runtime.episodes import run_episodes

    root = artifact_root(params.profile)
    ds = kd.load(root / "data" / "dataset.npz")
    method = build_methods(params, root, ds, [args.method])[args.method]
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
