#!/usr/bin/env python3
"""What a collision test between the samples would count: the Tables IV-V runs without uncertainty,
rerun one by one with their trace, and the true distance robot-person in continuous time.

    between_samples.py SWEEP_DIR [--crowds N] [--strategy S ...] [--tolerance M] [--keep DIR]

SWEEP_DIR is a folder of `scenarios/paper-tables.yaml` (or of `scenarios/fidelity/s11-sample-size.yaml`):
its stored crowds (crowds/size-16_speed-0.5/crowd-KKK.csv) and runs.csv. For each strategy and each
of the first N crowds of the cell ||m~|| = ||m~'|| = 0 the run is made again with `crowdwalk run`
(the scenario written here: paper-base.yaml's D_max, the sweep's grid values of that cell), and its
outcome and sampled minimal distance must equal the sweep's row (else the script stops: the rerun
would not be the same run).

The simulation tests a collision at the 0.1 s samples only (sim/failure.cpp: true distance
< d0 - tolerance at t_k), as the controller constrains the distance at the samples only (eq. 9-11).
Between t_k and t_k+1 the plant's CoM follows the constant-jerk cubic of the walking model
(c, c', c'' of the trace at t_k and c'' at t_k+1 give the jerk; the cubic's end is checked against
the trace's c at t_k+1 to 1e-9 m, and an interval that does not match -- the standing phase after a
stop, whose CoM follows the LIP -- is skipped and counted) and a constant-velocity person a straight
line (people.csv). The minimum over the interval is taken on 50 sub-samples and refined by golden
section. Printed per strategy: runs, failures as the sweep counts them, and the successes whose
continuous minimum is below d0 - tolerance, i.e. the failure rate a continuous test would give.
Standard library only; CROWDWALK names the program (default build/apps/crowdwalk/crowdwalk).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

T = 0.1  # robot.sampling_period of the paper's sweeps [s]
D0 = 0.5  # d0 of paper-tables [m]
CUBIC_MATCH = 1e-9  # [m]


def com_at(c, v, a, j, tau):
    """The constant-jerk CoM of the walking model at tau after a sample (formulation §1)."""
    return tuple(c[i] + v[i] * tau + a[i] * tau * tau / 2 + j[i] * tau ** 3 / 6 for i in range(2))


def interval_min_distance(c, v, a, a_next, person, period=T, subsamples=50, refine_below=math.inf):
    """Minimal distance over [0, period] between the cubic CoM (jerk (a_next - a) / period) and a
    person (x, y, vx, vy) moving straight; returns (distance, tau). The sub-sampled minimum is refined
    by golden section when it is below refine_below."""
    j = tuple((a_next[i] - a[i]) / period for i in range(2))
    x, y, vx, vy = person

    def dist(tau):
        p = com_at(c, v, a, j, tau)
        return math.hypot(p[0] - (x + vx * tau), p[1] - (y + vy * tau))

    taus = [period * s / subsamples for s in range(subsamples + 1)]
    values = [dist(t) for t in taus]
    i = min(range(len(values)), key=values.__getitem__)
    if values[i] >= refine_below:
        return values[i], taus[i]
    lo, hi = taus[max(i - 1, 0)], taus[min(i + 1, subsamples)]
    g = (math.sqrt(5) - 1) / 2
    for _ in range(60):
        m1, m2 = hi - g * (hi - lo), lo + g * (hi - lo)
        if dist(m1) < dist(m2):
            hi = m2
        else:
            lo = m1
    tau = (lo + hi) / 2
    best = min((values[i], taus[i]), (dist(tau), tau))
    return best


def analyse_run(folder):
    """Continuous minimum over a run's intervals; returns (min distance, its time, skipped intervals)."""
    trace = list(csv.DictReader(open(os.path.join(folder, "trace.csv"), encoding="utf-8")))
    people = {}
    for r in csv.DictReader(open(os.path.join(folder, "people.csv"), encoding="utf-8")):
        people.setdefault(int(r["cycle"]), []).append(tuple(float(r[k]) for k in ("x", "y", "vx", "vy")))
    best, when, skipped = math.inf, None, 0
    for k in range(len(trace) - 1):
        s, n = trace[k], trace[k + 1]
        c = (float(s["com_x"]), float(s["com_y"]))
        v = (float(s["com_vx"]), float(s["com_vy"]))
        a = (float(s["com_ax"]), float(s["com_ay"]))
        a1 = (float(n["com_ax"]), float(n["com_ay"]))
        j = tuple((a1[i] - a[i]) / T for i in range(2))
        end = com_at(c, v, a, j, T)
        if math.hypot(end[0] - float(n["com_x"]), end[1] - float(n["com_y"])) > CUBIC_MATCH:
            skipped += 1
            continue
        for person in people.get(k, []):
            x, y = person[0], person[1]
            if math.hypot(c[0] - x, c[1] - y) > 2.0:  # no robot or person covers 1.5 m in 0.1 s
                continue
            d, tau = interval_min_distance(c, v, a, a1, person, refine_below=D0 + 0.01)
            if d < best:
                best, when = d, float(s["t"]) + tau
    return best, when, skipped


SCENARIO = """robot:
  max_feet_separation: 0.6
controller:
  horizon: 1.8
  reference_velocity: [0.5, 0]
simulation:
  duration: 20
crowd:
  file: {crowd}
perception:
  fov_radius: 4
  error_model: exact
strategy:
  name: {strategy}
  min_separation: 0.5
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sweep_dir")
    ap.add_argument("--crowds", type=int, default=100)
    ap.add_argument("--strategy", action="append")
    ap.add_argument("--tolerance", type=float, default=1e-3, help="the collision test's (simulation.feasibility_tolerance)")
    ap.add_argument("--keep", help="folder for the reruns (default: a temporary one)")
    args = ap.parse_args()
    strategies = args.strategy or ["emergency-stop", "relaxed-collisions"]
    here = os.path.dirname(os.path.abspath(__file__))
    exe = os.environ.get("CROWDWALK", os.path.join(here, "..", "..", "build", "apps", "crowdwalk", "crowdwalk"))
    rows = {}
    for r in csv.DictReader(open(os.path.join(args.sweep_dir, "runs.csv"), encoding="utf-8")):
        if float(r["position_error"]) == 0 and float(r["velocity_error"]) == 0 and r["error_model"] == "exact":
            rows[(r["strategy"], int(r["crowd_index"]))] = r
    work = args.keep or tempfile.mkdtemp(prefix="between-samples-")
    os.makedirs(work, exist_ok=True)
    print(f"| strategy | runs | failures (at the samples) | successes below d0 - {args.tolerance:g} m between samples "
          "| failure rate: samples → continuous | smallest distance [m] | intervals skipped |")
    print("|---|---|---|---|---|---|---|")
    for strategy in strategies:
        failures, extra, deepest, skipped_total, n = 0, 0, math.inf, 0, 0
        for k in range(args.crowds):
            row = rows.get((strategy, k))
            if row is None:
                sys.exit(f"{args.sweep_dir}/runs.csv: expected a run of {strategy}, crowd {k} in the cell (0, 0)")
            crowd = os.path.abspath(os.path.join(args.sweep_dir, "crowds", "size-16_speed-0.5", f"crowd-{k:03d}.csv"))
            folder = os.path.join(work, f"{strategy}-{k:03d}")
            scenario = folder + ".yaml"
            with open(scenario, "w", encoding="utf-8") as f:
                f.write(SCENARIO.format(crowd=crowd, strategy=strategy))
            if not os.path.exists(os.path.join(folder, "summary.json")):
                subprocess.run([exe, "run", scenario, "--out", folder], check=True, stdout=subprocess.DEVNULL)
            summary = json.load(open(os.path.join(folder, "summary.json"), encoding="utf-8"))
            if summary["outcome"] != row["outcome"] or abs(summary["min_distance"] - float(row["min_distance"])) > 1e-12:
                sys.exit(f"{folder}: the rerun differs from the sweep's row (outcome {summary['outcome']} vs "
                         f"{row['outcome']}, min distance {summary['min_distance']} vs {row['min_distance']})")
            n += 1
            d, _, skipped = analyse_run(folder)
            skipped_total += skipped
            if row["outcome"] != "success":
                failures += 1
            elif d < D0 - args.tolerance:
                extra += 1
                deepest = min(deepest, d)
        print(f"| {strategy} | {n} | {failures} | {extra} | {100 * failures / n:.0f} % → {100 * (failures + extra) / n:.0f} % "
              f"| {deepest if extra else float('nan'):.4f} | {skipped_total} |")


if __name__ == "__main__":
    main()
