#!/usr/bin/python3
"""Plots of a crowdwalk sweep (doc/eval.md), drawn from runs.csv and the cells.csv written by
`crowdwalk report` (which computes every rate and its 95 % Wilson interval; this script only
draws). Called by `crowdwalk report DIR`; by hand:

    /usr/bin/python3 scripts/report/plots.py --runs DIR/runs.csv --cells DIR/report/cells.csv --out DIR/report

(the settings columns and their labels from DIR/report/columns.json, `crowdwalk columns`).

Writes PNG + SVG pairs into --out and prints the PNG names (relative to --out), one per line.
Figures:
  fig4_<panel>      failure rate and median anticipation time against R per (H, crowd speed),
                    R_min = H (crowd speed + 0.5) marked (when R varies)
  failures          failure rate per strategy and uncertainty pair, collisions and falls stacked
                    (when the strategy or the uncertainty varies)
  false_alarms      false-alarm rate per strategy and uncertainty pair
  collision_velocities  robot and person velocities along the contact direction at collisions
  anticipation      distribution of the anticipation times of failures per strategy and H
  d0_sensitivity    failure rate against d0 (when d0 varies)
Needs numpy and matplotlib (Debian: python3-numpy, python3-matplotlib).
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REFERENCE_SPEED = 0.5  # ċˣ_ref of eq. (12) [m/s]
# The settings columns and their plain labels (the combining accents of ṁ̃ do not render in
# matplotlib's default font): from the machine-readable column list (`crowdwalk columns`, written
# as columns.json beside cells.csv by `crowdwalk report`), read in main().
SETTINGS = []
LABELS = {}

plt.rcParams["svg.hashsalt"] = "crowdwalk"  # reproducible SVG ids
plt.rcParams["figure.dpi"] = 100
plt.rcParams["font.size"] = 9


def read_csv_header(path):
    with open(path, newline="") as f:
        return next(csv.reader(f), [])


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(text):
    return float("nan") if text in ("", None) else float(text)


def varying(rows, names):
    return [n for n in names if len({r[n] for r in rows}) > 1]


MARK = None  # --mark TEXT: written across every figure (a sweep whose runner is not the simulation)


def save(fig, out, name, written):
    fig.tight_layout()
    if MARK:
        fig.text(0.5, 0.5, MARK, ha="center", va="center", rotation=25, fontsize=16, color="#d62728", alpha=0.45,
                 transform=fig.transFigure, zorder=100)
    fig.savefig(os.path.join(out, name + ".png"), dpi=120, metadata={"Software": None})
    fig.savefig(os.path.join(out, name + ".svg"), metadata={"Date": None})
    plt.close(fig)
    written.append(name + ".png")


def slug(text):
    keep = "".join(c if c.isalnum() or c in "-." else "_" for c in text)
    return keep.strip("_") or "all"


def error_bars(cells, rate):
    r = np.array([num(c[rate]) for c in cells])
    lo = np.array([num(c[rate + "_lower"]) for c in cells])
    hi = np.array([num(c[rate + "_upper"]) for c in cells])
    return 100 * r, 100 * np.vstack([r - lo, hi - r])


def fig4(cells, vary, out, written):
    """Failure rate and median anticipation time against R, per H (columns) and speed (colours)."""
    panel_keys = [n for n in vary if n not in ("fov_radius", "horizon", "crowd_speed")]
    panels = {}
    for c in cells:
        panels.setdefault(tuple(c[k] for k in panel_keys), []).append(c)
    for key, panel in panels.items():
        horizons = sorted({float(c["horizon"]) for c in panel})
        speeds = sorted({float(c["crowd_speed"]) for c in panel})
        colours = plt.cm.viridis(np.linspace(0.0, 0.85, len(speeds)))
        fig, axes = plt.subplots(2, len(horizons), figsize=(max(5.5, 3.6 * len(horizons)), 6.4), squeeze=False,
                                 sharex=True)
        for j, H in enumerate(horizons):
            for colour, v in zip(colours, speeds):
                line = sorted((c for c in panel if float(c["horizon"]) == H and float(c["crowd_speed"]) == v),
                              key=lambda c: float(c["fov_radius"]))
                line = [c for c in line if math.isfinite(float(c["fov_radius"]))]
                if not line:
                    continue
                R = np.array([float(c["fov_radius"]) for c in line])
                rate, err = error_bars(line, "failure_rate")
                axes[0][j].errorbar(R, rate, yerr=err, color=colour, marker="o", ms=3, capsize=2,
                                    label=f"crowd speed {v:g} m/s")
                ant = np.array([num(c["anticipation_median"]) for c in line])
                axes[1][j].plot(R, ant, color=colour, marker="o", ms=3, label=f"crowd speed {v:g} m/s")
                r_min = H * (v + REFERENCE_SPEED)
                grid = np.linspace(min(R.min(), r_min), max(R.max(), r_min), 200)
                axes[1][j].plot(grid, np.minimum(H, grid / (v + REFERENCE_SPEED)), color=colour, ls=":", lw=1)
                for ax in (axes[0][j], axes[1][j]):
                    ax.axvline(r_min, color=colour, ls="--", lw=0.8)
            axes[0][j].set_title(f"H = {H:g} s")
            axes[0][j].set_ylim(-2, 102)
            axes[1][j].axhline(H, color="grey", lw=0.6)
            axes[1][j].set_xlabel("R, field of view [m]")
        axes[0][0].set_ylabel("failure rate [%] (95 % Wilson)")
        axes[1][0].set_ylabel("median anticipation time [s]")
        axes[0][0].legend(fontsize=7)
        title = ", ".join(f"{LABELS[k]} = {v}" for k, v in zip(panel_keys, key))
        fig.suptitle("Fig. 4 analogue" + (f" ({title})" if title else "") +
                     "\ndashed: R_min = H (crowd speed + 0.5 m/s), eq. (12); dotted: min(H, R / (crowd speed + 0.5 m/s))", fontsize=8)
        save(fig, out, "fig4" + ("_" + slug("_".join(key)) if key else ""), written)


def pair_label(c):
    return f"{float(c['position_error']):g} m\n{float(c['velocity_error']):g} m/s"


def by_strategy_and_uncertainty(cells, vary, out, written):
    others = [n for n in vary if n not in ("strategy", "position_error", "velocity_error")]
    groups = {}
    for c in cells:
        groups.setdefault(tuple(c[k] for k in others), []).append(c)
    for key, group in groups.items():
        suffix = ("_" + slug("_".join(key))) if key else ""
        title = ", ".join(f"{LABELS[k]} = {v}" for k, v in zip(others, key))
        strategies = list(dict.fromkeys(c["strategy"] for c in group))
        pairs = list(dict.fromkeys((c["position_error"], c["velocity_error"]) for c in group))
        width = 0.8 / len(strategies)
        x = np.arange(len(pairs))
        for what in ("failures", "false_alarms"):
            fig, ax = plt.subplots(figsize=(min(11.0, max(5.0, 0.3 * len(pairs) * len(strategies) + 2.0)), 4.4))
            for i, s in enumerate(strategies):
                row = []
                for p in pairs:
                    match = [c for c in group if c["strategy"] == s and (c["position_error"], c["velocity_error"]) == p]
                    row.append(match[0] if match else None)
                xs = x - 0.4 + width * (i + 0.5)
                colour = plt.cm.tab10(i)
                present = [c for c in row if c is not None]
                xs_present = np.array([xv for xv, c in zip(xs, row) if c is not None])
                if what == "failures":
                    coll = np.array([100 * num(c["collision_rate"]) for c in present])
                    fall = np.array([100 * num(c["fall_rate"]) for c in present])
                    ax.bar(xs_present, coll, width, color=colour, label=f"{s}: collisions")
                    ax.bar(xs_present, fall, width, bottom=coll, color=colour, alpha=0.45, hatch="//",
                           label=f"{s}: falls")
                    rate, err = error_bars(present, "failure_rate")
                else:
                    ok = [c for c in present if num(c["false_alarm_rate"]) == num(c["false_alarm_rate"])]
                    xs_present = np.array([xv for xv, c in zip(xs, row) if c is not None and c in ok])
                    present = ok
                    if not present:
                        continue
                    rate, err = error_bars(present, "false_alarm_rate")
                    ax.bar(xs_present, rate, width, color=colour, label=s)
                ax.errorbar(xs_present, rate, yerr=err, fmt="none", ecolor="black", capsize=2, lw=0.8)
            ax.set_xticks(x)
            ax.set_xticklabels([pair_label({"position_error": p[0], "velocity_error": p[1]}) for p in pairs], fontsize=7)
            ax.set_xlabel("uncertainty: position error bound [m] / velocity error bound [m/s]")
            if what == "failures":
                ax.set_ylabel("failure rate [%] (95 % Wilson)")
                ax.set_title("Tables IV–V analogue: failures per strategy" + (f" ({title})" if title else ""), fontsize=9)
            else:
                ax.set_ylabel("false alarms [% of successful runs]")
                ax.set_title("False alarms" + (f" ({title})" if title else ""), fontsize=9)
            ax.set_ylim(0, 105)
            ax.legend(fontsize=6, ncol=2)
            save(fig, out, what + suffix, written)


def collision_velocities(runs, out, written):
    collisions = [r for r in runs if r["outcome"] == "collision"]
    if not collisions:
        return
    strategies = list(dict.fromkeys(r["strategy"] for r in runs))
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.4), sharey=False)
    for ax, column, title in ((axes[0], "collision_robot_velocity", "robot ċ·n (negative: moving away)"),
                              (axes[1], "collision_person_velocity", "person −ṁ·n (positive: approaching)")):
        data = [[num(r[column]) for r in collisions if r["strategy"] == s] for s in strategies]
        keep = [(s, d) for s, d in zip(strategies, data) if d]
        ax.boxplot([d for _, d in keep], labels=[s for s, _ in keep], showfliers=True)
        ax.axhline(0, color="grey", lw=0.6)
        ax.set_title(title, fontsize=9)
        ax.set_ylabel("velocity along the contact [m/s]")
        ax.tick_params(axis="x", labelsize=7, rotation=15)
    fig.suptitle("Velocities at the collisions (Tables IV–V report their medians)", fontsize=9)
    save(fig, out, "collision_velocities", written)


def anticipation(runs, out, written):
    failures = [r for r in runs if r["outcome"] != "success" and r["anticipation_time"] != ""]
    if not failures:
        return
    groups = list(dict.fromkeys((r["strategy"], r["horizon"]) for r in failures))
    top = max(float(r["anticipation_time"]) for r in failures)
    bins = np.linspace(0, max(top, 0.1) * 1.05, 30)
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for i, (s, H) in enumerate(groups):
        values = [float(r["anticipation_time"]) for r in failures if (r["strategy"], r["horizon"]) == (s, H)]
        ax.hist(values, bins=bins, histtype="step", lw=1.4, color=plt.cm.tab10(i % 10),
                label=f"{s}, H = {float(H):g} s (n = {len(values)})")
        ax.axvline(float(H), color=plt.cm.tab10(i % 10), ls="--", lw=0.8)
    ax.set_xlabel("anticipation time [s] (failure − start of the alarm standing before it)")
    ax.set_ylabel("failures")
    ax.set_title("Anticipation times of failures; dashed: H", fontsize=9)
    ax.legend(fontsize=6)
    save(fig, out, "anticipation", written)


def d0_sensitivity(cells, vary, out, written):
    if "d0" not in vary:
        return
    others = [n for n in vary if n != "d0"]
    lines = {}
    for c in cells:
        lines.setdefault(tuple(c[k] for k in others), []).append(c)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for i, (key, line) in enumerate(lines.items()):
        line = sorted(line, key=lambda c: float(c["d0"]))
        rate, err = error_bars(line, "failure_rate")
        label = ", ".join(f"{LABELS[k]} = {v}" for k, v in zip(others, key)) or "all"
        ax.errorbar([float(c["d0"]) for c in line], rate, yerr=err, marker="o", ms=3, capsize=2,
                    color=plt.cm.tab10(i % 10), label=label)
    ax.set_xlabel("d0, minimal separation [m]")
    ax.set_ylabel("failure rate [%] (95 % Wilson)")
    ax.set_ylim(-2, 102)
    ax.set_title("Sensitivity to d0", fontsize=9)
    ax.legend(fontsize=6)
    save(fig, out, "d0_sensitivity", written)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", required=True, help="runs.csv of a sweep folder")
    parser.add_argument("--cells", required=True, help="cells.csv written by crowdwalk report")
    parser.add_argument("--out", required=True, help="folder of the figures")
    parser.add_argument("--mark", help="text written across every figure (crowdwalk report --allow-fake)")
    parser.add_argument("--columns", help="the column list (`crowdwalk columns`) [default: columns.json beside --cells]")
    args = parser.parse_args()
    global MARK
    MARK = args.mark
    columns = args.columns or os.path.join(os.path.dirname(args.cells), "columns.json")
    with open(columns, encoding="utf-8") as f:
        declared = json.load(f)["settings"]
    cell_columns = set(read_csv_header(args.cells))
    SETTINGS[:] = [s["name"] for s in declared if s["name"] in cell_columns]
    LABELS.update({s["name"]: s["plot_label"] for s in declared})
    runs = read_csv(args.runs)
    cells = read_csv(args.cells)
    os.makedirs(args.out, exist_ok=True)
    written = []
    if not runs:
        return 0
    vary = varying(cells, SETTINGS)
    if "fov_radius" in vary:
        fig4(cells, vary, args.out, written)
    if any(n in vary for n in ("strategy", "position_error", "velocity_error")) or "fov_radius" not in vary:
        by_strategy_and_uncertainty(cells, vary, args.out, written)
    collision_velocities(runs, args.out, written)
    anticipation(runs, args.out, written)
    d0_sensitivity(cells, vary, args.out, written)
    for name in written:
        print(name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
