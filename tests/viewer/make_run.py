#!/usr/bin/python3
"""Writes a synthetic run directory in the format of doc/viewer.md, for the viewer's tests and
size measurements, independent of the simulation: a robot walking at 0.5 m/s along x with
fixed-timing footsteps, a crowd walking against it at constant velocity, perception within R
with bounded errors, a plan over the horizon, alarms and (optionally) a collision.

Usage: make_run.py DIR [--duration 20] [--people 16] [--seed 1] [--ignore-collisions] [--alone] [--fov R]
  --alone              only trace.csv and summary.json (no people.csv, plan.csv, footsteps.csv)
  --ignore-collisions  run the whole duration (the synthetic robot does not avoid anybody; by
                       default the run ends at the first cycle where a person is within d0)
"""
import argparse
import json
import math
import os
import random

T = 0.1
STEP = 8  # samples per support period (0.8 s)
H = 1.8
N = 18
D = 0.2
D0 = 0.5
R = 4.0
POS_ERR = 0.15
VEL_ERR = 0.05
SPEED = 0.5
LEVELS = N + 3  # relaxed-collisions: F; C_1..C_N; S_N; O


def num(v):
    return "%.6g" % v


def robot_at(k):
    """CoM, velocity, support side and the support foot at sample k (synthetic gait)."""
    t = k * T
    x = SPEED * max(0.0, t - 0.4)
    period = k // STEP
    if period == 0:
        support, foot = "double", (0.0, 0.0)
    else:
        support = "right" if period % 2 == 1 else "left"
        foot = (SPEED * STEP * T * (period - 0.5), -D / 2 if support == "right" else D / 2)
    y = 0.03 * math.sin(math.pi * (t - STEP * T) / (STEP * T)) if period > 0 else 0.0
    vx = SPEED if t > 0.4 else 0.0
    vy = 0.03 * math.pi / (STEP * T) * math.cos(math.pi * (t - STEP * T) / (STEP * T)) if period > 0 else 0.0
    return (x, y), (vx, vy), support, foot


def disc(rng, radius):
    r = radius * math.sqrt(rng.random())
    a = 2 * math.pi * rng.random()
    return r * math.cos(a), r * math.sin(a)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--people", type=int, default=16)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--ignore-collisions", action="store_true")
    ap.add_argument("--alone", action="store_true")
    ap.add_argument("--fov", type=float, default=R, help="field of view radius R [m] (default 4)")
    a = ap.parse_args()
    os.makedirs(a.dir, exist_ok=True)
    rng = random.Random(a.seed)

    people = []
    while len(people) < (0 if a.alone else a.people):
        x, y = rng.uniform(1, 11), rng.uniform(-4, 4)
        if math.hypot(x, y) < D0:
            continue
        people.append((x, y, -SPEED, max(-0.2, min(0.2, rng.gauss(0, 0.2)))))

    cycles = int(round(a.duration / T))
    trace = ["t,com_x,com_y,com_vx,com_vy,com_ax,com_ay,cop_x,cop_y,foot_x,foot_y,support,status,iterations,"
             "solve_time_us,levels_satisfied,mode,ref_vx,ref_vy,build_time_us,cop_violation,leg_excess,alarm,perceived"]
    people_rows = ["cycle,t,id,x,y,vx,vy,perceived,est_x,est_y,est_vx,est_vy,radius0,radius_rate"]
    plan_rows = ["cycle,i,com_x,com_y,cop_x,cop_y"]
    step_rows = ["cycle,kind,side,x,y,t"]
    step_rows.append("0,landed,left,0,%s,0" % num(D / 2))
    step_rows.append("0,landed,right,0,%s,0" % num(-D / 2))
    first_alarm = None
    failure_person = None
    for k in range(cycles):
        t = round(k * T, 9)
        (cx, cy), (vx, vy), support, foot = robot_at(k)
        seen = 0
        near = (1e9, None)
        for pid, (px, py, pvx, pvy) in enumerate(people):
            mx, my = px + t * pvx, py + t * pvy
            dist = math.hypot(mx - cx, my - cy)
            near = min(near, (dist, pid))
            perceived = dist <= a.fov
            if perceived:
                seen += 1
                ex, ey = disc(rng, POS_ERR)
                evx, evy = disc(rng, VEL_ERR)
                est = "%s,%s,%s,%s,%s,%s" % (num(mx + ex), num(my + ey), num(pvx + evx), num(pvy + evy),
                                             num(D0 + POS_ERR), num(VEL_ERR))
            else:
                est = ",,,,,"
            people_rows.append("%d,%s,%d,%s,%s,%s,%s,%d,%s" % (k, num(t), pid, num(mx), num(my), num(pvx), num(pvy),
                                                              1 if perceived else 0, est))
        alarm = 1 if near[0] < 1.2 else 0
        if alarm and first_alarm is None:
            first_alarm = t
        if near[0] < D0 and not a.ignore_collisions:
            failure_person = near[1]
        levels = "y" + "".join("n" if alarm and i >= N // 2 else "y" for i in range(N)) + ("n" if alarm else "y") + "n"
        if support == "double":
            levels = "y" * (LEVELS - 1) + "n"
        trace.append(",".join([num(t), num(cx), num(cy), num(vx), num(vy), "0", "0", num(foot[0] + 0.02),
                               num(foot[1] * 0.8), num(foot[0]), num(foot[1]), support, "solved", str(20 + k % 7),
                               "800", levels, "walking", "0.5", "0", "100", "0", "0", str(alarm), str(seen)]))
        if failure_person is not None:
            plan_rows.append("%d,0,%s,%s,%s,%s" % (k, num(cx), num(cy), num(foot[0]), num(foot[1])))
            cycles = k + 1
            break
        for i in range(N + 1):
            (qx, qy), _, _, qfoot = robot_at(k + i)
            plan_rows.append("%d,%d,%s,%s,%s,%s" % (k, i, num(qx), num(qy), num(qfoot[0]), num(qfoot[1])))
        # Landed: a new support period starts at this cycle. Planned: the next two landings.
        if k % STEP == 0 and k > 0:
            step_rows.append("%d,landed,%s,%s,%s,%s" % (k, support, num(foot[0]), num(foot[1]), num(t)))
        for j in (1, 2):
            kk = (k // STEP + j) * STEP
            _, _, s2, f2 = robot_at(kk)
            if s2 != "double":
                step_rows.append("%d,planned,%s,%s,%s,%s" % (k, s2, num(f2[0]), num(f2[1]), num(kk * T)))

    failed = failure_person is not None
    end = round((cycles - 1) * T, 9) if failed else a.duration
    summary = {
        "scenario": "synthetic (tests/viewer/make_run.py, seed %d)" % a.seed,
        "outcome": "collision" if failed else "success",
        "end_time": end,
        "failure_time": end if failed else None,
        "collided_person": failure_person,
        "first_alarm_time": first_alarm if not a.alone else None,
        "anticipation_time": (end - first_alarm) if failed and first_alarm is not None else None,
        "cycles": cycles,
        "level_names": ["F"] + ["C%d" % (i + 1) for i in range(N)] + ["S_N", "O"],
        "settings": {
            "robot": {"foot_length": 0.24, "foot_width": 0.14, "feet_separation": D, "sampling_period": T},
            "controller": {"horizon": H},
            "perception": {"fov_radius": a.fov, "position_error_bound": POS_ERR, "velocity_error_bound": VEL_ERR},
            "strategy": {"name": "relaxed-collisions", "min_separation": D0},
        },
    }
    if a.alone:
        del summary["level_names"]
        for row in range(1, len(trace)):
            trace[row] = trace[row].rsplit(",", 2)[0]
        trace[0] = trace[0].rsplit(",", 2)[0]
    files = {"trace.csv": trace, "summary.json": None}
    if not a.alone:
        files.update({"people.csv": people_rows, "plan.csv": plan_rows, "footsteps.csv": step_rows})
    for name, rows in files.items():
        with open(os.path.join(a.dir, name), "w") as f:
            if rows is None:
                json.dump(summary, f, indent=2)
                f.write("\n")
            else:
                f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
