# SPDX-License-Identifier: MIT
"""The input contract of the Python entry points (dgap/_contract.py), property-based: whatever
the caller passes (random shapes, dtypes, non-finite values, huge sizes, wrong types), a bad
argument raises ValueError naming it before anything is built or stepped, and an environment
that refused an argument steps on exactly as if the call had not happened."""

import json
import math
import os
import pathlib

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st
from hypothesis.extra import numpy as hnp

import dgap

ROOT = pathlib.Path(__file__).resolve().parents[2]
EMPTY_00 = ROOT / "scenarios" / "empty" / "empty_00.yaml"
HOSPITAL_00 = ROOT / "scenarios" / "hospital" / "hospital_00.yaml"
RESULTS = ROOT / "results" / "results.jsonl"

# `tools/ci-fuzz.sh` runs this file with HYPOTHESIS_PROFILE=fuzz: many more examples.
settings.register_profile("default", max_examples=40, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.function_scoped_fixture])
settings.register_profile("fuzz", max_examples=1000, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.function_scoped_fixture])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))

NON_FINITE = st.sampled_from([math.nan, math.inf, -math.inf])
NOT_AN_INT = st.one_of(st.floats(allow_nan=True), st.text(max_size=5), st.booleans(),
                       st.none(), st.lists(st.integers(), max_size=2), st.just(1.5),
                       st.just("12"), st.just(np.float64(3.0)))
NOT_A_NUMBER = st.one_of(st.text(max_size=5), st.booleans(), st.lists(st.floats(), max_size=2),
                         st.just(object()), st.just(1j))


def _matches_name(error, name):
    assert str(error.value).startswith(f"{name}:"), str(error.value)


@pytest.fixture(scope="module")
def env():
    return dgap.Env(EMPTY_00)


@pytest.fixture(scope="module")
def vec():
    return dgap.VecEnv([str(EMPTY_00)], 2, seed=3, timeout=2.0)


# ---- wrong-shaped, wrong-typed or non-finite arrays ------------------------------------------

def _bad_array(good_shape):
    """Arrays that are not a finite float array of `good_shape`."""
    wrong_shape = hnp.array_shapes(min_dims=0, max_dims=3, max_side=5).filter(
        lambda s: s != good_shape)
    finite = st.floats(-10, 10)
    return st.one_of(
        hnp.arrays(np.float64, wrong_shape, elements=finite),
        hnp.arrays(np.float64, st.just(good_shape), elements=st.one_of(finite, NON_FINITE)).filter(
            lambda a: not np.isfinite(a).all()),
        hnp.arrays(st.sampled_from([np.bool_, np.complex128, np.dtype("U3")]),
                   st.just(good_shape)),
        st.text(max_size=4), st.none(), st.just(object()))


def _valid_action(action):
    return (isinstance(action, np.ndarray) and action.dtype.kind == "f"
            and action.shape in ((2,), (3,)) and np.isfinite(action).all())


@given(action=_bad_array((3,)))
def test_env_step_refuses_bad_actions_and_stays_usable(env, action):
    if action is None or _valid_action(action):
        return  # None is the planner's command; a (2,) action is a valid one
    env.reset()
    first = env.step([0.5, 0.0, 0.0])[0]["pose"]
    env.reset()
    with pytest.raises(ValueError) as e:
        env.step(action)
    _matches_name(e, "action")
    again = env.step([0.5, 0.0, 0.0])[0]["pose"]
    np.testing.assert_array_equal(first, again)  # the refused call changed nothing


@given(actions=_bad_array((2, 2)))
def test_vec_env_step_refuses_bad_actions_and_nothing_is_poisoned(vec, actions):
    with pytest.raises(ValueError) as e:
        vec.step(actions)
    _matches_name(e, "actions")
    vec.step(np.zeros((2, 2)))
    for buffer in (vec.goal, vec.velocity, vec.progress, vec.distance, vec.subgoal):
        assert np.isfinite(buffer).all()


def test_vec_env_nan_step_leaves_every_slot_as_before():
    a = dgap.VecEnv([str(EMPTY_00)], 2, seed=3)
    b = dgap.VecEnv([str(EMPTY_00)], 2, seed=3)
    nan = np.full((2, 2), math.nan)
    for t in range(5):
        with pytest.raises(ValueError, match="^actions: must be finite"):
            a.step(nan)
        a.step(np.full((2, 2), 0.5))
        b.step(np.full((2, 2), 0.5))
        np.testing.assert_array_equal(a.goal, b.goal)
        np.testing.assert_array_equal(a.velocity, b.velocity)


@given(scan=_bad_array((512,)))
def test_planner_refuses_bad_scans(scan):
    planner = dgap.Planner()
    if isinstance(scan, np.ndarray) and scan.ndim == 1 and scan.dtype.kind in "iuf" and \
            3 <= scan.shape[0] and np.isfinite(scan).all() and (scan >= 0).all():
        return  # another length of a valid scan is fine
    with pytest.raises(ValueError) as e:
        planner.step(0.0, scan, (1.0, 1.0, 0.0), (0.0, 0.0), (3.0, 1.0))
    _matches_name(e, "scan")


@given(which=st.sampled_from(["pose", "velocity", "goal", "global_path"]),
       value=st.one_of(NON_FINITE, st.just(1e300)))
def test_planner_refuses_non_finite_or_far_vectors(which, value):
    args = {"pose": [1.0, 1.0, 0.0], "velocity": [0.0, 0.0], "goal": [3.0, 1.0],
            "global_path": [[1.0, 1.0], [3.0, 1.0]]}
    if which == "velocity" and value == 1e300:
        return  # velocities have no coordinate bound
    bad = np.array(args[which], dtype=float)
    bad.flat[0] = value
    args[which] = bad
    with pytest.raises(ValueError) as e:
        dgap.Planner().step(0.0, np.full(512, 5.0), args["pose"], args["velocity"], args["goal"],
                            args["global_path"])
    _matches_name(e, which)


# ---- integers, seeds and upper bounds --------------------------------------------------------

@given(seed=st.one_of(NOT_AN_INT, st.integers(max_value=-1), st.integers(min_value=2**64)))
def test_seeds_are_integers_in_range_only(env, seed):
    if seed is None:
        return  # None means the scenario's seed
    with pytest.raises(ValueError) as e:
        env.reset(seed=seed)
    _matches_name(e, "seed")
    with pytest.raises(ValueError) as e:
        dgap.run_episode(EMPTY_00, "path", seed=seed)
    _matches_name(e, "seed")


@given(seed=st.integers(0, 2**64 - 1))
def test_every_seed_in_range_is_taken_exactly(env, seed):
    env.reset(seed=seed)
    assert env.seed == seed


@given(n=st.one_of(NOT_AN_INT, st.integers(max_value=0),
                   st.integers(min_value=dgap.LIMITS["envs"] + 1)))
def test_vec_env_size_is_bounded(n):
    with pytest.raises(ValueError) as e:
        dgap.VecEnv([str(EMPTY_00)], n)
    _matches_name(e, "n")


@given(k=st.one_of(NOT_AN_INT, st.integers(max_value=0),
                   st.integers(min_value=dgap.LIMITS["scan_stack"] + 1, max_value=10**12)))
def test_scan_stack_is_bounded(k):
    with pytest.raises(ValueError) as e:
        dgap.Env(EMPTY_00, scan_stack=k)
    _matches_name(e, "scan_stack")


@given(timeout=st.one_of(NON_FINITE, NOT_A_NUMBER, st.floats(max_value=0.0),
                         st.floats(min_value=dgap.LIMITS["timeout"], exclude_min=True)))
def test_timeout_is_bounded_by_the_scenario_limit(timeout):
    with pytest.raises(ValueError) as e:
        dgap.Env(EMPTY_00, timeout=timeout)
    _matches_name(e, "timeout")
    with pytest.raises(ValueError) as e:
        dgap.VecEnv([str(EMPTY_00)], 1, timeout=timeout)
    _matches_name(e, "timeout")


@given(rate=st.one_of(NON_FINITE, NOT_A_NUMBER, st.floats(max_value=0.0),
                      st.floats(min_value=200.0, exclude_min=True)))
def test_control_rate_is_bounded(rate):
    with pytest.raises(ValueError) as e:
        dgap.Env(EMPTY_00, control_rate=rate)
    _matches_name(e, "control_rate")


@given(flag=st.one_of(st.integers(), st.text(max_size=3), st.none(), st.floats()))
def test_flags_are_bools_only(flag):
    with pytest.raises(ValueError) as e:
        dgap.Env(EMPTY_00, pedestrians=flag)
    _matches_name(e, "pedestrians")


@given(section=st.one_of(st.integers(), st.text(max_size=3), st.lists(st.integers())),
       value=NON_FINITE)
def test_planner_sections_are_dicts_of_finite_values(section, value):
    with pytest.raises(ValueError, match="^dgap"):
        dgap.Env(EMPTY_00, dgap=section)
    with pytest.raises(ValueError, match=r"^dgap\.robot\.inf_ratio: must be finite"):
        dgap.Env(EMPTY_00, dgap={"robot": {"inf_ratio": value}})


def test_unknown_keywords_and_paths_name_the_argument(tmp_path):
    with pytest.raises(ValueError, match="^dgapp: unknown keyword"):
        dgap.Env(EMPTY_00, dgapp={})
    with pytest.raises(ValueError, match="^scenario: not a regular file"):
        dgap.Env(tmp_path)
    with pytest.raises(ValueError, match="^scenarios: expected a list"):
        dgap.VecEnv(str(EMPTY_00), 1)
    with pytest.raises(ValueError, match=r"^scenarios\[1\]: expected a file path"):
        dgap.VecEnv([str(EMPTY_00), 3], 1)
    with pytest.raises(ValueError, match="^weights: must be finite"):
        dgap.VecEnv([str(EMPTY_00)], 1).set_weights([math.nan])


def test_the_cost_guard_applies_to_python_too(tmp_path):
    text = HOSPITAL_00.read_text().replace("world: ../../worlds/", f"world: {ROOT}/worlds/")
    many = "agents:\n" + "".join(
        f"  - waypoints: [[{1 + (i % 20) * 0.1:.2f}, 2.0], [{1 + (i % 20) * 0.1:.2f}, 3.0]]\n"
        for i in range(1000))
    start = text.index("agents:")
    end = text.index("planner:") if "planner:" in text else len(text)
    crowded = tmp_path / "crowded.yaml"
    crowded.write_text(text[:start] + many + text[end:])
    with pytest.raises(ValueError, match="predicted work .* refused above 500"):
        dgap.Env(crowded, timeout=86400.0)


# ---- load_results: what the C++ reader rejects -----------------------------------------------

GOOD = RESULTS.read_text().splitlines()[0]


@pytest.mark.parametrize("line, message", [
    ('{"a": NaN}', "non-finite number NaN"),
    ('{"a": Infinity}', "non-finite number Infinity"),
    ('{"a": -Infinity}', "non-finite number -Infinity"),
    ('{"a": 1, "a": 2}', "a: duplicate key"),
    ('{"b": {"c": 1, "c": 2}}', "c: duplicate key"),
    ('[1, 2]', "expected a JSON object"),
    ('"text"', "expected a JSON object"),
    ('{not json', ""),
])
def test_load_results_rejects_what_the_cpp_reader_rejects(tmp_path, line, message):
    path = tmp_path / "results.jsonl"
    path.write_text(GOOD + "\n" + line + "\n")
    with pytest.raises(ValueError, match=rf"results\.jsonl:2: .*{message}"):
        dgap.load_results(path, frame=False)


@given(line=st.text(max_size=40))
def test_load_results_only_ever_raises_value_errors_with_the_line(tmp_path_factory, line):
    path = tmp_path_factory.mktemp("r") / "results.jsonl"
    path.write_text(GOOD + "\n" + line.replace("\n", " ") + "\n", encoding="utf-8")
    try:
        records = dgap.load_results(path, frame=False)
    except ValueError as e:
        assert ":2: " in str(e)
    else:
        assert all(isinstance(r, dict) for r in records)
        for r in records:
            json.dumps(r, allow_nan=False)  # nothing non-finite got through
