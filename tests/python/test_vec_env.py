# SPDX-License-Identifier: MIT
"""dgap.VecEnv, the trainers' environment: buffer shapes, determinism, and each slot equal to a
single Env over the same scenario and seed, including across the automatic restart."""

import os

import numpy as np
import pytest

import dgap
from dgap import _dgap

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EMPTY = os.path.join(ROOT, "scenarios", "empty", "empty_00.yaml")
HOSPITAL = os.path.join(ROOT, "scenarios", "hospital", "hospital_00.yaml")
POOL = [EMPTY, HOSPITAL]


def actions(n, t):
    """A fixed, varied action sequence in [−1, 1]² (some beyond, to exercise the clip)."""
    k = np.arange(n)
    return np.stack([1.2 * np.cos(0.1 * t + k), np.sin(0.07 * t + 2 * k)], 1)


def test_buffers_have_the_documented_shapes():
    vec = dgap.VecEnv(POOL, 3, seed=5, scan_stack=3, features="rlca")
    assert vec.features.shape == (3, _dgap.RLCA_SIZE) and vec.features.dtype == np.float32
    assert vec.final_features.shape == (3, _dgap.RLCA_SIZE)
    assert vec.scans.shape == (3, 3, 512)
    assert vec.goal.shape == (3, 2) and vec.velocity.shape == (3, 3) and vec.subgoal.shape == (3, 2)
    assert vec.status.shape == (3,) and vec.status.dtype == np.int8
    assert set(vec.scenario_index) <= {0, 1}
    trail = dgap.VecEnv(POOL, 2, seed=5, scan_stack=8, features="trail", timeout=2.0)
    assert trail.features.shape == (2, _dgap.TRAIL_SIZE)
    assert trail.pedestrians.shape == (2, 15, 4)
    assert list(trail.pedestrian_count) == [15, 15]
    trail.step(np.zeros((2, 2)))
    assert np.all(trail.status == 0)


def test_bad_arguments_are_value_errors():
    with pytest.raises(ValueError, match="scan_stack"):
        dgap.VecEnv(POOL, 2, scan_stack=1, features="rlca")
    with pytest.raises(ValueError, match="features"):
        dgap.VecEnv(POOL, 2, features="resnet")
    with pytest.raises(ValueError, match="n"):
        dgap.VecEnv(POOL, 0)
    vec = dgap.VecEnv(POOL, 2)
    with pytest.raises(ValueError, match="shape"):
        vec.step(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="weights"):
        vec.set_weights([1.0])
    with pytest.raises(ValueError, match="zero"):
        vec.set_weights([0.0, 0.0])


def test_weights_choose_the_scenarios():
    vec = dgap.VecEnv(POOL, 2, seed=3, timeout=0.3)
    vec.set_weights([0.0, 1.0])
    for t in range(4):
        vec.step(np.zeros((2, 2)))
    # Every episode is 3 steps long, so each slot restarted at least once, on the hospital.
    assert list(vec.scenario_index) == [1, 1]


def run(seed, steps, n=3):
    vec = dgap.VecEnv(POOL, n, seed=seed, scan_stack=3, features="rlca", timeout=1.5)
    trace = []
    for t in range(steps):
        vec.step(actions(n, t))
        trace.append((vec.features.copy(), vec.status.copy(), vec.progress.copy(),
                      vec.episode_seed.copy()))
    return trace


def test_is_deterministic():
    a, b = run(11, 40), run(11, 40)
    for x, y in zip(a, b):
        for u, v in zip(x, y):
            assert np.array_equal(u, v)
    c = run(12, 40)
    assert not all(np.array_equal(x[3], y[3]) for x, y in zip(a, c))


def test_each_slot_equals_a_single_env():
    """Slot by slot, the VecEnv's observations, encoded features, step facts and restarts are
    those of one Env over the same scenario and root seed driven by the same actions."""
    n, steps = 3, 45  # 1.5 s timeouts: every slot restarts at least twice
    vec = dgap.VecEnv(POOL, n, seed=7, scan_stack=3, features="rlca", timeout=1.5)
    singles = [None] * n
    obs = [None] * n
    restarts = 0

    def start(i):
        env = dgap.Env(POOL[vec.scenario_index[i]], seed=int(vec.episode_seed[i]), timeout=1.5,
                       scan_stack=3, reward=lambda o, a, info: 0.0)
        singles[i] = env
        obs[i], _ = env.reset()

    def encode(o):
        return _dgap.encode_rlca(o["scans"], 5.0, o["goal"], o["velocity"], 1.0)

    for i in range(n):
        start(i)
        assert np.array_equal(vec.features[i], encode(obs[i]))
    for t in range(steps):
        a = actions(n, t)
        vec.step(a)
        for i in range(n):
            command = np.clip(a[i], -1.0, 1.0)
            o, _, _, _, info = singles[i].step(np.array([command[0], command[1], 0.0]))
            assert vec.progress[i] == pytest.approx(info["progress"], abs=1e-12)
            assert vec.distance[i] == info["distance_to_goal"]
            assert vec.scan_min[i] == np.min(o["scan"])
            assert vec.new_collisions[i] == info["new_collisions"]
            outcome = info["outcome"] or "running"
            assert dgap.STATUS[vec.status[i]] == outcome
            if outcome == "running":
                assert np.array_equal(vec.features[i], encode(o))
                assert np.array_equal(vec.scans[i], o["scans"])
                assert np.array_equal(vec.goal[i], o["goal"])
            else:
                assert np.array_equal(vec.final_features[i], encode(o))
                restarts += 1
                start(i)
                assert np.array_equal(vec.features[i], encode(obs[i]))
    assert restarts >= 2 * n


def test_pedestrians_and_trail_features_match_a_single_env():
    vec = dgap.VecEnv([HOSPITAL], 1, seed=2, scan_stack=8, features="trail", timeout=3.0)
    env = dgap.Env(HOSPITAL, seed=int(vec.episode_seed[0]), timeout=3.0, scan_stack=8,
                   pedestrians=True)
    o, _ = env.reset()
    for t in range(10):
        a = actions(1, t)
        vec.step(a)
        command = np.clip(a[0], -1.0, 1.0)
        o, _, _, _, _ = env.step(np.array([command[0], command[1], 0.0]))
        assert np.array_equal(vec.pedestrians[0, :vec.pedestrian_count[0]], o["pedestrians"])
        assert np.array_equal(vec.subgoal[0], o["subgoal"])
        assert np.array_equal(
            vec.features[0], _dgap.encode_trail(o["scans"], 5.0, o["pedestrians"], o["subgoal"]))
