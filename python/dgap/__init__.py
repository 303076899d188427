# SPDX-License-Identifier: MIT
"""dgap: dynamic gap crowd navigation from Python.

- ``Env``: a gymnasium-style environment over one scenario (``reset`` / ``step``).
- ``VecEnv``: N episodes over a pool of scenarios stepped in one call, for the trainers.
- ``run_episode``: one episode as ``dgap run`` runs it; its record as a dict.
- ``load_results``: a ``results.jsonl`` file as records (a pandas DataFrame when available).
- ``metrics``: the per-episode metrics of a record (name, unit, definition), as the C++ list.
- ``Planner``: the dynamic gap pipeline alone, fed NumPy scans.

Bad input raises ``ValueError`` with the C++ ``file:line: key: message`` text,
``FileNotFoundError`` for a missing file, ``TypeError``/``ValueError`` for a bad action.
"""

import json
import math
import os

from . import _dgap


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

__all__ = ["Env", "Planner", "run_episode", "load_results", "metrics", "rlca_reward",
           "PLANNER_SECTIONS"]

#: The planner override sections a keyword override may name (as a scenario's ``planner:``).
PLANNER_SECTIONS = ("dgap", "mpc", "projection", "controller", "dwa", "teb", "mpc_local")


def _existing(path, what):
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(2, f"{what} not found", path)
    return path


def _split_overrides(overrides):
    """(timeout, planner-sections JSON) of an Env/run_episode keyword override dict."""
    overrides = dict(overrides)
    timeout = overrides.pop("timeout", None)
    if timeout is not None:
        timeout = float(timeout)
    return timeout, (json.dumps(overrides) if overrides else "")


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


class Env:
    """A gymnasium-style environment over one scenario.

    ``Env(scenario, *, map=None, planner=None, seed=None, control_rate=10.0, **overrides)``

    - ``scenario``: one of our YAML scenario files, or an Arena JSON file together with ``map=``.
    - ``planner``: a built-in planner (``"dgap"``, ``"path"``, ...) whose command ``step(None)``
      applies; an action given to ``step`` replaces it for that step.
    - ``control_rate``: steps per simulated second [Hz]; with a planner it must be the planner's.
    - ``overrides``: ``timeout=`` [s] and planner sections as in a scenario's ``planner:``
      (``dgap={...}``, ``mpc={...}``, ...); other environment options:
      ``scan_stack=K`` (observation ``scans``, the last K scans, newest last),
      ``pedestrians=True`` (observation ``pedestrians``, N × (x, y, v_x, v_y) in the robot
      frame, ground truth), ``reward=callable(obs, action, info) -> float`` (default
      ``rlca_reward``), ``terminate_on_collision=True`` (end at the first collision; False runs
      on to the goal or the timeout as ``dgap run`` does), ``copy_obs=True`` (False: ``scan``
      and ``scans`` are read-only views valid until the next step).

    Observations (dict of float64 arrays): ``scan`` (512,) ranges [m], beam i at bearing
    −π + i·2π/512 in the robot frame; ``goal`` (distance [m], bearing [rad]) in the robot
    frame; ``velocity`` (v_x, v_y [m/s], yaw rate [rad/s]) in the robot frame; ``pose``
    (x, y [m], yaw [rad]) in the world frame; ``subgoal`` (x, y [m]) in the robot frame, the
    point 2 m along the global path.

    Action: a robot-frame velocity command (v_x, v_y[, yaw_rate]) [m/s, rad/s], held for one
    control period; the simulated robot limits it to its speed and acceleration limits.

    ``terminated`` on success or collision, ``truncated`` on timeout, decided in the episode
    loop's order (timeout → collision → success). ``info`` holds ``time``, ``outcome``
    (``None`` while running), ``distance_to_goal``, ``progress``, ``collisions``,
    ``new_collisions``, ``action`` (the command applied, robot frame) and with a planner
    ``planner_action`` (its own command at that step); at the end ``record``, the episode's
    record as ``dgap run`` writes it.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario, *, map=None, planner=None, seed=None, control_rate=10.0,
                 **overrides):
        scan_stack = int(overrides.pop("scan_stack", 1))
        pedestrians = bool(overrides.pop("pedestrians", False))
        self._reward = overrides.pop("reward", None) or rlca_reward
        if not callable(self._reward):
            raise TypeError("reward must be callable(obs, action, info) -> float")
        terminate = bool(overrides.pop("terminate_on_collision", True))
        copy_obs = bool(overrides.pop("copy_obs", True))
        timeout, overrides_json = _split_overrides(overrides)
        scenario = _existing(scenario, "scenario")
        map = _existing(map, "map") if map is not None else ""
        self._env = _dgap._Env(scenario, map, planner or "", seed, float(control_rate),
                               overrides_json, timeout, scan_stack, pedestrians, terminate,
                               copy_obs)
        self.planner = planner
        self.control_rate = float(control_rate)
        self._distance = None
        self._ended = False

    @property
    def unwrapped(self):
        return self

    @property
    def time(self):
        """Simulated time [s]."""
        return self._env.time

    @property
    def seed(self):
        """The root seed of the current (or next) episode."""
        return self._env.seed

    def reset(self, seed=None, options=None):
        """Starts an episode; ``seed`` replaces the root seed from now on. ``(obs, info)``."""
        if options:
            raise ValueError(f"reset: unknown options {sorted(options)}")
        obs = self._env.reset(None if seed is None else int(seed))
        info = self._env.info()
        self._distance = info["distance_to_goal"]
        info.update(outcome=None, progress=0.0, new_collisions=0)
        self._ended = False
        return obs, info

    def step(self, action):
        """One control period: ``(obs, reward, terminated, truncated, info)``."""
        if self._ended:
            raise RuntimeError("step() after the episode ended; call reset()")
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

    def record(self):
        """The finished episode's record (as ``dgap run``); RuntimeError before the end."""
        return json.loads(self._env.record_json())

    def close(self):
        pass


def run_episode(scenario, planner="dgap", seed=None, *, map=None, **overrides):
    """One episode as ``dgap run SCENARIO --planner P [--seed S] [--map M]``; its record.

    ``overrides``: ``timeout=`` [s] and planner sections (``dgap={...}``, ``mpc={...}``, ...).
    """
    timeout, overrides_json = _split_overrides(overrides)
    scenario = _existing(scenario, "scenario")
    map = _existing(map, "map") if map is not None else ""
    text = _dgap._run_episode_json(scenario, planner, map,
                                   None if seed is None else int(seed), timeout, overrides_json)
    return json.loads(text)


STATUS = ("running", "success", "collision", "timeout")


class VecEnv:
    """N episodes stepped in one call (the trainers' environment, tools/train/ppo.py).

    ``VecEnv(scenarios, n, *, seed=1, control_rate=10.0, timeout=None, scan_stack=1,
    pedestrians=False, features=None, range_max=5.0, max_speed=1.0)``

    Each of the ``n`` slots runs an episode on a scenario drawn from ``scenarios`` (weights
    ``set_weights``, uniform at first) with a fresh root seed, both from a generator seeded by
    ``seed``; when the episode ends the slot starts the next one within the same ``step``.
    ``step(actions)`` takes an (n, 2) array in [−1, 1] (clipped), times ``max_speed`` the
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
    """

    def __init__(self, scenarios, n, *, seed=1, control_rate=10.0, timeout=None, scan_stack=1,
                 pedestrians=False, features=None, range_max=5.0, max_speed=1.0):
        scenarios = [_existing(s, "scenario") for s in scenarios]
        self._env = _dgap._VecEnv(scenarios, int(n), int(seed), float(control_rate),
                                  None if timeout is None else float(timeout), int(scan_stack),
                                  bool(pedestrians), features or "none", float(range_max),
                                  float(max_speed))
        self.scenarios = scenarios
        self.n = int(n)
        self.feature_size = self._env.feature_size
        self.max_pedestrians = self._env.max_pedestrians
        for name, array in self._env.buffers().items():
            setattr(self, name, array)

    def set_weights(self, weights):
        """Sampling weights of ``scenarios`` for the episodes started from now on."""
        self._env.set_weights([float(w) for w in weights])

    def step(self, actions):
        """Steps every slot; the buffers then hold the new observations (see the class)."""
        self._env.step(actions)


def _flatten(record, prefix="", out=None):
    out = {} if out is None else out
    for key, value in record.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict) and value:
            _flatten(value, name + ".", out)
        else:
            out[name] = value
    return out


def metrics():
    """The per-episode metrics every record holds, in order: a list of dicts with ``name``
    (the record key), ``unit``, ``definition`` and ``over`` ("all" episodes or "successes",
    the episodes its summary is taken over). Details: docs/metrics.md."""
    return _dgap._metric_list()


def load_results(path, *, frame=None):
    """The records of a ``results.jsonl`` file (or a folder holding one).

    With pandas importable (or ``frame=True``) a DataFrame with one row per record and
    flattened columns (``planner_time.mean``, ``provenance.build.git_revision``, ...): the
    identity and outcome columns first, then one column per metric of ``metrics()`` in its
    order (NaN where a record lacks it, e.g. one written before the metric existed), then the
    rest; ``frame=False`` (or without pandas) a list of dicts.
    """
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "results.jsonl")
    _existing(path, "results file")
    records = []
    with open(path, encoding="utf-8") as f:
        for line_number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError as e:
                raise ValueError(f"{path}:{line_number}: {e.msg}") from None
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


class Planner:
    """The dynamic gap pipeline alone (``dgap::Navigator``), for a user's own simulator.

    ``Planner(config=None)``: ``config`` a dict of the sections ``dgap``, ``mpc``,
    ``projection``, ``controller`` (as a scenario's ``planner:``), over the defaults for the
    simulated robot. Call ``step`` once per control period (0.1 s by default); it plans at the
    planning rate (5 Hz) and returns ``velocity`` (world frame) and ``velocity_robot``
    [m/s], ``status`` (the planner's), ``source`` (how the command was made), ``planned``
    and a ``debug`` dict (followed trajectory (M, 3) t, x, y in the world frame, gap and
    candidate counts, ...).
    """

    def __init__(self, config=None):
        self._planner = _dgap._Planner(json.dumps(config) if config else "")

    def step(self, time, scan, pose, velocity, goal, global_path=None, *, angle_min=-math.pi,
             range_max=5.0, yaw_rate=0.0):
        """``scan``: ranges over 360° counter-clockwise from ``angle_min`` [m] (no return:
        ``range_max``); ``pose`` (x, y, yaw) and ``velocity`` (v_x, v_y) in the world frame;
        ``goal`` (x, y); ``global_path`` (N, 2) from start to goal (default: the straight
        line to the goal)."""
        return self._planner.step(float(time), scan, pose, velocity, goal, global_path,
                                  float(angle_min), float(range_max), float(yaw_rate))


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
