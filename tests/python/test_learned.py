# SPDX-License-Identifier: MIT
"""The learned baselines from Python: the encoders the trainers share with the C++ controllers,
the sub-goal observation, the controllers acting in Env, and (with torch only) the trainer's
networks against the committed test vectors."""

import os

import numpy as np
import pytest

import dgap
from dgap import _dgap

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HOSPITAL = os.path.join(ROOT, "scenarios", "hospital", "hospital_00.yaml")


def test_encoders_have_the_documented_layout():
    scans = np.full((3, 512), 5.0)
    x = _dgap.encode_rlca(scans, 5.0, np.array([20.0, 0.0]), np.array([0.5, 0.0, 0.0]), 1.0)
    assert x.dtype == np.float32 and x.shape == (_dgap.RLCA_SIZE,)
    assert np.allclose(x[:1536], 0.5) and np.allclose(x[1536:], [1.0, 1.0, 0.0, 0.5, 0.0])
    peds = np.array([[1.1, -0.3, 0.4, -0.2]])
    y = _dgap.encode_trail(np.full((8, 512), 5.0), 5.0, peds, np.array([2.0, 0.0]))
    assert y.shape == (_dgap.TRAIL_SIZE,)
    maps = y[:-2].reshape(3, 32, 32)
    assert np.allclose(maps[0], 1.0)
    assert maps[1, 20, 14] == pytest.approx(0.2) and maps[2, 20, 14] == pytest.approx(-0.1)
    assert np.count_nonzero(maps[1:]) == 2
    assert np.allclose(y[-2:], [1.0, 0.0])
    with pytest.raises(ValueError, match="scans"):
        _dgap.encode_rlca(np.zeros(10), 5.0, np.zeros(2), np.zeros(3), 1.0)


def test_subgoal_lies_two_metres_along_the_path():
    env = dgap.Env(HOSPITAL)
    obs, _ = env.reset()
    assert np.hypot(*obs["subgoal"]) == pytest.approx(2.0, abs=0.3)


@pytest.mark.parametrize("planner", ["rlca", "trail"])
def test_learned_planners_act_in_env(planner):
    env = dgap.Env(HOSPITAL, planner=planner, timeout=3.0)
    obs, info = env.reset()
    speeds = []
    while info.get("outcome") is None:
        obs, _, _, _, info = env.step(None)
        speeds.append(np.hypot(*info["planner_action"][:2]))
    assert max(speeds) > 0.05


def test_trainer_networks_match_the_committed_vectors():
    torch = pytest.importorskip("torch", reason="torch (python3-torch) is not installed")
    import sys
    sys.path.insert(0, os.path.join(ROOT, "python", "train"))
    import json
    import rlca
    import trail
    for name, net in (("rlca", rlca.RlcaNet()), ("trail", trail.TrailNet())):
        with open(os.path.join(ROOT, "planner", "weights", name + ".json")) as f:
            header = json.load(f)
        data = open(os.path.join(ROOT, "planner", "weights", name + ".bin"), "rb").read()
        state = net.state_dict()
        for t in header["tensors"]:
            count = int(np.prod(t["shape"]))
            a = np.frombuffer(data, "<f4", count, t["offset"]).reshape(t["shape"])
            state[t["name"]] = torch.from_numpy(a.copy())
        net.load_state_dict(state)
        with open(os.path.join(ROOT, "tests", "planner", "data", name + "_vectors.txt")) as f:
            f.readline()
            cases, n_in, n_out = map(int, f.readline().split())
            for _ in range(cases):
                x = np.array(f.readline().split(), dtype=np.float32)
                y = np.array(f.readline().split(), dtype=np.float32)
                with torch.no_grad():
                    out = net.policy(torch.from_numpy(x[None]))[0].numpy()
                assert np.allclose(out, y, atol=1e-6), name


@pytest.mark.parametrize("name", ["rlca", "trail"])
def test_controller_sees_what_the_trainer_sees(name):
    """The C++ controller acting in Env commands what the trainer's network (torch) commands
    for the trainer's observation of the same step: same history, sub-goal and encoding."""
    torch = pytest.importorskip("torch", reason="torch (python3-torch) is not installed")
    import sys
    sys.path.insert(0, os.path.join(ROOT, "python", "train"))
    import json
    import rlca
    import trail
    net, task = (rlca.RlcaNet(), rlca.RlcaTask(dgap)) if name == "rlca" else (
        trail.TrailNet(), trail.TrailTask(dgap))
    with open(os.path.join(ROOT, "planner", "weights", name + ".json")) as f:
        header = json.load(f)
    data = open(os.path.join(ROOT, "planner", "weights", name + ".bin"), "rb").read()
    state = net.state_dict()
    for t in header["tensors"]:
        a = np.frombuffer(data, "<f4", int(np.prod(t["shape"])), t["offset"]).reshape(t["shape"])
        state[t["name"]] = torch.from_numpy(a.copy())
    net.load_state_dict(state)
    env = dgap.Env(HOSPITAL, planner=name, timeout=2.0, **task.env_kwargs)
    obs, info = env.reset()
    steps = 0
    while info.get("outcome") is None:
        with torch.no_grad():
            expected = net.policy(torch.as_tensor(task.encode(obs)[None]))[0].numpy()
        obs, _, _, _, info = env.step(None)
        assert np.allclose(info["planner_action"][:2], expected, atol=1e-5), steps
        steps += 1
    assert steps >= 15


def test_trail_observation_axes_agree(tmp_path):
    """With the robot turned (yaw π/2), a pedestrian 1.5 m to its right walking backwards
    relative to it shows up in the same place in all of trail's inputs: robot-frame
    (0, −1.5) with velocity (−v, 0) in Env's pedestrians, the velocity map cell of that
    position, the lidar sector of bearing −π/2 (sectors start at −π), and the sub-goal
    straight ahead."""
    scenario = tmp_path / "axes.yaml"
    scenario.write_text(
        f"name: axes\nworld: {os.path.join(ROOT, 'worlds', 'empty.yaml')}\nseed: 1\ntimeout: 5\n"
        "robot: {start: [12.0, 10.0], start_yaw: 1.5707963267948966, goal: [12.0, 20.0]}\n"
        "agents:\n  - waypoints: [[13.5, 10.3], [13.5, 2.0]]\n")
    env = dgap.Env(str(scenario), scan_stack=8, pedestrians=True)
    obs, _ = env.reset()
    for _ in range(3):  # let the pedestrian get going
        obs, _, _, _, _ = env.step(np.zeros(3))
    px, py, vx, vy = obs["pedestrians"][0]
    assert px == pytest.approx(0.0, abs=0.4) and py == pytest.approx(-1.5, abs=0.1)
    assert vx < -0.2 and abs(vy) < 0.1
    sx, sy = obs["subgoal"]
    assert sx == pytest.approx(2.0, abs=0.1) and abs(sy) < 0.1
    y = _dgap.encode_trail(obs["scans"], 5.0, obs["pedestrians"], obs["subgoal"])
    maps = y[:-2].reshape(3, 32, 32)
    i, j = int(np.floor((px + 4.0) / 0.25)), int(np.floor((py + 4.0) / 0.25))
    assert j == 10
    assert maps[1, i, j] == pytest.approx(vx / 2) and maps[2, i, j] == pytest.approx(vy / 2)
    # The last frame's minimum map row (rows 2f, f = 7): the nearest sector is 8, i.e. bearings
    # [−π/2, −π/2 + π/16) — or its neighbour 7 when a leg sits just right of −π/2.
    nearest = int(np.argmin(maps[0, 14]))
    assert nearest in (7, 8)
    assert maps[0, 14, nearest] < 2 * 1.7 / 5 - 1
    assert y[-2:] == pytest.approx([sx / 2, sy / 2])
