"""The catching environment: one readable Gymnasium env (id ``kinocatch/Catch-v0``).

An episode starts at launch: a throw and an object variant are drawn from the episode
seed, dynamics / observation / control randomization are drawn from it too, and the arm starts at
the home pose with the hand open.  At 50 Hz the policy commands

* ``action[:7]`` in [-1, 1]: joint-target increments, scaled by the velocity limit times the
  control period and acceleration-limited, tracked by per-joint impedance servos with gravity
  compensation (torque-limited);
* ``action[7]`` in [-1, 1]: the grasp synergy, from open (-1) to closed (+1), tracked by the
  low-stiffness finger servos.

Actions outside [-1, 1] are clipped (documented); NaN/inf raise ``ValueError``.

Each control step runs 10 physics substeps (+-1 with timing jitter) in one ``mujoco.rollout``
call (:mod:`kinocatch.world.substeps`); the object's contact forces and the palm's motion are
read from sensors after every substep, so the impact metrics see millisecond-scale peaks.
The episode ends when the object touches the floor or flies past the robot (terminated) or at
``max_episode_s`` (truncated); ``info["metrics"]`` then holds the episode metrics of
:mod:`kinocatch.world.metrics` and ``info["is_success"]`` the strict success flag.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from kinocatch.params import Params, load_params
from kinocatch.world.metrics import NO_CONTACT, EpisodeRecorder, contact_approach, episode_metrics
from kinocatch.world.objects import get_variant, make_variants, sample_mass
from kinocatch.world.perception import OBS_DIM, Perception
from kinocatch.world.randomization import ControlRandomizer, ObservationRandomizer
from kinocatch.world.reward import RewardInput, compute_reward, dist3, norm3
from kinocatch.world.scene import Scene, random_quat
from kinocatch.world.substeps import record_substeps
from kinocatch.world.throws import ClosestApproach, Throw, sample_throw, validate_throw

ACT_DIM = 8


def checked_action(action, size: int) -> np.ndarray:
    """``action`` as a float vector of ``size`` entries, clipped to [-1, 1].

    Raises ``ValueError`` for another shape, and for NaN/inf: clipping would turn an inf into a
    full-scale command.  Every action interface checks its actions with this.
    """
    a = np.asarray(action, dtype=float).reshape(-1)
    if a.shape != (size,):
        raise ValueError(f"action must have shape ({size},), got {a.shape}")
    # a finite sum is the common case's one check; only a non-finite one looks at each entry
    if not math.isfinite(np.add.reduce(a)) and not np.isfinite(a).all():
        raise ValueError(f"action contains NaN/inf: {a}")
    lo, hi = _unit_box(size)
    out = np.maximum(a, lo)  # a new array: ``a`` may be the caller's
    return np.minimum(out, hi, out=out)  # == np.clip(a, -1, 1), without its wrapper


@lru_cache(maxsize=8)
def _unit_box(size: int) -> tuple[np.ndarray, np.ndarray]:
    """Read-only bounds -1 and +1 of ``size`` entries (array bounds skip a scalar's conversion)."""
    lo, hi = np.full(size, -1.0), np.full(size, 1.0)
    lo.flags.writeable = hi.flags.writeable = False
    return lo, hi


class _StepGeometry:
    """The object's state and the palm's pose and velocity after a control step, as floats."""

    __slots__ = ("obj", "palm", "normal", "palm_vel", "rel_speed")

    def __init__(self, obj: list, palm: list, normal: list, palm_vel: list):
        self.obj, self.palm, self.normal, self.palm_vel = obj, palm, normal, palm_vel
        self.rel_speed = dist3(obj[3:], palm_vel)  # the object's speed relative to the palm


def _row_norms(x: np.ndarray) -> np.ndarray:
    """Euclidean norm of each row: exactly ``np.linalg.norm(x, axis=1)``, without its wrapper."""
    return np.sqrt(np.add.reduce(x * x, axis=1))


class CatchEnv(gym.Env):
    """xArm7 + compliant hand catching a thrown object (id ``kinocatch/Catch-v0``).

    ## Action space
    ``Box(-1, 1, (8,), float32)``; values outside are clipped, NaN/inf raise ``ValueError``.

    | index | meaning | scaling |
    |---|---|---|
    | 0-6 | joint-target increments | x ``env.arm.vel_limit_rad_s`` x period, then limited |
    | 7 | grasp synergy | -1 ``env.hand.open_synergy`` to +1 ``closed_synergy`` |

    The increments are acceleration-limited by ``env.arm.acc_limit_rad_s2``.

    The learned policies use wrappers of it (:mod:`kinocatch.learn.actions`); the planners call
    :meth:`step_command` with joint targets directly.

    ## Observation space
    ``Box(-inf, inf, (50,), float32)``, what the robot perceives (``randomization.observation``
    draws the noise and delays per episode; off when ``randomize=False``):

    | index | meaning | unit | noise / delay |
    |---|---|---|---|
    | 0-2 | object position estimate (world) | m | ``object_pos_noise_m``, vision (below) |
    | 3-5 | object velocity estimate | m/s | ``object_vel_noise_m_s``, as above |
    | 6-12 | arm joint positions | rad | ``arm_q_noise_rad``, ``proprio_delay_steps`` old |
    | 13-19 | arm joint velocities | rad/s | ``arm_qd_noise_rad_s``, as above |
    | 20-24 | finger tendon lengths | m | ``hand_q_noise_rad``, as above |
    | 25-29 | finger tendon velocities | m/s | ``hand_qd_noise_rad_s``, as above |
    | 30-32 | object estimate minus palm position | m | the estimate's |
    | 33-35 | object estimate minus palm velocity | m/s | the estimate's |
    | 36 | cosine between the palm normal and the incoming direction | - | the estimate's |
    | 37-39 | ballistic closest approach to the palm, minus the palm | m | the estimate's |
    | 40 | time to that closest approach | s | the estimate's |
    | 41 | episode progress (step / max steps) | - | none |
    | 42 | touching flag (hand or arm touched the object last step) | 0/1 | none |
    | 43-49 | joint target minus joint position | rad | none |

    Vision: a new object reading every ``vision_period_steps``, ``vision_delay_steps`` old,
    dropped with ``vision_dropout_prob``, then propagated ballistically to now.

    ## Rewards
    Three stages (``info["stage"]``): 1 before the soft zone (``env.soft_zone_m``), 2 inside it
    and during the contact buffer (``env.drag_buffer_s`` after first contact), 3 after it.
    Each term is a weight ``reward.weights.<w>`` times a shaped function
    (:mod:`kinocatch.world.reward`):

    | term | stage | weight | shaped by |
    |---|---|---|---|
    | ``s1_dist`` palm to interception point | 1 | ``dist`` | ``dist_scale_m`` |
    | ``s1_align`` palm normal against the flight | 1 | ``align`` | - |
    | ``s1_progress`` closing on the interception point | 1 | ``progress`` | ``dist_scale_m``|
    | ``s2_vel`` palm velocity matching the object's | 2 | ``vel`` | ``match_scale_m_s`` |
    | ``s2_drag`` giving with the incoming velocity | 2, buffer | ``drag`` | - |
    | ``s2_contact`` contact speed (once) | any | ``contact_speed`` | ``match_scale_m_s`` |
    | ``s2_impact`` contact force | any | ``impact`` | ``force_threshold_n``, ``force_scale_n`` |
    | ``s3_grasp`` fingertips around the object | 3 | ``grasp`` | ``enclosure_radius_m`` |
    | ``s3_stable`` object at rest in the hand | 3 | ``stable`` | ``vel_scale_m_s`` |
    | ``pen_impulse`` force jumps | any | ``impulse`` | ``impulse_scale_n`` |
    | ``pen_collision`` arm touching the object | any | ``collision`` | - |
    | ``pen_limit`` joints near their limits | any | ``limit`` | ``limit_margin_rad`` |
    | ``pen_drop`` object on the floor | any | ``drop`` | - |
    | ``success`` strict success at truncation | end | ``success`` | ``success_impact_share`` |

    Of the success bonus, the share ``success_impact_share`` is paid only for an episode peak
    force within ``gentle_force_n``.

    ## Episode end
    Terminated when the object touches the floor, flies ``env.far_terminate_m`` behind the
    robot or the simulation goes unstable; truncated after ``env.max_episode_s``.  Success
    (``info["is_success"]``) needs truncation and the ``success`` criteria of
    :mod:`kinocatch.world.metrics`.

    ## Info
    ``reset``: ``variant`` (object name), ``x0`` (launch state, 6), ``mass`` (kg).  Every
    ``step``: ``stage`` and ``peak_force_n`` (this step's peak hand-object force).  The last
    step also: ``metrics`` (:func:`~kinocatch.world.metrics.episode_metrics`: ``success``,
    ``peak_contact_force_n``, ``net_force_n``, ``peak_velocity_mm_s``, ``force_pulse_width_s``,
    ``first_contact_time_s``, ``interception_error_m``, ``time_to_stabilize_s``,
    ``duration_s``, ``arm_contact``, ``floor_contact``, plus ``max_joint_torque_nm``,
    ``unstable``, ``variant``), ``is_success`` and ``reward_terms`` (the terms summed over the
    episode).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(
        self,
        params: Params | None = None,
        variants: list[str] | None = None,
        randomize: bool = True,
        render_mode: str | None = None,
        render_size: tuple[int, int] = (320, 320),
        camera: str = "side",
    ):
        self.params = params if params is not None else load_params()
        p = self.params
        self.all_variants = make_variants(p.objects)
        names = list(self.all_variants) if variants is None else list(variants)
        self.scenes = {n: Scene(p, get_variant(self.all_variants, n)) for n in names}
        self.variant_names = names
        self.randomize = randomize
        self.render_mode = render_mode
        self.render_size = render_size
        self.camera = camera
        self._renderer = None

        e = p.env
        self.dt = e.timestep_s * e.frame_skip
        self.max_steps = int(round(e.max_episode_s / self.dt))
        self.g = np.asarray(e.gravity, dtype=float)
        self.home_q = np.asarray(e.arm.home_q, dtype=float)
        self.dq_max = e.arm.vel_limit_rad_s * self.dt
        self.dqd_max = e.arm.acc_limit_rad_s2 * self.dt
        self._syn_open = e.hand.open_synergy
        self._syn_span = e.hand.closed_synergy - e.hand.open_synergy
        rnd = p.randomization
        self.obs_rand = ObservationRandomizer(
            rnd.observation if randomize else rnd.observation.model_copy(update={"enabled": False}),
            self.g,
            self.dt,
        )
        self.ctrl_rand = ControlRandomizer(
            rnd.control if randomize else rnd.control.model_copy(update={"enabled": False}),
            e.frame_skip,
        )
        self._dyn_enabled = randomize and rnd.dynamics.enabled

        self.action_space = spaces.Box(-1.0, 1.0, shape=(ACT_DIM,), dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(OBS_DIM,), dtype=np.float32)
        self.scene = self.scenes[names[0]]
        self._res6 = np.zeros(6)
        self._obs = np.empty(OBS_DIM)  # the observation, assembled in float64
        self._approach = ClosestApproach(self.g)
        self.perception = Perception(self.obs_rand, self._approach)

    # ------------------------------------------------------------------------------------
    # accessors
    # ------------------------------------------------------------------------------------
    @property
    def command_time(self) -> float:
        """Seconds since launch on the control clock (control steps x control period).

        The joint-target limiter advances by one control period per step, while the physics
        time of a step varies with the timing jitter; timed references are indexed by this clock.
        """
        return self.steps * self.dt

    def set_estimate_bias(self, delta, steps: int | None = None) -> None:
        """Bias object estimates as if the object had been launched from ``x_o0 + delta``.

        Used by the sensitivity analysis; see :meth:`Perception.set_bias`.
        ``steps=None``: every estimate of every episode carries it (until zeros remove it);
        ``steps=k``: in each episode only the first ``k`` + 1 estimates do (the one returned by
        ``reset`` and those of the first ``k`` steps).  Persists across resets.
        """
        self.perception.set_bias(delta, steps)

    def set_reading_noise(self, bound, seed) -> None:
        """Bounded uniform noise drawn afresh on every object reading (the sensitivity
        analysis' ``per_reading``); see :meth:`Perception.set_reading_noise`."""
        self.perception.set_reading_noise(bound, seed)

    @property
    def estimate_bias(self) -> np.ndarray:
        """The launch-state error of the perception set by :meth:`set_estimate_bias` (6,)."""
        b = self.perception.bias
        return np.zeros(6) if b is None else b.copy()

    @property
    def model(self) -> mujoco.MjModel:
        return self.scene.model

    @property
    def data(self) -> mujoco.MjData:
        return self.scene.data

    def palm_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Palm site position and outward normal (site z axis), world frame."""
        v = self.scene.views
        return v.palm_pos.copy(), v.palm_normal.copy()

    def palm_velocity(self) -> np.ndarray:
        """Palm site linear velocity, world frame."""
        mujoco.mj_objectVelocity(
            self.model, self.data, mujoco.mjtObj.mjOBJ_SITE, self.scene.ix.palm_site, self._res6, 0
        )
        return self._res6[3:].copy()

    def object_state(self) -> np.ndarray:
        """True object state ``[p, v]`` (world frame, linear velocity)."""
        v = self.scene.views
        return np.concatenate([v.obj_pos, v.obj_vel])

    def synergy(self) -> tuple[np.ndarray, np.ndarray]:
        v = self.scene.views
        return v.ten_length.copy(), v.ten_velocity.copy()

    def _proprio(self) -> np.ndarray:
        v = self.scene.views
        return np.concatenate([v.arm_q, v.arm_v, v.ten_length, v.ten_velocity])

    # ------------------------------------------------------------------------------------
    # reset
    # ------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Start an episode at launch.

        ``options`` may fix ``variant`` (name), ``throw`` (a :class:`~kinocatch.world.throws.Throw`)
        or ``x0`` (initial object state, 6 numbers), and ``mass`` (kg); anything not given is
        drawn from the episode generator.  A given throw that never crosses the catch zone raises
        ``ValueError`` (pass ``validate_throw=False`` to allow it).
        """
        super().reset(seed=seed)
        rng = self.np_random
        options = options or {}
        p = self.params
        name = options.get("variant")
        if name is None:
            name = self.variant_names[int(rng.integers(len(self.variant_names)))]
        elif name not in self.scenes:
            raise KeyError(
                f"unknown or unloaded object variant '{name}'; loaded: {self.variant_names}"
            )
        self.scene = self.scenes[name]
        m, d, ix = self.model, self.data, self.scene.ix

        throw = options.get("throw")
        if throw is None and options.get("x0") is not None:
            throw = Throw.from_state(options["x0"])
        if throw is None:
            throw = sample_throw(rng, p.throws, self.g)
        elif options.get("validate_throw", True):
            validate_throw(throw, p.throws, self.g)  # user-given: must cross the catch zone
        self.throw = throw
        mass = float(options.get("mass", sample_mass(rng, p.objects)))
        if not p.objects.mass_range_kg[0] * 0.5 <= mass <= p.objects.mass_range_kg[1] * 2:
            raise ValueError(f"object mass {mass} kg is far outside objects.mass_range_kg")
        self.mass = mass

        # dynamics randomization on top of the exact nominal model, and the object's mass; the
        # randomizer recomputes the model's derived constants (without that the object flew
        # with gravity scaled by mass / nominal mass: see docs/design.md)
        dyn = self.scene.dyn
        if self._dyn_enabled:
            self.dyn_factors = dyn.apply(rng, object_mass=mass)
        else:
            dyn.restore(object_mass=mass)
            self.dyn_factors = {}

        mujoco.mj_resetData(m, d)
        d.qpos[ix.arm_qpos] = self.home_q
        qa = ix.object_qpos
        d.qpos[qa : qa + 3] = throw.p0
        d.qpos[qa + 3 : qa + 7] = random_quat(rng)
        va = ix.object_dof
        d.qvel[va : va + 3] = throw.v0
        d.qvel[va + 3 : va + 6] = throw.spin
        self.q_target = self.home_q.copy()
        self.qd_ref = np.zeros(7)
        self.grasp = 0.0
        h = p.env.hand
        cmd = np.concatenate([self.q_target, self.qd_ref, np.full(5, h.open_synergy)])
        self.ctrl_draw = self.ctrl_rand.reset(rng, cmd)
        m.opt.gravity[:] = self.ctrl_rand.tilted_gravity(self.g)
        self._write_ctrl(cmd)
        mujoco.mj_forward(m, d)

        self.obs_draw = self.obs_rand.reset(rng, self._proprio(), self.object_state())
        self.steps = 0
        self.rec = EpisodeRecorder()
        self.incoming_vel = throw.v0.copy()
        self.prev_force = 0.0
        self.episode_peak = 0.0  # max over every recorded substep so far
        palm, _ = self.palm_pose()
        self.intercept, _ = self._approach(self.object_state(), palm)
        self.prev_intercept_dist = float(np.linalg.norm(self.intercept - palm))
        self.reward_sums: dict[str, float] = {}
        self._last_contact = (False, False, False)
        self._near = False
        self._contact_rewarded = False
        self._substeps = None  # the last control step's substep rows (states, sensors)
        self.unstable = False
        obs = self._perceive(self.object_state())
        return obs, {"variant": name, "x0": throw.x0, "mass": mass}

    def _write_ctrl(self, cmd: np.ndarray) -> None:
        """Joint targets, target velocities and finger synergies (19) into the actuators."""
        self.scene.views.ctrl[:] = cmd

    # ------------------------------------------------------------------------------------
    # step
    # ------------------------------------------------------------------------------------
    def step(self, action):
        a = checked_action(action, ACT_DIM)
        syn = self._syn_open + 0.5 * (a[7] + 1.0) * self._syn_span
        qd = a[:7] * self.dq_max / self.dt
        qd = np.minimum(np.maximum(qd, self.qd_ref - self.dqd_max), self.qd_ref + self.dqd_max)
        return self._advance(qd, syn)

    def step_command(self, q_target: np.ndarray, synergy: float | np.ndarray, qd_ref=None):
        """Advance one control step towards an absolute joint target (used by scripted methods).

        The commanded joint target moves towards ``q_target`` at the fastest rate that respects
        the velocity and acceleration limits and can still brake at the target; ``qd_ref`` adds
        the feed-forward velocity of a moving reference.  :meth:`step` (the policy interface)
        goes through the same limiter with ``q_target = current target + increment``.
        """
        vmax, amax = self.dq_max / self.dt, self.dqd_max / self.dt
        err = np.asarray(q_target, dtype=float) - self.q_target
        # fastest velocity that can still brake to a stop at the target, then the limits
        v_brake = np.sqrt(2.0 * amax * np.abs(err))
        qd_new = np.sign(err) * np.minimum.reduce(
            [np.full(7, vmax), v_brake, np.abs(err) / self.dt]
        )
        if qd_ref is not None:  # feed-forward velocity of a moving reference
            qd_new = np.clip(qd_new + np.asarray(qd_ref, dtype=float), -vmax, vmax)
        qd_new = np.clip(qd_new, self.qd_ref - self.dqd_max, self.qd_ref + self.dqd_max)
        return self._advance(qd_new, synergy)

    def _advance(self, qd_new: np.ndarray, synergy):
        """Move the joint target with velocity ``qd_new`` for one control period and simulate."""
        peak, hand, arm, floor = self._simulate(qd_new, synergy)
        obj = self.object_state()
        palm, normal = self.palm_pose()
        palm_vel = self.palm_velocity()
        # the step's geometry as floats, for the per-step record and the reward
        geo = _StepGeometry(obj.tolist(), palm.tolist(), normal.tolist(), palm_vel.tolist())
        stage, in_buffer = self._track(obj, palm, geo)
        terminated = bool(floor or self.unstable or obj[0] < -self.params.env.far_terminate_m)
        truncated = bool(self.steps >= self.max_steps and not terminated)
        metrics = None
        if terminated or truncated:  # computed once, used by the reward and the info
            metrics = episode_metrics(
                self.rec.arrays(), self.rec.first_contact_t, self.params.success
            )
        success = bool(truncated and metrics["success"])
        reward = self._reward(stage, in_buffer, obj, geo, peak, arm, floor, success)
        self._last_contact = (hand, arm, floor)

        obs = self._perceive(obj, palm, normal, palm_vel)
        info: dict[str, Any] = {"stage": stage, "peak_force_n": peak}
        if metrics is not None:
            metrics["max_joint_torque_nm"] = self.rec.max_torque_nm
            metrics["unstable"] = self.unstable
            metrics["variant"] = self.scene.variant.name
            info["metrics"] = metrics
            info["is_success"] = bool(metrics["success"]) and truncated
            info["reward_terms"] = dict(self.reward_sums)
        return obs, reward, terminated, truncated, info

    def _simulate(self, qd_new: np.ndarray, synergy) -> tuple[float, bool, bool, bool]:
        """Write the command, run one control period's substeps and record them.

        Returns the period's peak hand-object force and whether the hand, the arm and the floor
        touched the object.
        """
        sc, m, d = self.scene, self.model, self.data
        v = sc.views
        syn = np.asarray(synergy, dtype=float)
        if syn.shape not in ((), (5,)):
            raise ValueError(f"synergy must be a number or 5 numbers, got shape {syn.shape}")
        self.q_target = np.minimum(np.maximum(self.q_target + qd_new * self.dt, sc.q_lo), sc.q_hi)
        self.qd_ref = qd_new
        cmd = np.empty(19)
        cmd[:7], cmd[7:14], cmd[14:] = self.q_target, qd_new, syn
        self._write_ctrl(self.ctrl_rand.command(cmd, n_backlash=7))

        # the substeps run in C; their states and sensor readings come back as rows.  While the
        # object is far from the palm and touches nothing, substeps are only simulated; near the
        # palm (soft zone) or once in contact every substep is recorded
        states, sensors = sc.physics.run(m, d, self.ctrl_rand.n_substeps())
        self._substeps = (states, sensors)
        near = self.rec.first_contact_t is not None or self._near
        peak, hand, arm, floor = record_substeps(self.rec, states, sensors, sc.physics.layout, near)
        self.episode_peak = max(self.episode_peak, peak)
        self.rec.max_torque_nm = max(
            self.rec.max_torque_nm, float(np.maximum.reduce(np.abs(v.arm_torque)))
        )
        self.steps += 1
        # a NaN/inf anywhere makes the sum non-finite (MuJoCo resets states beyond 1e10 itself)
        add = np.add.reduce
        if not math.isfinite(add(v.qpos) + add(v.qvel)) or np.logical_or.reduce(v.warnings):
            self.unstable = True
        return peak, hand, arm, floor

    def _track(self, obj, palm, geo: _StepGeometry) -> tuple[int, bool]:
        """Update the interception point, the per-step record and the near flag; return the
        reward stage (1 approach, 2 soft zone or contact buffer, 3 after it) and whether the
        contact buffer is on."""
        d, env = self.data, self.params.env
        t_contact = self.rec.first_contact_t
        if t_contact is None:
            self.incoming_vel = obj[3:].copy()
            self.intercept, _ = self._approach(obj, palm)
        o = geo.obj
        dist = dist3(o[:3], geo.palm)
        self._near = dist < env.soft_zone_m
        t = d.time
        if not self.rec.t or self.rec.t[-1] < t:  # keep one sample per control step
            pv, nx, ny, nz = geo.palm_vel, *geo.normal
            rel_n = -((o[3] - pv[0]) * nx + (o[4] - pv[1]) * ny + (o[5] - pv[2]) * nz)
            self.rec.add(t, NO_CONTACT, o[5], geo.rel_speed, dist, rel_n, norm3(o[3:]))
        in_buffer = t_contact is not None and d.time - t_contact <= env.drag_buffer_s
        if t_contact is None:
            stage = 1 if dist > env.soft_zone_m else 2
        else:
            stage = 2 if in_buffer else 3
        return stage, in_buffer

    def _reward(
        self, stage, in_buffer, obj, geo: _StepGeometry, peak, arm, floor, success
    ) -> float:
        """The step's reward (world.reward), its terms summed over the episode."""
        sc = self.scene
        t_contact = self.rec.first_contact_t
        rel_speed = geo.rel_speed
        intercept_dist = dist3(self.intercept.tolist(), geo.palm)
        # relative contact speed, once: in the step whose substeps saw the first contact
        contact_speed = 0.0
        if t_contact is not None and not self._contact_rewarded:
            self._contact_rewarded = True
            app = contact_approach(self.rec.arrays(), t_contact)
            contact_speed = app["rel_contact_speed_m_s"]
            if not math.isfinite(contact_speed):
                contact_speed = rel_speed
        rin = RewardInput(
            stage=stage,
            palm_to_intercept_m=intercept_dist,
            prev_palm_to_intercept_m=self.prev_intercept_dist,
            palm_normal=geo.normal,
            palm_vel=geo.palm_vel,
            obj_vel=geo.obj[3:],
            incoming_vel=self.incoming_vel,
            in_contact_buffer=in_buffer,
            peak_force_n=peak,
            force_change_n=peak - self.prev_force,
            tip_dists_m=_row_norms(sc.views.tips - obj[:3]) if stage == 3 else None,
            rel_speed_m_s=rel_speed,
            arm_contact=arm,
            floor_contact=floor,
            q=sc.views.arm_q,
            q_lo=sc.q_lo,
            q_hi=sc.q_hi,
            success=success,
            contact_speed_m_s=contact_speed,
            episode_peak_force_n=self.episode_peak,
        )
        reward, terms = compute_reward(rin, self.params.reward)
        self.prev_force = peak
        self.prev_intercept_dist = intercept_dist
        for k, v in terms.items():
            self.reward_sums[k] = self.reward_sums.get(k, 0.0) + v
        return reward

    def sensed_touch(self, threshold_n: float) -> float | None:
        """Time of the first substep of the last control step at which the hand's tactile
        sensor read more than ``threshold_n`` newtons (None: no such substep).

        What a method may react to: a reading of the hand's sensors, not the simulator's
        contact record (which the metrics use).
        """
        if self._substeps is None:
            return None
        states, sensors = self._substeps
        L = self.scene.physics.layout
        hit = np.flatnonzero(_row_norms(sensors[:, L.touch_force]) > threshold_n)
        return float(states[hit[0], L.time]) if hit.size else None

    # ------------------------------------------------------------------------------------
    # observation
    # ------------------------------------------------------------------------------------
    def _perceive(self, obj: np.ndarray, palm=None, normal=None, palm_vel=None) -> np.ndarray:
        """The observation after one more control step: noisy/delayed perception, then features.

        ``palm``, ``normal``, ``palm_vel``: the palm's state now, if the caller has read it.
        """
        proprio, est = self.perception.read(self._proprio(), obj, self.data.time, self.steps)
        if palm is None:
            palm, normal = self.palm_pose()
            palm_vel = self.palm_velocity()
        touching = 1.0 if (self._last_contact[0] or self._last_contact[1]) else 0.0
        q_err = self.q_target - self.scene.views.arm_q
        progress = self.steps / self.max_steps
        return self.perception.features(
            proprio, est, palm, normal, palm_vel, progress, touching, q_err, out=self._obs
        )

    # ------------------------------------------------------------------------------------
    # rendering
    # ------------------------------------------------------------------------------------
    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None or self._renderer_model is not self.model:
            if self._renderer is not None:
                self._renderer.close()
            w, h = self.render_size
            self._renderer = mujoco.Renderer(self.model, height=h, width=w)
            self._renderer_model = self.model
        self._renderer.update_scene(self.data, camera=self.camera)
        return self._renderer.render()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
