"""Sweeps from Python: crowdwalk.sweep runs a sweep file as `crowdwalk sweep` does (the same
runs.csv, timings aside, and the same sweep hash in the manifest); read_sweep reads a folder the
CLI wrote into arrays equal to its runs.csv; a folder whose runs.csv was edited is refused."""

import json

import numpy as np
import pytest

import crowdwalk
from conftest import REPO, TIMING_SUMMARY_KEYS, expect_columns_equal_file, read_csv_text, run_program, tool

SMOKE = REPO / "scenarios/smoke-sweep.yaml"


def timing(name):
    return name in TIMING_SUMMARY_KEYS  # the declared timing fields are runs.csv columns too


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    base = tmp_path_factory.mktemp("sweeps")
    run_program(tool("CROWDWALK_EXE"), "sweep", SMOKE, "--out", base / "cli", "--jobs", "2")
    ours = crowdwalk.sweep(SMOKE, base / "py", jobs=2, frame=False)
    return base / "cli", base / "py", ours


def test_sweep_equals_the_cli(folders):
    cli, py, ours = folders
    h1, r1 = read_csv_text(cli / "runs.csv")
    h2, r2 = read_csv_text(py / "runs.csv")
    assert h1 == h2 and len(r1) == len(r2) == 12
    keep = [i for i, h in enumerate(h1) if not timing(h)]
    assert [[r[i] for i in keep] for r in r1] == [[r[i] for i in keep] for r in r2]
    m1 = json.loads((cli / "manifest.json").read_text())
    assert ours.manifest["sweep_hash"] == m1["sweep_hash"] and ours.manifest["complete"]
    assert ours.manifest["crowd_files"] == m1["crowd_files"]


def test_read_sweep_equals_runs_csv(folders):
    cli, _, _ = folders
    s = crowdwalk.read_sweep(cli, frame=False)
    expect_columns_equal_file(s.runs, cli / "runs.csv")
    assert s.manifest == json.loads((cli / "manifest.json").read_text())
    assert set(np.unique(s.runs["strategy"])) == {"emergency-stop", "relaxed-collisions"}
    pandas = pytest.importorskip("pandas")
    frame = crowdwalk.read_sweep(cli).runs
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 12


def test_an_edited_runs_csv_is_refused(folders, tmp_path):
    import shutil

    cli, _, _ = folders
    copy = tmp_path / "edited"
    shutil.copytree(cli, copy)
    text = (copy / "runs.csv").read_text().splitlines(keepends=True)
    (copy / "runs.csv").write_text("".join(text[:-1]))  # one run deleted by hand
    with pytest.raises(crowdwalk.Error, match=r"runs.csv: expected the runs.csv recorded in manifest.json"):
        crowdwalk.read_sweep(copy)


def test_bad_sweep_file_raises_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("grid:\n  strategy: []\n")
    with pytest.raises(crowdwalk.Error) as raised:
        crowdwalk.sweep(bad, tmp_path / "out")
    cli = run_program(tool("CROWDWALK_EXE"), "sweep", bad, "--out", tmp_path / "out2", check=False)
    assert cli.returncode == 2
    assert f"crowdwalk: error: {raised.value}" in cli.stderr
    with pytest.raises(crowdwalk.Error, match="manifest.json"):
        crowdwalk.read_sweep(tmp_path)
