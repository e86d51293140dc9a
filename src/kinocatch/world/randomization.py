"""Domain randomization: observation, dynamics and control pipelines.

Each pipeline is switchable (``enabled`` in params) and draws its per-episode values from the
episode's own generator, so the same seed gives the same draws.  Dynamics draws are applied on top
of a snapshot of the nominal model taken at construction, and :meth:`DynamicsRandomizer.restore`
copies the snapshot back bit for bit, so nothing drifts across resets.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import mujoco
import numpy as np

from kinocatch.params import ControlRandomization, DynamicsRandomization, ObservationRandomization
from kinocatch.world.throws import ballistic_state

# --------------------------------------------------------------------------------------------
# dynamics
# --------------------------------------------------------------------------------------------
_DYN_FIELDS = (
    "dof_damping",
    "dof_frictionloss",
    "dof_armature",
    "body_inertia",
    "body_mass",
    "geom_friction",
    "geom_solref",
    "actuator_gainprm",
    "actuator_biasprm",
)


class DynamicsRandomizer:
    """Per-episode multiplicative perturbation of a model's dynamics parameters.

    ``robot_bodies``/``robot_dofs`` restrict the inertia / joint perturbations to the robot.
    The thrown object's mass is not perturbed but drawn per episode: :meth:`apply` and
    :meth:`restore` take it as ``object_mass`` and scale the object's inertia with it
    (``object_body`` is required for that).  After changing the model, both recompute its
    derived constants (``mj_setConst``, on a scratch ``MjData``): MuJoCo's mass matrix uses
    them, so a model whose masses changed without it simulates with stale ones.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        cfg: DynamicsRandomization,
        robot_bodies,
        robot_dofs,
        object_body: int | None = None,
    ):
        self.model = model
        self.cfg = cfg
        self.robot_bodies = np.asarray(robot_bodies, dtype=int)
        self.robot_dofs = np.asarray(robot_dofs, dtype=int)
        self.object_body = object_body
        self.nominal = {f: getattr(model, f).copy() for f in _DYN_FIELDS}
        self.nominal_gravity = model.opt.gravity.copy()
        self._scratch = mujoco.MjData(model)  # mj_setConst's workspace

    def restore(self, object_mass: float | None = None) -> None:
        """Copy the nominal parameters back (exactly), then set the object's mass, if given."""
        self._copy_nominal()
        self._finish(object_mass)

    def _copy_nominal(self) -> None:
        for f, v in self.nominal.items():
            getattr(self.model, f)[:] = v
        self.model.opt.gravity[:] = self.nominal_gravity

    def _finish(self, object_mass: float | None) -> None:
        """Set the object's mass (inertia scaled with it) and recompute the derived constants."""
        if object_mass is not None:
            if self.object_body is None:
                raise ValueError("object_mass needs the randomizer's object_body")
            b, n = self.object_body, self.nominal
            self.model.body_mass[b] = object_mass
            self.model.body_inertia[b] = n["body_inertia"][b] * (object_mass / n["body_mass"][b])
        mujoco.mj_setConst(self.model, self._scratch)

    def apply(
        self, rng: np.random.Generator, object_mass: float | None = None
    ) -> dict[str, np.ndarray]:
        """Restore, draw and apply new factors, set the object's mass; returns the factors.

        The factors are empty if the randomization is disabled.
        """
        self._copy_nominal()
        if not self.cfg.enabled:
            self._finish(object_mass)
            return {}
        m, c = self.model, self.cfg
        dofs, bodies = self.robot_dofs, self.robot_bodies
        u = lambda r, n: rng.uniform(r[0], r[1], size=n)  # noqa: E731
        f = {
            "joint_damping": u(c.joint_damping_scale, dofs.size),
            "joint_friction": u(c.joint_friction_scale, dofs.size),
            "joint_armature": u(c.joint_armature_scale, dofs.size),
            "body_inertia": u(c.body_inertia_scale, bodies.size),
            "geom_friction": u(c.geom_friction_scale, m.ngeom),
            "actuator_gain": u(c.actuator_gain_scale, m.nu),
            "contact_solver": u(c.contact_solver_scale, m.ngeom),
        }
        m.dof_damping[dofs] *= f["joint_damping"]
        m.dof_frictionloss[dofs] *= f["joint_friction"]
        m.dof_armature[dofs] *= f["joint_armature"]
        m.body_inertia[bodies] *= f["body_inertia"][:, None]
        m.geom_friction[:, 0] *= f["geom_friction"]
        m.geom_solref[:, 0] *= f["contact_solver"]
        # one stiffness factor per actuator, applied to gain and bias alike (a servo whose gain
        # and bias disagree would also get a steady-state offset; see docs/design.md)
        m.actuator_gainprm[:, 0] *= f["actuator_gain"]
        m.actuator_biasprm[:, 1:3] *= f["actuator_gain"][:, None]
        self._finish(object_mass)
        return f


# --------------------------------------------------------------------------------------------
# observation
# --------------------------------------------------------------------------------------------
@dataclass
class ObservationDraw:
    proprio_delay: int
    vision_period: int
    vision_delay: int
    dropout_prob: float


class ObservationRandomizer:
    """Noisy, delayed, intermittent perception of the robot and the object.

    Proprioception (arm q/qd, hand synergy position/velocity) gets Gaussian noise and a delay of
    0-1 control steps.  Vision measures the object every ``vision_period`` steps with a latency of
    ``vision_delay`` steps and drops a measurement with ``dropout_prob``; between measurements the
    estimate is propagated ballistically from the last one (what a simple filter would do).
    """

    def __init__(self, cfg: ObservationRandomization, gravity, dt_control: float):
        self.cfg = cfg
        self.g = np.asarray(gravity, dtype=float)
        self._half_g = 0.5 * self.g
        self._g_xyz, self._half_g_xyz = self.g.tolist(), self._half_g.tolist()
        self.dt = dt_control

    def reset(
        self, rng: np.random.Generator, proprio: np.ndarray, obj: np.ndarray
    ) -> ObservationDraw:
        c = self.cfg
        self.rng = rng
        if c.enabled:
            draw = ObservationDraw(
                proprio_delay=int(
                    rng.integers(c.proprio_delay_steps[0], c.proprio_delay_steps[1] + 1)
                ),
                vision_period=int(
                    rng.integers(c.vision_period_steps[0], c.vision_period_steps[1] + 1)
                ),
                vision_delay=int(
                    rng.integers(c.vision_delay_steps[0], c.vision_delay_steps[1] + 1)
                ),
                dropout_prob=float(rng.uniform(*c.vision_dropout_prob)),
            )
        else:
            draw = ObservationDraw(0, 1, 0, 0.0)
        self.draw = draw
        n_arm = 7
        self.proprio_sigma = np.concatenate(
            [
                np.full(n_arm, c.arm_q_noise_rad),
                np.full(n_arm, c.arm_qd_noise_rad_s),
                np.full((proprio.size - 2 * n_arm) // 2, c.hand_q_noise_rad),
                np.full((proprio.size - 2 * n_arm) // 2, c.hand_qd_noise_rad_s),
            ]
        )
        self.obj_sigma = np.concatenate(
            [np.full(3, c.object_pos_noise_m), np.full(3, c.object_vel_noise_m_s)]
        )
        self.proprio_buf: deque = deque(
            [proprio.copy()] * (draw.proprio_delay + 1), maxlen=draw.proprio_delay + 1
        )
        # The object flies before launch too: the vision buffer holds its ballistic past, so the
        # first observations are as late as every later one (the reset's reading is a step at
        # t = 0 whose measurement is ``vision_delay`` steps old), never ahead of the object.
        n = draw.vision_delay + 1
        self.obj_buf: deque = deque(
            [ballistic_state(obj, -(n - k) * self.dt, self.g) for k in range(n)], maxlen=n
        )
        self.step_count = 0
        # the initial estimate: a (noisy) reading of the state one step before launch, which the
        # reset's reading propagates to t = 0
        self.estimate = self._noisy_obj(ballistic_state(obj, -self.dt, self.g))
        self.estimate_age = 0.0
        return draw

    def _noisy_obj(self, obj: np.ndarray) -> np.ndarray:
        if not self.cfg.enabled:
            return obj.copy()
        return obj + self.rng.normal(0.0, 1.0, 6) * self.obj_sigma

    def observe(self, proprio: np.ndarray, obj: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Perceived (proprio, object state) after one more control step."""
        self.step_count += 1
        self.proprio_buf.append(proprio.copy())
        self.obj_buf.append(obj.copy())
        p = self.proprio_buf[0]
        if self.cfg.enabled:
            noise = self.rng.normal(0.0, 1.0, p.size)
            noise *= self.proprio_sigma
            p = p + noise
        self.estimate_age += self.dt
        if self.step_count % self.draw.vision_period == 0 and not (
            self.draw.dropout_prob > 0 and self.rng.random() < self.draw.dropout_prob
        ):
            self.estimate = self._noisy_obj(self.obj_buf[0])
            self.estimate_age = self.draw.vision_delay * self.dt
        # ballistic propagation by the estimate's age: p + v a + (g / 2) a^2, v + g a (in floats:
        # numpy's per-call cost dominates on 3-vectors; the same operations, so the same bits)
        a = self.estimate_age
        px, py, pz, vx, vy, vz = self.estimate.tolist()
        (hx, hy, hz), (gx, gy, gz) = self._half_g_xyz, self._g_xyz
        est = np.array(
            [
                vx * a + px + hx * a * a,
                vy * a + py + hy * a * a,
                vz * a + pz + hz * a * a,
                gx * a + vx,
                gy * a + vy,
                gz * a + vz,
            ]
        )
        return p, est


# --------------------------------------------------------------------------------------------
# control
# --------------------------------------------------------------------------------------------
@dataclass
class ControlDraw:
    command_delay: int
    packet_loss_prob: float
    backlash: float
    gravity_tilt_rad: float
    gravity_tilt_axis: np.ndarray


class ControlRandomizer:
    """Command delay, packet loss, joint backlash, gravity tilt and timing jitter."""

    def __init__(self, cfg: ControlRandomization, frame_skip: int):
        self.cfg = cfg
        self.frame_skip = frame_skip

    def reset(self, rng: np.random.Generator, command: np.ndarray) -> ControlDraw:
        c = self.cfg
        self.rng = rng
        if c.enabled:
            phi = rng.uniform(0, 2 * np.pi)
            draw = ControlDraw(
                command_delay=int(
                    rng.integers(c.command_delay_steps[0], c.command_delay_steps[1] + 1)
                ),
                packet_loss_prob=float(rng.uniform(*c.packet_loss_prob)),
                backlash=float(rng.uniform(*c.backlash_rad)),
                gravity_tilt_rad=float(np.deg2rad(rng.uniform(0.0, c.gravity_tilt_deg))),
                gravity_tilt_axis=np.array([np.cos(phi), np.sin(phi), 0.0]),
            )
        else:
            draw = ControlDraw(0, 0.0, 0.0, 0.0, np.array([1.0, 0.0, 0.0]))
        self.draw = draw
        self.buf: deque = deque(
            [command.copy()] * (draw.command_delay + 1), maxlen=draw.command_delay + 1
        )
        self.applied = command.copy()
        self.backlash_state = command.copy()
        return draw

    def tilted_gravity(self, g: np.ndarray) -> np.ndarray:
        """``g`` rotated by the drawn tilt about a horizontal axis (Rodrigues)."""
        th, k = self.draw.gravity_tilt_rad, self.draw.gravity_tilt_axis
        g = np.asarray(g, dtype=float)
        return g * np.cos(th) + np.cross(k, g) * np.sin(th) + k * np.dot(k, g) * (1 - np.cos(th))

    def command(self, cmd: np.ndarray, n_backlash: int) -> np.ndarray:
        """The command that reaches the robot this step.

        Delayed by ``command_delay`` steps; a lost packet keeps the previous command; the first
        ``n_backlash`` entries (joint position targets) pass through a backlash dead band.
        """
        self.buf.append(cmd.copy())
        out = self.buf[0]
        if self.draw.packet_loss_prob > 0 and self.rng.random() < self.draw.packet_loss_prob:
            out = self.applied
        out = out.copy()
        b = self.draw.backlash / 2
        if b > 0:
            # dead band: the state follows x only when x leaves [s - b, s + b]
            s = self.backlash_state[:n_backlash]
            x = out[:n_backlash]
            gap = x - s  # s - x > b  <=>  x - s < -b (negation is exact)
            np.copyto(s, x - b, where=gap > b)
            np.copyto(s, x + b, where=gap < -b)
            x[:] = s
        self.applied = out
        return out

    def n_substeps(self) -> int:
        """Physics substeps in this control period (frame skip +- jitter)."""
        j = self.cfg.timing_jitter_substeps if self.cfg.enabled else 0
        if j == 0:
            return self.frame_skip
        return max(1, self.frame_skip + int(self.rng.integers(-j, j + 1)))
