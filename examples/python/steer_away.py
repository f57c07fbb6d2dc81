#!/usr/bin/env python3
"""Drives the robot through a crowd with a hand-written policy (steer away from the nearest
perceived person) in crowdwalk.Env, and plots the walk with matplotlib (a PNG, no display).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/steer_away.py \
        --scenario scenarios/crowd-demo.yaml --seed 1 --out build/steer-away.png

The policy only proposes the reference velocity; the scenario's controller (its strategy's
hierarchy) keeps walking feasible and its safety levels first (doc/python.md)."""

import argparse
import sys

import numpy as np

import crowdwalk


def steer_away(obs, nominal, radius=2.0, gain=0.6):
    """The nominal reference, pushed away from the nearest perceived person within `radius` [m]
    (harder the nearer), at no more than the nominal speed."""
    com = obs["robot"][0:2]
    people = obs["people"][obs["people_mask"]]
    if len(people) == 0:
        return nominal
    offsets = com - people[:, 0:2]
    distances = np.linalg.norm(offsets, axis=1)
    i = int(np.argmin(distances))
    d = distances[i]
    if d >= radius or d == 0.0:
        return nominal
    away = offsets[i] / d
    v = nominal + gain * (1.0 - d / radius) * away
    speed, limit = np.linalg.norm(v), np.linalg.norm(nominal)
    return v * (limit / speed) if speed > limit > 0.0 else v


def drive(scenario, seed, strategy=None):
    """One episode with the policy; returns the finished Run and the number of steps."""
    env = crowdwalk.Env(scenario, seed=seed, strategy=strategy)
    obs, _ = env.reset()
    steps = 0
    while True:
        obs, _, terminated, truncated, _ = env.step(steer_away(obs, env.reference_velocity(obs["t"])))
        steps += 1
        if terminated or truncated:
            return env.result(frame=False), steps


def plot(run, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    trace, people = run.trace, run.people
    fig, ax = plt.subplots(figsize=(8, 4))
    if len(people["id"]):
        for pid in np.unique(people["id"]):
            mine = people["id"] == pid
            ax.plot(people["x"][mine], people["y"][mine], color="0.7", lw=0.8)
            ax.plot(people["x"][mine][-1:], people["y"][mine][-1:], "o", color="0.5", ms=3)
    ax.plot(trace["com_x"], trace["com_y"], color="tab:blue", lw=2, label="robot CoM")
    near = trace["min_distance"] < 1.0
    ax.plot(trace["com_x"][near], trace["com_y"][near], ".", color="tab:red", ms=4, label="a person within 1 m")
    s = run.summary
    ax.set_title(f"steer-away policy, {s['strategy'] or 'walking alone'}: {s['outcome']} at t = {s['end_time']} s")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="scenarios/crowd-demo.yaml")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--strategy", default=None, help="overrides the scenario's strategy.name")
    parser.add_argument("--duration", type=float, default=None, help="overrides simulation.duration [s]")
    parser.add_argument("--out", default="steer-away.png", help="the figure (PNG)")
    args = parser.parse_args(argv)
    try:
        scenario = crowdwalk.Scenario.load(args.scenario)
        if args.duration is not None:
            d = scenario.to_dict()
            d["simulation"]["duration"] = args.duration
            scenario = crowdwalk.Scenario.from_dict(d, source=scenario.source)
        run, steps = drive(scenario, args.seed, args.strategy)
    except crowdwalk.Error as e:
        print(f"steer_away: error: {e}", file=sys.stderr)
        return 2
    plot(run, args.out)
    s = run.summary
    print(f"{steps} steps: {s['outcome']} at t = {s['end_time']} s, min distance {s['min_distance']} m; figure {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
