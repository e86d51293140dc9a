"""Typed parameters: ``params.yaml`` (the ``paper`` profile) plus optional profile overrides.

Every number the experiments use lives in ``params.yaml``.  :func:`load_params` reads it,
deep-merges a profile file from ``profiles/<name>.yaml`` over it (``ci`` is the tiny smoke-test
profile) and validates the result against the pydantic schema (:mod:`kinocatch.params.world`,
:mod:`kinocatch.params.stages`).  An unknown key, a wrong type or an out-of-range value stops
with an error that names the dotted key.

The profile is chosen by the ``profile`` argument, else the ``KINOCATCH_PROFILE`` environment
variable, else ``paper`` (no overrides).  Every section class is importable from here.
"""

from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError, field_validator, model_validator

from kinocatch.params.methods import METHODS, MethodSpec, planning_methods
from kinocatch.params.stages import (
    ComputeParams,
    ControlParams,
    DatasetFilterParams,
    DatasetParams,
    EvaluateParams,
    ManifoldParams,
    OnlineOptParams,
    ReplayParams,
    SensitivityParams,
    TeacherGiveParams,
    TeachersParams,
    TrainParams,
)
from kinocatch.params.types import NonNegInt, _Strict
from kinocatch.params.world import (
    ArmParams,
    Box3,
    ContactParams,
    ControlRandomization,
    DynamicsRandomization,
    EnvCheckParams,
    EnvParams,
    HandParams,
    ObjectParams,
    ObservationRandomization,
    RandomizationParams,
    RewardParams,
    RewardWeights,
    ScriptedParams,
    ShapeParams,
    SuccessParams,
    ThrowParams,
)

REPO_ROOT = Path(__file__).resolve().parents[3]
PROFILE_ENV = "KINOCATCH_PROFILE"
RUNS_DIR = REPO_ROOT / "runs"  # git-ignored: the artifacts of every profile but paper


def artifact_root(profile: str) -> Path:
    """Where a profile's stages read and write their artifacts.

    The ``paper`` profile owns the committed results at the repository root; every other
    profile (``ci``, a user's own) gets ``runs/<profile>/`` with the same layout, so a small
    run never overwrites the paper's figures, models or metrics.
    """
    return REPO_ROOT if profile == "paper" else RUNS_DIR / profile


__all__ = [
    "METHODS",
    "MethodSpec",
    "planning_methods",
    "PROFILE_ENV",
    "POLICIES",
    "REPO_ROOT",
    "RUNS_DIR",
    "policy_params",
    "artifact_root",
    "ArmParams",
    "Box3",
    "ComputeParams",
    "ContactParams",
    "ControlParams",
    "ControlRandomization",
    "DatasetFilterParams",
    "DatasetParams",
    "DynamicsRandomization",
    "EnvCheckParams",
    "EnvParams",
    "EvaluateParams",
    "HandParams",
    "ManifoldParams",
    "ObjectParams",
    "ObservationRandomization",
    "OnlineOptParams",
    "Params",
    "ParamsError",
    "RandomizationParams",
    "ReplayParams",
    "RewardParams",
    "RewardWeights",
    "ScriptedParams",
    "SensitivityParams",
    "ShapeParams",
    "SuccessParams",
    "TeacherGiveParams",
    "TeachersParams",
    "ThrowParams",
    "TrainParams",
    "deep_merge",
    "load_params",
    "load_raw",
    "validate_params",
]


class Params(_Strict):
    profile: str
    seed: NonNegInt
    env: EnvParams
    objects: ObjectParams
    throws: ThrowParams
    randomization: RandomizationParams
    reward: RewardParams
    success: SuccessParams
    scripted: ScriptedParams
    env_check: EnvCheckParams
    train: TrainParams
    dataset: DatasetParams
    manifold: ManifoldParams
    control: ControlParams
    online_opt: OnlineOptParams
    evaluate: EvaluateParams
    replay: ReplayParams
    sensitivity: SensitivityParams
    teachers: TeachersParams
    compute: ComputeParams = ComputeParams()
    # the residual policy (residual_rl, this artifact's extra baseline): train_residual trains
    # it with the train section's settings and these keys changed (action_mode is residual)
    train_residual: dict[str, Any] = {}

    @field_validator("train_residual")
    @classmethod
    def _known_train_keys(cls, v: dict[str, Any]) -> dict[str, Any]:
        unknown = sorted(set(v) - set(TrainParams.model_fields))
        if unknown:
            raise ValueError(f"unknown train key(s) {unknown}")
        if v.get("action_mode", "residual") != "residual":
            raise ValueError("action_mode of the residual policy must be 'residual'")
        return v

    @model_validator(mode="after")
    def _residual_settings_valid(self):
        TrainParams.model_validate(self._residual_train())
        return self

    @model_validator(mode="after")
    def _validation_is_not_test(self):
        if self.train.val_seed == self.evaluate.test_seed:
            raise ValueError(
                "train.val_seed must differ from evaluate.test_seed (validation != test throws)"
            )
        return self

    @model_validator(mode="after")
    def _replay_is_evaluated(self):
        missing = [m for m in self.replay.methods if m not in self.evaluate.methods]
        if missing:
            raise ValueError(f"replay.methods: {missing} are not in evaluate.methods")
        return self

    def _residual_train(self) -> dict[str, Any]:
        return {**self.train.model_dump(), **self.train_residual, "action_mode": "residual"}


POLICIES = ("direct", "residual")


def policy_params(params: Params, policy: str) -> Params:
    """The params a policy trains and runs with: ``direct`` the train section as it is (the
    paper's policy, ``train.action_mode``), ``residual`` the train section with
    ``train_residual``'s keys over it."""
    if policy == "direct":
        return params
    if policy == "residual":
        train = TrainParams.model_validate(params._residual_train())
        return params.model_copy(update={"train": train})
    raise ValueError(f"unknown policy {policy!r}; expected one of {POLICIES}")


# --------------------------------------------------------------------------------------------
# loading
# --------------------------------------------------------------------------------------------
class ParamsError(ValueError):
    """params.yaml (or a profile / override) is malformed; the message names the key."""


def deep_merge(base: dict, override: dict, _path: str = "") -> dict:
    """Return ``base`` with ``override`` merged in; overriding an unknown key is an error."""
    out = copy.deepcopy(base)
    for key, val in override.items():
        path = f"{_path}{key}"
        if key not in out:
            raise ParamsError(f"override of unknown key '{path}'")
        if isinstance(val, dict) and isinstance(out[key], dict):
            out[key] = deep_merge(out[key], val, path + ".")
        else:
            out[key] = val
    return out


def _set_dotted(d: dict, dotted: str, value: Any) -> None:
    keys = dotted.split(".")
    cur = d
    for k in keys[:-1]:
        if not isinstance(cur, dict) or k not in cur:
            raise ParamsError(f"override of unknown key '{dotted}'")
        cur = cur[k]
    if keys[-1] not in cur:
        raise ParamsError(f"override of unknown key '{dotted}'")
    cur[keys[-1]] = value


def _format_validation_error(err: ValidationError) -> str:
    lines = []
    for e in err.errors():
        key = ".".join(str(p) for p in e["loc"])
        msg = e["msg"].removeprefix("Value error, ")
        if isinstance(e.get("input"), dict):  # a check across a section: its message names keys
            lines.append(f"{key}: {msg}" if key else msg)
        else:
            lines.append(f"{key or '<root>'}: {msg} (got {e.get('input')!r})")
    return "invalid parameters: " + "; ".join(lines)  # one line: the CLI and runner print it


def validate_params(raw: dict) -> Params:
    """Validate a raw dict (already merged) into :class:`Params`, or raise :class:`ParamsError`."""
    try:
        return Params.model_validate(raw)
    except ValidationError as err:
        raise ParamsError(_format_validation_error(err)) from None


def load_raw(
    path: str | Path | None = None,
    profile: str | None = None,
    overrides: dict[str, Any] | None = None,
) -> dict:
    """Read params.yaml, merge the profile and dotted ``overrides``; no validation."""
    path = Path(path) if path is not None else REPO_ROOT / "params.yaml"
    if not path.exists():
        raise ParamsError(f"parameter file not found: {path}")
    with open(path) as fh:
        raw = yaml.safe_load(fh)
    if not isinstance(raw, dict):
        raise ParamsError(f"{path}: top level must be a mapping")
    profile = profile or os.environ.get(PROFILE_ENV) or raw.get("profile", "paper")
    if profile != raw.get("profile", "paper"):
        prof_path = path.parent / "profiles" / f"{profile}.yaml"
        if not prof_path.exists():
            raise ParamsError(f"unknown profile '{profile}': {prof_path} does not exist")
        with open(prof_path) as fh:
            prof = yaml.safe_load(fh) or {}
        raw = deep_merge(raw, prof)
        raw["profile"] = profile
    for key, val in (overrides or {}).items():
        _set_dotted(raw, key, val)
    return raw


def load_params(
    path: str | Path | None = None,
    profile: str | None = None,
    overrides: dict[str, Any] | None = None,
) -> Params:
    """Load and validate parameters (see module docstring)."""
    return validate_params(load_raw(path, profile, overrides))
