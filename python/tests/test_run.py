"""A scenario from Python (Scenario.load / from_dict, crowdwalk.run) is the CLI's: the same
validation and messages, and the same run (summary.json, trace.csv, people.csv, plan.csv,
footsteps.csv) as `crowdwalk run`, on runs alone, through stored and generated crowds, a
reactive crowd (ORCA) and a UCY replay, with each kind of strategy, and on runs that end in a
collision and in a fall."""

import json

import numpy as np
import pytest

import crowdwalk
from conftest import REPO, TIMING_SUMMARY_KEYS, cli_run, expect_columns_equal_file, expect_same_run_files, run_program, tool

CASES = [
    ("scenarios/walk-alone.yaml", None, None),
    ("scenarios/crowd-demo.yaml", "emergency-stop", 1),
    ("scenarios/crowd-demo.yaml", "relaxed-collisions", 2),
    ("scenarios/paper-table3.yaml", "deferrable-stop", 3),
    ("scenarios/library/group.yaml", None, 2),           # a reactive crowd (ORCA) that sees the robot
    ("scenarios/library/zara01-window.yaml", None, 1),   # a UCY replay; the run ends in a fall
]


def args_of(strategy, seed):
    out = []
    if strategy is not None:
        out += ["--strategy", strategy]
    if seed is not None:
        out += ["--seed", str(seed)]
    return out


@pytest.mark.parametrize("path, strategy, seed", CASES)
def test_run_equals_the_cli(tmp_path, path, strategy, seed):
    scenario = crowdwalk.Scenario.load(REPO / path)
    run = crowdwalk.run(scenario, strategy=strategy, seed=seed, frame=False)
    theirs = cli_run(REPO / path, tmp_path / "cli", *args_of(strategy, seed))
    run.write(tmp_path / "py")
    expect_same_run_files(tmp_path / "py", theirs)
    # the summary dict and the tables in memory are the files' content
    summary = json.loads((theirs / "summary.json").read_text())
    summary.pop("rows")
    for key in TIMING_SUMMARY_KEYS:
        assert isinstance(run.summary.pop(key), float) and isinstance(summary.pop(key), float)
    assert run.summary == summary
    for name in ("trace", "plan", "footsteps") + (("people",) if (theirs / "people.csv").exists() else ()):
        expect_columns_equal_file(run.table(name), theirs / f"{name}.csv")


def test_a_collision_run_equals_the_cli(tmp_path):
    # The crowd-demo people with the robot walking blind (no strategy section): it collides.
    d = crowdwalk.Scenario.load(REPO / "scenarios/crowd-demo.yaml").to_dict()
    del d["strategy"]
    d["crowd"] = {"file": str(REPO / "scenarios/crowds/demo-seed1.csv")}
    path = tmp_path / "blind.yaml"
    path.write_text(json.dumps(d))  # JSON is YAML
    run = crowdwalk.run(crowdwalk.Scenario.from_dict(d, source=str(path)))
    assert run.summary["outcome"] == "collision" and run.summary["strategy"] is None
    run.write(tmp_path / "py")
    expect_same_run_files(tmp_path / "py", cli_run(path, tmp_path / "cli"))


def test_tables_are_dataframes_with_pandas_and_arrays_without():
    run = crowdwalk.run(REPO / "scenarios/walk-alone.yaml", frame=False)
    trace = run.trace
    assert isinstance(trace, dict) and trace["t"].dtype == np.float64 and trace["support"].dtype.kind == "U"
    assert len(trace["t"]) == run.summary["cycles"]
    pandas = pytest.importorskip("pandas")
    frame = crowdwalk.run(REPO / "scenarios/walk-alone.yaml", frame=True).trace
    assert isinstance(frame, pandas.DataFrame) and list(frame.columns) == list(trace)
    assert np.array_equal(frame["com_x"].to_numpy(), trace["com_x"])


def test_from_dict_reads_as_the_file():
    s = crowdwalk.Scenario.load(REPO / "scenarios/crowd-demo.yaml")
    again = crowdwalk.Scenario.from_dict(s.to_dict(), source=str(REPO / "scenarios/crowd-demo.yaml"))
    assert again.to_dict() == s.to_dict()
    assert again.use_strategy and again.strategy_name == "emergency-stop"
    a, b = crowdwalk.run(s, seed=4), crowdwalk.run(again, seed=4)
    assert np.array_equal(a.trace["com_x"], b.trace["com_x"])


BAD_FILES = [
    ("robot:\n  gravity: -1\n", None),
    ("robot:\n  foo: 1\n", None),
    ("simulation:\n  duration: 20\nsimulation:\n  seed: 1\n", None),
    ("simulation:\n  duration: 0.05\n", None),
    ("controller:\n  reference_velocity: [0.5]\n", None),
    ("crowd:\n  file: no-such-crowd.csv\n", None),
    ("strategy:\n  name: nope\n", None),
    ("[1, 2\n", None),
]


@pytest.mark.parametrize("text, _", BAD_FILES)
def test_bad_scenarios_raise_the_cli_message(tmp_path, text, _):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(crowdwalk.Error) as raised:
        crowdwalk.run(crowdwalk.Scenario.load(path))
    cli = run_program(tool("CROWDWALK_EXE"), "run", path, "--out", tmp_path / "out", check=False)
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"crowdwalk: error: {raised.value}"
    assert not (tmp_path / "out" / "summary.json").exists()


@pytest.mark.parametrize("strategy, seed", [("nope", None), (None, -1), (None, 2**64), (None, "x")])
def test_bad_overrides_raise_the_cli_message(tmp_path, strategy, seed):
    with pytest.raises(crowdwalk.Error) as raised:
        crowdwalk.run(REPO / "scenarios/walk-alone.yaml", strategy=strategy, seed=seed)
    cli = run_program(tool("CROWDWALK_EXE"), "run", REPO / "scenarios/walk-alone.yaml", "--out", tmp_path / "o",
                      *args_of(strategy, seed), check=False)
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"crowdwalk: error: --{raised.value}"


def test_from_dict_errors_name_the_key():
    with pytest.raises(crowdwalk.Error, match=r"^<dict>: unknown key 'robot.foo' \(expected one of: com_height"):
        crowdwalk.Scenario.from_dict({"robot": {"foo": 1}})
    with pytest.raises(crowdwalk.Error, match=r"^mine: simulation.duration: expected"):
        crowdwalk.Scenario.from_dict({"simulation": {"duration": -1}}, source="mine")
    with pytest.raises(ValueError):  # crowdwalk.Error is a ValueError; NaN is not a number of a file
        crowdwalk.Scenario.from_dict({"simulation": {"duration": float("nan")}})
