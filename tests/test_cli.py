"""The command line refuses bad input up front: exit code 2, one line on stderr, no work."""

import subprocess
import sys

import pytest

from kinocatch.cli import method_names, profile_names, variant_names

BAD = [
    (["--method", "fastest"], "--method"),
    (["--variant", "teapot_huge"], "--variant"),
    (["--x0", "1", "2", "3"], "--x0"),
    (["--x0", "2.4", "0.1", "1.1", "-3.6", "nan", "1.9"], "--x0"),
    (["--x0", "2.4", "0.1", "inf", "-3.6", "0.1", "1.9"], "--x0"),
    (["--seed", "-3"], "--seed"),
    (["--video", "catch.avi"], "--video"),
    (["--profile", "huge"], "--profile"),
]


def _cli(args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "kinocatch", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=120,
    )


@pytest.mark.parametrize("args,names", BAD)
def test_bad_input_is_refused_in_one_line(args, names, tmp_path):
    r = _cli(args, tmp_path)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and names in lines[0], r.stderr
    assert "Traceback" not in r.stderr and r.stdout == ""
    assert list(tmp_path.iterdir()) == []  # nothing written (no video, no partial file)


def test_help_lists_methods_variants_and_profiles(params):
    r = _cli(["--help"], None)
    assert r.returncode == 0
    text = " ".join(r.stdout.split())
    for name in method_names() + variant_names(params) + profile_names():
        assert name in text, name


def test_variant_names_are_the_envs(params, variants):
    assert variant_names(params) == list(variants)
