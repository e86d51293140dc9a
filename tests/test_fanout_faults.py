"""A worker that dies mid-call costs a retry, not the run; an error in a chunk stops it."""

import os
import signal
import sys

import pytest
from ray import cloudpickle

from kinocatch.runtime.fanout import Recipe, map_chunks


class _Counter:
    log_attrs = ("seen",)

    def __init__(self):
        self.seen: list[int] = []


def _square(obj, x: int, die_at: int, marker: str):
    """A seeded chunk: the worker process running chunk ``die_at`` kills itself, once."""
    if x == die_at and not os.path.exists(marker):
        open(marker, "w").close()
        os.kill(os.getpid(), signal.SIGKILL)
    obj.seen.append(x)
    return x * x


def _fails(obj, x: int):
    if x == 2:
        raise ValueError("an episode's own error")
    return x


@pytest.fixture(scope="module", autouse=True)
def _by_value():
    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers cannot import tests/
    yield
    cloudpickle.unregister_pickle_by_value(sys.modules[__name__])


def _run(tmp_path, die_at: int):
    obj = _Counter()
    chunks = [{"x": i, "die_at": die_at, "marker": str(tmp_path / "died")} for i in range(8)]
    out = map_chunks(obj, Recipe(_Counter), _square, chunks, [1] * 8, 2, progress=False)
    return out, obj.seen


@pytest.mark.slow
def test_a_killed_worker_is_restarted_and_the_rows_are_a_clean_runs(tmp_path):
    clean = _run(tmp_path / "a", die_at=-1)
    (tmp_path / "b").mkdir()
    faulty = _run(tmp_path / "b", die_at=3)
    assert (tmp_path / "b" / "died").exists()  # a worker did die in the middle
    assert faulty == clean == ([i * i for i in range(8)], list(range(8)))


@pytest.mark.slow
def test_an_error_inside_a_chunk_stops_the_call_at_once():
    with pytest.raises(Exception, match="an episode's own error"):
        map_chunks(_Counter(), Recipe(_Counter), _fails, [{"x": i} for i in range(4)], [1] * 4, 2)


_CHILD = """
import sys, time
from kinocatch.runtime.fanout import Recipe, _init_ray, map_chunks
import ray

def slow(obj, x):
    time.sleep(60)
    return x

class Obj:
    log_attrs = ()

_init_ray(2)
print(ray._private.worker._global_node.get_session_dir_path(), flush=True)
from ray import cloudpickle
cloudpickle.register_pickle_by_value(sys.modules[__name__])
map_chunks(Obj(), Recipe(Obj), slow, [{"x": i} for i in range(4)], [1] * 4, 2, progress=False)
"""


@pytest.mark.slow
def test_no_ray_process_outlives_a_stage_stopped_with_sigterm(tmp_path):
    import subprocess
    import time

    script = tmp_path / "stage.py"
    script.write_text(_CHILD)
    env = dict(os.environ, RAY_USAGE_STATS_ENABLED="0")
    proc = subprocess.Popen(
        [sys.executable, str(script)], stdout=subprocess.PIPE, text=True, env=env
    )
    session = proc.stdout.readline().strip()
    assert session, "the child did not start Ray"
    time.sleep(8)  # the fan-out is running
    proc.send_signal(signal.SIGTERM)
    proc.wait(timeout=120)

    def alive() -> list[str]:
        out = subprocess.run(["ps", "-eo", "args"], capture_output=True, text=True).stdout
        return [line for line in out.splitlines() if session in line]

    deadline = time.time() + 30
    while alive() and time.time() < deadline:
        time.sleep(1)
    assert alive() == [], alive()
