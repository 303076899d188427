# SPDX-License-Identifier: MIT
"""The Python package dgap: environment, records, planner binding (run by ctest as python_tests)."""

import json
import math
import os
import pathlib
import subprocess
import sys
import types

import numpy as np
import pytest

import dgap

ROOT = pathlib.Path(__file__).resolve().parents[2]
HOSPITAL_00 = ROOT / "scenarios" / "hospital" / "hospital_00.yaml"
EMPTY_00 = ROOT / "scenarios" / "empty" / "empty_00.yaml"
RESULTS = ROOT / "results" / "results.jsonl"
ARENA = ROOT.parent / "shared" / "arena"


def committed(planner, scenario):
    for line in RESULTS.read_text().splitlines():
        r = json.loads(line)
        if r["planner"] == planner and r["scenario"] == scenario:
            return r
    raise AssertionError(f"no committed record for {planner} {scenario}")


def run_to_end(env, action=None):
    obs, info = env.reset()
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(action)
        steps += 1
        if terminated or truncated:
            return info, steps


def test_reset_observation_shapes_and_frames():
    env = dgap.Env(HOSPITAL_00)
    obs, info = env.reset()
    assert set(obs) == {"scan", "goal", "velocity", "pose", "subgoal"}
    assert obs["scan"].shape == (512,) and obs["scan"].dtype == np.float64
    assert np.all(obs["scan"] > 0) and np.all(obs["scan"] <= 5.0)
    assert obs["goal"].shape == (2,) and obs["velocity"].shape == (3,)
    assert obs["pose"].shape == (3,)
    # The goal in polar robot-frame coordinates agrees with the pose and the scenario goal.
    goal = (-14.67, -9.56)  # hospital_00.yaml robot.goal
    x, y, yaw = obs["pose"]
    d, bearing = obs["goal"]
    assert d == pytest.approx(math.hypot(goal[0] - x, goal[1] - y))
    assert math.cos(bearing + yaw) == pytest.approx((goal[0] - x) / d)
    assert math.sin(bearing + yaw) == pytest.approx((goal[1] - y) / d)
    assert info["time"] == 0.0 and info["outcome"] is None


def test_step_advances_one_control_period_and_moves_in_the_robot_frame():
    env = dgap.Env(EMPTY_00)
    obs, _ = env.reset()
    yaw = obs["pose"][2]
    for _ in range(10):
        obs, reward, terminated, truncated, info = env.step([0.5, 0.0, 0.0])
    assert info["time"] == pytest.approx(1.0)
    assert not terminated and not truncated
    # Forward in the robot frame is along the heading in the world frame.
    assert obs["velocity"][0] == pytest.approx(0.5, abs=0.01)  # first-order tracker, gain 5
    assert abs(obs["velocity"][1]) < 1e-3
    assert isinstance(reward, float)
    np.testing.assert_allclose(info["action"], [0.5, 0.0, 0.0])
    assert obs["pose"][2] == pytest.approx(yaw)


def test_dgap_acting_reproduces_the_committed_hospital_00_record():
    record = committed("dgap", "hospital_00")
    env = dgap.Env(HOSPITAL_00, planner="dgap", terminate_on_collision=False)
    info, steps = run_to_end(env)
    got = info["record"]
    assert got["trajectory_hash"] == record["trajectory_hash"]
    assert got["outcome"] == record["outcome"]
    assert got["duration"] == record["duration"]
    assert got["path_length"] == record["path_length"]
    config = record["config"]
    if "metrics" not in config["episode"]:  # recorded before the metric thresholds existed
        config = dict(config, episode=dict(config["episode"], metrics=got["config"]["episode"]["metrics"]))
    # Recorded before the diff-drive keys existed: they hold their holonomic defaults.
    if "model" not in config["sim"]["robot"]:
        config = json.loads(json.dumps(config))
        config["sim"]["robot"].update(model="holonomic", min_speed=0.0)
        config["controller"]["dgap"]["robot.max_vel_theta"] = 0.0
        config["controller"]["controller"]["min_vel_x"] = 0.0
    # Recorded before sim.pedestrians.behavior existed: it holds its default.
    if "behavior" not in config["sim"]["pedestrians"]:
        config = json.loads(json.dumps(config))
        config["sim"]["pedestrians"]["behavior"] = "impassive"
    assert got["config"] == config
    assert steps == math.ceil(record["duration"] * 10 - 1e-9)
    assert "planner_action" in info


def test_run_episode_is_the_dgap_run_record():
    record = dgap.run_episode(HOSPITAL_00, planner="path")
    env = dgap.Env(HOSPITAL_00, planner="path", terminate_on_collision=False)
    info, _ = run_to_end(env)
    assert record["planner"] == "path" and record["scenario"] == "hospital_00"
    assert info["record"]["trajectory_hash"] == record["trajectory_hash"]
    assert record["trajectory_hash"] == committed("path", "hospital_00")["trajectory_hash"]
    for key in ("provenance", "config", "collision_events", "planner_time"):
        assert key in record


def test_same_seed_and_actions_give_the_same_hash_as_the_cpp_loop():
    rng = np.random.default_rng(3)
    actions = rng.uniform(-1, 1, size=(60, 3))

    def hash_of(seed, actions):
        env = dgap.Env(EMPTY_00, seed=seed, timeout=6.0, terminate_on_collision=False)
        env.reset()
        for a in actions:
            obs, r, terminated, truncated, info = env.step(a)
            if terminated or truncated:
                return info["record"]["trajectory_hash"]
        raise AssertionError("episode did not end")

    assert hash_of(5, actions) == hash_of(5, actions)
    assert hash_of(5, actions) != hash_of(6, actions)
    # Zero actions from Python and zero commands stepped in C++ give one trajectory.
    zeros = np.zeros((60, 3))
    env = dgap.Env(EMPTY_00, seed=5, timeout=6.0, terminate_on_collision=False)
    env.reset()
    assert env._env.step_zero(1000) == 60
    assert json.loads(env._env.record_json())["trajectory_hash"] == hash_of(5, zeros)


def test_timeout_truncates_and_step_after_the_end_raises():
    env = dgap.Env(EMPTY_00, timeout=1.0)
    env.reset()
    for k in range(10):
        obs, reward, terminated, truncated, info = env.step(np.zeros(3))
    assert truncated and not terminated and info["outcome"] == "timeout"
    assert info["record"]["outcome"] == "timeout"
    with pytest.raises(RuntimeError):
        env.step(np.zeros(3))
    env.reset()  # a new episode
    env.step(np.zeros(2))


def test_collision_terminates_with_the_collision_reward():
    env = dgap.Env(HOSPITAL_00, planner="path")
    env.reset()
    rewards = []
    while True:
        obs, reward, terminated, truncated, info = env.step(None)
        rewards.append(reward)
        if terminated or truncated:
            break
    # The path follower walks into pedestrians in hospital_00 (committed: a collision).
    assert committed("path", "hospital_00")["outcome"] == "collision"
    assert terminated and info["outcome"] == "collision"
    assert info["record"]["outcome"] == "collision"
    assert info["new_collisions"] == 1 and rewards[-1] < -10


def test_reset_seed_changes_the_episode():
    env = dgap.Env(EMPTY_00, timeout=2.0)
    env.reset(seed=11)
    assert env.seed == 11
    env.reset()
    assert env.seed == 11


def test_stacked_scans_and_pedestrians_in_the_robot_frame():
    env = dgap.Env(EMPTY_00, scan_stack=3, pedestrians=True)
    obs, _ = env.reset()
    assert obs["scans"].shape == (3, 512)
    np.testing.assert_array_equal(obs["scans"][0], obs["scan"])
    first = obs["scan"].copy()
    obs, *_ = env.step([0.0, 0.0, 0.0])
    obs, *_ = env.step([0.0, 0.0, 0.0])
    np.testing.assert_array_equal(obs["scans"][0], first)
    np.testing.assert_array_equal(obs["scans"][2], obs["scan"])
    peds = obs["pedestrians"]
    assert peds.ndim == 2 and peds.shape[1] == 4 and peds.shape[0] > 0
    # A pedestrian within laser range shows up in the scan at its bearing.
    d = np.hypot(peds[:, 0], peds[:, 1])
    k = int(np.argmin(d))
    if d[k] < 4.0:
        bearing = math.atan2(peds[k, 1], peds[k, 0])
        beam = int(round((bearing + math.pi) / (2 * math.pi / 512))) % 512
        assert obs["scan"][beam] == pytest.approx(d[k] - 0.3, abs=0.1)


def test_views_are_read_only_and_copies_are_independent():
    env = dgap.Env(EMPTY_00, copy_obs=False)
    obs, _ = env.reset()
    with pytest.raises(ValueError):
        obs["scan"][0] = 1.0
    env = dgap.Env(EMPTY_00)
    obs, _ = env.reset()
    before = obs["scan"].copy()
    env.step([1.0, 0.0, 0.0])
    np.testing.assert_array_equal(obs["scan"], before)


def test_reward_callable():
    seen = []

    def reward(obs, action, info):
        seen.append(info["progress"])
        return 42.0

    env = dgap.Env(EMPTY_00, reward=reward)
    env.reset()
    _, r, *_ = env.step([1.0, 0.0, 0.0])
    assert r == 42.0 and len(seen) == 1
    assert dgap.rlca_reward(None, None, {"progress": 0.1, "outcome": "success",
                                         "new_collisions": 0, "action": [0, 0, 1.0]}) == \
        pytest.approx(0.25 + 15 - 0.1)


@pytest.mark.parametrize("action, error", [
    ([1.0], ValueError), (np.zeros((2, 3)), ValueError), ([0.0, math.nan, 0.0], ValueError),
    ([0.0, 0.0, math.inf], ValueError), ("fast", (TypeError, ValueError)),
    (object(), (TypeError, ValueError)),
])
def test_bad_actions_raise(action, error):
    env = dgap.Env(EMPTY_00)
    env.reset()
    with pytest.raises(error):
        env.step(action)
    env.step([0.0, 0.0])  # the environment is still usable


def test_step_none_without_planner_and_before_reset_raise():
    env = dgap.Env(EMPTY_00)
    with pytest.raises(RuntimeError):
        env.step([0.0, 0.0])
    env.reset()
    with pytest.raises(ValueError, match="planner"):
        env.step(None)


def test_bad_input_messages(tmp_path):
    with pytest.raises(FileNotFoundError):
        dgap.Env(tmp_path / "missing.yaml")
    with pytest.raises(FileNotFoundError):
        dgap.run_episode(tmp_path / "missing.yaml")
    text = HOSPITAL_00.read_text().replace("timeout:", "timeuot:")
    text = text.replace("world: ../../worlds/", f"world: {ROOT}/worlds/")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if l.startswith("timeuot"))
    with pytest.raises(ValueError, match=rf"bad\.yaml:{line}: timeuot: "):
        dgap.Env(bad)
    with pytest.raises(ValueError, match=r"<overrides>:\d+: planner\.dgap\.nope"):
        dgap.Env(HOSPITAL_00, dgap={"nope": 1})
    with pytest.raises(ValueError, match="unknown planner"):
        dgap.Env(HOSPITAL_00, planner="nope")
    with pytest.raises(ValueError, match="control_rate"):
        dgap.Env(HOSPITAL_00, planner="dgap", control_rate=20.0)
    with pytest.raises(ValueError, match="timeout"):
        dgap.Env(HOSPITAL_00, timeout=-1)


def test_planner_overrides_reach_the_record():
    env = dgap.Env(EMPTY_00, planner="dgap", timeout=0.5, controller={"goal_approach_range": 2.0})
    info, _ = run_to_end(env)
    assert info["record"]["config"]["controller"]["controller"]["goal_approach_range"] == 2.0


def test_load_results_records_and_frame(tmp_path):
    records = dgap.load_results(RESULTS, frame=False)
    assert len(records) == len(RESULTS.read_text().splitlines())
    assert {r["planner"] for r in records} >= {"dgap", "path"}
    bad = tmp_path / "results.jsonl"
    bad.write_text(RESULTS.read_text().splitlines()[0] + "\n{not json\n")
    with pytest.raises(ValueError, match=r"results\.jsonl:2: "):
        dgap.load_results(tmp_path)
    with pytest.raises(FileNotFoundError):
        dgap.load_results(tmp_path / "none.jsonl")
    pandas = pytest.importorskip("pandas", reason="python3-pandas not installed")
    df = dgap.load_results(RESULTS)
    assert isinstance(df, pandas.DataFrame) and len(df) == len(records)
    assert "planner_time.mean" in df.columns and "provenance.build.compiler" in df.columns
    dgap_hospital = df[(df.planner == "dgap") & (df.world == "hospital")]
    assert len(dgap_hospital) == 25


def test_planner_binding_on_a_simulated_scan():
    env = dgap.Env(HOSPITAL_00, pedestrians=False)
    obs, _ = env.reset()
    planner = dgap.Planner()
    x, y, yaw = obs["pose"]
    d, bearing = obs["goal"]
    goal = (x + d * math.cos(bearing + yaw), y + d * math.sin(bearing + yaw))
    out = None
    for k in range(6):
        out = planner.step(0.1 * k, obs["scan"], obs["pose"], (0.0, 0.0), goal)
        assert out["planned"] == (k % 2 == 0)
    assert out["velocity"].shape == (2,) and np.all(np.isfinite(out["velocity"]))
    assert out["status"] in ("following_gap", "go_to_goal", "following_path", "stand_still",
                             "no_trajectory")
    assert out["debug"]["raw_gaps"] > 0
    assert out["debug"]["trajectory"].shape[1] == 3
    with pytest.raises(ValueError, match=r"<config>:\d+: "):
        dgap.Planner({"dgap": {"nope": 1}})
    with pytest.raises(ValueError, match=r"<config>.*planner\.projection\.r_zero"):
        dgap.Planner({"projection": {"r_zero": -1.0}})
    with pytest.raises(ValueError):
        planner.step(1.0, obs["scan"], (0.0, math.nan, 0.0), (0.0, 0.0), goal)


def test_gymnasium_registration_without_gymnasium(monkeypatch):
    registered = {}
    fake = types.ModuleType("gymnasium")
    fake.envs = types.SimpleNamespace(registry=registered)
    fake.register = lambda id, entry_point: registered.__setitem__(id, entry_point)
    monkeypatch.setitem(sys.modules, "gymnasium", fake)
    assert dgap._register_with_gymnasium()
    assert registered == {"dgap/Crowd-v0": "dgap:Env"}
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # import fails
    assert not dgap._register_with_gymnasium()


@pytest.mark.skipif(not (ARENA / "scenarios").is_dir(), reason="../shared/arena is absent")
def test_arena_scenario_with_map():
    scenario = sorted((ARENA / "scenarios" / "factory").glob("*.json"))[0]
    env = dgap.Env(scenario, map=ARENA / "maps" / "factory" / "map.yaml")
    obs, _ = env.reset()
    assert obs["scan"].shape == (512,)


def test_planners_are_the_registry_the_cli_help_and_the_override_sections_read():
    listed = dgap.planners()
    names = [p["name"] for p in listed]
    assert names[:2] == ["dgap", "pgap"] and len(set(names)) == len(names)
    assert all(p["description"] for p in listed)
    sections = tuple(dict.fromkeys(s for p in listed for s in p["sections"]))
    assert dgap.PLANNER_SECTIONS == sections
    binary = pathlib.Path(dgap._dgap.__file__).resolve().parents[2] / "tools" / "dgap"
    if not binary.exists():
        pytest.skip("no dgap binary beside the package")
    help_text = subprocess.run([str(binary), "run", "--help"], capture_output=True, text=True,
                               check=True).stdout
    help_names = [line.split()[0] for line in help_text.splitlines()
                  if line.startswith("  ") and line.split()
                  and line.split()[0] in names + ["x"] and len(line.split()) > 2]
    assert help_names == names
    bad = subprocess.run([str(binary), "run", str(ROOT / "scenarios/empty/empty_00.yaml"),
                          "--planner", "x"], capture_output=True, text=True)
    assert bad.returncode == 2
    assert f"unknown planner 'x'; available: {', '.join(names)}" in bad.stderr


def test_every_override_section_is_accepted_and_a_misspelt_one_named():
    scenario = ROOT / "scenarios" / "empty" / "empty_00.yaml"
    for section in dgap.PLANNER_SECTIONS:
        dgap.Env(scenario, **{section: {}})
    with pytest.raises(ValueError, match="dgapp: unknown keyword"):
        dgap.Env(scenario, dgapp={})
