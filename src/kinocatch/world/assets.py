"""Assets and scene: the xArm7 + hand MJCF, the thrown object, the floor and physics options.

The robot is written by hand in ``assets/xarm7_hand.xml``; :func:`build_spec` loads it with
``mujoco.MjSpec``, overwrites every number that ``params.yaml`` owns (gains, limits, contact
parameters, physics options), and adds the floor, lights, cameras and one free-flying object.
One compiled model per object variant.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import mujoco
import numpy as np

from kinocatch.params import REPO_ROOT, Params
from kinocatch.world.objects import ObjectVariant

ROBOT_XML = REPO_ROOT / "assets" / "xarm7_hand.xml"

ARM_JOINTS = tuple(f"joint{i}" for i in range(1, 8))
ARM_BODIES = ("link_base", "link1", "link2", "link3", "link4", "link5", "link6", "link7")
FINGERS = ("ff", "mf", "rf", "lf", "th")
HAND_JOINTS = tuple(f"{f}_j{k}" for f in FINGERS for k in (1, 2, 3))
SYNERGY_TENDONS = tuple(f"{f}_syn" for f in FINGERS)
FINGERTIP_SITES = tuple(f"{f}_tip" for f in FINGERS)
ARM_KP_ACTUATORS = tuple(f"kp{i}" for i in range(1, 8))
ARM_KV_ACTUATORS = tuple(f"kv{i}" for i in range(1, 8))
HAND_ACTUATORS = tuple(f"{f}_act" for f in FINGERS)
OBJECT_BODY = "object"
OBJECT_GEOM = "object_geom"
FLOOR_GEOM = "floor"
PALM_SITE = "palm"

_INTEGRATORS = {
    "Euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "RK4": mujoco.mjtIntegrator.mjINT_RK4,
}
_CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}
_GEOMS = {
    "box": mujoco.mjtGeom.mjGEOM_BOX,
    "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
    "ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID,
    "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
    "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE,
}

#: nominal object mass used at compile time; the env rescales mass and inertia per episode
NOMINAL_OBJECT_MASS = 0.05


def _pad(vals, n: int = 10) -> list[float]:
    out = [0.0] * n
    out[: len(vals)] = list(vals)
    return out


def build_spec(params: Params, variant: ObjectVariant | None) -> mujoco.MjSpec:
    """The scene as an ``MjSpec`` (not compiled): robot from params, floor, and ``variant``."""
    if not ROBOT_XML.exists():
        raise FileNotFoundError(f"robot MJCF not found: {ROBOT_XML}")
    spec = mujoco.MjSpec.from_file(str(ROBOT_XML))
    e = params.env
    spec.modelname = f"kinocatch_{variant.name if variant else 'robot'}"

    # physics options
    spec.option.timestep = e.timestep_s
    spec.option.integrator = _INTEGRATORS[e.integrator]
    spec.option.cone = _CONES[e.cone]
    spec.option.impratio = e.impratio
    spec.option.gravity = list(e.gravity)
    _set_robot(spec, params)
    _add_scene(spec)
    if variant is not None:
        _add_object(spec, params, variant)
        _add_substep_sensors(spec)
    return spec


def _set_robot(spec: mujoco.MjSpec, params: Params) -> None:
    """Arm servos and limits, hand synergy actuators and the hand's contact parameters."""
    e = params.env
    # arm: impedance servos, torque limits, velocity limits are enforced by the env / controller
    arm = e.arm
    for i, jn in enumerate(ARM_JOINTS):
        j = spec.joint(jn)
        j.actfrclimited = mujoco.mjtLimited.mjLIMITED_TRUE
        j.actfrcrange = [-arm.torque_limit_nm[i], arm.torque_limit_nm[i]]
        kp = spec.actuator(ARM_KP_ACTUATORS[i])
        kp.gainprm = _pad([arm.kp[i]])
        kp.biasprm = _pad([0.0, -arm.kp[i], 0.0])
        kp.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        kp.ctrlrange = list(j.range)
        kv = spec.actuator(ARM_KV_ACTUATORS[i])
        kv.gainprm = _pad([arm.kv[i]])
        kv.biasprm = _pad([0.0, 0.0, -arm.kv[i]])
        kv.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        kv.ctrlrange = [-arm.vel_limit_rad_s, arm.vel_limit_rad_s]

    # hand: compliant synergies
    h = e.hand
    for jn in HAND_JOINTS:
        j = spec.joint(jn)
        j.damping = [h.damping, 0.0, 0.0]
        j.armature = h.armature
    for an in HAND_ACTUATORS:
        a = spec.actuator(an)
        a.gainprm = _pad([h.kp])
        a.biasprm = _pad([0.0, -h.kp, 0.0])
        a.ctrlrange = [h.open_synergy, h.closed_synergy]
        a.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        a.forcerange = [-h.force_limit_nm, h.force_limit_nm]
    c = e.contact
    for g in spec.geoms:
        if g.name and (g.name.startswith(FINGERS) or g.name in ("palm", "hand_mount")):
            g.solref = list(c.hand_solref)
            g.solimp = _pad(list(c.hand_solimp), 5)[:5]
            g.friction = list(c.hand_friction)


def _add_scene(spec: mujoco.MjSpec) -> None:
    """The floor, the lights and the cameras."""
    spec.add_texture(
        name="grid",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.82, 0.84, 0.86],
        rgb2=[0.72, 0.74, 0.76],
        width=512,
        height=512,
    )
    spec.add_material(name="grid", texrepeat=[8, 8], reflectance=0.05).textures[
        mujoco.mjtTextureRole.mjTEXROLE_RGB
    ] = "grid"
    wb = spec.worldbody
    wb.add_geom(
        name=FLOOR_GEOM,
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[6.0, 6.0, 0.1],
        material="grid",
        contype=1,
        conaffinity=2,
    )
    wb.add_light(pos=[1.0, -1.0, 3.0], dir=[-0.3, 0.3, -1.0], diffuse=[0.7, 0.7, 0.7])
    wb.add_light(pos=[2.0, 1.5, 2.5], dir=[-0.6, -0.4, -1.0], diffuse=[0.4, 0.4, 0.4])
    wb.add_camera(name="side", pos=[0.9, -1.9, 0.9], xyaxes=[1, 0.35, 0, -0.1, 0.3, 0.95])
    wb.add_camera(name="front", pos=[2.2, -0.9, 1.2], xyaxes=[0.4, 0.92, 0, -0.35, 0.15, 0.92])
    # a narrow camera beside the catch zone that keeps the hand in view: the catch itself
    wb.add_camera(
        name="closeup",
        pos=[0.75, -0.75, 0.75],
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TARGETBODY,
        targetbody="hand",
        fovy=28.0,
    )


def _add_object(spec: mujoco.MjSpec, params: Params, variant: ObjectVariant) -> None:
    """The thrown object: a free body with one geom of ``variant``'s shape."""
    c = params.env.contact
    body = spec.worldbody.add_body(name=OBJECT_BODY, pos=[2.5, 0.0, 1.0])
    body.add_freejoint(name="object_free")
    body.add_geom(
        name=OBJECT_GEOM,
        type=_GEOMS[variant.geom_type],
        size=_pad(variant.mj_size, 3)[:3],
        mass=NOMINAL_OBJECT_MASS,
        rgba=list(variant.rgba),
        contype=2,
        conaffinity=1,
        condim=c.object_condim,
        friction=list(c.object_friction),
        solref=list(c.object_solref),
        solimp=_pad(list(c.object_solimp), 5)[:5],
    )
    body.add_site(name="object_center", size=[0.004, 0, 0], rgba=[0, 0, 1, 1], group=4)


# the sensors every physics substep is read through (the env's contact and palm records):
# contact sensors between the object and the robot (its whole body tree, the hand's, and the
# pedestal) and the floor, with the number of contacts found and their net force, and the palm
# site's position, linear velocity and normal
CONTACT_SENSORS = {
    "robot": ("xbody", "link_base", "found force"),
    "hand": ("xbody", "hand", "found"),
    "pedestal": ("geom", "pedestal", "found force"),
    "floor": ("geom", FLOOR_GEOM, "found"),
}
PALM_SENSORS = {"pos": "framepos", "vel": "framelinvel", "normal": "framezaxis"}
# the hand's tactile reading: the net contact force on the hand's whole body tree from anything
# it touches, what a method may react to (the object-specific sensors above feed the metrics)
TOUCH_SENSOR = "hand_touch"
_OBJTYPES = {"xbody": mujoco.mjtObj.mjOBJ_XBODY, "geom": mujoco.mjtObj.mjOBJ_GEOM}
_CONTACT_DATA = {"found": 1, "force": 2}  # mjtConDataField bits
_NETFORCE = 3  # contact sensor reduction: one virtual contact with the net force


def _add_substep_sensors(spec: mujoco.MjSpec) -> None:
    for name, (kind, other, data) in CONTACT_SENSORS.items():
        sensor = spec.add_sensor(
            name=f"object_{name}_contact",
            type=mujoco.mjtSensor.mjSENS_CONTACT,
            objtype=mujoco.mjtObj.mjOBJ_BODY,
            objname=OBJECT_BODY,
            reftype=_OBJTYPES[kind],
            refname=other,
        )
        sensor.intprm[0] = sum(_CONTACT_DATA[f] for f in data.split())
        sensor.intprm[1] = _NETFORCE
        sensor.intprm[2] = 1
    touch = spec.add_sensor(
        name=TOUCH_SENSOR,
        type=mujoco.mjtSensor.mjSENS_CONTACT,
        objtype=_OBJTYPES["xbody"],
        objname="hand",
    )
    touch.intprm[0] = _CONTACT_DATA["force"]
    touch.intprm[1] = _NETFORCE
    touch.intprm[2] = 1
    for name, kind in PALM_SENSORS.items():
        spec.add_sensor(
            name=f"palm_{name}",
            type=getattr(mujoco.mjtSensor, f"mjSENS_{kind.upper()}"),
            objtype=mujoco.mjtObj.mjOBJ_SITE,
            objname=PALM_SITE,
        )


def build_model(params: Params, variant: ObjectVariant | None) -> mujoco.MjModel:
    """Compile the scene for one object variant (``None``: robot and floor only)."""
    model = build_spec(params, variant).compile()
    return model


def as_slice(idx) -> slice | np.ndarray:
    """A slice for consecutive indices (reads become views, not fancy-index copies), else ``idx``.

    For the address arrays of :class:`SceneIndex`: ``qpos[as_slice(ix.arm_qpos)]``.
    """
    idx = np.asarray(idx)
    if idx.size and np.array_equal(idx, np.arange(idx[0], idx[0] + idx.size)):
        return slice(int(idx[0]), int(idx[0]) + idx.size)
    return idx


@dataclass(frozen=True)
class SceneIndex:
    """Integer ids and address arrays into one compiled model, looked up once."""

    model: mujoco.MjModel

    def _ids(self, objtype, names) -> np.ndarray:
        return np.array([mujoco.mj_name2id(self.model, objtype, n) for n in names], dtype=int)

    @cached_property
    def arm_qpos(self) -> np.ndarray:
        return self.model.jnt_qposadr[self._ids(mujoco.mjtObj.mjOBJ_JOINT, ARM_JOINTS)]

    @cached_property
    def arm_dof(self) -> np.ndarray:
        return self.model.jnt_dofadr[self._ids(mujoco.mjtObj.mjOBJ_JOINT, ARM_JOINTS)]

    @cached_property
    def hand_dof(self) -> np.ndarray:
        return self.model.jnt_dofadr[self._ids(mujoco.mjtObj.mjOBJ_JOINT, HAND_JOINTS)]

    @cached_property
    def arm_range(self) -> np.ndarray:
        return self.model.jnt_range[self._ids(mujoco.mjtObj.mjOBJ_JOINT, ARM_JOINTS)].copy()

    @cached_property
    def tendons(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_TENDON, SYNERGY_TENDONS)

    @cached_property
    def kp_act(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_ACTUATOR, ARM_KP_ACTUATORS)

    @cached_property
    def kv_act(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_ACTUATOR, ARM_KV_ACTUATORS)

    @cached_property
    def hand_act(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_ACTUATOR, HAND_ACTUATORS)

    @cached_property
    def palm_site(self) -> int:
        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, PALM_SITE)

    @cached_property
    def tip_sites(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_SITE, FINGERTIP_SITES)

    @cached_property
    def object_body(self) -> int:
        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, OBJECT_BODY)

    @cached_property
    def object_geom(self) -> int:
        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, OBJECT_GEOM)

    @cached_property
    def floor_geom(self) -> int:
        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, FLOOR_GEOM)

    @cached_property
    def object_qpos(self) -> int:
        return int(self.model.jnt_qposadr[self.model.body_jntadr[self.object_body]])

    @cached_property
    def object_dof(self) -> int:
        return int(self.model.jnt_dofadr[self.model.body_jntadr[self.object_body]])

    def sensor_adr(self, name: str) -> int:
        """Address of sensor ``name`` in ``sensordata``."""
        i = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SENSOR, name)
        if i < 0:
            raise KeyError(f"the model has no sensor '{name}' (a scene without an object?)")
        return int(self.model.sensor_adr[i])

    @cached_property
    def geom_class(self) -> np.ndarray:
        """Per geom: 0 other, 1 hand, 2 arm link, 3 floor, 4 object."""
        m = self.model
        hand_root = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "hand")
        arm_ids = set(self._ids(mujoco.mjtObj.mjOBJ_BODY, ARM_BODIES).tolist())
        hand_ids = {hand_root}
        for b in range(m.nbody):  # bodies are ordered parent-before-child
            if m.body_parentid[b] in hand_ids:
                hand_ids.add(b)
        cls = np.zeros(m.ngeom, dtype=np.int8)
        for g in range(m.ngeom):
            b = m.geom_bodyid[g]
            if b in hand_ids:
                cls[g] = 1
            elif b in arm_ids or (b == 0 and g != self.floor_geom and m.geom_contype[g]):
                cls[g] = 2  # arm links and the pedestal
        cls[self.floor_geom] = 3
        if self.object_geom >= 0:
            cls[self.object_geom] = 4
        return cls
