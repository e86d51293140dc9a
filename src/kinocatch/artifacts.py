"""The artifacts one stage hands to the next, and a cheap check that they are whole.

Each artifact is a file or folder under a profile's artifact root
(:func:`kinocatch.params.artifact_root`), made by one stage.  :func:`check_inputs` checks what a
stage (or the command line) is about to read before any work starts: that the files exist, are
not truncated (zip archives pass their CRC check, JSON parses) and match the params (a policy
of the configured action mode).  The message names the file and the stage that makes it.  The
loaders (:func:`kinocatch.learn.policy.load_policy`, :func:`kinocatch.manifold.dataset.load`,
:meth:`kinocatch.manifold.model.ManifoldModel.load`) check more, later.
"""

from __future__ import annotations

import json
import zipfile
from dataclasses import dataclass
from pathlib import Path

from kinocatch.params import Params


@dataclass(frozen=True)
class Artifact:
    """A stage's product: ``path`` under the artifact root, made by ``stage``."""

    name: str
    path: str
    stage: str
    zips: tuple[str, ...]  # zip archives inside (or the path itself, "")
    jsons: tuple[str, ...] = ()
    pickles: tuple[str, ...] = ()


ARTIFACTS = {
    a.name: a
    for a in (
        Artifact(
            "policy",
            "models/direct_policy",
            "train_rl",
            ("policy.zip",),
            ("config.json",),
            ("vecnormalize.pkl",),
        ),
        Artifact(
            "residual_policy",
            "models/residual_policy",
            "train_residual",
            ("policy.zip",),
            ("config.json",),
            ("vecnormalize.pkl",),
        ),
        Artifact("dataset", "data/dataset.npz", "build_dataset", ("",)),
        Artifact(
            "manifold", "models/manifold/ours", "fit_manifold", ("model.pt",), ("config.json",)
        ),
        Artifact(
            "manifold_no_geo",
            "models/manifold/no_geo",
            "fit_manifold",
            ("model.pt",),
            ("config.json",),
        ),
    )
}

STAGE_INPUTS = {
    "build_dataset": ("teacher",),  # the policy of dataset.teacher
    "fit_manifold": ("dataset",),
    "evaluate": ("policy", "residual_policy", "dataset", "manifold", "manifold_no_geo"),
    "sensitivity": ("policy", "residual_policy", "dataset", "manifold", "manifold_no_geo"),
}

POLICY_MODES = {"policy": None, "residual_policy": "residual"}  # None: params.train.action_mode
# the policy artifact of each dataset.teacher (dvc.yaml's build_dataset reads
# models/${dataset.teacher}_policy, the path of that artifact)
TEACHER_ARTIFACTS = {"direct": "policy", "residual": "residual_policy"}


def _bad(a: Artifact, file: Path, why: str) -> ValueError:
    return ValueError(f"{file} ({a.name}) is {why}; rerun the {a.stage} stage")


def check_artifact(name: str, params: Params, root: Path) -> Path:
    """Raise FileNotFoundError / ValueError (one line) unless artifact ``name`` is whole."""
    a = ARTIFACTS[name]
    base = Path(root) / a.path
    for rel in a.zips + a.jsons + a.pickles:
        f = base / rel if rel else base
        if not f.is_file():
            raise FileNotFoundError(f"{f} ({a.name}) not found; run the {a.stage} stage")
        if f.stat().st_size == 0:
            raise _bad(a, f, "empty")
    for rel in a.zips:
        f = base / rel if rel else base
        try:
            with zipfile.ZipFile(f) as z:
                broken = z.testzip()
        except (zipfile.BadZipFile, OSError) as err:
            raise _bad(a, f, f"not a readable archive ({err})") from None
        if broken is not None:
            raise _bad(a, f, f"corrupted ({broken} fails its CRC check)")
    for rel in a.pickles:
        if (base / rel).read_bytes()[:1] != b"\x80":
            raise _bad(a, base / rel, "not a pickle")
    for rel in a.jsons:
        try:
            cfg = json.loads((base / rel).read_text())
        except (json.JSONDecodeError, UnicodeDecodeError) as err:
            raise _bad(a, base / rel, f"not valid JSON ({err})") from None
        if name in POLICY_MODES:
            want = POLICY_MODES[name] or params.train.action_mode
            if cfg.get("action_mode") != want:
                raise ValueError(
                    f"{base} ({a.name}) holds a policy of action mode {cfg.get('action_mode')!r}, "
                    f"the params ask for {want!r}; rerun the {a.stage} stage"
                )
    return base


def check_inputs(
    stage: str, params: Params, root: Path, names: tuple[str, ...] | None = None
) -> None:
    """Check every artifact ``stage`` reads (or the given ``names``) under ``root``."""
    for name in names if names is not None else STAGE_INPUTS.get(stage, ()):
        if name == "teacher":
            name = TEACHER_ARTIFACTS[params.dataset.teacher]
        check_artifact(name, params, root)
