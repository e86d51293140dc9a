"""The evaluate stage's episode recorder: filmed frames per camera around first contact."""

import numpy as np

from kinocatch.report import eval_plots
from kinocatch.world.env import CatchEnv
from kinocatch.world.episodes import ScriptedMethod


def test_record_episode_films_each_camera_inside_the_window(params):
    method = ScriptedMethod(params)
    env = CatchEnv(
        params, variants=["sphere_larger"], render_mode="rgb_array", render_size=(48, 40)
    )
    row, rec, frames = eval_plots.record_episode(
        method, env, 5, cameras=("side", "closeup"), window=(-0.06, 0.1)
    )
    t_c = rec["first_contact_t"]
    assert t_c is not None and set(frames) == {"side", "closeup"}
    assert len(frames["side"]) == len(frames["closeup"]) >= 5
    for img, t in frames["closeup"]:
        assert img.shape == (40, 48, 3) and t_c - 0.06 <= t <= t_c + 0.1
    # the close-up sees something other than the scene camera
    assert not np.array_equal(frames["side"][0][0], frames["closeup"][0][0])
    _, _, few = eval_plots.record_episode(method, env, 5, cameras=("side",), n_frames=3)
    assert len(few["side"]) == 3
    assert eval_plots.first_catch(method, env, [5, 6, 7], max_tries=3) in (5, 6, 7, None)
    env.close()
