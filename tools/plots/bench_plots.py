#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Plots of a `dgap bench` results file, in the layout of the paper's benchmark figure: one
column per world; rows: outcome shares per planner (stacked bars), collisions per trial
(box + points) and planning time per trial (box of the episodes' mean per-call time, on a log
scale: the planners' times span four orders of magnitude).

With OUTDIR/summary.json (written by dgap bench before the plots) also pareto.png, success
against time to goal (one point per planner x world, with the Wilson interval of the success
share and the bootstrap interval of the mean time to goal; the Pareto front of each world
dashed), and metrics.png, the distribution of every metric by planner (all worlds pooled, over
the episodes the metric's definition covers).

usage: bench_plots.py RESULTS.jsonl OUTDIR
writes OUTDIR/benchmark.png (all three rows) and outcomes.png, collisions.png,
planning_time.png (one row each), pareto.png and metrics.png. Planner order follows
OUTDIR/summary.json when present.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

OUTCOMES = [("success", "#4c9a2a"), ("collision", "#d1495b"), ("timeout", "#edae49"),
            ("error", "#444444")]


def read_records(path):
    """One record per episode_key; a last line without its newline is an interrupted write."""
    with open(path, "rb") as f:
        text = f.read().decode("utf-8", errors="replace")
    lines = text.split("\n")
    records = {}
    for line in lines[:-1]:  # the piece after the last newline is partial (or empty)
        if line.strip():
            record = json.loads(line)
            records[record["episode_key"]] = record
    return list(records.values())


def orders(records, summary_path):
    worlds = sorted({r["world"] for r in records})
    planners = sorted({r["planner"] for r in records})
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
        ranked = []
        for world in summary.get("worlds", []):
            for row in world.get("planners", []):
                if row["planner"] not in ranked:
                    ranked.append(row["planner"])
        planners = [p for p in ranked if p in planners] + [p for p in planners if p not in ranked]
    return worlds, planners


def group(records, world, planner):
    return [r for r in records if r["world"] == world and r["planner"] == planner]


def planning_ms(record):
    timing = record.get("planner_time") or {}
    return 1000.0 * timing["mean"] if timing.get("count", 0) > 0 else None


def draw_outcomes(ax, records, world, planners):
    bottom = [0.0] * len(planners)
    for outcome, colour in OUTCOMES:
        shares = []
        for planner in planners:
            rows = group(records, world, planner)
            hits = sum(1 for r in rows if r.get("outcome") == outcome)
            shares.append(100.0 * hits / len(rows) if rows else 0.0)
        ax.bar(planners, shares, bottom=bottom, color=colour)
        bottom = [b + s for b, s in zip(bottom, shares)]
    ax.set_ylim(0, 100)
    ax.set_ylabel("episodes [%]")


# Planning times below this are drawn at it: a log axis has no zero (the path follower plans in
# well under a microsecond).
PLANNING_FLOOR_MS = 1e-4


def draw_distribution(ax, values_per_planner, planners, ylabel):
    present = [(i, v) for i, v in enumerate(values_per_planner) if v]
    if present:
        ax.boxplot([v for _, v in present], positions=[i for i, _ in present], widths=0.5,
                   showfliers=False)
        for i, values in present:
            # deterministic spread of the points around the box centre
            offsets = [((k * 0.618) % 1.0 - 0.5) * 0.3 for k in range(len(values))]
            ax.plot([i + o for o in offsets], values, ".", color="#1f77b4", alpha=0.6)
    ax.set_xticks(range(len(planners)))
    ax.set_xticklabels(planners)
    ax.set_xlim(-0.6, len(planners) - 0.4)
    ax.set_ylabel(ylabel)


def draw_collisions(ax, records, world, planners):
    values = [[r["collisions"] for r in group(records, world, p)
               if isinstance(r.get("collisions"), (int, float))] for p in planners]
    draw_distribution(ax, values, planners, "collisions per trial")


def draw_planning(ax, records, world, planners):
    values = [[max(t, PLANNING_FLOOR_MS) for t in (planning_ms(r) for r in group(records, world, p))
               if t is not None] for p in planners]
    draw_distribution(ax, values, planners, "planning time per call [ms]")
    ax.set_yscale("log")
    ax.set_ylim(bottom=PLANNING_FLOOR_MS / 2)


def sweep_label(planner):
    """'dgap[inf_ratio=1.5,v0=1]' as 'dgap' over one line per value."""
    return planner.replace("[", "\n").replace(",", "\n").rstrip("]")


ROWS = [("outcomes", draw_outcomes), ("collisions", draw_collisions),
        ("planning_time", draw_planning)]


def figure(records, worlds, planners, rows):
    width = max(3.2 * len(worlds), 4.5)
    if any("[" in p for p in planners):  # sweep cells: room for their multi-line labels
        chars = max(len(line) for p in planners for line in sweep_label(p).split("\n"))
        width = max(width, len(worlds) * (1.0 + 0.075 * chars * len(planners)))
    fig, axes = plt.subplots(len(rows), len(worlds), figsize=(width, 3.0 * len(rows)),
                             squeeze=False)
    for c, world in enumerate(worlds):
        for r, (_, draw) in enumerate(rows):
            draw(axes[r][c], records, world, planners)
            if any("[" in p for p in planners):  # sweep cells: one line per swept value
                axes[r][c].set_xticks(range(len(planners)))
                axes[r][c].set_xticklabels([sweep_label(p) for p in planners], fontsize=7)
            if c > 0:
                axes[r][c].set_ylabel("")
        axes[0][c].set_title(world)
    if rows[0][0] == "outcomes":
        handles = [Patch(color=colour, label=outcome) for outcome, colour in OUTCOMES]
        # One world leaves room for two entries per legend row; more worlds for all four.
        columns = len(handles) if len(worlds) > 1 else 2
        legend_rows = -(-len(handles) // columns)
        fig.legend(handles=handles, loc="upper center", ncol=columns, frameon=False)
        fig.tight_layout(rect=(0, 0, 1, 1 - 0.3 * legend_rows / (3.0 * len(rows))))
    else:
        fig.tight_layout()
    return fig


MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]


def pareto_front(points):
    """The points no other point beats on both success (higher) and time (lower), by time."""
    front = [p for p in points
             if not any(q[1] >= p[1] and q[0] <= p[0] and q != p for q in points)]
    return sorted(front)


def pareto_figure(summary, planners):
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for w, world in enumerate(summary.get("worlds", [])):
        points = []
        for row in world.get("planners", []):
            cell = row.get("metrics", {}).get("time_to_goal")
            if not cell or row["planner"] not in planners:
                continue
            x, y = cell["mean"], row["success_percent"]
            low, high = row["success_ci95_percent"]
            colour = colours[planners.index(row["planner"]) % len(colours)]
            ax.errorbar(x, y, xerr=[[x - cell["ci95"][0]], [cell["ci95"][1] - x]],
                        yerr=[[y - low], [high - y]], fmt=MARKERS[w % len(MARKERS)],
                        color=colour, capsize=2, alpha=0.85)
            points.append((x, y))
        front = pareto_front(points)
        if len(front) > 1:
            ax.plot([p[0] for p in front], [p[1] for p in front], "--", color="#888888",
                    linewidth=0.8)
    handles = [plt.Line2D([], [], color=colours[i % len(colours)], marker="o", linestyle="",
                          label=p) for i, p in enumerate(planners)]
    handles += [plt.Line2D([], [], color="#444444", marker=MARKERS[w % len(MARKERS)],
                           linestyle="", label=world["world"])
                for w, world in enumerate(summary.get("worlds", []))]
    ax.legend(handles=handles, loc="lower left", fontsize=8, ncol=2, framealpha=0.8)
    ax.set_xlabel("time to goal [s] (mean over successes, 95 % bootstrap interval)")
    ax.set_ylabel("success [%] (95 % Wilson interval)")
    ax.set_ylim(-2, 102)
    fig.tight_layout()
    return fig


def metric_values(records, planner, name, over):
    values = []
    for r in records:
        if r.get("planner") != planner or r.get("outcome") in (None, "error"):
            continue
        if over == "successes" and r.get("outcome") != "success":
            continue
        value = r.get(name)
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            values.append(value)
    return values


def metrics_figure(records, summary, planners):
    metrics = [m for m in summary.get("metric_list", [])
               if any(metric_values(records, p, m["name"], m["over"]) for p in planners)]
    if not metrics:
        return None
    columns = 5
    rows = -(-len(metrics) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 2.6 * rows), squeeze=False)
    for k, metric in enumerate(metrics):
        ax = axes[k // columns][k % columns]
        values = [metric_values(records, p, metric["name"], metric["over"]) for p in planners]
        draw_distribution(ax, values, planners, f"[{metric['unit']}]")
        ax.set_title(metric["name"], fontsize=9)
        ax.tick_params(axis="x", labelsize=7, labelrotation=45)
    for k in range(len(metrics), rows * columns):
        axes[k // columns][k % columns].axis("off")
    fig.tight_layout()
    return fig


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    results, outdir = argv[1], argv[2]
    records = read_records(results)
    if not records:
        print(f"bench_plots: {results} holds no records", file=sys.stderr)
        return 1
    os.makedirs(outdir, exist_ok=True)
    worlds, planners = orders(records, os.path.join(outdir, "summary.json"))
    outputs = [("benchmark", ROWS)] + [(name, [row]) for row in ROWS for name in [row[0]]]
    for name, rows in outputs:
        fig = figure(records, worlds, planners, rows)
        fig.savefig(os.path.join(outdir, name + ".png"), dpi=120)
        plt.close(fig)
    summary_path = os.path.join(outdir, "summary.json")
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
        for name, fig in (("pareto", pareto_figure(summary, planners)),
                          ("metrics", metrics_figure(records, summary, planners))):
            if fig is not None:
                fig.savefig(os.path.join(outdir, name + ".png"), dpi=120)
                plt.close(fig)
    return 0


def run(argv):
    """main, with a failure to read the results or write a plot (a missing file, a full disk)
    as one line naming the file and exit 1, not a traceback."""
    try:
        return main(argv)
    except OSError as e:
        print(f"bench_plots: {e.filename or argv[1:]}: {e.strerror or e}", file=sys.stderr)
    except (ValueError, KeyError) as e:
        print(f"bench_plots: {argv[1]}: not a results file dgap bench wrote ({e})", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(run(sys.argv))
