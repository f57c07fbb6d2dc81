"""examples/python/steer_away.py: its policy steers away from the nearest person (checked on
planted observations), and the script runs briefly and writes a PNG."""

import importlib.util
import subprocess
import sys

import numpy as np

import crowdwalk
from conftest import REPO

SCRIPT = REPO / "examples/python/steer_away.py"


def load_example():
    spec = importlib.util.spec_from_file_location("steer_away", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def observation(com, people):
    n = 4
    obs = {"robot": np.zeros(10), "people": np.zeros((n, 6)), "people_mask": np.zeros(n, bool)}
    obs["robot"][0:2] = com
    for i, p in enumerate(people):
        obs["people"][i, 0:2] = p
        obs["people_mask"][i] = True
    return obs


def test_the_policy_steers_away_from_the_nearest_person():
    example = load_example()
    nominal = np.array([0.5, 0.0])
    # nobody near: the nominal reference
    assert np.array_equal(example.steer_away(observation([0, 0], [[5.0, 0.0]]), nominal), nominal)
    # the nearest person ahead and to the left: the robot turns right (vy < 0), no faster than nominal
    v = example.steer_away(observation([0, 0], [[1.0, 0.5], [3.0, -0.5]]), nominal)
    assert v[1] < 0.0 and np.linalg.norm(v) <= np.linalg.norm(nominal) + 1e-12
    # the one on the right is nearer: it turns left
    v = example.steer_away(observation([0, 0], [[1.0, 0.9], [1.0, -0.4]]), nominal)
    assert v[1] > 0.0


def test_the_script_runs_and_writes_a_png(tmp_path):
    out = tmp_path / "walk.png"
    done = subprocess.run([sys.executable, str(SCRIPT), "--scenario", str(REPO / "scenarios/crowd-demo.yaml"),
                           "--seed", "1", "--duration", "4", "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "40 steps" in done.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_policy_changes_the_walk():
    example = load_example()
    scenario = crowdwalk.Scenario.load(REPO / "scenarios/crowd-demo.yaml")
    steered, _ = example.drive(scenario, 1)
    plain = crowdwalk.run(scenario, seed=1, frame=False)
    assert not np.array_equal(steered.trace["ref_vy"], plain.trace["ref_vy"])
    assert np.any(steered.trace["ref_vy"] != 0.0)


def test_a_bad_scenario_is_exit_code_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot:\n  foo: 1\n")
    done = subprocess.run([sys.executable, str(SCRIPT), "--scenario", str(bad), "--out", str(tmp_path / "x.png")],
                          capture_output=True, text=True)
    assert done.returncode == 2
    assert "unknown key 'robot.foo'" in done.stderr and not (tmp_path / "x.png").exists()
