# SPDX-License-Identifier: MIT
"""A differential-drive robot from Python: Env(robot=...) takes (v, ω), run_episode(robot=...) is
``dgap run --robot``."""

import json
import math
import pathlib
import subprocess

import numpy as np
import pytest

import dgap

ROOT = pathlib.Path(__file__).resolve().parents[2]
EMPTY_00 = ROOT / "scenarios" / "empty" / "empty_00.yaml"


def test_presets_are_listed_with_their_sources():
    assert {"rto", "turtlebot2", "jackal"} <= set(dgap.ROBOTS)
    turtlebot = dgap.ROBOTS["turtlebot2"]
    assert turtlebot["values"]["model"] == "diff_drive"
    assert float(turtlebot["values"]["max_speed"]) == 0.4
    assert turtlebot["source"]


def test_a_diff_drive_env_takes_forward_speed_and_yaw_rate():
    env = dgap.Env(EMPTY_00, robot="turtlebot2")
    assert env.diff_drive
    space = env.action_space
    assert space.shape == (2,)
    np.testing.assert_allclose(space.low, [0.0, -0.8])
    np.testing.assert_allclose(space.high, [0.4, 0.8])
    obs, _ = env.reset()
    x0, y0, yaw0 = obs["pose"]
    for _ in range(20):  # 2 s turning left at 0.5 rad/s, then 2 s ahead at 0.3 m/s
        obs, *_ = env.step([0.0, 0.5])
    x, y, yaw = obs["pose"]
    assert (x, y) == pytest.approx((x0, y0), abs=1e-9)  # turning in place moves nothing
    turned = math.remainder(yaw - yaw0, 2 * math.pi)
    assert 0.8 < turned <= 1.0  # 0.5 rad/s for 2 s, less the tracker's lag
    for _ in range(20):
        obs, *_ = env.step([0.3, 0.0])
    x1, y1, yaw1 = obs["pose"]
    assert math.atan2(y1 - y, x1 - x) == pytest.approx(yaw1, abs=0.05)  # along the heading
    with pytest.raises(ValueError, match="action"):
        env.step([0.3, 0.0, 0.0])  # (v_x, v_y, yaw_rate) is the holonomic robot's


def test_unknown_robot_is_named():
    with pytest.raises(ValueError, match="robot"):
        dgap.Env(EMPTY_00, robot="roomba")


def test_learned_planners_refuse_a_diff_drive_robot():
    with pytest.raises(ValueError, match="sim.robot.model"):
        dgap.Env(EMPTY_00, planner="rlca", robot="turtlebot2")


def test_run_episode_reproduces_the_cli_hash_for_turtlebot2():
    record = dgap.run_episode(EMPTY_00, planner="dgap", robot="turtlebot2")
    assert record["config"]["sim"]["robot"]["model"] == "diff_drive"
    env = dgap.Env(EMPTY_00, planner="dgap", robot="turtlebot2", terminate_on_collision=False)
    env.reset()
    while True:
        *_, terminated, truncated, info = env.step(None)
        if terminated or truncated:
            break
    assert info["record"]["trajectory_hash"] == record["trajectory_hash"]
    binary = pathlib.Path(dgap._dgap.__file__).resolve().parents[2] / "tools" / "dgap"
    if not binary.exists():
        pytest.skip("no dgap binary beside the package")
    cli = subprocess.run([str(binary), "run", str(EMPTY_00), "--planner", "dgap", "--robot",
                          "turtlebot2"], capture_output=True, text=True, check=True)
    assert json.loads(cli.stdout)["trajectory_hash"] == record["trajectory_hash"]
