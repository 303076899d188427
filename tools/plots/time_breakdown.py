#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Where a planner's time to goal goes, over every episode of result files.

Reads results.jsonl files (ours and Arena's) and, with --trajectories DIR, one trajectory CSV
per episode (`dgap run --trajectory`; made here with --make when missing). Prints markdown:

  * per world: successes, collisions, the median time-to-goal ratio against each reference
    planner over the scenarios both reached;
  * per world: shares of the planner's episode time standing (speed < 0.05 m/s), below half
    speed, within the goal-approach range of the goal, the planning calls following a gap,
    the global path (stall recovery), go-to-goal, stand-still, the control periods with the
    safety filter active / its moving-return and escape terms active, the MPC solves with a
    barrier active, mean speed against the per-axis box limit in the direction travelled,
    and per-episode stand-still time and direction reversals.

Reads files only; with --make it runs the `dgap` binary, nothing else.
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

STAND_SPEED = 0.05  # m/s: below this the robot stands
REVERSAL_MIN_SPEED = 0.2  # m/s: headings compared only while moving
REVERSAL_WINDOW = 1.0  # s: a reversal is a heading change over 120° within this window
REVERSAL_ANGLE = 2.0 * math.pi / 3.0
SAMPLE = 0.1  # s: resampling period of the trajectory CSV


def load(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def label(record):
    """World label: Arena's maps (scenario `<map>/<index>`) get an `arena/` prefix, since
    both suites have a `factory`."""
    return ("arena/" if "/" in record["scenario"] else "") + record["world"]


def scenario_path(record, data_dir, arena_dir):
    name = record["scenario"]
    if "/" in name:  # Arena: <map>/<index>
        world, index = name.split("/")
        return (os.path.join(arena_dir, "scenarios", world, index + ".json"),
                os.path.join(arena_dir, "maps", world, "map.yaml"))
    return os.path.join(data_dir, "scenarios", record["world"], name + ".yaml"), None


def goal_of(scenario_file):
    if scenario_file.endswith(".json"):
        with open(scenario_file) as f:
            return json.load(f)["robots"][0]["goal"][:2]
    import yaml  # only ours are YAML
    with open(scenario_file) as f:
        return yaml.safe_load(f)["robot"]["goal"]


def csv_name(record):
    return record["episode_key"].replace("/", "__") + ".csv"


def make_trajectories(records, args):
    os.makedirs(args.trajectories, exist_ok=True)

    def run(r):
        out = os.path.join(args.trajectories, csv_name(r))
        if os.path.exists(out):
            return
        scen, map_yaml = scenario_path(r, args.data_dir, args.arena_dir)
        cmd = ["nice", "-n", "19", args.dgap, "run", scen, "--planner", r["planner"],
               "--trajectory", out + ".tmp"]
        if map_yaml:
            cmd += ["--map", map_yaml]
        for s in args.set or []:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        os.replace(out + ".tmp", out)

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        list(pool.map(run, records))


def series_metrics(path, goal, approach_range):
    """Time-weighted shares from one trajectory CSV, resampled every SAMPLE seconds (the
    velocity direction comes from the position change over one sample)."""
    total = stand = slow = approach = 0.0
    box_sum = box_time = 0.0
    reversals = 0
    headings = []  # (t, heading) while moving, for reversals
    prev = None
    with open(path) as f:
        for row in csv.DictReader(f):
            t = float(row["t"])
            if prev is not None and t - prev[0] < SAMPLE - 1e-9:
                continue
            x, y = float(row["x"]), float(row["y"])
            if prev is None:
                prev = (t, x, y)
                continue
            dt = t - prev[0]
            vx, vy = (x - prev[1]) / dt, (y - prev[2]) / dt
            prev = (t, x, y)
            v = math.hypot(vx, vy)
            total += dt
            stand += dt if v < STAND_SPEED else 0.0
            slow += dt if v < 0.5 else 0.0
            if math.hypot(goal[0] - x, goal[1] - y) < approach_range:
                approach += dt
            if v > REVERSAL_MIN_SPEED:
                # Speed as a share of the per-axis box limit along the heading (1 m/s axes).
                box_sum += dt * max(abs(vx), abs(vy))
                box_time += dt
                h = math.atan2(vy, vx)
                while headings and t - headings[0][0] > REVERSAL_WINDOW:
                    headings.pop(0)
                if any(abs(math.remainder(h - h0, 2 * math.pi)) > REVERSAL_ANGLE
                       for _, h0 in headings):
                    reversals += 1
                    headings.clear()
                headings.append((t, h))
    return dict(total=total, stand=stand, slow=slow, approach=approach,
                box_use=box_sum / box_time if box_time > 0 else float("nan"),
                reversals=reversals)


def pct(a, b):
    return f"{100.0 * a / b:.0f} %" if b else "–"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="+", help="results.jsonl files")
    ap.add_argument("--planner", default="dgap")
    ap.add_argument("--against", default="teb,dwa,mpc",
                    help="reference planners for the time-to-goal ratio")
    ap.add_argument("--reference", action="append",
                    help="results.jsonl to take the reference planners from (default: the "
                    "same files)")
    ap.add_argument("--trajectories", help="folder of <planner>__<world>__<scenario>.csv")
    ap.add_argument("--make", action="store_true", help="run dgap for missing CSVs")
    ap.add_argument("--dgap", default="build/tools/dgap")
    ap.add_argument("--data-dir", default=".")
    ap.add_argument("--arena-dir", default="../shared/arena")
    ap.add_argument("--set", action="append", help="override passed to dgap run with --make")
    ap.add_argument("-j", "--jobs", type=int, default=2)
    ap.add_argument("--goal-approach-range", type=float, default=5.0)
    args = ap.parse_args()

    records = [r for f in args.results for r in load(f)]
    mine = [r for r in records if r["planner"] == args.planner and r.get("outcome") != "error"]
    refs = [r for f in (args.reference or args.results) for r in load(f)]
    worlds = list(dict.fromkeys(label(r) for r in mine))
    time_of = {(r["planner"], label(r), r["scenario"]): r["time_to_goal"] for r in refs
               if r["outcome"] == "success"}

    print(f"### {args.planner}: outcomes and median time-to-goal ratio\n")
    against = [a for a in args.against.split(",") if a]
    print("| world | success | collision | timeout | " +
          " | ".join(f"vs {a} (n)" for a in against) + " |")
    print("|---|---|---|---|" + "---|" * len(against))
    for w in worlds:
        rs = [r for r in mine if label(r) == w]
        n = {o: sum(r["outcome"] == o for r in rs) for o in ("success", "collision", "timeout")}
        cells = []
        for a in against:
            ratios = [r["time_to_goal"] / time_of[(a, w, r["scenario"])] for r in rs
                      if r["outcome"] == "success" and time_of.get((a, w, r["scenario"]))]
            cells.append(f"{statistics.median(ratios):.3f} ({len(ratios)})" if ratios else "–")
        print(f"| {w} | {n['success']} | {n['collision']} | {n['timeout']} | " +
              " | ".join(cells) + " |")

    print(f"\n### {args.planner}: where the time goes (sums over each world's episodes)\n")
    cols = ["standing s / ep (record)", "reversals / ep (record)", "planning: gap", "path", "go-to-goal", "stand-still", "goal approach calls",
            "filter active", "filter moving", "filter escape", "MPC barrier active"]
    if args.trajectories:
        if args.make:
            make_trajectories(mine, args)
        cols = ["standing", "< 0.5 m/s", "near goal", "mean speed",
                "speed / box limit", "reversals / ep", "standing s / ep"] + cols
    print("| world | " + " | ".join(cols) + " |")
    print("|---|" + "---|" * len(cols))
    for w in worlds:
        rs = [r for r in mine if label(r) == w]
        c = lambda k: sum(r["counters"].get(k, 0) for r in rs)  # noqa: E731
        ps = lambda k: c("plan_status." + k)  # noqa: E731
        plans = sum(r["plan_calls"] for r in rs)
        controls = sum(r["control_time"]["count"] for r in rs)
        solves = sum(v for r in rs for k, v in r["counters"].items() if k.startswith("mpc_status."))
        motion = [r for r in rs if "stalled_time" in r]
        row = [f"{statistics.mean(r['stalled_time'] for r in motion):.1f}" if motion else "–",
               f"{statistics.mean(r['direction_reversals'] for r in motion):.1f}" if motion
               else "–",
               pct(ps("following_gap"), plans), pct(ps("following_path"), plans),
               pct(ps("go_to_goal"), plans), pct(ps("stand_still"), plans),
               pct(c("goal_approaches"), plans), pct(c("safety_filter_active"), controls),
               pct(c("safety_filter_moving_active"), controls),
               pct(c("safety_filter_escape_active"), controls),
               pct(c("mpc_barrier_active"), solves) if any(
                   "mpc_barrier_active" in r["counters"] for r in rs) else "–"]
        if args.trajectories:
            ms = []
            for r in rs:
                path = os.path.join(args.trajectories, csv_name(r))
                if not os.path.exists(path):
                    continue
                scen, _ = scenario_path(r, args.data_dir, args.arena_dir)
                ms.append(series_metrics(path, goal_of(scen), args.goal_approach_range))
            tot = sum(m["total"] for m in ms)
            dist = sum(r["path_length"] for r in rs)
            box = [m["box_use"] for m in ms if not math.isnan(m["box_use"])]
            row = [pct(sum(m["stand"] for m in ms), tot), pct(sum(m["slow"] for m in ms), tot),
                   pct(sum(m["approach"] for m in ms), tot),
                   f"{dist / sum(r['duration'] for r in rs):.2f}",
                   f"{statistics.mean(box):.2f}" if box else "–",
                   f"{statistics.mean(m['reversals'] for m in ms):.1f}" if ms else "–",
                   f"{statistics.mean(m['stand'] for m in ms):.1f}" if ms else "–"] + row
        print(f"| {w} | " + " | ".join(row) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
