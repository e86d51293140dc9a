"""The replay export and the page writer, without a browser (tests/test_replay_page.py drives
the page in Chromium)."""

import base64
import json

import mujoco
import numpy as np
import pandas as pd
import pytest

from kinocatch.evaluation import replay
from kinocatch.methods.scripted import ScriptedMethod
from kinocatch.report.replay_page import replay_html
from kinocatch.world.env import CatchEnv


def _rows(a: list[bool], b: list[bool]) -> pd.DataFrame:
    seeds = list(range(100, 100 + len(a)))
    return pd.DataFrame(
        {
            "method": ["baseline"] * len(a) + ["ours"] * len(b),
            "seed": seeds + seeds,
            "success": a + b,
        }
    )


def test_one_throw_of_each_outcome_first_in_test_order():
    df = _rows([True, True, False, False, True, False], [True, False, True, False, False, True])
    got = replay.choose_throws(df, "baseline", "ours", 1)
    names = replay.outcome_names("baseline", "ours")
    assert got == [(100, names[0]), (101, names[1]), (102, names[2]), (103, names[3])]
    two = replay.choose_throws(df, "baseline", "ours", 2)
    assert [s for s, _ in two] == [100, 101, 104, 102, 105, 103]


def test_an_outcome_no_throw_has_is_left_out_and_an_unknown_method_named():
    df = _rows([True, True], [True, True])
    both = replay.outcome_names("baseline", "ours")[0]
    assert replay.choose_throws(df, "baseline", "ours", 3) == [(100, both), (101, both)]
    with pytest.raises(ValueError, match="promp"):
        replay.choose_throws(df, "baseline", "promp", 1)


def test_scene_geoms_are_the_visible_primitives_in_their_bodies(params):
    env = CatchEnv(params, randomize=False)
    env.reset(seed=3)
    m = env.unwrapped.model
    bodies = list(range(1, m.nbody))
    geoms = replay.scene_geoms(m, bodies)
    names = {g["name"] for g in geoms}
    assert {"palm", "floor", "object_geom", "link4_geom"} <= names
    for g in geoms:
        gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, g["name"])
        assert m.geom_group[gid] in replay.VISIBLE_GROUPS
        body = m.geom_bodyid[gid]
        assert g["body"] == (bodies.index(body) if body else -1)
        assert np.allclose(g["size"], m.geom_size[gid], atol=1e-5)
    env.close()


def test_a_replay_records_every_step_and_ends_as_the_episode_does(params):
    method = ScriptedMethod(params)
    env = method.make_env(params, randomize=True)
    rep = replay.record_replay(method, env, seed=11)
    n, nb = rep["steps"], len(rep["bodies"])
    pos = np.frombuffer(base64.b64decode(rep["pos"]), "<f4").reshape(n, nb, 3)
    quat = np.frombuffer(base64.b64decode(rep["quat"]), "<f4").reshape(n, nb, 4)
    assert len(rep["t"]) == len(rep["force_n"]) == len(rep["phase"]) == n
    assert np.all(np.diff(rep["t"]) > 0)
    assert np.allclose(np.linalg.norm(quat, axis=2), 1.0, atol=1e-5)
    base = env.unwrapped  # left at the episode's end
    obj = mujoco.mj_name2id(base.model, mujoco.mjtObj.mjOBJ_BODY, "object")
    assert np.allclose(pos[-1, rep["bodies"].index("object")], base.data.xpos[obj], atol=1e-5)
    assert rep["phase"] == sorted(rep["phase"])  # approach, then contact, then hold
    assert (max(rep["force_n"]) > 0) == (rep["first_contact_s"] is not None) == (1 in rep["phase"])
    env.close()


def test_the_page_holds_its_data_and_viewer_and_cannot_be_broken_by_the_data():
    data = {"methods": ["a", "b"], "throws": [{"seed": 1, "outcome": "</script><b>x", "runs": {}}]}
    html = replay_html(data)
    assert html.count("</script>") == 2  # the data's own '</' is escaped
    start = html.index('type="application/json">') + len('type="application/json">')
    payload = html[start : html.index("</script>", start)]
    assert json.loads(payload) == data
    with pytest.raises(ValueError, match="no throws"):
        replay_html({"throws": []})
