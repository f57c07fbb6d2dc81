#!/usr/bin/env python3
"""The scenario library (scenarios/library/*.yaml but the *-seeded ones, the 12 hand-made, replayed
and generated scenarios) with each gait option against the paper's gait,
scenario by scenario and strategy by strategy (issue 19's paired evidence "on the crowd library").

    library.py CROWDWALK OUT_DIR

CROWDWALK: the program; OUT_DIR: where the variant scenarios and the runs go (created). Each
library file is run by `crowdwalk compare --out` (the four strategies on the same people and seed)
as it is (A, the paper's gait) and with each option written into its text (B): turning feet away
from the nearest predicted collision (controller.turning.yaw_reference: away_from_collision), and
adaptive timing (strategy.adaptive_timing: the first foot and 0.5–1.0 s). Prints, per option, a
Markdown table of every (scenario, strategy) pair whose outcome or failure time differs, and per
strategy the failures of A and B over the library with the discordant pairs and the exact McNemar
p-value. Standard library only.
"""
import glob
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paired import mcnemar_exact  # noqa: E402

OPTIONS = {  # the lines each option inserts after a top-level section key
    "paper": {},
    "turning-away": {"controller:": "  turning: {yaw_reference: away_from_collision}"},
    "adaptive": {"strategy:": "  adaptive_timing: {first_support: true, min_step_duration: 0.5, max_step_duration: 1.0}"},
}
STRATEGIES = ["emergency-stop", "deferrable-stop", "relaxed-collisions", "relaxed-all"]


def variant(text, folder, insert):
    """The scenario's text with `insert`'s lines after their top-level section keys and every
    `file:` made absolute (the variant lives elsewhere)."""
    out = []
    for line in text.splitlines():
        m = re.match(r"^(\s*file:\s*)(\S+)(.*)$", line)
        if m:
            line = m.group(1) + os.path.normpath(os.path.join(folder, m.group(2))) + m.group(3)
        out.append(line)
        key = line.split("#")[0].rstrip()
        if key in insert:
            out.append(insert[key])
    missing = [k for k in insert if k not in (l.split("#")[0].rstrip() for l in text.splitlines())]
    if missing:
        raise ValueError(f"expected a top-level {missing[0]} section, got none")
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    cw, out = argv[1], os.path.abspath(argv[2])
    library = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenarios", "library")
    library = os.path.normpath(library)
    results = {}  # (option, scenario, strategy) -> summary
    for path in sorted(glob.glob(os.path.join(library, "*.yaml"))):
        name = os.path.splitext(os.path.basename(path))[0]
        if name.endswith("-seeded"):
            continue  # one crowd of a seeded archetype: those are swept (scenarios/crowd-models-library.yaml)
        text = open(path).read()
        for option, insert in OPTIONS.items():
            d = os.path.join(out, option, name)
            os.makedirs(d, exist_ok=True)
            scenario = os.path.join(d, "scenario.yaml")
            try:
                varied = variant(text, library, insert)
            except ValueError as e:
                print(f"library.py: {path}: {e}", file=sys.stderr)
                sys.exit(2)
            with open(scenario, "w") as f:
                f.write(varied)
            subprocess.run([cw, "compare", scenario, "--out", os.path.join(d, "runs")], check=True,
                           stdout=subprocess.DEVNULL)
            for s in STRATEGIES:
                with open(os.path.join(d, "runs", s, "summary.json")) as f:
                    results[(option, name, s)] = json.load(f)
    names = sorted({k[1] for k in results})
    failed = lambda r: r["outcome"] in ("collision", "fall")  # noqa: E731
    show = lambda r: r["outcome"] + ("" if r["failure_time"] is None else f" {r['failure_time']:.1f} s")  # noqa: E731
    for option in OPTIONS:
        if option == "paper":
            continue
        print(f"\n{option} (B) against the paper's gait (A), {len(names)} scenarios:\n")
        print("| strategy | failures A | failures B | fail A only | fail B only | McNemar p |")
        print("|---|---|---|---|---|---|")
        for s in STRATEGIES:
            a = [failed(results[("paper", n, s)]) for n in names]
            b = [failed(results[(option, n, s)]) for n in names]
            only_a = sum(x and not y for x, y in zip(a, b))
            only_b = sum(y and not x for x, y in zip(a, b))
            print(f"| {s} | {sum(a)} | {sum(b)} | {only_a} | {only_b} | {mcnemar_exact(only_a, only_b):.2g} |")
        print("\n| scenario | strategy | A | B | time to goal A / B [s] |")
        print("|---|---|---|---|---|")
        for n in names:
            for s in STRATEGIES:
                ra, rb = results[("paper", n, s)], results[(option, n, s)]
                if show(ra) != show(rb) or ra.get("time_to_goal") != rb.get("time_to_goal"):
                    print(f"| {n} | {s} | {show(ra)} | {show(rb)} | {ra.get('time_to_goal')} / {rb.get('time_to_goal')} |")


if __name__ == "__main__":
    main(sys.argv)
