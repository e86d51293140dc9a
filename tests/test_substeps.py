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
