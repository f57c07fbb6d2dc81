#!/usr/bin/env python3
"""Compare a sweep's runs.csv with the paper's Tables IV(a) and V(a) and check the Fig. 4 claims.

    compare.py tables RUNS_CSV [--strategy emergency-stop] [--by error_model,...] [--where column=value]
                               [--columns COLUMNS_JSON]
    compare.py fig4 RUNS_CSV [--where-r 6,8] [--where-speed 1,1.5]
    compare.py claims RUNS_CSV      (a Tables IV–V sweep: the claims of §V-B with verdicts)
    compare.py early RUNS_CSV       (per strategy: failures whose first alarm is at t = 0, or before H)
    compare.py falls RUNS_A RUNS_B  (Hierarchy 2's falls in two sweeps of the same crowds: when, which
                                     side the robot went, and which crowds fall in both)
    compare.py noise RUNS_CSV       (the 18-cell mean |ours - paper| of Tables IV(a) and V(a) against
                                     what two samples of the same rates give: independent cells, and
                                     our crowds shared by every cell)
    compare.py same RUNS_A RUNS_B [--rounding REL] [--absolute ABS] [--ignore COLUMN,...] [--columns COLUMNS_JSON]
                                    (every run of A is in B with the same run id and the same row,
                                     apart from run_index and the declared timing fields; a RUNS
                                     may be a sweep's --out folder; --rounding, --absolute: numbers
                                     within REL relative or ABS absolute difference are rounding,
                                     listed but not a failure;
                                     --ignore: more columns left out, e.g. iterations_median,
                                     iterations_max when two solvers take different paths)
    Every command takes --crowds N first: only the runs of crowds 0..N-1 (for `same`, of A); and
    --where COLUMN=VALUE (repeatable, after --crowds): only the runs whose COLUMN equals VALUE (as a
    number when both are numbers, e.g. d0=0.6), for example one candidate of a sweep with a d0 axis.
    A RUNS_CSV may be several joined by "+" (e.g. two sweeps of the same crowds with different
    strategies), read as one; a run id given twice is refused.

`tables`: one table per group of the settings that vary besides the uncertainty pair (or the
`--by` columns; the settings are the declared ones that are not per crowd, read from the column
list `crowdwalk columns` writes: --columns, else report/columns.json beside RUNS_CSV (written by
`crowdwalk report`), else the output of `$CROWDWALK columns`), each cell beside the paper's (Table IV(a) for emergency-stop, V(a) for
relaxed-collisions): failure rate with its 95 % Wilson interval, collisions / falls, median robot
and person velocities at collision, and the two-proportion test of ours against the paper's
(ours with its n runs per cell, the paper's taken as 100, pooled z, two-sided); then the mean |ours - paper| over the nine
cells and the number of cells significantly different at alpha = 0.01.
`same`: the timings left out are the run fields the column list (found as for `tables`) declares
of kind timing, so that a new timing column needs no change here.
`noise`: two bootstraps of the headline distance under "the paper and we measure the same rates".
In each cell the common rate p_c is estimated by pooling ours and the paper's (k + k_paper) / (n + 100),
and the paper's side is always a binomial sample of 100 drawn from p_c. Our side is either
(independent) a binomial sample of n from p_c in each cell, each cell on its own, or (clustered)
our n crowds resampled with replacement, each crowd carrying its outcome in every published cell
of both strategies at once (every cell of a sweep uses the same crowds: crowd k's seed is
crowd_set_seed(seed, k)), the resampled rate moved by p_c - k / n so that it is centred on p_c.
For each, 20,000 seeded draws of the 18-cell mean |difference| give the distance sampling alone
produces, its 95th percentile, and the share of draws at least as far apart as ours (a one-sided
p-value of "the 18 cells differ by more than sampling noise"). Sharing the crowds does not change
a cell's spread, so the mean distance is the same under both; it widens the spread of the
18-cell mean, because the cells' errors move together.
`fig4`: the claims of §V-A per (H, crowd speed): false alarms, median anticipation against H and
against min(H, failure time) above R_min, failure rate at 1-1.5 m/s.
Standard library only.
"""
import csv
import json
import math
import os
import subprocess
import statistics
import sys
from collections import OrderedDict, defaultdict

# The paper's Tables IV(a) and V(a): (pos, vel) -> (robot velocity, person velocity, failure %).
PAPER = {
    "emergency-stop": {
        (0, 0): (-0.04, 0.48, 27), (0, 0.05): (0.00, 0.52, 34), (0, 0.1): (0.00, 0.41, 36),
        (0.15, 0): (-0.01, 0.44, 28), (0.15, 0.05): (0.00, 0.40, 38), (0.15, 0.1): (0.00, 0.41, 38),
        (0.3, 0): (0.00, 0.46, 34), (0.3, 0.05): (0.00, 0.50, 40), (0.3, 0.1): (0.00, 0.41, 39),
    },
    "relaxed-collisions": {
        (0, 0): (-0.33, 0.39, 19), (0, 0.05): (-0.71, 0.60, 4), (0, 0.1): (-0.53, 0.59, 2),
        (0.15, 0): (-0.19, 0.49, 15), (0.15, 0.05): (-0.74, 0.58, 5), (0.15, 0.1): (-0.64, 0.58, 2),
        (0.3, 0): (-0.14, 0.56, 15), (0.3, 0.05): (-0.48, 0.58, 5), (0.3, 0.1): (-0.28, 0.57, 2),
    },
}
TABLE_NAME = {"emergency-stop": "Table IV(a)", "relaxed-collisions": "Table V(a)"}
# The settings columns of runs.csv that a cell is made of (not the per-crowd ones), from the
# declared column list (`crowdwalk columns`): read by settings_of() when `tables` needs them.
PER_CROWD = "per crowd"
ALPHA = 0.01


def bad_input(message):
    """Exit 2 with the message on stderr: an argument or an input file is not what was expected."""
    print(message if message.startswith("compare.py") else f"compare.py: {message}", file=sys.stderr)
    sys.exit(2)


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def two_proportion_p(k1, n1, k2, n2):
    """Two-sided p-value of the pooled two-proportion z-test."""
    p = (k1 + k2) / (n1 + n2)
    if p in (0.0, 1.0):
        return 1.0
    z = (k1 / n1 - k2 / n2) / math.sqrt(p * (1 - p) * (1 / n1 + 1 / n2))
    return math.erfc(abs(z) / math.sqrt(2))


def median_or_dash(values):
    return f"{statistics.median(values):.2f}" if values else "–"


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    return float(s)


def declared_columns(runs_csv, columns):
    """The declared column list `crowdwalk columns` writes (its settings and run fields): the file
    `columns` (--columns), else report/columns.json beside RUNS_CSV (written by `crowdwalk report`),
    else the output of `$CROWDWALK columns` (default: this checkout's build)."""
    if columns is None:
        beside = os.path.join(os.path.dirname(os.path.abspath(runs_csv)), "report", "columns.json")
        if os.path.exists(beside):
            columns = beside
    if columns is not None:
        with open(columns, encoding="utf-8") as f:
            return json.load(f)
    here = os.path.dirname(os.path.abspath(__file__))
    exe = os.environ.get("CROWDWALK", os.path.join(here, "..", "..", "build", "apps", "crowdwalk", "crowdwalk"))
    try:
        out = subprocess.run([exe, "columns"], check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        bad_input(f"compare.py: expected the column list: --columns FILE, report/columns.json beside {runs_csv} "
                 f"or the program `{exe} columns` (set CROWDWALK), got {e}")
    return json.loads(out)


def settings_of(runs_csv, columns):
    """The declared settings that are not per crowd, in their runs.csv order."""
    return [s["name"] for s in declared_columns(runs_csv, columns)["settings"] if s["role"] != PER_CROWD]


def timing_fields(runs_csv, columns):
    """The run fields declared as timings (measured wall time, not simulated)."""
    return [f["name"] for f in declared_columns(runs_csv, columns)["run_fields"] if f["kind"] == "timing"]


def tables(rows, strategy, by, settings):
    rows = [r for r in rows if r["strategy"] == strategy]
    if not rows:
        bad_input(f"no runs of {strategy}")
    present = [c for c in settings if c in rows[0]]
    if by is None:
        by = [c for c in present if c not in ("strategy", "position_error", "velocity_error")
              and len({r[c] for r in rows}) > 1]
    groups = OrderedDict()
    for r in rows:
        groups.setdefault(tuple(r[c] for c in by), []).append(r)
    paper = PAPER.get(strategy, {})
    summary = []
    for key, group in groups.items():
        label = ", ".join(f"{c} = {v}" for c, v in zip(by, key)) or "all runs"
        print(f"\n### {strategy} ({TABLE_NAME.get(strategy, 'no published numbers')}), {label}\n")
        print("| ‖m̃‖ | ‖ṁ̃‖ | paper % | ours % [95 % CI] | coll / falls | robot: paper / ours | "
              "person: paper / ours | p (two-proportion) |")
        print("|---|---|---|---|---|---|---|---|")
        cells = defaultdict(list)
        for r in group:
            cells[(num(r["position_error"]), num(r["velocity_error"]))].append(r)
        diffs, significant, n_cells = [], 0, 0
        for pair in sorted(cells):
            runs = cells[pair]
            n = len(runs)
            coll = [r for r in runs if r["outcome"] == "collision"]
            falls = sum(r["outcome"] == "fall" for r in runs)
            k = len(coll) + falls
            lo, hi = wilson(k, n)
            pp = paper.get((pair[0], pair[1]))
            rv = [num(r["collision_robot_velocity"]) for r in coll if r["collision_robot_velocity"]]
            pv = [num(r["collision_person_velocity"]) for r in coll if r["collision_person_velocity"]]
            if pp is None:
                print(f"| {pair[0]:g} | {pair[1]:g} | – | {100 * k / n:.0f} [{100 * lo:.0f}, {100 * hi:.0f}] | "
                      f"{len(coll)} / {falls} | – / {median_or_dash(rv)} | – / {median_or_dash(pv)} | – |")
                continue
            p = two_proportion_p(k, n, pp[2], 100)
            n_cells += 1
            diffs.append(abs(100 * k / n - pp[2]))
            significant += p < ALPHA
            mark = " **" if p < ALPHA else ""
            print(f"| {pair[0]:g} | {pair[1]:g} | {pp[2]} | {100 * k / n:.0f} [{100 * lo:.0f}, {100 * hi:.0f}] | "
                  f"{len(coll)} / {falls} | {pp[0]:.2f} / {median_or_dash(rv)} | {pp[1]:.2f} / {median_or_dash(pv)} | "
                  f"{p:.3g}{mark} |")
        if n_cells:
            mean = sum(diffs) / len(diffs)
            print(f"\nmean |ours − paper| over {n_cells} cells: {mean:.1f} points; "
                  f"significantly different (α = {ALPHA}): {significant}")
            summary.append((label, mean, significant, n_cells))
    if len(summary) > 1:
        print(f"\n### Summary, {strategy}\n")
        print("| group | mean |ours − paper| [points] | cells with p < 0.01 |")
        print("|---|---|---|")
        for label, mean, significant, n_cells in summary:
            print(f"| {label} | {mean:.1f} | {significant} / {n_cells} |")


def fig4(rows):
    """The §V-A claims on a Fig. 4 sweep (no uncertainty), with verdicts."""
    groups = OrderedDict()
    for r in rows:
        groups.setdefault((num(r["horizon"]), num(r["crowd_speed"])), []).append(r)
    ref = 0.5
    print("\n### Fig. 4 per (H, ṁˣ), R ≥ R_min = H(ṁˣ + 0.5)\n")
    print("| H [s] | ṁˣ [m/s] | R_min [m] | failure % (R ≥ R_min) | false alarms (all R) | "
          "median anticipation [s] | anticipation = min(H, t_fail) | ≥ min(H, t_fail) | failures before H |")
    print("|---|---|---|---|---|---|---|---|---|")
    total_false = exact_n = atleast_n = fail_n = 0
    fast_rates = []
    for (H, v), group in sorted(groups.items()):
        rmin = H * (v + ref)
        above = [r for r in group if num(r["fov_radius"]) >= rmin - 1e-9]
        fails = [r for r in above if r["outcome"] != "success"]
        false = sum(r["false_alarm"] == "1" for r in group)
        total_false += false
        antic = [num(r["anticipation_time"]) for r in fails]
        permitted = [min(H, num(r["failure_time"])) for r in fails]
        exact = sum(abs(a - p) < 1e-6 for a, p in zip(antic, permitted))
        atleast = sum(a >= p - 1e-6 for a, p in zip(antic, permitted))
        exact_n, atleast_n, fail_n = exact_n + exact, atleast_n + atleast, fail_n + len(fails)
        early = sum(num(r["failure_time"]) < H - 1e-9 for r in fails)
        rate = 100 * len(fails) / len(above) if above else float("nan")
        if v >= 1.0:
            fast_rates.append(rate)
        print(f"| {H:g} | {v:g} | {rmin:g} | {rate:.0f} ({len(above)} runs) | {false} | "
              f"{median_or_dash(antic)} | {exact} / {len(fails)} | {atleast} / {len(fails)} | {early} |")
    # R_min of eq. (12) covers the relative motion over H; a person is first seen at R, so the
    # contact at d0 comes H after first sight only when R >= R_min + d0.
    tot = ok_d0 = exact_d0 = 0
    for r in rows:
        H, v, R = num(r["horizon"]), num(r["crowd_speed"]), num(r["fov_radius"])
        if R < H * (v + ref) + num(r["d0"]) - 1e-9 or r["outcome"] == "success":
            continue
        a, permitted = num(r["anticipation_time"]), min(H, num(r["failure_time"]))
        tot += 1
        ok_d0 += a >= permitted - 1e-6
        exact_d0 += abs(a - permitted) < 1e-6
    print(f"\nwith R >= R_min + d0: {exact_d0} of {tot} failures anticipated by exactly min(H, t_fail), "
          f"{ok_d0} of {tot} at least that early")
    print(f"\nfalse alarms without uncertainty: {total_false} of {len(rows)} runs")
    fa = [r for r in rows if r["false_alarm"] == "1"]
    if fa:
        gap = [num(r["min_distance"]) - num(r["d0"]) for r in fa if r["min_distance"]]
        near = sum(g < 2e-3 for g in gap)
        print(f"of which the closest approach is within 2 mm of d0: {near} (median gap "
              f"{statistics.median(gap) * 1000:.2f} mm)")
    print("\n| claim (§V-A) | measured | verdict |\n|---|---|---|")
    verdict = lambda ok: "reproduced" if ok else "NOT reproduced"
    print(f"| above R_min the anticipation equals H (or the whole run, when the failure comes before H) | "
          f"R ≥ R_min: {exact_n} of {fail_n} failures exactly, {atleast_n} at least that early; "
          f"R ≥ R_min + d0: {exact_d0} of {tot} exactly, {ok_d0} at least that early | "
          f"{verdict(exact_d0 == tot)} (exactly); {verdict(ok_d0 == tot)} (at least, R ≥ R_min + d0) |")
    print(f"| no false alarm without uncertainty | {total_false} of {len(rows)} runs | {verdict(total_false == 0)} |")
    ok = bool(fast_rates) and min(fast_rates) > 50
    print(f"| crowds at 1–1.5 m/s fail more than 50 % (R ≥ R_min) | "
          f"{min(fast_rates):.0f}–{max(fast_rates):.0f} % | {verdict(ok)} |" if fast_rates else "")


def cell_counts(rows):
    """(strategy, pos, vel) -> dict(n, failures, collisions, falls, robot velocities)."""
    out = defaultdict(lambda: {"n": 0, "failures": 0, "collisions": 0, "falls": 0, "robot": []})
    for r in rows:
        c = out[(r["strategy"], num(r["position_error"]), num(r["velocity_error"]))]
        c["n"] += 1
        if r["outcome"] != "success":
            c["failures"] += 1
        if r["outcome"] == "collision":
            c["collisions"] += 1
            if r["collision_robot_velocity"]:
                c["robot"].append(num(r["collision_robot_velocity"]))
        if r["outcome"] == "fall":
            c["falls"] += 1
    return out


def pooled(cells, strategy, key, pos=None, vel=None):
    k = n = 0
    for (s, p, v), c in cells.items():
        if s == strategy and (pos is None or p == pos) and (vel is None or v == vel):
            k += c[key]
            n += c["n"]
    return k, n


def claims(rows):
    """The paper's §V-B claims on a Tables IV–V sweep, each with its measured numbers and a verdict."""
    cells = cell_counts(rows)
    P, V = [0.0, 0.15, 0.3], [0.0, 0.05, 0.1]
    verdicts = []

    def rate(strategy, pos, vel, key="failures"):
        c = cells[(strategy, pos, vel)]
        return c[key], c["n"]

    def report(name, ok, detail):
        verdicts.append(ok)
        print(f"| {name} | {detail} | {'reproduced' if ok else 'NOT reproduced'} |")

    print("\n### The paper's claims on Tables IV–V\n")
    print("| claim | measured | verdict |")
    print("|---|---|---|")
    for strategy, label, direction in (("emergency-stop", "EM", +1), ("deferrable-stop", "deferrable stop", -1)):
        if not any(k[0] == strategy for k in cells):
            continue
        # Position: at each velocity error, no significant difference between the extreme
        # position errors (two-proportion, alpha = 0.01).
        pv = []
        for v in V:
            k0, n0 = rate(strategy, 0.0, v)
            k3, n3 = rate(strategy, 0.3, v)
            pv.append((v, 100 * k0 / n0, 100 * k3 / n3, two_proportion_p(k0, n0, k3, n3)))
        ok = all(p >= ALPHA for *_, p in pv)
        detail = "; ".join(f"‖ṁ̃‖ = {v:g}: {a:.0f} → {b:.0f} % (p = {p:.2g})" for v, a, b, p in pv)
        what = "varies little with the position error" if direction > 0 else "is unaffected by the position error"
        report(f"{label}'s failure rate {what} (‖m̃‖ = 0 vs 0.3 m)", ok, detail)
        # Velocity: pooled over the position errors, the rate moves in the paper's direction from
        # 0 to 0.1 m/s, and so in every row.
        k0, n0 = pooled(cells, strategy, "failures", vel=0.0)
        k1, n1 = pooled(cells, strategy, "failures", vel=0.1)
        rows_ok = sum(direction * (rate(strategy, p, 0.1)[0] - rate(strategy, p, 0.0)[0]) > 0 for p in P)
        ok = direction * (k1 / n1 - k0 / n0) > 0 and rows_ok == 3
        what = "grows" if direction > 0 else "falls"
        report(f"{label}'s failure rate {what} with the velocity error", ok,
               f"pooled over ‖m̃‖: {100 * k0 / n0:.0f} % at 0 → {100 * k1 / n1:.0f} % at 0.1 m/s "
               f"(p = {two_proportion_p(k0, n0, k1, n1):.2g}); in {rows_ok} of 3 rows")
    if any(k[0] == "emergency-stop" for k in cells):
        med = [statistics.median(cells[("emergency-stop", p, v)]["robot"]) for p in P for v in V
               if cells[("emergency-stop", p, v)]["robot"]]
        ok = all(-0.1 <= m <= 0.005 for m in med)
        report("EM's robot velocity at collision is zero or slightly negative", ok,
               f"cell medians {min(med):.3f} … {max(med):.3f} m/s ({len(med)} cells)")
    strategies = [s for s in ("emergency-stop", "deferrable-stop", "relaxed-collisions", "relaxed-all")
                  if any(k[0] == s for k in cells)]
    if "relaxed-all" in strategies and "relaxed-collisions" in strategies:
        coll = {s: pooled(cells, s, "collisions")[0] for s in strategies}
        falls3 = pooled(cells, "relaxed-all", "falls")[0]
        ok = all(coll["relaxed-all"] < coll[s] for s in strategies if s != "relaxed-all") and falls3 > coll["relaxed-all"]
        report("Hierarchy 3 collides least, only because it falls", ok,
               "collisions over the 9 cells: " + ", ".join(f"{s} {coll[s]}" for s in strategies) +
               f"; Hierarchy 3 falls {falls3}")
        f2 = pooled(cells, "relaxed-collisions", "failures")[0]
        f3 = pooled(cells, "relaxed-all", "failures")[0]
        ok = coll["relaxed-collisions"] > coll["relaxed-all"] and f2 < f3
        report("Hierarchy 2 collides more than Hierarchy 3 but fails less", ok,
               f"collisions {coll['relaxed-collisions']} vs {coll['relaxed-all']}, failures {f2} vs {f3}")
    if "relaxed-collisions" in strategies and "emergency-stop" in strategies:
        less = [(p, v) for p in P for v in V
                if rate("relaxed-collisions", p, v)[0] < rate("emergency-stop", p, v)[0]]
        report("Hierarchy 2 fails less than the emergency stop in every cell", len(less) == 9,
               f"in {len(less)} of 9 cells")
    if "relaxed-collisions" in strategies:
        med = [statistics.median(cells[("relaxed-collisions", p, v)]["robot"]) for p in P for v in V
               if cells[("relaxed-collisions", p, v)]["robot"]]
        ok = bool(med) and all(m < 0 for m in med)
        detail = (f"cell medians {min(med):.2f} … {max(med):.2f} m/s in the {len(med)} cells with collisions "
                  f"(paper −0.74 … −0.14)") if med else "no collision"
        report("Hierarchy 2's robot moves away at collision (negative velocity)", ok, detail)
    print(f"\n{sum(verdicts)} of {len(verdicts)} claims reproduced")


def alarmed_at_start(r):
    """The run's first alarm is raised in its first cycle (t = 0)."""
    return r["first_alarm_time"] != "" and num(r["first_alarm_time"]) == 0.0


def early(rows):
    """Failures that start with a threat at t = 0 (the first alarm in the first cycle) or come
    before t = H, per strategy: what the crowd's near edge contributes to the failure rates."""
    print("| strategy | runs | failures | first alarm at t = 0 | failure before t = H | runs with an alarm at t = 0 |")
    print("|---|---|---|---|---|---|")
    by_strategy = OrderedDict()
    for r in rows:
        by_strategy.setdefault(r["strategy"], []).append(r)
    for strategy, runs in by_strategy.items():
        failed = [r for r in runs if r["outcome"] != "success"]
        at_zero = [r for r in failed if alarmed_at_start(r)]
        before_h = [r for r in failed if num(r["failure_time"]) < num(r["horizon"])]
        alarmed = [r for r in runs if alarmed_at_start(r)]
        print(f"| {strategy} | {len(runs)} | {len(failed)} | {len(at_zero)} | {len(before_h)} | {len(alarmed)} |")
    # The crowd's own share: its run without uncertainty alarms in the first cycle.
    print("\n| strategy | crowds | with an alarm at t = 0 without uncertainty (‖m̃‖ = ‖ṁ̃‖ = 0) | share [95 % CI] |")
    print("|---|---|---|---|")
    for strategy, runs in by_strategy.items():
        plain = [r for r in runs if num(r["position_error"]) == 0 and num(r["velocity_error"]) == 0]
        if plain:
            k = sum(alarmed_at_start(r) for r in plain)
            lo, hi = wilson(k, len(plain))
            print(f"| {strategy} | {len(plain)} | {k} | {100 * k / len(plain):.1f} % [{100 * lo:.1f}, {100 * hi:.1f}] |")


def falls(rows_a, rows_b, strategy="relaxed-collisions"):
    """Hierarchy 2's falls in two sweeps over the same crowds and pairs (e.g. the first support
    right, then left): their timing, the side of the robot's final CoM, and the overlap."""
    def fallen(rows):
        out = {}
        for r in rows:
            if r["strategy"] == strategy and r["outcome"] == "fall":
                out[(r["crowd_index"], r["position_error"], r["velocity_error"])] = r
        return out
    print("| sweep | falls | first alarm at t = 0 | at t = 2.0 s | final CoM y < 0 (right) | final CoM y > 0 (left) | steps = 1 |")
    print("|---|---|---|---|---|---|---|")
    sets = []
    for name, rows in (("A", rows_a), ("B", rows_b)):
        f = fallen(rows)
        sets.append(set(f))
        v = list(f.values())
        print(f"| {name} | {len(v)} | {sum(alarmed_at_start(r) for r in v)} | "
              f"{sum(num(r['failure_time']) == 2.0 for r in v)} | {sum(num(r['final_com_y']) < 0 for r in v)} | "
              f"{sum(num(r['final_com_y']) > 0 for r in v)} | {sum(r['steps'] == '1' for r in v)} |")
    print(f"\nruns (crowd, uncertainty pair) that fall in both sweeps: {len(sets[0] & sets[1])}")


def paper_cells(rows):
    """(strategy, pos, vel) -> (failures, runs, paper %) over the published cells present."""
    out = {}
    for strategy, table in PAPER.items():
        for (pos, vel), (_, _, rate) in table.items():
            runs = [r for r in rows if r["strategy"] == strategy and num(r["position_error"]) == pos
                    and num(r["velocity_error"]) == vel]
            if runs:
                k = sum(r["outcome"] in ("collision", "fall") for r in runs)
                out[(strategy, pos, vel)] = (k, len(runs), rate)
    return out


def binomial_sampler(n, p, rng):
    """A draw of Binomial(n, p) by inverting its cumulative distribution (lgamma pmf, bisect)."""
    import bisect
    if p <= 0.0:
        return lambda: 0
    if p >= 1.0:
        return lambda: n
    cdf, acc = [], 0.0
    for k in range(n + 1):
        acc += math.exp(math.lgamma(n + 1) - math.lgamma(k + 1) - math.lgamma(n - k + 1)
                        + k * math.log(p) + (n - k) * math.log1p(-p))
        cdf.append(acc)
    cdf[-1] = float("inf")
    return lambda: bisect.bisect_right(cdf, rng.random())


def failing_crowds(rows, cells):
    """Our crowds (sorted crowd indices) and, per published cell, the positions of the crowds that fail
    in it. Every cell must hold one run of each crowd: the crowds are what the cells share."""
    crowds = sorted({int(r["crowd_index"]) for r in rows})
    where = {c: i for i, c in enumerate(crowds)}
    failing = {key: [] for key in cells}
    seen = {key: set() for key in cells}
    for r in rows:
        key = (r["strategy"], num(r["position_error"]), num(r["velocity_error"]))
        if key not in cells:
            continue
        i = where[int(r["crowd_index"])]
        if i in seen[key]:
            bad_input(f"noise: crowd {r['crowd_index']} appears twice in the cell {key}: expected one run per crowd")
        seen[key].add(i)
        if r["outcome"] in ("collision", "fall"):
            failing[key].append(i)
    for key, s in seen.items():
        if len(s) != len(crowds):
            bad_input(f"noise: the cell {key} has {len(s)} of the {len(crowds)} crowds: expected every crowd in every cell")
    return crowds, failing


def bootstrap(rows, draws=20000, seed=20161115, clustered=True):
    """Seeded draws of the 18-cell (mean |ours - paper|, mean (ours - paper)) [points] when both
    measure the pooled rates; see the module's `noise`."""
    import random
    cells = paper_cells(rows)
    rng = random.Random(seed)
    keys = list(cells)
    pooled = {key: (k + rate) / (n + 100) for key, (k, n, rate) in cells.items()}
    paper = {key: binomial_sampler(100, pooled[key], rng) for key in keys}
    if clustered:
        crowds, failing = failing_crowds(rows, cells)
        n = len(crowds)
        shift = {key: pooled[key] - len(failing[key]) / n for key in keys}
        indices = range(n)
    else:
        ours = {key: binomial_sampler(cells[key][1], pooled[key], rng) for key in keys}
    out = []
    for _ in range(draws):
        if clustered:
            weight = [0] * n
            for i in rng.choices(indices, k=n):
                weight[i] += 1
            rate = {key: sum(weight[i] for i in failing[key]) / n + shift[key] for key in keys}
        else:
            rate = {key: ours[key]() / cells[key][1] for key in keys}
        diff = [100 * rate[key] - paper[key]() for key in keys]
        out.append((sum(abs(d) for d in diff) / len(keys), sum(diff) / len(keys)))
    return out


def noise(rows, draws=20000, seed=20161115):
    cells = paper_cells(rows)
    if not cells:
        bad_input("no runs in the published cells of Tables IV(a) and V(a)")
    observed = sum(abs(100 * k / n - rate) for k, n, rate in cells.values()) / len(cells)
    tables_present = " and ".join(TABLE_NAME[s] for s in PAPER if any(key[0] == s for key in cells))
    print(f"cells: {len(cells)} ({tables_present}, ours n = {sorted({n for _, n, _ in cells.values()})}, paper 100)")
    print(f"observed mean |ours − paper|: {observed:.2f} points")
    for clustered, label in ((False, "independent cells"), (True, "crowds shared by the cells")):
        samples = sorted(a for a, _ in bootstrap(rows, draws, seed, clustered))
        at_least = sum(s >= observed - 1e-12 for s in samples)
        print(f"{label} (same rates, {draws} draws, seed {seed}): mean {statistics.fmean(samples):.2f}, "
              f"median {samples[len(samples) // 2]:.2f}, sd {statistics.pstdev(samples):.2f}, "
              f"95th percentile {samples[int(0.95 * len(samples))]:.2f} points; "
              f"share at least as far apart as ours: {at_least / draws:.3f}; "
              f"above 5 points: {sum(s > 5.0 for s in samples) / draws:.3f}")


def relative_difference(a, b):
    """|a - b| / max(|a|, |b|) for two numbers (0 when equal), None when either is not a number."""
    try:
        x, y = float(a), float(b)
    except ValueError:
        return None
    if x == y:
        return 0.0
    if not (math.isfinite(x) and math.isfinite(y)):
        return math.inf
    return abs(x - y) / max(abs(x), abs(y))


def same(rows_a, rows_b, ignored, rounding=0.0, absolute=0.0):
    """Every run of A is in B under the same run id, with equal values in the columns both have but
    `ignored` (run_index and the declared timings: measured, not simulated). A difference between
    two numbers within `rounding` relative (|a - b| / max(|a|, |b|)) or within `absolute` (|a - b|:
    for values that are zero but for rounding) is a rounding difference; a column with only those
    is listed, not a failure. Prints, per column that differs, the runs it differs in and its
    largest relative and absolute differences (over the differences that are not rounding, when
    the column has any)."""
    by_id = {r["run_id"]: r for r in rows_b}
    missing = []
    runs_of, rel_of, abs_of, text_of = defaultdict(list), defaultdict(float), defaultdict(float), set()
    beyond = set()  # the columns with a difference that is not rounding
    for r in rows_a:
        b = by_id.get(r["run_id"])
        if b is None:
            missing.append(r["run_id"])
            continue
        for c in r:
            if c not in b or c in ignored or r[c] == b[c]:
                continue
            runs_of[c].append(r["run_id"])
            rel = relative_difference(r[c], b[c])
            if rel is None:
                text_of.add(c)
                continue
            gap = abs(float(r[c]) - float(b[c]))
            if not (rel <= rounding or gap <= absolute):
                if c not in beyond:
                    rel_of[c], abs_of[c] = 0.0, 0.0
                beyond.add(c)
            elif c in beyond:
                continue
            rel_of[c] = max(rel_of[c], rel)
            abs_of[c] = max(abs_of[c], gap)
    common = [c for c in rows_a[0] if c in rows_b[0] and c not in ignored] if rows_a and rows_b else []
    failing = [c for c in runs_of if c in text_of or c in beyond]
    differing_runs = {run for c in failing for run in runs_of[c]}
    found = len(rows_a) - len(missing)
    print(f"runs of A: {len(rows_a)}; in B with the same run id: {found}; "
          f"of those, equal in all {len(common)} compared columns: {found - len({x for v in runs_of.values() for x in v})}"
          + (f"; equal up to rounding (relative {rounding:g}, absolute {absolute:g}): {found - len(differing_runs)}"
             if rounding > 0 or absolute > 0 else ""))
    for c in [c for c in common if c in runs_of]:
        kind = ("not numbers" if c in text_of else
                f"largest difference {rel_of[c]:.3g} relative, {abs_of[c]:.3g} absolute")
        verdict = "" if c in failing else " (rounding)"
        print(f"  {c}: differs in {len(runs_of[c])} runs ({kind}){verdict}, e.g. {runs_of[c][0]}")
    if missing:
        print(f"  missing from B: {len(missing)} runs, e.g. {missing[0]}")
    if missing or failing:
        sys.exit(1)


def runs_path(path):
    """A runs.csv, or a sweep's --out folder holding one."""
    return os.path.join(path, "runs.csv") if os.path.isdir(path) else path


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def read_joined(paths):
    """The rows of one runs.csv, or of several joined by "+", each run id once."""
    rows, seen = [], set()
    for path in paths.split("+"):
        for r in read(path):
            if r["run_id"] in seen:
                bad_input(f"compare.py: {path}: expected each run once over {paths}, got run id {r['run_id']} again")
            seen.add(r["run_id"])
            rows.append(r)
    return rows


def first_crowds(rows, value):
    try:
        n = int(value)
    except ValueError:
        n = -1
    if n < 1:
        bad_input(f"--crowds: expected a number of crowds >= 1, got '{value}'")
    return [r for r in rows if int(r["crowd_index"]) < n]


def where_equal(rows, condition):
    """The rows whose column equals the value of condition "COLUMN=VALUE" (numerically when both parse)."""
    column, sep, value = condition.partition("=")
    if not sep or not column:
        bad_input(f"--where: expected COLUMN=VALUE, got '{condition}'")
    if rows and column not in rows[0]:
        bad_input(f"--where: expected a column of runs.csv, got '{column}'")

    def equal(text):
        try:
            return float(text) == float(value)
        except ValueError:
            return text == value
    return [r for r in rows if equal(r[column])]


def options(command, args, names):
    """The (--NAME, VALUE) pairs of `args`, in order, each NAME one of `names`; anything else is
    bad input."""
    pairs = []
    while args:
        if args[0] not in names:
            bad_input(f"compare.py {command}: unknown argument {args[0]}")
        if len(args) < 2:
            bad_input(f"compare.py {command}: expected a value after {args[0]}")
        pairs.append((args[0], args[1]))
        args = args[2:]
    return pairs


def number_in(command, name, text, low, high, what):
    """The number `text` of option `name`, in [low, high); else bad input."""
    value = float(text) if is_number(text) else math.nan
    if not (low <= value < high):
        bad_input(f"compare.py {command}: {name}: expected {what} in [{low:g}, {high:g}), got '{text}'")
    return value


def main(argv):
    crowds, conditions = None, []
    if len(argv) > 2 and argv[1] == "--crowds":
        crowds, argv = argv[2], argv[:1] + argv[3:]
    while len(argv) > 2 and argv[1] == "--where":
        conditions.append(argv[2])
        argv = argv[:1] + argv[3:]
    if len(argv) < 3 or argv[1] not in ("tables", "fig4", "claims", "early", "falls", "noise", "same"):
        bad_input(__doc__.strip())

    def load(path):
        rows = read_joined(path)
        if crowds is not None:
            rows = first_crowds(rows, crowds)
        for condition in conditions:
            rows = where_equal(rows, condition)
        return rows
    if argv[1] == "same":  # --crowds and --where select A's runs: a larger sweep's first crowds
        if len(argv) < 4:
            bad_input(__doc__.strip())
        a, b = runs_path(argv[2]), "+".join(runs_path(p) for p in argv[3].split("+"))
        rounding, absolute, extra, columns = 0.0, 0.0, [], None
        for name, value in options("same", argv[4:], ("--rounding", "--absolute", "--ignore", "--columns")):
            if name == "--rounding":
                rounding = number_in("same", name, value, 0.0, 1.0, "a relative difference")
            elif name == "--absolute":
                absolute = number_in("same", name, value, 0.0, math.inf, "a difference")
            elif name == "--ignore":
                extra = [c for c in value.split(",") if c]
            else:
                columns = value
        rows_a, rows_b = load(a), read_joined(b)
        known = set(rows_a[0]) if rows_a else set()
        unknown = [c for c in extra if c not in known]
        if unknown:
            bad_input(f"compare.py same: --ignore: expected columns of {a}, got {', '.join(unknown)}")
        same(rows_a, rows_b, ["run_index"] + timing_fields(a, columns) + extra, rounding, absolute)
        return
    if argv[1] == "falls":
        if len(argv) != 4:
            bad_input(__doc__.strip())
        falls(load(argv[2]), load(argv[3]))
        return
    rows = load(argv[2])
    if argv[1] == "early":
        early(rows)
        return
    if argv[1] == "noise":
        noise(rows)
        return
    if argv[1] == "fig4":
        args = argv[3:]
        while args:  # --where-r 6,8 --where-speed 1,1.5: a subset of the runs
            column = {"--where-r": "fov_radius", "--where-speed": "crowd_speed"}.get(args[0])
            if column is None:
                bad_input(f"unknown argument {args[0]}")
            keep = {float(x) for x in args[1].split(",")}
            rows = [r for r in rows if num(r[column]) in keep]
            args = args[2:]
        fig4(rows)
        return
    if argv[1] == "claims":
        claims(rows)
        return
    strategy, by, columns = "emergency-stop", None, None
    for name, value in options("tables", argv[3:], ("--strategy", "--where", "--by", "--columns")):
        if name == "--strategy":
            strategy = value
        elif name == "--where":
            column, _, wanted = value.partition("=")
            rows = [r for r in rows if r[column] == wanted]
        elif name == "--by":
            by = [c for c in value.split(",") if c]
        else:
            columns = value
    tables(rows, strategy, by, settings_of(argv[2], columns) if by is None else [])


if __name__ == "__main__":
    main(sys.argv)
