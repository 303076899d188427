#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Steps per second of dgap.Env in the hospital at 10 Hz control, against the C++ loop.

    PYTHONPATH=build/python python3 bench/python_env_bench.py [--steps 3000] [--repeat 3]
        [--vec 16] [--only vec]

Rows: zero action from Python (Env.step), the same zero commands stepped in C++
(the C++ loop's per-step cost, no Python in between), the path follower acting
(step(None)), dynamic gap acting (step(None)), a random external action, and
dgap.VecEnv with --vec environments and zero actions (one VecEnv.step is --vec
environment steps; the row counts environment steps). Each row reports the best of
--repeat runs, in CPU time (time.process_time, fair on a shared machine; one thread,
so CPU time is one core's) and wall time. --only vec runs the VecEnv row alone.
"""

import argparse
import pathlib
import time

import numpy as np

import dgap

SCENARIO = pathlib.Path(__file__).resolve().parents[1] / "scenarios/hospital/hospital_00.yaml"


def measure(make_env, steps, step_fn):
    env = make_env()
    env.reset()
    done = 0
    cpu = wall = 0.0
    while done < steps:
        c0, w0 = time.process_time(), time.perf_counter()
        n = step_fn(env, steps - done)
        cpu += time.process_time() - c0
        wall += time.perf_counter() - w0
        done += n
        if done < steps:
            env.reset()
    return done, cpu, wall


def python_steps(action):
    def run(env, budget):
        n = 0
        while n < budget:
            a = action() if callable(action) else action
            _, _, terminated, truncated, _ = env.step(a)
            n += 1
            if terminated or truncated:
                break
        return n
    return run


def cpp_steps(env, budget):
    return env._env.step_zero(budget)


def measure_vec(n_envs, steps):
    """Environment steps, CPU and wall seconds of VecEnv stepping zero actions."""
    vec = dgap.VecEnv([str(SCENARIO)], n_envs, seed=1)
    actions = np.zeros((n_envs, 2))
    calls = max(1, steps // n_envs)
    c0, w0 = time.process_time(), time.perf_counter()
    for _ in range(calls):
        vec.step(actions)
    return calls * n_envs, time.process_time() - c0, time.perf_counter() - w0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--vec", type=int, default=16, help="environments of the VecEnv row")
    parser.add_argument("--only", choices=["all", "vec"], default="all")
    args = parser.parse_args()
    zero = np.zeros(3)
    rng = np.random.default_rng(1)
    rows = [
        ("zero action (Python Env.step)", lambda: dgap.Env(SCENARIO, terminate_on_collision=False),
         python_steps(zero)),
        ("zero action (C++ loop, same env)", lambda: dgap.Env(SCENARIO, terminate_on_collision=False),
         cpp_steps),
        ("random external action", lambda: dgap.Env(SCENARIO, terminate_on_collision=False),
         python_steps(lambda: rng.uniform(-1, 1, 3))),
        ("path planner acting (step(None))",
         lambda: dgap.Env(SCENARIO, planner="path", terminate_on_collision=False),
         python_steps(None)),
        ("dgap acting (step(None))",
         lambda: dgap.Env(SCENARIO, planner="dgap", terminate_on_collision=False),
         python_steps(None)),
    ]
    print(f"| what | steps | CPU µs/step | steps/s (CPU) | steps/s (wall) |")
    print("|---|---|---|---|---|")
    if args.only == "vec":
        rows = []
    results = {}
    for name, make_env, fn in rows:
        best = None
        for _ in range(args.repeat):
            n, cpu, wall = measure(make_env, args.steps, fn)
            if best is None or cpu < best[1]:
                best = (n, cpu, wall)
        n, cpu, wall = best
        results[name] = cpu / n
        print(f"| {name} | {n} | {1e6 * cpu / n:.1f} | {n / cpu:.0f} | {n / wall:.0f} |",
              flush=True)
    best = None
    for _ in range(args.repeat):
        n, cpu, wall = measure_vec(args.vec, args.steps)
        if best is None or cpu < best[1]:
            best = (n, cpu, wall)
    n, cpu, wall = best
    print(f"| VecEnv, {args.vec} environments, zero actions | {n} | {1e6 * cpu / n:.1f} | "
          f"{n / cpu:.0f} | {n / wall:.0f} |", flush=True)
    if args.only == "vec":
        return
    py = results["zero action (Python Env.step)"]
    cpp = results["zero action (C++ loop, same env)"]
    print(f"\nPython overhead over the C++ loop (zero action, CPU): {100 * (py / cpp - 1):.1f} %")


if __name__ == "__main__":
    main()
