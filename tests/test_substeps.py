"""The substeps in C: the same world as an ``mj_step`` loop, and sensors that read the same
contact forces as ``mj_contactForce`` contact by contact."""

import mujoco
import numpy as np
import pytest

from kinocatch.learn.actions import wrap_action_mode
from kinocatch.world.assets import SceneIndex
from kinocatch.world.env import CatchEnv
from kinocatch.world.metrics import ContactMonitor
from kinocatch.world.substeps import STATE_SPEC, SubstepPhysics


def _loop_run(samples: list | None = None):
    """``SubstepPhysics.run`` as a Python loop of ``mj_step`` (the reference), optionally
    recording the ContactMonitor's reading beside the sensors' after every substep."""

    def run(self, model, data, nstep):
        states = np.empty((nstep, self._nstate))
        sensors = np.empty((nstep, self._nsensor))
        monitor = None
        if samples is not None:
            ix = SceneIndex(model)
            monitor = ContactMonitor(model, ix.geom_class, ix.object_geom)
        for i in range(nstep):
            mujoco.mj_step(model, data)
            mujoco.mj_getState(model, data, states[i], STATE_SPEC)
            sensors[i] = data.sensordata
            if monitor is not None:
                samples.append((monitor.sample(data), sensors[i].copy(), self.layout))
        return states, sensors

    return run


def _episodes(params, n: int):
    env = wrap_action_mode(CatchEnv(params), "residual", params.train)
    rng = np.random.default_rng(3)
    out = []
    for seed in range(n):
        obs, _ = env.reset(seed=seed)
        trace, done = [obs], False
        while not done:
            obs, r, term, trunc, _ = env.step(rng.normal(0.0, 0.1, env.action_space.shape))
            trace += [obs, np.float64(r)]
            done = term or trunc
        out.append((trace, env.unwrapped.rec.arrays()))
    return out


def test_rollout_leaves_the_world_where_an_mj_step_loop_does(params, monkeypatch):
    fast = _episodes(params, 4)
    monkeypatch.setattr(SubstepPhysics, "run", _loop_run())
    slow = _episodes(params, 4)
    for (ta, ra), (tb, rb) in zip(fast, slow, strict=True):
        assert len(ta) == len(tb) and all(np.array_equal(x, y) for x, y in zip(ta, tb, strict=True))
        assert ra.keys() == rb.keys()
        assert all(np.array_equal(ra[k], rb[k]) for k in ra)
    assert any(r["force_n"].max() > 1.0 for _, r in fast), "no contact: nothing was compared"


def test_contact_sensors_read_the_contact_force_computation(params, monkeypatch):
    samples: list = []
    monkeypatch.setattr(SubstepPhysics, "run", _loop_run(samples))
    _episodes(params, 6)
    n_contact = 0
    for s, se, L in samples:
        f = se[L.robot_force] + se[L.pedestal_force]
        ref = np.linalg.norm(s.force_robot)
        assert np.linalg.norm(f) == pytest.approx(ref, rel=1e-9, abs=1e-9)
        found = {k: se[a] for k, a in L.found.items()}
        assert (found["hand"] > 0) == s.hand
        assert (found["robot"] - found["hand"] + found["pedestal"] > 0) == s.arm
        assert (found["floor"] > 0) == s.floor
        n_contact += ref > 1.0
    assert n_contact > 100, f"only {n_contact} substeps with robot contact force"


def test_substeps_need_at_least_one_step(params):
    env = CatchEnv(params)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="nstep"):
        env.scene.physics.run(env.model, env.data, 0)


def _record_one_by_one(rec, states, sensors, L, near):
    """The substep record sample by sample with numpy 3-vectors (the reference of the
    float-arithmetic :func:`record_substeps`)."""
    import math

    from kinocatch.world.metrics import NO_CONTACT, ContactSample

    f = sensors[:, L.found_cols]
    touching = (f[:, 0] + f[:, 2] + f[:, 3]) > 0
    for i in range(len(states)) if near else np.flatnonzero(touching):
        st, se = states[i], sensors[i]
        s = NO_CONTACT
        if touching[i]:
            s = ContactSample(
                se[L.robot_force] + se[L.pedestal_force],
                hand=bool(f[i, 1] > 0),
                arm=bool(f[i, 0] - f[i, 1] + f[i, 2] > 0),
                floor=bool(f[i, 3] > 0),
            )
        ov, pv = st[L.obj_vel], se[L.palm_vel]
        rel_n = -float((ov - pv).dot(se[L.palm_normal]))
        rec.add(
            st[0],
            s,
            float(ov[2]),
            math.dist(ov, pv),
            math.dist(st[L.obj_pos], se[L.palm_pos]),
            rel_n,
            math.hypot(*ov),
        )


def test_record_substeps_matches_the_sample_by_sample_record(params):
    from kinocatch.world.metrics import EpisodeRecorder
    from kinocatch.world.substeps import record_substeps

    env = wrap_action_mode(CatchEnv(params), "residual", params.train)
    base = env.unwrapped
    fast, ref = EpisodeRecorder(), EpisodeRecorder()
    rng = np.random.default_rng(5)
    contacts = 0
    for seed in range(3):
        env.reset(seed=seed)
        done = False
        while not done:
            _, _, term, trunc, _ = env.step(rng.normal(0.0, 0.1, env.action_space.shape))
            done = term or trunc
            states, sensors = base._substeps
            L = base.scene.physics.layout
            for near in (False, True):
                out = record_substeps(fast, states, sensors, L, near)
                _record_one_by_one(ref, states, sensors, L, near)
                contacts += out[0] > 0
    a, b = fast.arrays(), ref.arrays()
    for k in a:
        if k == "rel_normal":  # a dot product: numpy's may fuse multiply-adds on some hosts
            np.testing.assert_allclose(a[k], b[k], rtol=1e-12, atol=1e-12)
        else:
            assert np.array_equal(a[k], b[k]), k
    assert fast.first_contact_t == ref.first_contact_t
    assert contacts > 0, "no contact: the force path was not compared"
