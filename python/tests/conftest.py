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


import crowdwalk  # noqa: E402

# Wall-clock timings, the only fields of a run that differ from one run of it to the next, as the
# declarations mark them (sim/run_metrics.hpp, sim/run_output.hpp).
TIMING_COLUMNS = {f["name"] for f in crowdwalk.TRACE_COLUMNS if f["kind"] == "timing"}
TIMING_SUMMARY_KEYS = {f["name"] for f in crowdwalk.RUN_FIELDS if f["kind"] == "timing"}


def cli_run(scenario_path, out, *args):
    """`crowdwalk run SCENARIO --out OUT ARGS...`; returns the folder."""
    run_program(tool("CROWDWALK_EXE"), "run", scenario_path, "--out", out, *args)
    return out


def read_csv_text(path):
    """A CSV file as (header, rows of cells), read with the csv module (not the module's reader)."""
    import csv

    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def expect_same_run_files(ours, theirs):
    """Two run folders hold the same run: every CSV equal cell by cell except the timing columns,
    summary.json equal except the timings; the files present are the same."""
    import json

    names = sorted(p.name for p in ours.iterdir())
    assert names == sorted(p.name for p in theirs.iterdir())
    for name in names:
        if name.endswith(".csv"):
            h1, r1 = read_csv_text(ours / name)
            h2, r2 = read_csv_text(theirs / name)
            assert h1 == h2, name
            assert len(r1) == len(r2), name
            keep = [i for i, h in enumerate(h1) if h not in TIMING_COLUMNS]
            for k, (a, b) in enumerate(zip(r1, r2)):
                assert [a[i] for i in keep] == [b[i] for i in keep], f"{name} row {k + 1}"
    s1 = json.loads((ours / "summary.json").read_text())
    s2 = json.loads((theirs / "summary.json").read_text())
    for key in TIMING_SUMMARY_KEYS:
        s1.pop(key), s2.pop(key)
    assert s1 == s2


def expect_columns_equal_file(columns, path):
    """{column: array} from the module equals the CSV file bit for bit (numbers) and text for text."""
    import numpy as np

    header, rows = read_csv_text(path)
    assert list(columns) == header
    for j, name in enumerate(header):
        if name in TIMING_COLUMNS:
            continue
        cells = [row[j] for row in rows]
        got = np.asarray(columns[name])
        assert len(got) == len(cells), name
        if got.dtype == np.float64:
            want = np.array([float(c) if c != "" else np.nan for c in cells])
            missing = np.isnan(want)
            assert np.array_equal(np.isnan(got), missing), name
            assert np.array_equal(got[~missing].view(np.uint64), want[~missing].view(np.uint64)), name  # bit for bit
        else:
            assert list(got) == cells, name
