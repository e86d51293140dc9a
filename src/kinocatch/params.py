"""Typed parameters: ``params.yaml`` (the ``paper`` profile) plus optional profile overrides.

Every number the experiments use lives in ``params.yaml``.  :func:`load_params` reads it,
deep-merges a profile file from ``profiles/<name>.yaml`` over it (``ci`` is the tiny smoke-test
profile) and validates the result against the pydantic schema below.  An unknown key, a wrong
type or an out-of-range value stops with an error that names the dotted key.

The profile is chosen by the ``profile`` argument, else the ``KINOCATCH_PROFILE`` environment
variable, else ``paper`` (no overrides).
"""

from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

REPO_ROOT = Path(__file__).resolve().parents[2]
PROFILE_ENV = "KINOCATCH_PROFILE"

PosFloat = Annotated[float, Field(gt=0)]
NonNegFloat = Annotated[float, Field(ge=0)]
Prob = Annotated[float, Field(ge=0, le=1)]
PosInt = Annotated[int, Field(gt=0)]
NonNegInt = Annotated[int, Field(ge=0)]
Range = tuple[float, float]
IntRange = tuple[NonNegInt, NonNegInt]
Vec7 = tuple[float, float, float, float, float, float, float]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _check_range(name: str, r: tuple[float, float]) -> None:
    if r[0] > r[1]:
        raise ValueError(f"{name}: lower bound {r[0]} is above upper bound {r[1]}")


# --------------------------------------------------------------------------------------------
# env
# --------------------------------------------------------------------------------------------
class ArmParams(_Strict):
    home_q: Vec7
    kp: Vec7
    kv: Vec7
    torque_limit_nm: Vec7
    vel_limit_rad_s: PosFloat
    acc_limit_rad_s2: PosFloat


class HandParams(_Strict):
    kp: PosFloat
    force_limit_nm: PosFloat
    damping: PosFloat
    armature: PosFloat
    open_synergy: NonNegFloat
    closed_synergy: PosFloat


class ContactParams(_Strict):
    hand_solref: tuple[PosFloat, PosFloat]
    hand_solimp: tuple[Prob, Prob, PosFloat]
    object_solref: tuple[PosFloat, PosFloat]
    object_solimp: tuple[Prob, Prob, PosFloat]
    object_condim: Literal[3, 4, 6]
    object_friction: tuple[NonNegFloat, NonNegFloat, NonNegFloat]
    hand_friction: tuple[NonNegFloat, NonNegFloat, NonNegFloat]


class EnvParams(_Strict):
    timestep_s: PosFloat
    frame_skip: PosInt
    max_episode_s: PosFloat
    integrator: Literal["Euler", "implicit", "implicitfast", "RK4"]
    cone: Literal["pyramidal", "elliptic"]
    impratio: PosFloat
    gravity: tuple[float, float, float]
    soft_zone_m: PosFloat
    drag_buffer_s: PosFloat
    far_terminate_m: PosFloat
    arm: ArmParams
    hand: HandParams
    contact: ContactParams


# --------------------------------------------------------------------------------------------
# objects, throws
# --------------------------------------------------------------------------------------------
class ShapeParams(_Strict):
    type: Literal["box", "sphere", "ellipsoid", "cylinder", "capsule"]
    size_mm: list[PosFloat] = Field(min_length=1, max_length=3)


class ObjectParams(_Strict):
    mass_range_kg: tuple[PosFloat, PosFloat]
    scales: dict[str, PosFloat]
    shapes: dict[str, ShapeParams]
    colors: dict[str, tuple[Prob, Prob, Prob, Prob]]

    @model_validator(mode="after")
    def _validate(self) -> ObjectParams:
        _check_range("objects.mass_range_kg", self.mass_range_kg)
        missing = set(self.scales) - set(self.colors)
        if missing:
            raise ValueError(f"objects.colors: no color for scale(s) {sorted(missing)}")
        n = {"box": 1, "sphere": 1, "ellipsoid": 3, "cylinder": 2, "capsule": 2}
        for name, s in self.shapes.items():
            if len(s.size_mm) != n[s.type]:
                raise ValueError(
                    f"objects.shapes.{name}.size_mm: a {s.type} needs {n[s.type]} number(s), "
                    f"got {len(s.size_mm)}"
                )
        return self


class Box3(_Strict):
    x: Range
    y: Range
    z: Range

    @model_validator(mode="after")
    def _validate(self) -> Box3:
        for k in ("x", "y", "z"):
            _check_range(k, getattr(self, k))
        return self


class ThrowParams(_Strict):
    launch: Box3
    target: Box3
    flight_time_s: tuple[PosFloat, PosFloat]
    spin_rad_s: NonNegFloat

    @model_validator(mode="after")
    def _validate(self) -> ThrowParams:
        _check_range("throws.flight_time_s", self.flight_time_s)
        return self


# --------------------------------------------------------------------------------------------
# randomization (SPEC 3.6)
# --------------------------------------------------------------------------------------------
class ObservationRandomization(_Strict):
    enabled: bool
    arm_q_noise_rad: NonNegFloat
    arm_qd_noise_rad_s: NonNegFloat
    hand_q_noise_rad: NonNegFloat
    hand_qd_noise_rad_s: NonNegFloat
    object_pos_noise_m: NonNegFloat
    object_vel_noise_m_s: NonNegFloat
    proprio_delay_steps: IntRange
    vision_period_steps: tuple[PosInt, PosInt]
    vision_delay_steps: IntRange
    vision_dropout_prob: tuple[Prob, Prob]


class DynamicsRandomization(_Strict):
    enabled: bool
    joint_damping_scale: Range
    joint_friction_scale: Range
    joint_armature_scale: Range
    body_inertia_scale: Range
    geom_friction_scale: Range
    actuator_gain_scale: Range
    contact_solver_scale: Range


class ControlRandomization(_Strict):
    enabled: bool
    command_delay_steps: IntRange
    packet_loss_prob: tuple[Prob, Prob]
    backlash_rad: tuple[NonNegFloat, NonNegFloat]
    gravity_tilt_deg: NonNegFloat
    timing_jitter_substeps: NonNegInt


class RandomizationParams(_Strict):
    observation: ObservationRandomization
    dynamics: DynamicsRandomization
    control: ControlRandomization

    @model_validator(mode="after")
    def _validate(self) -> RandomizationParams:
        for group in ("observation", "dynamics", "control"):
            for key, val in getattr(self, group):
                if isinstance(val, tuple) and len(val) == 2:
                    _check_range(f"randomization.{group}.{key}", val)
        return self


# --------------------------------------------------------------------------------------------
# reward (SPEC 4) and success (SPEC 3.7)
# --------------------------------------------------------------------------------------------
class RewardWeights(_Strict):
    dist: float
    align: float
    progress: float
    vel: float
    drag: float
    impact: float
    grasp: float
    stable: float
    impulse: float
    collision: float
    limit: float
    drop: float
    success: float
    contact_speed: NonNegFloat


class RewardParams(_Strict):
    weights: RewardWeights
    dist_scale_m: PosFloat
    vel_scale_m_s: PosFloat
    match_scale_m_s: PosFloat
    success_impact_share: Prob
    gentle_force_n: tuple[NonNegFloat, NonNegFloat]
    force_threshold_n: NonNegFloat
    force_scale_n: PosFloat
    impulse_scale_n: PosFloat
    enclosure_radius_m: PosFloat
    limit_margin_rad: PosFloat

    @model_validator(mode="after")
    def _validate(self) -> RewardParams:
        lo, hi = self.gentle_force_n
        if not lo < hi:
            raise ValueError(
                f"reward.gentle_force_n: the soft force must be below the hard one, got {lo}, {hi}"
            )
        return self


class SuccessParams(_Strict):
    palm_radius_m: PosFloat
    rel_speed_m_s: PosFloat
    window_s: PosFloat
    net_force_window_s: PosFloat
    stabilize_speed_m_s: PosFloat
    rebound_delay_s: NonNegFloat


# --------------------------------------------------------------------------------------------
# scripted catcher and env_check stage
# --------------------------------------------------------------------------------------------
class ScriptedParams(_Strict):
    nominal_catch_point: tuple[float, float, float]
    object_standoff_m: float
    ik_iters: PosInt
    ik_damping: PosFloat
    normal_up_blend: Prob
    close_distance_m: PosFloat
    preshape_synergy: NonNegFloat
    contact_palm_speed_m_s: NonNegFloat  # palm speed along the object's direction at t_c
    joint_speed_fraction: Prob  # of the joint velocity limit, for that motion
    give_damping: PosFloat  # damped least squares of that joint velocity
    approach_time_s: PosFloat
    cushion_time_s: PosFloat
    min_catch_time_s: PosFloat
    fingers_down: bool
    aim_offset_m: float


class EnvCheckParams(_Strict):
    n_scripted_throws: PosInt
    n_stat_throws: PosInt
    throughput_steps: PosInt
    render_width: PosInt
    render_height: PosInt
    filmstrip_frames: PosInt
    seed: NonNegInt


# --------------------------------------------------------------------------------------------
# train_rl and build_dataset stages (SPEC 4, 5)
# --------------------------------------------------------------------------------------------
class TrainParams(_Strict):
    action_mode: Literal["joint", "cartesian", "residual"]
    total_timesteps: PosInt
    n_envs: PosInt
    vec_env: Literal["dummy", "subproc"]
    learning_rate: PosFloat
    lr_final_fraction: Annotated[float, Field(gt=0, le=1)]
    n_steps: PosInt
    batch_size: PosInt
    n_epochs: PosInt
    gamma: Annotated[float, Field(gt=0, le=1)]
    gae_lambda: Annotated[float, Field(gt=0, le=1)]
    clip_range: PosFloat
    ent_coef: NonNegFloat
    vf_coef: PosFloat
    max_grad_norm: PosFloat
    net_arch: list[PosInt]
    log_std_init: float
    norm_reward: bool
    clip_obs: PosFloat
    checkpoint_every: PosInt
    eval_every: PosInt
    n_val_throws: PosInt
    val_seed: NonNegInt
    n_test_throws: PosInt
    test_seed: NonNegInt
    cartesian_lin_m_s: PosFloat
    cartesian_ang_rad_s: PosFloat
    dls_damping: PosFloat
    residual_scale_rad: PosFloat
    residual_synergy: NonNegFloat
    replan_steps: list[NonNegInt]

    @model_validator(mode="after")
    def _check(self):
        if self.batch_size > self.n_steps * self.n_envs:
            raise ValueError(
                f"batch_size {self.batch_size} exceeds the rollout size n_steps*n_envs "
                f"= {self.n_steps * self.n_envs}"
            )
        if len({self.val_seed, self.test_seed}) < 2:
            raise ValueError("val_seed and test_seed must differ (validation != test throws)")
        return self


class DatasetFilterParams(_Strict):
    max_rel_contact_ratio: PosFloat  # relative contact speed / incoming speed
    max_peak_force_n: PosFloat
    min_trajectories: NonNegInt  # fewer left: the stage stops


class DatasetParams(_Strict):
    n_throws: PosInt
    seed: NonNegInt
    horizon_pre: Annotated[int, Field(ge=2)]
    horizon_post: Annotated[int, Field(ge=2)]
    post_window_s: PosFloat
    retime_tol_rad: PosFloat
    interpolation: Literal["hermite", "linear"] = "hermite"
    filter: DatasetFilterParams


# --------------------------------------------------------------------------------------------
# fit_manifold stage and synthesis (SPEC 6)
# --------------------------------------------------------------------------------------------
class ManifoldParams(_Strict):
    latent_dim: Annotated[int, Field(ge=1, le=16)]
    enc_hidden: list[PosInt]
    dec_hidden: list[PosInt]
    map_hidden: list[PosInt]
    out_rank: NonNegInt = 0
    epochs: PosInt
    batch_size: PosInt
    lr: PosFloat
    weight_decay: NonNegFloat
    w_q: PosFloat
    w_qd: PosFloat
    w_tc: NonNegFloat
    w_gen: NonNegFloat
    w_map: NonNegFloat
    w_latent: NonNegFloat
    l_smooth: NonNegFloat
    l_dyn: NonNegFloat
    l_geo: NonNegFloat
    l_tan: NonNegFloat
    n_neighbors: PosInt
    pairs_per_batch: PosInt
    geo_segments: Annotated[int, Field(ge=1, le=64)]
    acc_limit_rad_s2: PosFloat
    val_fraction: Annotated[float, Field(gt=0, lt=0.5)]
    test_fraction: Annotated[float, Field(gt=0, lt=0.5)]
    split_seed: NonNegInt
    torch_threads: PosInt
    geodesic_points: Annotated[int, Field(ge=4)]
    geodesic_iters: PosInt
    n_geodesic_pairs: PosInt
    ood_threshold: PosFloat
    refine_steps: NonNegInt
    refine_rho: PosFloat
    refine_lambda: PosFloat
    refine_beta: NonNegFloat
    refine_fd_eps: PosFloat
    correct_ik_iters: PosInt
    correct_ik_damping: PosFloat
    correct_rest_weight: NonNegFloat


# --------------------------------------------------------------------------------------------
# compliant controller (SPEC 7)
# --------------------------------------------------------------------------------------------
class ControlParams(_Strict):
    soft_outer_m: PosFloat
    soft_inner_m: PosFloat
    soft_scale: Annotated[float, Field(gt=0, le=1)]
    contact_scale: Annotated[float, Field(gt=0, le=1)]
    recover_s: NonNegFloat
    recover_ramp_s: PosFloat
    close_distance_m: PosFloat
    close_lead_s: float
    preshape_synergy: NonNegFloat

    @model_validator(mode="after")
    def _check(self):
        if self.soft_inner_m >= self.soft_outer_m:
            raise ValueError("control.soft_inner_m must be below control.soft_outer_m")
        return self


# --------------------------------------------------------------------------------------------
# evaluate stage (SPEC 8) and the online-optimization baseline
# --------------------------------------------------------------------------------------------
# the methods that plan from a launch-state estimate (kinocatch.methods.ReferenceMethod)
PLANNING_METHODS = (
    "ours",
    "ours_refined",
    "ours_stiff",
    "ours_no_geo",
    "ours_replan",
    "ours_corrected",
    "ours_replan_corrected",
    "nearest",
    "promp",
    "online_opt",
)


class OnlineOptParams(_Strict):
    n_nodes: Annotated[int, Field(ge=2)]
    n_post: PosInt
    post_time_s: PosFloat
    w_acc: NonNegFloat
    w_pos: PosFloat
    w_normal: NonNegFloat
    w_vel: NonNegFloat
    velocity_match: float
    standoff_m: float
    max_iter: PosInt
    tol: PosFloat


class EvaluateParams(_Strict):
    methods: list[str]
    estimate_steps: NonNegInt
    estimate_steps_per_method: dict[str, NonNegInt]
    n_test_throws: PosInt
    test_seed: NonNegInt
    n_bootstrap: PosInt
    bootstrap_seed: NonNegInt
    promp_basis: Annotated[int, Field(ge=2)]
    promp_ridge: PosFloat
    n_profile_episodes: PosInt
    filmstrip_throws: PosInt
    filmstrip_frames: PosInt
    render_width: PosInt
    render_height: PosInt

    @model_validator(mode="after")
    def _check(self):
        unknown = sorted(set(self.estimate_steps_per_method) - set(PLANNING_METHODS))
        if unknown:
            raise ValueError(
                f"evaluate.estimate_steps_per_method: {unknown} are not planning methods "
                f"(known: {list(PLANNING_METHODS)})"
            )
        return self


class SensitivityParams(_Strict):
    methods: list[str]
    n_levels: Annotated[int, Field(ge=2)]
    n_eval_seeds: PosInt
    n_throws: PosInt
    seed: NonNegInt
    pos_max_m: NonNegFloat
    vel_max_m_s: NonNegFloat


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
    sensitivity: SensitivityParams
    # later stages (train_rl, dataset, manifold, eval, sensitivity) add their sections here;
    # until they exist their keys are accepted untyped so params.yaml can grow stage by stage.
    stages: dict[str, Any] = Field(default_factory=dict)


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
        key = ".".join(str(p) for p in e["loc"]) or "<root>"
        lines.append(f"  {key}: {e['msg']} (got {e.get('input')!r})")
    return "invalid parameters:\n" + "\n".join(lines)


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
