"""Parameter sections of the later stages: training, dataset, manifold, control, the
online-optimization baseline, evaluation and sensitivity."""

from __future__ import annotations

import itertools
from typing import Annotated, Literal

from pydantic import Field, model_validator

from kinocatch.params.methods import check_methods
from kinocatch.params.types import (
    NonNegFloat,
    NonNegInt,
    PosFloat,
    PosInt,
    Range,
    _Strict,
)


# --------------------------------------------------------------------------------------------
# train_rl and build_dataset stages
# --------------------------------------------------------------------------------------------
class TrainParams(_Strict):
    action_mode: Literal["joint", "cartesian", "residual"]
    total_timesteps: PosInt
    n_envs: PosInt
    vec_env: Literal["dummy", "subproc", "block"]
    vec_local_envs: NonNegInt = 0  # block: this many envs stepped by the trainer's own process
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
    select_by: Literal["success", "score"]  # which validation measure keeps a checkpoint
    n_test_throws: PosInt  # train_rl's test episodes: the first ones of evaluate.test_seed
    cartesian_lin_m_s: PosFloat
    cartesian_ang_rad_s: PosFloat
    dls_damping: PosFloat
    residual_scale_rad: NonNegFloat  # 0: no joint correction (grasp and give only)
    residual_synergy: NonNegFloat
    residual_give_m_s: NonNegFloat  # 0: no give action (8-D residual)
    replan_steps: list[NonNegInt]
    residual_fit_obs: bool = False  # the policy also sees the base's launch fit (learn.actions)
    fit_obs: bool = False  # joint / cartesian: the policy sees the readings' launch fit too

    @model_validator(mode="after")
    def _check(self):
        if self.vec_local_envs >= self.n_envs:
            raise ValueError(
                f"vec_local_envs {self.vec_local_envs} must be below n_envs {self.n_envs} "
                "(the workers step the rest)"
            )
        if self.batch_size > self.n_steps * self.n_envs:
            raise ValueError(
                f"batch_size {self.batch_size} exceeds the rollout size n_steps*n_envs "
                f"= {self.n_steps * self.n_envs}"
            )
        return self


class DatasetFilterParams(_Strict):
    max_rel_contact_ratio: PosFloat | None  # relative contact speed / incoming speed; None: off
    max_peak_force_n: PosFloat | None  # None: off
    # the ratio judged among similar throws: a success is kept when at most this fraction of
    # its `local_neighbours` nearest successful throws (launch state) gave more; None: off
    local_ratio_quantile: Annotated[float, Field(gt=0, le=1)] | None = None
    # the peak force judged the same way: kept when at most this fraction of those neighbours
    # caught with less force; None: off
    local_force_quantile: Annotated[float, Field(gt=0, le=1)] | None = None
    local_neighbours: PosInt = 40
    min_trajectories: NonNegInt  # fewer left: the stage stops


class DatasetParams(_Strict):
    # whose catches the dataset keeps: train_rl's (direct) or train_residual's
    teacher: Literal["direct", "residual"] = "direct"
    n_throws: PosInt
    seed: NonNegInt
    horizon_pre: Annotated[int, Field(ge=2)]
    horizon_post: Annotated[int, Field(ge=2)]
    post_window_s: PosFloat
    interpolation: Literal["hermite", "linear"] = "hermite"
    filter: DatasetFilterParams


# --------------------------------------------------------------------------------------------
# fit_manifold stage and synthesis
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
    w_palm: NonNegFloat = 0.0
    palm_window: tuple[int, int] = (0, 0)
    palm_scale_m: PosFloat = 0.01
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
    refine_impact_weight: NonNegFloat = 0.0
    refine_halvings: NonNegInt
    correct_ik_iters: PosInt
    correct_ik_damping: PosFloat
    correct_rest_weight: NonNegFloat

    @model_validator(mode="after")
    def _check(self):
        lo, hi = self.palm_window
        if not lo <= 0 <= hi:
            raise ValueError(
                f"manifold.palm_window must be [before, after] with before <= 0 <= after "
                f"(samples around the catch sample), got {list(self.palm_window)}"
            )
        return self


# --------------------------------------------------------------------------------------------
# compliant controller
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
    # a reference method's own pre-shape, in place of preshape_synergy (others: preshape_synergy)
    preshape_per_method: dict[str, NonNegFloat] = {}
    touch_threshold_n: PosFloat  # the hand's tactile reading that counts as contact

    @model_validator(mode="after")
    def _check(self):
        if self.soft_inner_m >= self.soft_outer_m:
            raise ValueError("control.soft_inner_m must be below control.soft_outer_m")
        check_methods("control.preshape_per_method", self.preshape_per_method, planning=True)
        return self

    def for_method(self, name: str) -> ControlParams:
        """The controller's settings as method ``name`` runs with them: its
        ``preshape_per_method`` entry as the pre-shape, if it has one."""
        pre = self.preshape_per_method.get(name)
        return self if pre is None else self.model_copy(update={"preshape_synergy": pre})


# --------------------------------------------------------------------------------------------
# evaluate stage and the online-optimization baseline
# --------------------------------------------------------------------------------------------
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


def is_schedule(steps: list[int]) -> bool:
    """A query schedule: a non-empty, strictly increasing list of control steps >= 0."""
    return bool(steps) and steps[0] >= 0 and all(b > a for a, b in itertools.pairwise(steps))


class EvaluateParams(_Strict):
    methods: list[str]
    # control steps at which a planning method queries its planner on the launch-state fit of
    # every observation so far (the arm holds its start pose until the first; open loop after
    # the last, unless the method re-plans every step)
    plan_steps: list[NonNegInt]
    plan_steps_per_method: dict[str, list[NonNegInt]]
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
    closeup_window_s: Range  # close-up filmstrip frames, relative to first contact
    gif_window_s: Range  # the catch GIFs, relative to first contact
    gif_fps: PosInt  # one frame per control step, so below 50 fps is slow motion
    gif_max_tries: PosInt  # test throws tried to find a caught one per GIF
    # the planning methods' launch-state fit weighs a reading forgetting^age (1: every reading
    # alike), so a wrong start fades as later readings come in
    fit_forgetting: Annotated[float, Field(gt=0, le=1)] = 1.0
    # ... and restarts from the latest readings when fit_reset_count of them in a row lie
    # farther than fit_reset_sigma noise levels from its prediction (None: never)
    fit_reset_sigma: PosFloat | None = None
    fit_reset_count: PosInt = 3

    @model_validator(mode="after")
    def _check(self):
        check_methods("evaluate.methods", self.methods)
        keys = self.plan_steps_per_method
        check_methods("evaluate.plan_steps_per_method", keys, planning=True)
        schedules = {"evaluate.plan_steps": self.plan_steps}
        schedules |= {
            f"evaluate.plan_steps_per_method.{k}": v for k, v in self.plan_steps_per_method.items()
        }
        for key, steps in schedules.items():
            if not is_schedule(steps):
                raise ValueError(f"{key}: need a non-empty, strictly increasing list, got {steps}")
        return self

    def plan_steps_of(self, method: str) -> list[int]:
        """``method``'s query steps: its ``plan_steps_per_method`` entry, else ``plan_steps``."""
        return list(self.plan_steps_per_method.get(method, self.plan_steps))


class ReplayParams(_Strict):
    # the methods replayed on each chosen throw; the first two define the outcomes (both catch,
    # only the first, only the second, neither), one throw of each being recorded
    methods: list[str]
    per_outcome: PosInt  # test throws recorded per outcome (the first ones in test order)
    speeds: list[PosFloat]  # the playback speeds the page offers, the first one selected

    @model_validator(mode="after")
    def _check(self):
        check_methods("replay.methods", self.methods)
        if len(self.methods) < 2 or len(set(self.methods)) != len(self.methods):
            raise ValueError(
                f"replay.methods: need two or more distinct methods, got {self.methods}"
            )
        if not self.speeds:
            raise ValueError("replay.speeds: need at least one playback speed")
        return self


READING_RE = r"^(launch|per_reading|window_all|window_(0|[1-9][0-9]*))$"


def error_steps(reading: str) -> int | None:
    """The readings a ``reading``'s launch-state error lasts after the launch one (None: all);
    ``per_reading`` has none (its noise is fresh on every reading)."""
    if reading == "launch":
        return 0
    if reading == "window_all":
        return None
    if reading.startswith("window_"):
        return int(reading.removeprefix("window_"))
    raise ValueError(f"{reading!r} carries no launch-state error")


class SensitivityParams(_Strict):
    methods: list[str]
    # how long the error lasts, each its own curve: ``launch`` (the launch reading only; the
    # later ones clean), ``window_<k>`` (the launch reading and the next k), ``window_all``
    # (every reading), ``per_reading`` (bounded noise drawn afresh on every reading)
    readings: list[Annotated[str, Field(pattern=READING_RE)]]
    full_levels: list[str]  # the readings run at every level; the others at level 1 only
    n_levels: Annotated[int, Field(ge=2)]
    n_eval_seeds: PosInt
    n_throws: PosInt
    seed: NonNegInt
    pos_max_m: NonNegFloat
    vel_max_m_s: NonNegFloat

    @model_validator(mode="after")
    def _check(self):
        check_methods("sensitivity.methods", self.methods)
        if len(set(self.readings)) != len(self.readings):
            raise ValueError(f"sensitivity.readings: a reading is listed twice in {self.readings}")
        extra = [r for r in self.full_levels if r not in self.readings]
        if extra:
            raise ValueError(f"sensitivity.full_levels: {extra} are not in sensitivity.readings")
        return self

    def bias_steps(self, reading: str) -> int | None:
        """:func:`error_steps` of ``reading``."""
        return error_steps(reading)


# --------------------------------------------------------------------------------------------
# where episodes run (evaluate, sensitivity, dataset rollouts, the trained policy's test)
# --------------------------------------------------------------------------------------------
class ComputeParams(_Strict):
    """Episode fan-out over Ray workers; results do not depend on these (same rows for any
    worker count), so no stage lists them as a DVC param."""

    workers: PosInt | None = None  # None: this machine's cores (on a cluster: its CPUs)
    min_episodes: PosInt = 4  # fewer episodes in one call run in process (no Ray start)
    # a worker that dies (killed, its node lost) is restarted and its chunk run again, this
    # many times per worker and per chunk; an exception inside an episode is never retried
    worker_restarts: NonNegInt = 3


# --------------------------------------------------------------------------------------------
# the teacher frontier: teacher_policies, teacher, teacher_union and frontier stages
# --------------------------------------------------------------------------------------------
# a teacher is one of: a snapshot of the direct run picked by its validation success
# (``checkpoints``), the final direct policy, the residual policy, the direct policy trained
# with the give term, and the union of the others' kept catches
FIXED_TEACHERS = ("direct_final", "residual", "direct_give")
UNION_TEACHER = "union"


class TeacherGiveParams(_Strict):
    """The give term of the giving teacher's reward (:mod:`kinocatch.learn.give`)."""

    weight: PosFloat  # per control step at full give
    window_s: PosFloat  # paid while the object is at most this long from the palm, before contact
    speed_m_s: PosFloat  # palm speed along the object's flight that earns the full term
    max_ratio: PosFloat  # the kept snapshot: the most successful among those giving this much
    val_every: PosInt  # its run is validated (and a snapshot kept) this often


class TeachersParams(_Strict):
    # the policy teachers of the frontier, in order (each an item of the DVC foreach)
    names: list[str]
    union: bool  # also distil ours from the union of their kept catches (teacher_union stage)
    # snapshot teachers: name -> the validation success the picking rule aims at
    checkpoints: dict[str, Annotated[float, Field(gt=0, lt=1)]]
    val_every: PosInt  # the direct run is validated (and a snapshot kept) this often ...
    stop_step: PosInt  # ... until this step
    give: TeacherGiveParams
    n_rollouts: PosInt  # the same rollout throws for every teacher
    rollout_seed: NonNegInt
    n_kept: PosInt  # catches kept per teacher (the same for all; fewer if it has fewer)
    keep_by: Literal["contact_ratio", "peak_force"]  # the impact rule: the gentlest n_kept
    min_kept: Annotated[int, Field(ge=2)]  # fewer catches than this: no manifold, no ours row
    n_test_throws: PosInt  # the paired evaluation: the first of evaluate.test_seed's throws

    @model_validator(mode="after")
    def _check(self):
        clash = sorted(set(self.checkpoints) & (set(FIXED_TEACHERS) | {UNION_TEACHER}))
        if clash:
            raise ValueError(f"teachers.checkpoints: {clash} are names of other teachers")
        known = set(self.checkpoints) | set(FIXED_TEACHERS)
        unknown = [n for n in self.names if n not in known]
        if unknown:
            raise ValueError(
                f"teachers.names: unknown teacher(s) {unknown}; known: {sorted(known)}"
            )
        if len(set(self.names)) != len(self.names):
            raise ValueError(f"teachers.names: a name is listed twice in {self.names}")
        return self

    @property
    def all_names(self) -> list[str]:
        """Every teacher of the frontier: the policies, then ``union`` if it is on."""
        return [*self.names, *([UNION_TEACHER] if self.union else [])]
