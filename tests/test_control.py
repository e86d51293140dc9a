import json

import numpy as np
import pytest

from kinocatch.control.impedance import CompliantController
from kinocatch.control.interceptor import hermite, run_scripted_episode, saturated_dls
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.world.env import CatchEnv
from kinocatch.world.throws import Throw

# a throw that lands far in front of the robot: nothing touches the arm for the first 0.5 s
FAR = Throw(
    p0=np.array([3.0, 1.5, 1.0]),
    v0=np.array([-1.0, 0.0, 1.0]),
    target=np.full(3, np.nan),
    flight_time=np.nan,
    spin=np.zeros(3),
)


@pytest.fixture(scope="module")
def env(params):
    e = CatchEnv(params, variants=["sphere_larger"], randomize=False)
    yield e
    e.close()


def _run(env, ctrl, times, q, qd, n_steps):
    env.reset(seed=0, options={"throw": FAR, "validate_throw": False})
    ctrl.reset(env, times, q, qd, t_c=10.0)
    far_obj = np.array([5.0, 5.0, 5.0, 0, 0, 0])
    errs = []
    for _ in range(n_steps):
        ctrl.step(env, far_obj)
        q_ref, _ = ctrl.reference_at(env.data.time)
        errs.append(np.abs(q_ref - env.data.qpos[env.scene.ix.arm_qpos]).max())
    return np.asarray(errs)


def test_holds_pose_against_gravity(env, params):
    home = np.asarray(params.env.arm.home_q)
    times = np.array([0.0, 2.0])
    ctrl = CompliantController(params.control)
    errs = _run(env, ctrl, times, np.stack([home, home]), np.zeros((2, 7)), 25)
    assert errs.max() < 0.01  # rad


def test_tracks_a_feasible_reference(env, params):
    home = np.asarray(params.env.arm.home_q)
    t = np.linspace(0, 1.0, 51)
    amp, w = 0.25, 2 * np.pi * 0.8  # peak 1.26 rad/s, 15.8 rad/s^2: inside the limits
    q = home + amp * (1 - np.cos(w * t))[:, None] * np.ones(7) * 0.5
    qd = amp * w * np.sin(w * t)[:, None] * np.ones(7) * 0.5
    ctrl = CompliantController(params.control, stiff=True)
    errs = _run(env, ctrl, t, q, qd, 45)
    assert errs.max() < 0.05


def test_stiffness_drops_in_soft_zone_and_on_contact(env, params):
    # the schedule's mechanics with a pre-contact softening (the paper profile has none: 1.0)
    c = params.control.model_copy(update={"soft_scale": 0.35})
    ctrl = CompliantController(c)
    assert ctrl.stiffness_scale(1.0, 0.5, None) == 1.0
    mid = ctrl.stiffness_scale(0.5 * (c.soft_outer_m + c.soft_inner_m), 0.5, None)
    assert c.soft_scale < mid < 1.0
    assert ctrl.stiffness_scale(0.05, 0.5, None) == pytest.approx(c.soft_scale)
    assert ctrl.stiffness_scale(0.05, 0.6, 0.55) == pytest.approx(c.contact_scale)
    assert ctrl.stiffness_scale(0.05, 0.55 + c.recover_s + c.recover_ramp_s + 0.1, 0.55) == 1.0
    assert CompliantController(c, stiff=True).stiffness_scale(0.05, 0.6, 0.55) == 1.0
    # the servo gains in the model follow the schedule
    env.reset(seed=0, options={"throw": FAR, "validate_throw": False})
    ix = env.scene.ix
    k0 = env.model.actuator_gainprm[ix.kp_act, 0].copy()
    home = np.asarray(params.env.arm.home_q)
    ctrl.reset(env, np.array([0.0, 2.0]), np.stack([home, home]), np.zeros((2, 7)), 10.0)
    palm, _ = env.palm_pose()
    ctrl.step(env, np.concatenate([palm + [0.05, 0, 0], np.zeros(3)]))
    np.testing.assert_allclose(env.model.actuator_gainprm[ix.kp_act, 0], k0 * c.soft_scale)
    np.testing.assert_allclose(env.model.actuator_biasprm[ix.kp_act, 1], -k0 * c.soft_scale)
    env.reset(seed=0, options={"throw": FAR, "validate_throw": False})
    np.testing.assert_allclose(env.model.actuator_gainprm[ix.kp_act, 0], k0)  # restored at reset


def _feasible_reference(params):
    home = np.asarray(params.env.arm.home_q)
    t = np.linspace(0, 1.0, 51)  # control grid (dt = 0.02 s)
    amp, w = 0.25, 2 * np.pi * 0.8
    q = home + amp * (1 - np.cos(w * t))[:, None] * np.ones(7) * 0.5
    qd = amp * w * np.sin(w * t)[:, None] * np.ones(7) * 0.5
    return t, q, qd


def test_joint_target_follows_a_feasible_reference_exactly(env, params):
    """On the control clock the commanded joint target is the reference itself."""
    t, q, qd = _feasible_reference(params)
    ctrl = CompliantController(params.control, stiff=True)
    env.reset(seed=0, options={"throw": FAR, "validate_throw": False})
    ctrl.reset(env, t, q, qd, t_c=10.0)
    far_obj = np.array([5.0, 5.0, 5.0, 0, 0, 0])
    errs = []
    for _ in range(40):
        ctrl.step(env, far_obj)
        q_ref, _ = ctrl.reference_at(env.command_time)
        errs.append(np.abs(q_ref - env.q_target).max())
    assert max(errs) < 1e-9


def test_joint_target_starting_late_catches_up(env, params):
    """Planning after a few steps: the target starts behind the reference and catches up."""
    t, q, qd = _feasible_reference(params)
    ctrl = CompliantController(params.control, stiff=True)
    env.reset(seed=0, options={"throw": FAR, "validate_throw": False})
    far_obj = np.array([5.0, 5.0, 5.0, 0, 0, 0])
    for _ in range(8):  # hold the start pose while the reference moves on
        env.step_command(env.q_target, 0.0)
    ctrl.reset(env, t, q, qd, t_c=10.0)
    errs = []
    for _ in range(35):
        ctrl.step(env, far_obj)
        q_ref, _ = ctrl.reference_at(env.command_time)
        errs.append(np.abs(q_ref - env.q_target).max())
    assert errs[0] > 0.02 and max(errs[-5:]) < 2e-3, np.round(errs, 4)


def test_hermite_meets_its_end_conditions():
    q0, v0, q1, v1 = np.zeros(7), np.ones(7), np.full(7, 0.5), np.full(7, 2.0)
    np.testing.assert_allclose(hermite(0.2, 0.2, 0.5, q0, v0, q1, v1), q0)
    np.testing.assert_allclose(hermite(0.5, 0.2, 0.5, q0, v0, q1, v1), q1)
    np.testing.assert_allclose(hermite(0.9, 0.2, 0.5, q0, v0, q1, v1), q1)  # held after
    h = 1e-6
    slope = hermite(0.5, 0.2, 0.5, q0, v0, q1, v1) - hermite(0.5 - h, 0.2, 0.5, q0, v0, q1, v1)
    np.testing.assert_allclose(slope / h, v1, rtol=1e-4)


def test_saturated_dls_keeps_the_limit_and_the_direction_when_it_can():
    rng = np.random.default_rng(0)
    J = rng.normal(size=(3, 7))
    target = np.array([1.0, -0.5, 0.3])
    qd = saturated_dls(J, target, limit=10.0, damping=1e-3)  # no joint near its limit
    np.testing.assert_allclose(J @ qd, target, atol=1e-4)
    qd = saturated_dls(J, 20 * target, limit=1.0, damping=1e-3)
    assert np.abs(qd).max() <= 1.0 + 1e-12
    # more speed along the target than scaling the unconstrained solution into the limits
    free = np.linalg.pinv(J) @ (20 * target)
    scaled = free / np.abs(free).max()
    u = target / np.linalg.norm(target)
    assert (J @ qd) @ u > (J @ scaled) @ u


def test_scripted_catcher_gives_at_contact(params):
    """The base planner's palm moves along the object's direction when the object arrives."""
    env = CatchEnv(params, variants=["sphere_larger"], randomize=False)
    info = run_scripted_episode(env, params.scripted, seed=3)
    m = info["metrics"]
    assert m["rel_contact_speed_m_s"] < 0.9 * m["incoming_speed_m_s"]
    assert info["plan"]["palm_speed_planned_m_s"] > 0.5 * params.scripted.contact_palm_speed_m_s
    env.close()


def test_scripted_reference_reaches_the_give_velocity_before_t_c(params):
    """From give_lead_s before t_c the reference moves at the give's joint velocity through
    the catch pose; the whole reference is read servo_lead_s ahead of the control clock."""
    from kinocatch.control.interceptor import ScriptedCatcher

    env = CatchEnv(params, variants=["sphere_larger"], randomize=False)
    _, info = env.reset(seed=3)
    c = ScriptedCatcher(params.scripted)
    plan = c.reset(env, info["x0"])
    s = params.scripted
    v = c.give_velocity()
    for t in (plan["t_c"] - s.give_lead_s + 1e-3, plan["t_c"] - 0.5 * s.give_lead_s):
        q, qd = c._reference(env, t - s.servo_lead_s)  # no contact yet: still approaching
        np.testing.assert_allclose(qd, v, atol=1e-9)
        np.testing.assert_allclose(q, plan["q_c"] + (t - plan["t_c"]) * v, atol=1e-9)
    q, qd = c._reference(env, plan["t_c"] - s.servo_lead_s)
    np.testing.assert_allclose(q, plan["q_c"], atol=1e-9)
    env.close()


def test_contact_is_sensed_by_the_hand_near_the_recorded_first_contact(params):
    """The tactile reading that methods react to fires within a control step of the
    simulator's recorded first contact, and not before it."""
    from kinocatch.methods.scripted import ScriptedMethod
    from kinocatch.world.env import CatchEnv

    env = CatchEnv(params, variants=["sphere_larger"])
    method = ScriptedMethod(params)
    obs, info = env.reset(seed=5)
    method.reset(env, obs, info)
    sensed, done = None, False
    while not done:
        obs, _, term, trunc, _ = method.step(env, obs)
        if sensed is None:
            sensed = env.sensed_touch(params.control.touch_threshold_n)
        done = term or trunc
    first = env.rec.first_contact_t
    assert first is not None and sensed is not None
    assert first <= sensed <= first + env.dt
    assert env.sensed_touch(1e9) is None  # a threshold no touch reaches


def test_hand_preshape_is_the_validation_choice():
    """params.yaml's pre-shape and closing distance are studies/hand_closure.py's choice, and
    that choice follows the study's rule on its own rows (ours catches most, then softest)."""
    res = json.loads((REPO_ROOT / "studies/results/hand_closure.json").read_text())
    c = load_params(profile="paper").control
    assert (c.preshape_synergy, c.close_distance_m) == (
        res["best"]["preshape_synergy"],
        res["best"]["close_distance_m"],
    )
    top = max(r["ours"]["success_rate"] for r in res["settings"])
    kept = [
        r
        for r in res["settings"]
        if (r["preshape_synergy"], r["close_distance_m"])
        == (c.preshape_synergy, c.close_distance_m)
    ]
    assert len(kept) == 1 and kept[0]["ours"]["success_rate"] == top
    assert kept[0]["ours"]["peak_contact_force_n"] == min(
        r["ours"]["peak_contact_force_n"]
        for r in res["settings"]
        if r["ours"]["success_rate"] == top
    )
