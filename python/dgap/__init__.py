# SPDX-License-Identifier: MIT
"""dgap: dynamic gap crowd navigation from Python.

- ``Env``: a gymnasium environment over one scenario (``reset`` / ``step``, spaces, render).
- ``VecEnv``: N episodes over a pool of scenarios stepped in one call, for the trainers.
- ``run_episode``: one episode as ``dgap run`` runs it; its record as a dict.
- ``load_results``: a ``results.jsonl`` file as records (a pandas DataFrame when available).
- ``metrics``: the per-episode metrics of a record (name, unit, definition), as the C++ list.
- ``Planner``: the dynamic gap pipeline alone, fed NumPy scans.
- ``planners()``: the built-in planners (name, override sections, description).

Every argument is checked first (``_contract.py``): a bad one raises ``ArgumentError`` (a
``ValueError`` and a ``TypeError``) starting with its name; bad file contents raise
``ValueError`` with the C++ ``file:line: key: message`` text, a missing file
``FileNotFoundError``. ``LIMITS`` is the limits table every input path shares.
"""

import json
import math
import os

import numpy as np

from . import _dgap
from . import _contract as check
from . import _spaces
from ._contract import LIMITS, ArgumentError


def _find_data_dir():
    """The dgap data folder (share/dgap) beside the package: build/share/dgap for the build
    tree's build/python/dgap, PREFIX/share/dgap for an installed one."""
    here = os.path.dirname(os.path.abspath(__file__))
    for up in range(2, 6):
        candidate = os.path.normpath(os.path.join(here, *[".."] * up, "share", "dgap"))
        if os.path.isdir(os.path.join(candidate, "worlds")):
            return candidate
    return None


# The C++ side finds data (the learned baselines' weights) beside the executable, which for
# Python is the interpreter: point it at the package's own data folder unless the user did.
if not os.environ.get("DGAP_DATA_DIR") and _find_data_dir():
    os.environ["DGAP_DATA_DIR"] = _find_data_dir()

__all__ = ["Env", "VecEnv", "Planner", "run_episode", "load_results", "metrics", "rlca_reward",
           "planners", "PLANNER_SECTIONS", "ROBOTS", "LIMITS", "ArgumentError"]


def planners():
    """The built-in planners, in display order, from the C++ registry (the one `dgap run
    --planner` reads): a list of dicts with ``name``, ``sections`` (the ``planner:`` sections it
    reads, as keyword overrides may name them) and ``description``."""
    return _dgap._planners()


#: The planner override sections a keyword override may name (as a scenario's ``planner:``).
PLANNER_SECTIONS = tuple(dict.fromkeys(s for p in planners() for s in p["sections"]))


def _split_overrides(overrides):
    """(timeout, planner-sections JSON) of an Env/run_episode keyword override dict: only
    ``timeout`` and the planner sections (dicts) are accepted."""
    overrides = dict(overrides)
    timeout = overrides.pop("timeout", None)
    if timeout is not None:
        timeout = check.real("timeout", timeout, low=0.0, low_open=True, high=LIMITS["timeout"])
    for name, value in overrides.items():
        if name not in PLANNER_SECTIONS:
            check.fail(name, "unknown keyword (expected timeout or a planner section: "
                       + ", ".join(PLANNER_SECTIONS) + ")")
        check.section_dict(name, value)
    return timeout, (json.dumps(overrides, allow_nan=False) if overrides else "")


#: The robot presets (``robot=`` of Env and run_episode, ``--robot`` of the CLI): name →
#: {"values": sim.robot.* values as YAML text, "source": where they come from}.
ROBOTS = {p["name"]: {"values": p["values"], "source": p["source"]}
          for p in _dgap._robot_presets()}


def _robot_name(robot):
    return "" if robot is None else check.text("robot", robot, tuple(ROBOTS))


def _map_path(map):
    return check.file("map", map) if map is not None else ""


def _planner_name(planner):
    return "" if planner is None else check.text("planner", planner)


def rlca_reward(obs, action, info):
    """The default reward, RLCA-style (Long et al. 2018):

    - progress: 2.5 × the decrease of the distance to the goal during the step [1/m],
    - arrival: +15 when the goal was reached (outcome ``success``),
    - collision: −15 for each collision that began during the step,
    - rotation: −0.1 × |yaw rate| when the commanded |yaw rate| exceeds 0.7 rad/s.
    """
    reward = 2.5 * info["progress"]
    if info["outcome"] == "success":
        reward += 15.0
    reward -= 15.0 * info["new_collisions"]
    w = abs(float(info["action"][2]))
    if w > 0.7:
        reward -= 0.1 * w
    return reward


#: Width and height of ``Env.render()``'s frames [px].
RENDER_SIZE = 400

try:  # Env is a gymnasium.Env where gymnasium is importable (check_env requires it)
    from gymnasium import Env as _EnvBase
except ImportError:
    _EnvBase = object


class Env(_EnvBase):
    """A gymnasium environment over one scenario (``gymnasium.Env``'s API and attributes).

    ``Env(scenario, *, map=None, planner=None, seed=None, control_rate=10.0, render_mode=None,
    allow_long=False, robot=None, **overrides)``

    - ``scenario``: one of our YAML scenario files, or an Arena JSON file together with ``map=``.
    - ``planner``: a built-in planner (``"dgap"``, ``"path"``, ...) whose command ``step(None)``
      applies; an action given to ``step`` replaces it for that step.
    - ``seed``: the root seed, an integer in [0, 2^64 − 1] (default: the scenario's).
    - ``control_rate``: steps per simulated second, in (0, 200] [Hz]; with a planner it must be
      the planner's.
    - ``render_mode``: ``None`` or ``"rgb_array"`` (``render()`` returns our renderer's frame,
      a (400, 400, 3) uint8 array of the whole map).
    - ``allow_long``: run a scenario the cost guard refuses (``LIMITS["max_episode_cost"]``).
    - ``robot``: a robot preset of ``ROBOTS`` (``"turtlebot2"``, ``"jackal"``, ``"rto"``), as
      ``dgap run --robot``; ``None`` is ``rto``, the holonomic default.
    - ``overrides``: ``timeout=`` in (0, 86 400] [s] (the scenario limit) and planner sections
      as in a scenario's ``planner:`` (``dgap={...}``, ``mpc={...}``, ...); other environment
      options: ``scan_stack=K``, an integer in [1, 64] (observation ``scans``, the last K scans,
      newest last), ``pedestrians=True`` (observation ``pedestrians``, N × (x, y, v_x, v_y) in
      the robot frame, ground truth), ``reward=callable(obs, action, info) -> float`` (default
      ``rlca_reward``), ``terminate_on_collision=True`` (end at the first collision; False runs
      on to the goal or the timeout as ``dgap run`` does), ``copy_obs=True`` (False: ``scan``
      and ``scans`` are read-only views valid until the next step).

    Every argument is checked before anything is built: a wrong type, a non-finite number or a
    value beyond its bound raises ``ArgumentError`` (a ``ValueError``) naming the argument.

    Observations (dict of float64 arrays, ``observation_space``): ``scan`` (512,) ranges [m],
    beam i at bearing −π + i·2π/512 in the robot frame; ``goal`` (distance [m], bearing [rad])
    in the robot frame; ``velocity`` (v_x, v_y [m/s], yaw rate [rad/s]) in the robot frame;
    ``pose`` (x, y [m], yaw [rad]) in the world frame; ``subgoal`` (x, y [m]) in the robot
    frame, the point 2 m along the global path.

    Action (``action_space``): a robot-frame velocity command (v_x, v_y, yaw_rate) [m/s, rad/s]
    within the robot's limits (a 2-vector has yaw rate 0), held for one control period; the
    simulated robot limits it to its speed and acceleration limits. For a differential-drive
    robot (``robot="turtlebot2"``, ``"jackal"``) the action is (v, ω): forward speed in
    [min_speed, max_speed] [m/s] and yaw rate in [−max_yaw_rate, max_yaw_rate] [rad/s].

    ``terminated`` on success or collision, ``truncated`` on timeout, decided in the episode
    loop's order (timeout → collision → success). ``info`` holds ``time``, ``outcome``
    (``None`` while running), ``distance_to_goal``, ``progress``, ``collisions``,
    ``new_collisions``, ``action`` (the command applied, robot frame) and with a planner
    ``planner_action`` (its own command at that step); at the end ``record``, the episode's
    record as ``dgap run`` writes it.

    Seeding follows gymnasium: ``reset(seed=s)`` seeds ``np_random`` (for the caller's own
    randomness, e.g. ``action_space.sample()``) and makes ``s`` the episode's root seed from
    now on; ``reset()`` leaves both alone, so the same episode is simulated again.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario, *, map=None, planner=None, seed=None, control_rate=10.0,
                 render_mode=None, allow_long=False, robot=None, **overrides):
        scan_stack = check.integer("scan_stack", overrides.pop("scan_stack", 1), 1,
                                   int(LIMITS["scan_stack"]))
        pedestrians = check.flag("pedestrians", overrides.pop("pedestrians", False))
        self._reward = overrides.pop("reward", None) or rlca_reward
        if not callable(self._reward):
            check.fail("reward", "must be callable(obs, action, info) -> float")
        terminate = check.flag("terminate_on_collision",
                               overrides.pop("terminate_on_collision", True))
        copy_obs = check.flag("copy_obs", overrides.pop("copy_obs", True))
        if render_mode is not None:
            check.text("render_mode", render_mode, self.metadata["render_modes"])
        timeout, overrides_json = _split_overrides(overrides)
        self._env = _dgap._Env(check.file("scenario", scenario), _map_path(map),
                               _planner_name(planner), check.seed("seed", seed),
                               check.real("control_rate", control_rate, low=0.0, low_open=True,
                                          high=200.0),
                               overrides_json, timeout, scan_stack, pedestrians, terminate,
                               copy_obs, check.flag("allow_long", allow_long),
                               RENDER_SIZE if render_mode == "rgb_array" else 0,
                               _robot_name(robot))
        self.diff_drive = self._env.robot_model == "diff_drive"
        self.planner = planner
        self.control_rate = float(control_rate)
        self.render_mode = render_mode
        self.observation_space = _observation_space(self._env, scan_stack, pedestrians)
        self.action_space = _action_space(self._env)
        self._np_random = None
        self._distance = None
        self._ended = False
        self._renderer = None

    @property
    def unwrapped(self):
        return self

    @property
    def np_random(self):
        """The environment's generator (gymnasium's): seeded by ``reset(seed=...)``, else from
        fresh entropy at first use."""
        if self._np_random is None:
            self._np_random = np.random.Generator(np.random.PCG64())
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    @property
    def time(self):
        """Simulated time [s]."""
        return self._env.time

    @property
    def seed(self):
        """The root seed of the current (or next) episode."""
        return self._env.seed

    def reset(self, *, seed=None, options=None):
        """Starts an episode; ``seed`` (an integer in [0, 2^64 − 1]) seeds ``np_random`` and
        replaces the root seed from now on. ``(obs, info)``."""
        seed = check.seed("seed", seed)
        if options is not None and not isinstance(options, dict):
            check.fail("options", f"expected a dict or None, got {type(options).__name__}")
        if options:
            check.fail("options", f"unknown options {sorted(options)}")
        if seed is not None:
            self._np_random = np.random.Generator(np.random.PCG64(seed))
        obs = self._env.reset(seed)
        info = self._env.info()
        self._distance = info["distance_to_goal"]
        info.update(outcome=None, progress=0.0, new_collisions=0)
        self._ended = False
        return obs, info

    def step(self, action):
        """One control period: ``(obs, reward, terminated, truncated, info)``. ``action``: a
        finite (2,) or (3,) array, or ``None`` for the planner's command."""
        if self._ended:
            raise RuntimeError("step() after the episode ended; call reset()")
        if action is not None and self.diff_drive:
            action = check.action("action", action, (2,))
            obs, status, new_collisions = self._env.step(np.array([action[0], 0.0, action[1]]))
        else:
            if action is not None:
                action = check.action("action", action, (2, 3))
            obs, status, new_collisions = self._env.step(action)
        info = self._env.info()
        distance = info["distance_to_goal"]
        outcome = None if status == "running" else status
        info.update(outcome=outcome, progress=self._distance - distance,
                    new_collisions=new_collisions)
        self._distance = distance
        terminated = outcome in ("success", "collision")
        truncated = outcome == "timeout"
        if outcome is not None:
            self._ended = True
            info["record"] = json.loads(self._env.record_json())
        reward = float(self._reward(obs, action, info))
        return obs, reward, terminated, truncated, info

    def render(self):
        """With ``render_mode="rgb_array"``: the current state drawn by our renderer (the frame
        ``dgap render`` writes), an (H, W, 3) uint8 array; ``None`` without a render mode."""
        if self.render_mode is None:
            return None
        if not self._env.started:
            raise RuntimeError("render() before reset()")
        return self._env.render_rgb()

    def record(self):
        """The finished episode's record (as ``dgap run``); RuntimeError before the end."""
        return json.loads(self._env.record_json())

    def close(self):
        """Nothing to release (no window, no files); here for gymnasium."""


def _observation_space(env, scan_stack, pedestrians):
    inf, pi, range_max = math.inf, math.pi, env.range_max
    spaces = {
        "scan": _spaces.box(0.0, range_max, (env.beams,)),
        "goal": _spaces.box(np.array([0.0, -pi]), np.array([inf, pi]), (2,)),
        "velocity": _spaces.box(-inf, inf, (3,)),
        "pose": _spaces.box(np.array([-inf, -inf, -pi]), np.array([inf, inf, pi]), (3,)),
        "subgoal": _spaces.box(-inf, inf, (2,)),
    }
    if scan_stack > 1:
        spaces["scans"] = _spaces.box(0.0, range_max, (scan_stack, env.beams))
    if pedestrians:
        spaces["pedestrians"] = _spaces.box(-inf, inf, (env.pedestrian_count, 4))
    return _spaces.dict_space(spaces)


def _action_space(env):
    v, w = env.max_speed, env.max_yaw_rate
    if env.robot_model == "diff_drive":
        return _spaces.box(np.array([env.min_speed, -w]), np.array([v, w]), (2,))
    return _spaces.box(np.array([-v, -v, -w]), np.array([v, v, w]), (3,))


def run_episode(scenario, planner="dgap", seed=None, *, map=None, allow_long=False, robot=None,
                **overrides):
    """One episode as ``dgap run SCENARIO --planner P [--seed S] [--map M] [--robot R]``; its
    record. ``robot``: a preset of ``ROBOTS`` (``None``: rto).

    ``seed``: an integer in [0, 2^64 − 1]; ``overrides``: ``timeout=`` in (0, 86 400] [s] and
    planner sections (``dgap={...}``, ``mpc={...}``, ...); ``allow_long`` as ``--allow-long``.
    Bad arguments raise ``ArgumentError`` (a ``ValueError``) naming the argument.
    """
    timeout, overrides_json = _split_overrides(overrides)
    text = _dgap._run_episode_json(check.file("scenario", scenario),
                                   check.text("planner", planner), _map_path(map),
                                   check.seed("seed", seed), timeout, overrides_json,
                                   check.flag("allow_long", allow_long), _robot_name(robot))
    return json.loads(text)


STATUS = ("running", "success", "collision", "timeout")


class VecEnv:
    """N episodes stepped in one call (the trainers' environment, python/train/ppo.py).

    ``VecEnv(scenarios, n, *, seed=1, control_rate=10.0, timeout=None, scan_stack=1,
    pedestrians=False, features=None, range_max=5.0, max_speed=1.0)``

    Bounds (``ArgumentError``, a ``ValueError`` naming the argument, beyond them):
    ``scenarios`` a non-empty list of scenario files; ``n`` an integer in [1, 256]; ``seed`` an
    integer in [0, 2^64 − 1]; ``control_rate`` in (0, 200] [Hz]; ``timeout`` in (0, 86 400]
    [s]; ``scan_stack`` an integer in [1, 64]; ``range_max`` in (0, 1000] [m]; ``max_speed`` in
    (0, 100] [m/s].

    Each of the ``n`` slots runs an episode on a scenario drawn from ``scenarios`` (weights
    ``set_weights``, uniform at first) with a fresh root seed, both from a generator seeded by
    ``seed``; when the episode ends the slot starts the next one within the same ``step``.
    ``step(actions)`` takes a finite (n, 2) array in [−1, 1] (clipped), times ``max_speed`` the
    robot-frame command (v_x, v_y), yaw rate 0, as ``Env.step`` would apply it.

    The arrays below are views of C++ buffers, rewritten in place by every ``step``:
    ``features`` (n, F) float32, the network input of ``features="rlca"`` or ``"trail"`` (the
    encoders the C++ controllers use); ``scans`` (n, scan_stack, 512); ``goal`` (n, 2);
    ``velocity`` (n, 3); ``subgoal`` (n, 2); ``pedestrians`` (n, P, 4), zero-padded to
    ``pedestrian_count``; ``scenario_index`` and ``episode_seed`` (n,) of the current episodes.
    What the last step did: ``status`` (n,) int8, an index into ``STATUS``; ``progress``,
    ``distance`` (to the goal after the step) and ``scan_min`` (nearest return after it) (n,);
    ``new_collisions`` (n,); for a slot that ended, ``final_features`` (its terminal input)
    and ``ended_scenario`` (its pool index, −1 for slots still running).

    gymnasium's vector attributes: ``num_envs``, ``single_action_space`` (Box [−1, 1]²),
    ``action_space`` (n, 2), ``single_observation_space`` / ``observation_space`` (the
    features, when ``features`` is given), ``metadata``, ``render_mode`` (None), ``close()``.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenarios, n, *, seed=1, control_rate=10.0, timeout=None, scan_stack=1,
                 pedestrians=False, features=None, range_max=5.0, max_speed=1.0):
        if isinstance(scenarios, (str, bytes, os.PathLike)) or not hasattr(scenarios, "__iter__"):
            check.fail("scenarios", "expected a list of scenario files")
        scenarios = [check.file(f"scenarios[{i}]", s) for i, s in enumerate(scenarios)]
        if not scenarios:
            check.fail("scenarios", "expected at least one scenario file")
        n = check.integer("n", n, 1, int(LIMITS["envs"]))
        if features is not None:
            check.text("features", features, ("none", "rlca", "trail"))
        self._env = _dgap._VecEnv(
            scenarios, n, check.integer("seed", seed, 0, check.MAX_SEED),
            check.real("control_rate", control_rate, low=0.0, low_open=True, high=200.0),
            None if timeout is None else check.real("timeout", timeout, low=0.0, low_open=True,
                                                    high=LIMITS["timeout"]),
            check.integer("scan_stack", scan_stack, 1, int(LIMITS["scan_stack"])),
            check.flag("pedestrians", pedestrians), features or "none",
            check.real("range_max", range_max, low=0.0, low_open=True, high=1000.0),
            check.real("max_speed", max_speed, low=0.0, low_open=True, high=100.0))
        self.scenarios = scenarios
        self.n = self.num_envs = n
        self.feature_size = self._env.feature_size
        self.max_pedestrians = self._env.max_pedestrians
        for name, array in self._env.buffers().items():
            setattr(self, name, array)
        self.single_action_space = _spaces.box(-1.0, 1.0, (2,))
        self.action_space = _spaces.box(-1.0, 1.0, (n, 2))
        self.single_observation_space = _spaces.box(-math.inf, math.inf, (self.feature_size,))
        self.observation_space = _spaces.box(-math.inf, math.inf, (n, self.feature_size))

    def set_weights(self, weights):
        """Sampling weights of ``scenarios`` for the episodes started from now on: finite,
        >= 0, not all zero, one per scenario."""
        weights = check.array("weights", weights, (len(self.scenarios),), low=0.0)
        self._env.set_weights([float(w) for w in weights])

    def step(self, actions):
        """Steps every slot; the buffers then hold the new observations (see the class).
        ``actions``: a finite (n, 2) array; nothing is stepped when it is not one."""
        self._env.step(check.array("actions", actions, (self.n, 2)))

    def close(self):
        """Nothing to release; here for gymnasium."""


def _flatten(record, prefix="", out=None):
    out = {} if out is None else out
    for key, value in record.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict) and value:
            _flatten(value, name + ".", out)
        else:
            out[name] = value
    return out


def _no_constant(name):
    raise ValueError(f"non-finite number {name} (JSON has none)")


def _unique_keys(pairs):
    seen = {}
    for key, value in pairs:
        if key in seen:
            raise ValueError(f"{key}: duplicate key (the second value would silently win)")
        seen[key] = value
    return seen


def _parse_record(line, where):
    """One JSONL record, as strictly as the C++ reader parses it."""
    try:
        record = json.loads(line, parse_constant=_no_constant, object_pairs_hook=_unique_keys)
    except json.JSONDecodeError as e:
        raise ValueError(f"{where}: {e.msg}") from None
    except RecursionError:
        raise ValueError(f"{where}: JSON nested too deeply") from None
    except ValueError as e:
        raise ValueError(f"{where}: {e}") from None
    if not isinstance(record, dict):
        raise ValueError(f"{where}: expected a JSON object (one episode record per line), got "
                         f"{type(record).__name__}")
    return record


def metrics():
    """The per-episode metrics every record holds, in order: a list of dicts with ``name``
    (the record key), ``unit``, ``definition`` and ``over`` ("all" episodes or "successes",
    the episodes its summary is taken over). Details: docs/metrics.md."""
    return _dgap._metric_list()


def load_results(path, *, frame=None):
    """The records of a ``results.jsonl`` file (or a folder holding one).

    Read as strictly as ``dgap merge`` reads it: a line that is not JSON, holds ``NaN`` or
    ``Infinity``, repeats a key or is not an object raises ``ValueError`` with
    ``path:line:``. With pandas importable (or ``frame=True``) a DataFrame with one row per
    record and flattened columns (``planner_time.mean``, ``provenance.build.git_revision``,
    ...): the identity and outcome columns first, then one column per metric of ``metrics()``
    in its order (NaN where a record lacks it, e.g. one written before the metric existed),
    then the rest; ``frame=False`` (or without pandas) a list of dicts.
    """
    if not isinstance(path, (str, os.PathLike)):
        check.fail("path", f"expected a file or folder path, got {type(path).__name__}")
    if frame is not None:
        frame = check.flag("frame", frame)
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "results.jsonl")
    check.file("path", path)
    records = []
    # Lines end at "\n" only, as the C++ reader splits them (a lone "\r" is inside a line).
    with open(path, encoding="utf-8", newline="") as f:
        for line_number, line in enumerate(f.read().split("\n"), 1):
            if not line.strip():
                continue
            records.append(_parse_record(line, f"{path}:{line_number}"))
    if frame is None:
        try:
            import pandas  # noqa: F401
        except ImportError:
            frame = False
        else:
            frame = True
    if not frame:
        return records
    import pandas
    table = pandas.DataFrame([_flatten(r) for r in records])
    leading = ["episode_key", "planner", "world", "scenario", "seed", "outcome", "reached_goal",
               "duration", "collisions"]
    metric_names = [m["name"] for m in metrics()]
    for name in metric_names:
        if name not in table.columns:
            table[name] = float("nan")
    first = [c for c in leading if c in table.columns] + metric_names
    return table[first + [c for c in table.columns if c not in first]]


#: The sections ``Planner(config)`` takes (dynamic gap's own, as in a scenario's ``planner:``).
PLANNER_CONFIG_SECTIONS = ("dgap", "mpc", "projection", "controller")


class Planner:
    """The dynamic gap pipeline alone (``dgap::Navigator``), for a user's own simulator.

    ``Planner(config=None)``: ``config`` a dict of the sections ``dgap``, ``mpc``,
    ``projection``, ``controller`` (as a scenario's ``planner:``), over the defaults for the
    simulated robot. Call ``step`` once per control period (0.1 s by default); it plans at the
    planning rate (5 Hz) and returns ``velocity`` (world frame) and ``velocity_robot``
    [m/s], ``status`` (the planner's), ``source`` (how the command was made), ``planned``
    and a ``debug`` dict (followed trajectory (M, 3) t, x, y in the world frame, gap and
    candidate counts, ...). Every argument is checked before the planner is touched
    (``ArgumentError``, a ``ValueError`` naming the argument).
    """

    def __init__(self, config=None):
        if config is not None and not isinstance(config, dict):
            check.fail("config", f"expected a dict of sections, got {type(config).__name__}")
        for name, section in (config or {}).items():
            check.text("config", name, PLANNER_CONFIG_SECTIONS)
            check.section_dict(f"config.{name}", section)
        self._planner = _dgap._Planner(json.dumps(config, allow_nan=False) if config else "")

    def step(self, time, scan, pose, velocity, goal, global_path=None, *, angle_min=-math.pi,
             range_max=5.0, yaw_rate=0.0):
        """``time`` [s]; ``scan``: ranges over 360° counter-clockwise from ``angle_min`` [m]
        (no return: ``range_max``), finite and >= 0; ``pose`` (x, y, yaw) and ``velocity``
        (v_x, v_y) in the world frame; ``goal`` (x, y); ``global_path`` (N, 2) from start to
        goal (default: the straight line to the goal)."""
        scan = check.array("scan", scan, (None,), low=0.0)
        if not 3 <= scan.shape[0] <= 100_000:
            check.fail("scan", f"expected 3 to 100000 ranges, got {scan.shape[0]}")
        far = LIMITS["coordinate"]
        path = None
        if global_path is not None:
            path = check.array("global_path", global_path, (None, 2), bound=far)
            if not 1 <= path.shape[0] <= 1_000_000:
                check.fail("global_path", f"expected 1 to 1000000 points, got {path.shape[0]}")
        return self._planner.step(
            check.real("time", time), scan, check.array("pose", pose, (3,), bound=far),
            check.array("velocity", velocity, (2,)), check.array("goal", goal, (2,), bound=far),
            path,
            check.real("angle_min", angle_min),
            check.real("range_max", range_max, low=0.0, low_open=True),
            check.real("yaw_rate", yaw_rate))


def _register_with_gymnasium():
    """Registers ``dgap/Crowd-v0`` (``Env``) when gymnasium is importable."""
    try:
        import gymnasium
    except ImportError:
        return False
    if "dgap/Crowd-v0" not in gymnasium.envs.registry:
        gymnasium.register(id="dgap/Crowd-v0", entry_point="dgap:Env")
    return True


_register_with_gymnasium()
