#!/usr/bin/env python3
"""scripts/fidelity/compare.py's `noise` bootstrap against planted sweeps and a closed form.

- a sweep whose every published cell has exactly the paper's failure count is at distance 0, and
  every bootstrap draw is at least that far: share 1;
- a sweep with no failure anywhere is farther than any draw: share 0;
- with one pooled rate p in every cell, the independent bootstrap's mean distance is E|X - Y| for
  X, Y independent Binomial(100, p), summed exactly over the two pmfs (within 4 standard errors);
  the clustered one's is E|X_c - k_c + 100 p - Y| averaged over the cells, X_c ~ Binomial(100, k_c / 100)
  (the resampled count of the k_c failing crowds, centred on the pooled rate);
- the spread of the 18-cell signed mean (ours - paper) against its closed form, for a planted sweep
  whose failing crowds are nested across cells (crowds 0..k_c-1 fail in cell c): the independent
  bootstrap gives sum_c Var(X_c) + Var(Y_c) over 18^2, the clustered one adds the covariances of
  the shared crowds, n (P(A and B) - P(A) P(B)) for the crowd sets A, B of two cells (a multinomial
  resample of n crowds), each within 5 standard errors of a sample variance.
Standard library only; exits 1 naming the first check that fails.
"""
import contextlib, importlib.util, io, math, os, statistics, sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location(
    "compare", os.path.join(here, "..", "..", "scripts", "fidelity", "compare.py"))
compare = importlib.util.module_from_spec(spec)
spec.loader.exec_module(compare)


def sweep(failures_of):
    """100 runs per published cell; failures_of(strategy, pos, vel, paper_rate) of them fail."""
    rows = []
    for strategy, table in compare.PAPER.items():
        for (pos, vel), (_, _, rate) in table.items():
            k = failures_of(strategy, pos, vel, rate)
            for i in range(100):
                rows.append({"strategy": strategy, "position_error": str(pos), "velocity_error": str(vel),
                             "crowd_index": str(i), "outcome": "collision" if i < k else "success"})
    return rows


def run(rows, draws):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        compare.noise(rows, draws=draws)
    return out.getvalue()


def value(text, label):
    line = next(l for l in text.splitlines() if label in l)
    return float(line.split(label)[1].split()[0].rstrip(",;"))


def fail(message):
    print("FAILED:", message)
    sys.exit(1)


def values(text, label):
    """The value after `label` on each line that has it (independent, then clustered)."""
    return [float(l.split(label)[1].split()[0].rstrip(",;")) for l in text.splitlines() if label in l]


exact = run(sweep(lambda s, p, v, rate: rate), draws=400)
if value(exact, "observed mean |ours − paper|:") != 0.0:
    fail("the paper's own counts are not at distance 0:\n" + exact)
if values(exact, "as far apart as ours:") != [1.0, 1.0]:
    fail("a distance of 0 is not reached by every draw:\n" + exact)

none = run(sweep(lambda s, p, v, rate: 0), draws=400)
if values(none, "as far apart as ours:") != [0.0, 0.0]:
    fail("a sweep without failures is reached by sampling noise:\n" + none)

p = 0.2  # ours 40 - paper's in every cell: the pooled rate (k + paper) / 200 is 0.2 everywhere
common = run(sweep(lambda s, pos, v, rate: 40 - rate), draws=4000)
pmf = [math.comb(100, k) * p ** k * (1 - p) ** (100 - k) for k in range(101)]
expected = sum(pmf[a] * pmf[b] * abs(a - b) for a in range(101) for b in range(101))
second = sum(pmf[a] * pmf[b] * (a - b) ** 2 for a in range(101) for b in range(101))
# Each draw is a mean over 18 independent cells; its standard error over 4000 draws:
se = math.sqrt((second - expected ** 2) / 18 / 4000)
got = values(common, "draws, seed 20161115): mean")[0]
if abs(got - expected) > 4 * se:
    fail(f"independent bootstrap mean {got:.3f} against E|X-Y| = {expected:.3f} (se {se:.3f}):\n{common}")
print(f"ok: E|X-Y| = {expected:.3f}, independent bootstrap {got:.3f} (se {se:.3f})")


def pmf_of(n, q):
    return [math.comb(n, k) * q ** k * (1 - q) ** (n - k) for k in range(n + 1)]


ks = [40 - rate for table in compare.PAPER.values() for (_, _, rate) in table.values()]
first = second = 0.0
for kc in ks:
    px = pmf_of(100, kc / 100)
    e1 = sum(px[a] * pmf[b] * abs(a - kc + 20 - b) for a in range(101) for b in range(101))
    e2 = sum(px[a] * pmf[b] * (a - kc + 20 - b) ** 2 for a in range(101) for b in range(101))
    first, second = first + e1 / len(ks), second + (e2 - e1 ** 2) / len(ks)
# A bound on the draws' standard error: the cells' |differences| are positively correlated at most
# fully, so the sd of the 18-cell mean is at most the mean of the cells' sds.
se_c = math.sqrt(second) / math.sqrt(4000)
got = values(common, "draws, seed 20161115): mean")[1]
if abs(got - first) > 4 * se_c:
    fail(f"clustered bootstrap mean {got:.3f} against {first:.3f} (se at most {se_c:.3f}):\n{common}")
print(f"ok: clustered mean distance {got:.3f}, exact {first:.3f} (se at most {se_c:.3f})")

# The nested sweep of the last check (crowds 0..k_c-1 fail in cell c, k_c = 40 - paper): every
# pooled rate is 0.2, so the paper's side has Var(Y_c) = 100 p (1 - p) = 16 points^2 in each cell.
nested = sweep(lambda s, pos, v, rate: 40 - rate)
m, draws = len(ks), 4000
paper_var = m * 100 * p * (1 - p)
# Independent: our count is Binomial(100, 0.2) in each cell, on its own.
independent = (m * 100 * p * (1 - p) + paper_var) / m ** 2
# Clustered: the resampled count of cell c is W_c = the resample's draws among crowds 0..k_c-1, and
# Cov(W_c, W_d) = 100 (min(k_c, k_d) / 100 - k_c k_d / 100^2) (points^2, n = 100).
clustered = (sum(100 * (min(a, b) / 100 - a * b / 100 ** 2) for a in ks for b in ks) + paper_var) / m ** 2
for is_clustered, closed in ((False, independent), (True, clustered)):
    signed = [d for _, d in compare.bootstrap(nested, draws=draws, clustered=is_clustered)]
    var = statistics.pvariance(signed)
    if abs(var - closed) > 5 * closed * math.sqrt(2 / draws):
        fail(f"{'clustered' if is_clustered else 'independent'}: variance of the 18-cell signed mean "
             f"{var:.3f} against the closed form {closed:.3f}")
    print(f"ok: {'clustered' if is_clustered else 'independent'} variance of the signed mean {var:.3f}, "
          f"closed form {closed:.3f}")

# `same`: a sweep against itself (a timing may differ) passes; one changed outcome fails; a number
# changed within --rounding passes (listed), beyond it fails; a text column never passes by rounding.
def same_exit(rows_a, rows_b, ignored, rounding=0.0, absolute=0.0):
    out = io.StringIO()
    try:
        with contextlib.redirect_stdout(out):
            compare.same(rows_a, rows_b, ignored, rounding, absolute)
    except SystemExit as e:
        return e.code, out.getvalue()
    return 0, out.getvalue()


ignored = ["run_index", "solve_time_max_us"]
rows = [dict(r, run_id=f"id{i}", run_index=str(i), solve_time_max_us=str(i), min_distance=str(0.5 + i / 7))
        for i, r in enumerate(nested)]
other = [dict(r, run_index=str(i + 7), solve_time_max_us="0") for i, r in enumerate(rows)]
if same_exit(rows, other, ignored)[0] != 0:
    fail("`same` refuses a sweep whose only differences are run_index and a timing")
code, text = same_exit(rows, other, ["run_index"])
if code != 1 or "solve_time_max_us: differs in" not in text:
    fail(f"`same` with the timing not ignored: expected exit 1 naming solve_time_max_us, got {code}: {text}")
changed = [dict(r) for r in other]
changed[5] = dict(changed[5], outcome="fall" if changed[5]["outcome"] != "fall" else "success")
for rounding in (0.0, 0.5):
    code, text = same_exit(rows, changed, ignored, rounding)
    if code != 1 or "outcome: differs in 1 runs (not numbers)" not in text:
        fail(f"`same` on a changed outcome, rounding {rounding}: expected exit 1 naming it, got {code}: {text}")
nudged = [dict(r) for r in other]
x = float(rows[3]["min_distance"])
nudged[3] = dict(nudged[3], min_distance=repr(x * (1 + 3e-9)))
code, text = same_exit(rows, nudged, ignored)
if code != 1 or "min_distance: differs in 1 runs" not in text:
    fail(f"`same` on a nudged number without --rounding: expected exit 1, got {code}: {text}")
code, text = same_exit(rows, nudged, ignored, 1e-8)
if code != 0 or "(rounding)" not in text or "largest difference 3e-09 relative" not in text:
    fail(f"`same --rounding 1e-8` on a number 3e-9 off: expected a pass listing the rounding, got {code}: {text}")
if same_exit(rows, nudged, ignored, 1e-9)[0] != 1:
    fail("`same --rounding 1e-9` accepts a number 3e-9 relative off")
zero = [dict(r, max_cop_violation="0") for r in rows]
tiny = [dict(r) for r in zero]
tiny[2] = dict(tiny[2], max_cop_violation="3.9e-12")
if same_exit(zero, tiny, ignored, 1e-5)[0] != 1:
    fail("`same --rounding 1e-5` accepts 0 against 3.9e-12 (relative difference 1)")
code, text = same_exit(zero, tiny, ignored, 1e-5, 4e-12)
if code != 0 or "max_cop_violation: differs in 1 runs" not in text:
    fail(f"`same --absolute 4e-12` on 0 against 3.9e-12: expected a pass listing it, got {code}: {text}")
missing = other[:-1]
code, text = same_exit(rows, missing, ignored)
if code != 1 or "missing from B: 1 runs" not in text:
    fail(f"`same` with a run missing from B: expected exit 1, got {code}: {text}")

# The timings left out are the declared ones: read from the column list beside a report.
import json, tempfile
with tempfile.TemporaryDirectory() as tmp:
    os.makedirs(os.path.join(tmp, "report"))
    with open(os.path.join(tmp, "report", "columns.json"), "w") as f:
        json.dump({"settings": [], "run_fields": [{"name": "outcome", "kind": "result"},
                                                    {"name": "solve_time_max_us", "kind": "timing"},
                                                    {"name": "cycle_time_median_us", "kind": "timing"}]}, f)
    got = compare.timing_fields(os.path.join(tmp, "runs.csv"), None)
    if got != ["solve_time_max_us", "cycle_time_median_us"]:
        fail(f"timing_fields from report/columns.json: expected the two declared timings, got {got}")
print("ok: same")

# "+"-joined runs files read as one; a run given twice is refused.
import csv, tempfile
with tempfile.TemporaryDirectory() as tmp:
    paths = []
    for name, part in (("a", rows[:900]), ("b", rows[900:])):
        paths.append(os.path.join(tmp, name + ".csv"))
        with open(paths[-1], "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(part[0]))
            w.writeheader()
            w.writerows(part)
    if [r["run_id"] for r in compare.read_joined("+".join(paths))] != [r["run_id"] for r in rows]:
        fail("a+b does not read as the rows of a then b")
    err = io.StringIO()
    try:
        with contextlib.redirect_stderr(err):
            compare.read_joined(paths[0] + "+" + paths[0])
        fail("a+a is accepted")
    except SystemExit as e:
        if e.code != 2 or "again" not in err.getvalue():
            fail(f"a+a: expected exit 2 and an error naming the repeated run, got {e.code}: {err.getvalue()}")
print("ok: joined runs files")

# --where COLUMN=VALUE: one candidate of a sweep with a d0 axis, compared as numbers ("0.60" is
# 0.6), strings otherwise; a column runs.csv does not have is refused by name.
rows = [{"d0": d0, "error_model": m, "crowd_index": str(i)}
        for i, (d0, m) in enumerate([("0.5", "exact"), ("0.6", "exact"), ("0.60", "persistent"), ("0.7", "exact")])]
if [r["crowd_index"] for r in compare.where_equal(rows, "d0=0.6")] != ["1", "2"]:
    fail("--where d0=0.6 does not select the runs at d0 = 0.6 and 0.60")
if [r["crowd_index"] for r in compare.where_equal(rows, "error_model=exact")] != ["0", "1", "3"]:
    fail("--where error_model=exact does not select by string")
for bad, expected in (("collision_d0=0.5", "column of runs.csv"), ("d0", "COLUMN=VALUE")):
    err = io.StringIO()
    try:
        with contextlib.redirect_stderr(err):
            compare.where_equal(rows, bad)
        fail(f"--where {bad} is accepted")
    except SystemExit as e:
        if e.code != 2 or expected not in err.getvalue():
            fail(f"--where {bad}: expected exit 2 and an error with '{expected}', got {e.code}: {err.getvalue()}")
print("ok: --where")

# `same` from the command line: a bad --rounding or an unknown --ignore column is bad input (exit 2,
# the message on stderr), not a difference (exit 1).
import subprocess
script = os.path.join(here, "..", "..", "scripts", "fidelity", "compare.py")
with tempfile.TemporaryDirectory() as tmp:
    runs = os.path.join(tmp, "runs.csv")
    with open(runs, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["run_index", "run_id", "outcome", "solve_time_max_us"])
        w.writeheader()
        w.writerow({"run_index": "0", "run_id": "a", "outcome": "success", "solve_time_max_us": "1"})
    columns = os.path.join(tmp, "columns.json")
    with open(columns, "w") as f:
        json.dump({"settings": [], "run_fields": [{"name": "outcome", "kind": "result"},
                                                    {"name": "solve_time_max_us", "kind": "timing"}]}, f)
    for extra, code, text in ((["--rounding", "x"], 2, "--rounding"), (["--rounding", "1.5"], 2, "--rounding"),
                              (["--ignore", "nope"], 2, "nope"), (["--frobnicate", "1"], 2, "unknown argument"),
                              ([], 0, "equal in all")):
        p = subprocess.run([sys.executable, script, "same", tmp, runs, "--columns", columns] + extra,
                           capture_output=True, text=True)
        if p.returncode != code or text not in p.stderr + p.stdout:
            fail(f"same {' '.join(extra)}: expected exit {code} with '{text}', got {p.returncode}: {p.stderr}{p.stdout}")
print("ok: same's arguments")
