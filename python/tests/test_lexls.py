"""The solver from Python equals the C++ solve bit for bit on the shipped problems (the LexLS
walking problem and the 120 hierarchies of tests/data/mpc-sequence), cold, from the file's guess
and warm-started along the sequence; levels as arrays solve as the same hierarchy read from the
file; bad input raises crowdwalk.Error with the C++ message."""

import numpy as np
import pytest

import crowdwalk
from conftest import REPO, run_program, tool

LEXLS = REPO / "tests/data/lexls/walking_mpc_88vars_5levels.dat"
SEQUENCE = sorted((REPO / "tests/data/mpc-sequence").glob("*.dat"))


def bits(values):
    return ",".join(f"{b:016x}" for b in np.ascontiguousarray(values, dtype=np.float64).view(np.uint64))


def reference(mode, files):
    """The C++ solves: {file: (status, iterations, x, level_violation_sq, violation)} as bit strings."""
    out = run_program(tool("CROWDWALK_SOLVE_REFERENCE"), mode, *files).stdout
    lines = [line.split("\t") for line in out.splitlines()]
    assert [line[0] for line in lines] == [str(f) for f in files]
    return [(line[1], int(line[2]), line[3], line[4], line[5]) for line in lines]


def ours(result):
    return (result.status, result.iterations, bits(result.x), bits(result.level_violation_sq), bits(result.violation))


def test_sequence_files_are_shipped():
    assert LEXLS.is_file()
    assert len(SEQUENCE) == 120


def test_cold_solve_equals_cpp_bit_for_bit():
    files = [LEXLS] + SEQUENCE
    expected = reference("cold", files)
    for f, want in zip(files, expected):
        assert ours(crowdwalk.solve(crowdwalk.read_lexls(f))) == want, f


def test_solve_from_the_files_guess_equals_cpp():
    problem = crowdwalk.read_lexls(LEXLS)
    assert problem.solution_guess is not None and problem.working_set is not None
    (want,) = reference("guess", [LEXLS])
    got = crowdwalk.solve(problem, x0=problem.solution_guess, working_set=problem.working_set)
    assert ours(got) == want
    assert got.info["status"] == want[0]


def test_solver_keeps_its_warm_start_along_the_sequence():
    expected = reference("chain", SEQUENCE)
    solver = crowdwalk.Solver()
    warm_solves = 0
    previous = None
    for f, want in zip(SEQUENCE, expected):
        h = crowdwalk.read_lexls(f).hierarchy
        got = solver.solve(h)
        assert ours(got) == want, f
        if previous is not None and previous == (h.num_variables, h.num_rows):
            warm_solves += 1
        previous = (h.num_variables, h.num_rows)
    assert warm_solves > 60  # most of the sequence is warm-started (same sizes cycle to cycle)
    # Warm-starting changes the path: at least one solve takes another number of iterations
    # than cold (otherwise this test would not tell a warm Solver from a cold one).
    cold = reference("cold", SEQUENCE)
    assert any(c[1] != w[1] for c, w in zip(cold, expected))


def test_levels_as_arrays_solve_as_the_file():
    problem = crowdwalk.read_lexls(SEQUENCE[0])
    h = problem.hierarchy
    levels = h.levels()
    assert len(levels) == h.num_levels
    assert sum(a.shape[0] for a, _, _ in levels) == h.num_rows
    again = crowdwalk.Hierarchy(levels)
    assert np.array_equal(again.A, h.A)
    assert np.array_equal(again.lower, h.lower) and np.array_equal(again.upper, h.upper)
    assert ours(crowdwalk.solve(levels)) == ours(crowdwalk.solve(h))


def test_planted_solution_is_found():
    # Level 0: x0 + x1 = 1 (equality, (A, b)); level 1: x0 >= 2 (inequality); level 2: x1 = 0
    # conflicts with both and keeps the least squares: x = (2, -1).
    levels = [
        (np.array([[1.0, 1.0]]), np.array([1.0])),
        (np.array([[1.0, 0.0]]), np.array([2.0]), None),
        (np.array([[0.0, 1.0]]), np.array([0.0])),
    ]
    r = crowdwalk.solve(levels)
    assert r.status == "solved" and r.is_success
    np.testing.assert_allclose(r.x, [2.0, -1.0], atol=1e-12)
    np.testing.assert_allclose(r.level_violation_sq, [0.0, 0.0, 1.0], atol=1e-12)
    assert r.working_set.dtype == np.int8 and r.working_set[0] == 3  # the equality row


def test_result_arrays_are_views_that_keep_the_result_alive():
    r = crowdwalk.solve(crowdwalk.read_lexls(LEXLS))
    x = r.x
    assert x.base is not None and not x.flags.writeable
    before = bits(x)
    del r
    assert bits(x) == before


def test_hierarchy_arrays_are_writable_views():
    h = crowdwalk.Hierarchy([(np.eye(2), np.zeros(2), np.ones(2))])
    h.lower[0] = 0.5
    assert crowdwalk.solve(h).x[0] == pytest.approx(0.5)


def test_write_then_read_round_trips(tmp_path):
    problem = crowdwalk.read_lexls(LEXLS)
    r = crowdwalk.solve(problem)
    out = tmp_path / "solved.dat"
    crowdwalk.write_lexls(out, problem.hierarchy, working_set=r.working_set, solution=r.x)
    back = crowdwalk.read_lexls(out)
    assert np.array_equal(back.hierarchy.A, problem.hierarchy.A)
    assert bits(back.solution) == bits(r.x)
    assert np.array_equal(back.working_set, r.working_set)
    # the CLI reads the written file and reports the same x
    report = run_program(tool("CROWDWALK_EXE"), "solve", out, "--json").stdout
    import json

    assert bits(json.loads(report)["x"]) == bits(r.x)


def test_settings_are_read_by_name():
    s = crowdwalk.Solver({"least_norm": False, "iteration_limit_per_row": 5})
    assert s.settings["least_norm"] is False and s.settings["iteration_limit_per_row"] == 5
    with pytest.raises(crowdwalk.Error, match=r"settings: unknown key 'tolerance' \(expected one of: feasibility_tolerance"):
        crowdwalk.Solver({"tolerance": 1.0})
    with pytest.raises(crowdwalk.Error, match=r"settings.least_norm: expected true or false"):
        crowdwalk.Solver({"least_norm": 1})


@pytest.mark.parametrize(
    "levels, message",
    [
        ([], r"levels: expected at least one level \(A, lower, upper\), got none"),
        ([(np.eye(2),)], r"levels\[0\]: expected a tuple \(A, lower, upper\) or \(A, b\)"),
        ([(np.ones(2), np.zeros(2))], r"levels\[0\].A: expected a 2-D array, got 1-D"),
        ([(np.eye(2), np.zeros(3))], r"levels\[0\].b: expected 2, got 3"),
        ([(np.eye(2), np.zeros(2)), (np.ones((1, 3)), None, None)],
         r"levels\[1\].A: expected 2 columns \(the variables of levels\[0\]\), got 3"),
        ([(np.eye(2), np.array([1.0, 0.0]), np.array([0.0, 0.0]))], r"lower"),
        ([(np.array([[np.nan, 0.0]]), np.zeros(1))], r"NaN|not finite|finite"),
    ],
)
def test_bad_levels_raise_with_the_message(levels, message):
    with pytest.raises(crowdwalk.Error, match=message):
        crowdwalk.solve(levels)


def test_bad_warm_start_raises():
    with pytest.raises(crowdwalk.Error, match=r"x0: expected 2, got 3"):
        crowdwalk.solve([(np.eye(2), np.zeros(2))], x0=np.zeros(3))
    with pytest.raises(crowdwalk.Error, match=r"working_set\[1\]: expected a row state 0..3, got 7"):
        crowdwalk.solve([(np.eye(2), np.zeros(2))], working_set=np.array([0, 7]))


def test_bad_file_raises_the_cli_message(tmp_path):
    bad = tmp_path / "bad.dat"
    bad.write_text("#nVar\n2\n#nObj\nx\n")
    with pytest.raises(crowdwalk.Error) as raised:
        crowdwalk.read_lexls(bad)
    cli = run_program(tool("CROWDWALK_EXE"), "solve", bad, check=False)
    assert cli.returncode == 2
    assert str(raised.value) in cli.stderr
    assert issubclass(crowdwalk.Error, ValueError)
