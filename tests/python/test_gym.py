# SPDX-License-Identifier: MIT
"""gymnasium conformance of dgap.Env and dgap.VecEnv: what gymnasium's check_env checks,
repeated here (gymnasium is not packaged by Debian), and check_env itself where gymnasium is
installed."""

import inspect
import pathlib

import numpy as np
import pytest

import dgap
from dgap import _spaces

ROOT = pathlib.Path(__file__).resolve().parents[2]
EMPTY_00 = ROOT / "scenarios" / "empty" / "empty_00.yaml"
HOSPITAL_00 = ROOT / "scenarios" / "hospital" / "hospital_00.yaml"


def is_space(space):
    return all(hasattr(space, name) for name in ("sample", "contains", "seed", "np_random"))


def assert_obs_equal(a, b):
    assert a.keys() == b.keys()
    for key in a:
        np.testing.assert_array_equal(a[key], b[key])


@pytest.fixture
def env():
    return dgap.Env(HOSPITAL_00, scan_stack=3, pedestrians=True)


def test_spaces_are_spaces_with_the_documented_shapes(env):
    assert is_space(env.observation_space) and is_space(env.action_space)
    spaces = env.observation_space.spaces
    assert spaces.keys() == {"scan", "goal", "velocity", "pose", "subgoal", "scans",
                             "pedestrians"}
    assert spaces["scan"].shape == (512,) and spaces["scans"].shape == (3, 512)
    assert spaces["pedestrians"].shape == (15, 4)
    assert env.action_space.shape == (3,) and env.action_space.dtype == np.float64
    np.testing.assert_array_equal(env.action_space.high, [1.0, 1.0, 1.0])


def test_observations_are_in_the_space_and_the_step_tuple_has_gymnasiums_types(env):
    obs, info = env.reset(seed=3)
    assert isinstance(info, dict) and env.observation_space.contains(obs)
    env.action_space.seed(7)
    for _ in range(30):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs), {
            k: v for k, v in obs.items() if not env.observation_space[k].contains(v)}
        assert isinstance(reward, float) and isinstance(info, dict)
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        if terminated or truncated:
            break
    env.close()


def test_reset_and_step_signatures_are_gymnasiums():
    reset = inspect.signature(dgap.Env.reset).parameters
    assert reset["seed"].kind == inspect.Parameter.KEYWORD_ONLY and reset["seed"].default is None
    assert reset["options"].kind == inspect.Parameter.KEYWORD_ONLY
    assert list(inspect.signature(dgap.Env.step).parameters) == ["self", "action"]
    assert dgap.Env.metadata["render_modes"] == ["rgb_array"]
    assert "render_fps" in dgap.Env.metadata


def test_seeding_follows_gymnasium(env):
    obs_1, _ = env.reset(seed=123)
    state_123 = env.np_random.bit_generator.state
    obs_2, _ = env.reset(seed=123)
    assert_obs_equal(obs_1, obs_2)
    assert env.np_random.bit_generator.state == state_123
    env.np_random.random()  # use it, as a policy would
    used = env.np_random.bit_generator.state
    obs_3, _ = env.reset()  # no seed: the generator is left alone, the episode replays
    assert env.np_random.bit_generator.state == used
    assert_obs_equal(obs_1, obs_3)
    env.reset(seed=456)
    assert env.np_random.bit_generator.state != state_123
    assert env.seed == 456
    unseeded = dgap.Env(EMPTY_00)
    assert isinstance(unseeded.np_random, np.random.Generator)


def test_render_returns_rgb_frames_of_our_renderer():
    env = dgap.Env(EMPTY_00, render_mode="rgb_array")
    assert env.render_mode == "rgb_array"
    env.reset()
    first = env.render()
    assert first.shape == (dgap.RENDER_SIZE, dgap.RENDER_SIZE, 3) and first.dtype == np.uint8
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 3  # a picture, not a blank
    for _ in range(10):
        env.step([1.0, 0.0, 0.0])
    assert not np.array_equal(env.render(), first)  # the robot moved
    assert dgap.Env(EMPTY_00).render() is None
    with pytest.raises(ValueError, match="^render_mode"):
        dgap.Env(EMPTY_00, render_mode="human")


def test_rendering_does_not_change_the_episode():
    plain, drawn = dgap.Env(EMPTY_00), dgap.Env(EMPTY_00, render_mode="rgb_array")
    plain.reset(seed=5)
    drawn.reset(seed=5)
    for t in range(20):
        action = [np.cos(0.3 * t), np.sin(0.2 * t), 0.1]
        a, b = plain.step(action)[0], drawn.step(action)[0]
        drawn.render()
        assert_obs_equal(a, b)


def test_our_spaces_sample_inside_themselves_and_are_seeded():
    box = _spaces.Box(np.array([-1.0, 0.0, -np.inf]), np.array([1.0, np.inf, np.inf]))
    box.seed(4)
    samples = [box.sample() for _ in range(50)]
    assert all(box.contains(s) for s in samples)
    box.seed(4)
    np.testing.assert_array_equal(box.sample(), samples[0])
    assert not box.contains(np.array([2.0, 0.0, 0.0]))
    assert not box.contains(np.zeros(2)) and not box.contains("x")
    space = _spaces.Dict({"a": box, "b": _spaces.Box(0.0, 1.0, (2, 2))})
    space.seed(1)
    sample = space.sample()
    assert space.contains(sample) and not space.contains({"a": sample["a"]})


def test_vec_env_has_gymnasiums_vector_attributes():
    vec = dgap.VecEnv([str(EMPTY_00)], 3, features="rlca", scan_stack=3, timeout=1.0)
    assert vec.num_envs == 3
    assert vec.single_action_space.shape == (2,) and vec.action_space.shape == (3, 2)
    assert vec.single_observation_space.shape == (vec.feature_size,)
    assert vec.action_space.contains(np.zeros((3, 2)))
    vec.action_space.seed(2)
    vec.step(vec.action_space.sample())
    assert vec.render_mode is None and "render_modes" in vec.metadata
    vec.close()


def test_gymnasium_check_env_passes_where_gymnasium_is_installed():
    gymnasium = pytest.importorskip("gymnasium", reason="gymnasium is not installed (not in Debian)")
    from gymnasium.utils.env_checker import check_env
    env = dgap.Env(EMPTY_00)
    assert isinstance(env.observation_space, gymnasium.spaces.Dict)
    check_env(env, skip_render_check=True)
