#!/usr/bin/env python3
"""The overhead of one crowdwalk.Env.step over the C++ control cycle it runs (doc/python.md).

Both run the same scenario in one process, alternating (C++ run, Env run, C++ run, ...) so that
the machine's load falls on both alike. The C++ side times each sim::Simulation::step inside C++
(crowdwalk._crowdwalk._CycleTimer: one Simulation kept from run to run, as the Env keeps its
own); the Python side times each env.step(action) call from Python, the action being the
scenario's own reference (precomputed, so that no policy is timed), and reads the wall time of
the C++ cycle inside that same call (info["step_time_us"]): their difference is the overhead,
measured on the same cycle.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/bench_env.py [--repeats 20]
"""

import argparse
import statistics
import time

import numpy as np

import crowdwalk

CASES = [
    ("walk-alone", "scenarios/walk-alone.yaml", None, None),
    ("crowd-demo emergency-stop", "scenarios/crowd-demo.yaml", "emergency-stop", 1),
    ("crowd-demo relaxed-collisions", "scenarios/crowd-demo.yaml", "relaxed-collisions", 1),
]


def env_step_times(env, actions):
    """Each env.step's wall time from Python, and the C++ cycle's inside it (info["step_time_us"]) [µs]."""
    env.reset()
    times, inside = [], []
    clock = time.perf_counter_ns
    for a in actions:
        begin = clock()
        out = env.step(a)
        times.append((clock() - begin) / 1000.0)
        inside.append(out[4]["step_time_us"])
        if out[2] or out[3]:
            break
    return times, inside


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20, help="runs of each side, alternating")
    parser.add_argument("--root", default=".", help="the repository (scenario paths are relative to it)")
    args = parser.parse_args()
    print(f"crowdwalk {crowdwalk.__version__}; {args.repeats} alternating runs of each side per scenario")
    print("| scenario | steps | C++ cycle, C++ loop: median [µs] | Env.step: median [µs] | overhead vs the C++ loop "
          "(medians) | Env.step − its own C++ cycle: median [µs] | the same, relative to the C++ cycle |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, path, strategy, seed in CASES:
        scenario = crowdwalk.Scenario.load(f"{args.root}/{path}").with_overrides(strategy=strategy, seed=seed)
        env = crowdwalk.Env(scenario)
        timer = crowdwalk._crowdwalk._CycleTimer(scenario)
        actions = [np.array(scenario.reference_velocity(k * scenario.sampling_period)) for k in range(scenario.num_cycles)]
        cxx, py, paired = [], [], []
        for _ in range(args.repeats):
            c = timer.run()
            p, inside = env_step_times(env, actions)
            assert len(c) == len(p), (len(c), len(p))
            cxx.extend(c)
            py.extend(p)
            paired.extend(a - b for a, b in zip(p, inside))
        mc, mp, mo = statistics.median(cxx), statistics.median(py), statistics.median(paired)
        print(f"| {name} | {len(actions)} | {mc:.1f} | {mp:.1f} | {100 * (mp - mc) / mc:+.1f} % | {mo:.2f} "
              f"| {100 * mo / mc:.1f} % |")


if __name__ == "__main__":
    main()
