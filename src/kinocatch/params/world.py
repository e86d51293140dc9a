"""Parameter sections of the simulated world: env, objects, throws, randomization, reward,
success rule, scripted base planner and the env_check stage (4)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from kinocatch.params.types import (
    IntRange,
    NonNegFloat,
    NonNegInt,
    PosFloat,
    PosInt,
    Prob,
    Range,
    Vec7,
    _check_range,
    _Strict,
)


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
# randomization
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
# reward and success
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
    give_lead_s: NonNegFloat  # the approach ends this long before t_c, at the give's velocity
    servo_lead_s: NonNegFloat  # the reference is commanded this far ahead of the control clock
    cushion_time_s: PosFloat
    min_catch_time_s: PosFloat
    fingers_down: bool
    aim_offset_m: float

    @model_validator(mode="after")
    def _check_leads(self):
        if self.give_lead_s >= self.approach_time_s:
            raise ValueError(
                f"scripted.give_lead_s ({self.give_lead_s}) must be shorter than "
                f"scripted.approach_time_s ({self.approach_time_s})"
            )
        return self


class EnvCheckParams(_Strict):
    n_scripted_throws: PosInt
    n_stat_throws: PosInt
    throughput_steps: PosInt
    render_width: PosInt
    render_height: PosInt
    filmstrip_frames: PosInt
    seed: NonNegInt
