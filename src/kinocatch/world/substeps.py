"""One control period of physics in C: ``mujoco.rollout`` steps a world's own ``MjData`` through
its substeps and returns every substep's state and sensor values as arrays.

The env reads the impact metrics at every substep (the force peak lasts a few milliseconds).
Stepping in a Python loop and reading MuJoCo's contacts after each substep costs more than the
physics itself; here the loop runs in C and the readings come from the scene's sensors
(:data:`kinocatch.world.assets.CONTACT_SENSORS` and ``PALM_SENSORS``). The rollout runs on the
world's own data and starts from its solver warm start, so the data ends exactly where the
same substeps of ``mj_step`` would leave it (tested).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import rollout

from kinocatch.world.assets import CONTACT_SENSORS, PALM_SENSORS, TOUCH_SENSOR, SceneIndex
from kinocatch.world.metrics import EpisodeRecorder

STATE_SPEC = mujoco.mjtState.mjSTATE_FULLPHYSICS
_CONTROL_SPEC = int(mujoco.mjtState.mjSTATE_CTRL)


@dataclass(frozen=True)
class SubstepLayout:
    """Where each reading sits in a substep's state row and sensor row."""

    time: int
    obj_pos: slice
    obj_vel: slice
    found: dict[str, int]  # contacts found, per contact sensor
    found_cols: list[int]  # the same, as columns: robot, hand, pedestal, floor
    robot_force: slice
    pedestal_force: slice
    palm_pos: slice
    palm_vel: slice
    palm_normal: slice
    touch_force: slice  # the hand's tactile sensor (net force on the hand, N)
    record_sensors: np.ndarray  # sensor columns a recorded substep reads (record_substeps' order)
    record_states: np.ndarray  # state columns it reads: time, object position and velocity

    @classmethod
    def of(cls, model: mujoco.MjModel, ix: SceneIndex) -> SubstepLayout:
        # a FULLPHYSICS state row is [time, qpos, qvel, ...]
        nq = model.nq
        oq, od = 1 + ix.object_qpos, 1 + nq + ix.object_dof
        adr = {n: ix.sensor_adr(f"object_{n}_contact") for n in CONTACT_SENSORS}
        palm = {n: ix.sensor_adr(f"palm_{n}") for n in PALM_SENSORS}
        found = [adr["robot"], adr["hand"], adr["pedestal"], adr["floor"]]
        vec3 = [adr["robot"] + 1, adr["pedestal"] + 1, palm["pos"], palm["vel"], palm["normal"]]
        return cls(
            time=0,
            obj_pos=slice(oq, oq + 3),
            obj_vel=slice(od, od + 3),
            found=adr,
            found_cols=[adr["robot"], adr["hand"], adr["pedestal"], adr["floor"]],
            robot_force=slice(adr["robot"] + 1, adr["robot"] + 4),
            pedestal_force=slice(adr["pedestal"] + 1, adr["pedestal"] + 4),
            palm_pos=slice(palm["pos"], palm["pos"] + 3),
            palm_vel=slice(palm["vel"], palm["vel"] + 3),
            palm_normal=slice(palm["normal"], palm["normal"] + 3),
            touch_force=slice(ix.sensor_adr(TOUCH_SENSOR), ix.sensor_adr(TOUCH_SENSOR) + 3),
            record_sensors=np.array(found + [a + k for a in vec3 for k in range(3)]),
            record_states=np.r_[0, oq : oq + 3, od : od + 3],
        )


class SubstepPhysics:
    """Runs ``nstep`` substeps of one world in C; owns the rollout's buffers."""

    def __init__(self, model: mujoco.MjModel, ix: SceneIndex):
        self.layout = SubstepLayout.of(model, ix)
        self._rollout = rollout.Rollout(nthread=0)
        self._nstate = mujoco.mj_stateSize(model, STATE_SPEC)
        self._x0 = np.empty((1, self._nstate))
        self._warm = np.empty((1, model.nv))
        self._nu, self._nsensor = model.nu, model.nsensordata
        self._buffers: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}

    def _buffers_for(self, nstep: int):
        if nstep not in self._buffers:
            self._buffers[nstep] = (
                np.empty((1, nstep, self._nu)),
                np.empty((1, nstep, self._nstate)),
                np.empty((1, nstep, self._nsensor)),
            )
        return self._buffers[nstep]

    def run(
        self, model: mujoco.MjModel, data: mujoco.MjData, nstep: int
    ) -> tuple[np.ndarray, np.ndarray]:
        """Step ``data`` ``nstep`` times with its current controls held.

        Returns the state rows (``nstep`` x FULLPHYSICS size) and sensor rows
        (``nstep`` x nsensordata) after each substep; they are overwritten by the next call.
        """
        if nstep < 1:
            raise ValueError(f"nstep must be >= 1, got {nstep}")
        control, state, sensors = self._buffers_for(nstep)
        mujoco.mj_getState(model, data, self._x0[0], STATE_SPEC)
        self._warm[0] = data.qacc_warmstart
        control[0] = data.ctrl
        self._rollout.rollout(
            [model],
            [data],
            self._x0,
            control,
            control_spec=_CONTROL_SPEC,
            skip_checks=True,
            nstep=nstep,
            initial_warmstart=self._warm,
            state=state,
            sensordata=sensors,
            chunk_size=1,
        )
        return state[0], sensors[0]


def record_substeps(
    rec: EpisodeRecorder,
    states: np.ndarray,
    sensors: np.ndarray,
    layout: SubstepLayout,
    near: bool,
) -> tuple[float, bool, bool, bool]:
    """Add the substeps to ``rec``: all of them when ``near``, else those with a contact.

    Returns the largest robot force on the object among them and whether the object touched
    the hand, the arm (links or pedestal) and the floor.

    The rows are read as Python floats (one gather per array) and combined with float
    arithmetic: on ten rows of 3-vectors that is faster than numpy's calls, and gives the
    numbers of :meth:`EpisodeRecorder.add` sample by sample.
    """
    L = layout
    found = L.found_cols  # robot, hand, pedestal, floor
    touching = sensors[:, found[0]] + sensors[:, found[2]] + sensors[:, found[3]] > 0
    if not near:  # far from the palm: only substeps with a contact are recorded
        if not np.logical_or.reduce(touching):
            return 0.0, False, False, False
        states, sensors = states[touching], sensors[touching]
    t, force, vz, rel_speed, dist, rel_n, speed = [], [], [], [], [], [], []
    hands, arms, floors = [], [], []
    dist_ = math.dist
    # per row: contacts found with the robot (r), hand (h), pedestal (pd), floor (fl); the
    # robot's and the pedestal's force (rx.., qx..); the palm's position, velocity, normal
    for (r, h, pd, fl, *f), (ti, ox, oy, oz, vx, vy, vz_) in zip(
        sensors[:, L.record_sensors].tolist(), states[:, L.record_states].tolist(), strict=True
    ):
        rx, ry, rz, qx, qy, qz, px, py, pz, wx, wy, wz, nx, ny, nz = f
        if r + pd + fl > 0:  # a contact: the robot's (links' and pedestal's) force on the object
            ax, ay, az = rx + qx, ry + qy, rz + qz
            force.append(math.sqrt(ax * ax + ay * ay + az * az))
            hand, arm, floor = h > 0, r - h + pd > 0, fl > 0
        else:
            force.append(0.0)
            hand = arm = floor = False
        t.append(ti)
        vz.append(vz_)
        ov, pv = (vx, vy, vz_), (wx, wy, wz)
        rel_speed.append(dist_(ov, pv))
        dist.append(dist_((ox, oy, oz), (px, py, pz)))
        rel_n.append(-((vx - wx) * nx + (vy - wy) * ny + (vz_ - wz) * nz))  # speed into the palm
        speed.append(math.hypot(vx, vy, vz_))
        hands.append(hand)
        arms.append(arm)
        floors.append(floor)
    rec.extend(t, force, vz, rel_speed, dist, rel_n, speed, hands, arms, floors)
    peak = 0.0
    for x in force:  # as max(peak, x) one by one
        if x > peak:
            peak = x
    return peak, any(hands), any(arms), any(floors)
