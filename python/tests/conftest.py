"""Shared helpers of the crowdwalk pytest suite (run by ctest: python/CMakeLists.txt sets
PYTHONPATH to the built module, CROWDWALK_EXE to the program, CROWDWALK_SOLVE_REFERENCE to the
C++ solve helper)."""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def tool(name):
    """The path of a built program given by ctest's environment; a missing one fails the test."""
    path = os.environ.get(name)
    if not path or not pathlib.Path(path).is_file():
        pytest.fail(f"{name}: expected the path of a built program in the environment (run from ctest), got {path!r}")
    return path


def run_program(*args, check=True):
    """Runs a program; returns the CompletedProcess (text)."""
    done = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    if check and done.returncode != 0:
        pytest.fail(f"{' '.join(map(str, args))}: exit code {done.returncode}\n{done.stderr}")
    return done


@pytest.fixture
def repo():
    return REPO
