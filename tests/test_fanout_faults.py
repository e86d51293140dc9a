"""A worker that dies mid-call costs a retry, not the run; an error in a chunk stops it."""

import os
import signal
import sys

import pytest
from ray import cloudpickle

from kinocatch.world.fanout import Recipe, map_chunks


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
