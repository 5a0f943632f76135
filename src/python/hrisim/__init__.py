"""hrisim from Python: scenarios as environments with Gymnasium's calling pattern (docs/python.md).

    env = hrisim.Env("scenarios/e1-crossing.yaml")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step([0.2, 0.0])

Every step is real MuJoCo physics, stepped by the same trial code as `hrisim run` (sim/trial.h);
the robot named by `agent` is decided for by the caller, every other agent runs as in a trial.
"""
import csv
import math
import os
import shutil
import tempfile

import numpy as np


def _data_dir():
    """models/ and scenarios/ for the C++ core (common/data_dir.h reads HRISIM_DATA_DIR)."""
    here = os.path.dirname(os.path.abspath(__file__))
    marker = os.path.join(here, "hrisim-source-dir")  # the build tree (written by CMake)
    if os.path.isfile(marker):
        with open(marker) as f:
            return f.read().strip()
    # Installed: <prefix>/lib/python3/dist-packages/hrisim -> <prefix>/share/hrisim
    return os.path.normpath(os.path.join(here, "..", "..", "..", "..", "share", "hrisim"))


if not os.environ.get("HRISIM_DATA_DIR"):
    _dir = _data_dir()
    if os.path.isdir(os.path.join(_dir, "models")):
        os.environ["HRISIM_DATA_DIR"] = _dir

from . import _core  # noqa: E402  (after HRISIM_DATA_DIR)

ConfigError = _core.ConfigError
DEFAULT_REWARD = _core.default_reward()

try:  # Gymnasium is optional: its spaces and Env base class when it can be imported
    import gymnasium as _gym
    from gymnasium import spaces as _gym_spaces
except ImportError:  # pragma: no cover - not packaged in Debian 12
    _gym = None
    _gym_spaces = None


class Box:
    """A box of numbers, as gymnasium.spaces.Box: shape, dtype, low and high (arrays)."""

    def __init__(self, low, high, shape, dtype):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        if np.issubdtype(self.dtype, np.integer):
            return self._rng.integers(lo, hi + 1, size=self.shape).astype(self.dtype)
        return self._rng.uniform(lo, hi, size=self.shape).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return "Box(%s, %s)" % (self.shape, self.dtype)


class Dict(dict):
    """A dict of spaces, as gymnasium.spaces.Dict."""

    def sample(self):
        return {k: s.sample() for k, s in self.items()}

    def seed(self, seed=None):
        for i, s in enumerate(self.values()):
            s.seed(None if seed is None else seed + i)

    def contains(self, x):
        return set(x) == set(self) and all(s.contains(x[k]) for k, s in self.items())

    @property
    def spaces(self):
        return self


def _box(low, high, shape, dtype):
    if _gym_spaces is not None:
        return _gym_spaces.Box(low=np.asarray(low, dtype=dtype) * np.ones(shape, dtype=dtype),
                               high=np.asarray(high, dtype=dtype) * np.ones(shape, dtype=dtype),
                               shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)


def _dict(d):
    return _gym_spaces.Dict(d) if _gym_spaces is not None else Dict(d)


def _spaces(spec, path_points):
    inf = np.inf
    m = spec["max_others"]
    limits = spec["limits"]
    obs = {
        "t_s": _box(0.0, inf, (1,), np.float64),
        "pose": _box([-inf, -inf, -math.pi], [inf, inf, math.pi], (3,), np.float64),
        "velocity_mps": _box(-inf, inf, (2,), np.float64),
        "speed_mps": _box(-inf, inf, (1,), np.float64),
        "goal": _box([-inf, -inf, -inf], [inf, inf, inf], (3,), np.float64),
        "goal_index": _box(0, len(spec["goals"]), (1,), np.int64),
        "others_pose": _box(-inf, inf, (m, 3), np.float64),
        "others_velocity_mps": _box(-inf, inf, (m, 2), np.float64),
        "others_radius_m": _box(0.0, inf, (m,), np.float64),
        "others_is_human": _box(0, 1, (m,), np.uint8),
        "others_mask": _box(0, 1, (m,), np.uint8),
    }
    if "map_shape" in spec:
        obs["map_occupied"] = _box(0, 1, tuple(spec["map_shape"]), np.uint8)
        obs["map_obstacle"] = _box(0, 1, tuple(spec["map_shape"]), np.uint8)
    if spec["action"] == "velocity":
        action = _box([0.0, -limits["max_turn_rate_radps"]], [limits["max_speed_mps"], limits["max_turn_rate_radps"]],
                      (2,), np.float64)
    else:
        action = _box(-inf, inf, (path_points, 2), np.float64)
    return _dict(obs), action


_EnvBase = _gym.Env if _gym is not None else object


class Env(_EnvBase):
    """One scenario configuration as an environment (docs/python.md#env).

    scenario: a scenario or sweep file; variant: one of its variants (default: the first);
    agent: the robot the caller decides for; action: "velocity" ([v_mps, omega_radps], clamped to
    the robot's limits and ramped by its accelerations, as every robot's) or "path" (points
    (n, 2), followed by hanp's local planner); sets: {"path": value} overrides as `--set`;
    reward: a dict of term weights (DEFAULT_REWARD: CrowdNav's) or a callable
    reward(obs, info) -> float, info["reward_terms"] holding the terms; render_mode: "rgb_array".
    """

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, scenario, variant=None, agent="robot", action="velocity", sets=None, render_mode=None,
                 reward=None, max_others=None, path_points=1, render_size=(640, 480), camera="top"):
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode: None or 'rgb_array', got %r" % (render_mode,))
        self._reward_fn = reward if callable(reward) else None
        weights = dict(reward) if isinstance(reward, dict) else {}
        self._core = _core.Env(os.fspath(scenario), variant or "", agent, action, _sets(sets),
                               -1 if max_others is None else int(max_others), weights)
        self.render_mode = render_mode
        self._render_size = render_size
        self._camera = camera
        self._started = False
        self.spec_info = self._core.spec()
        self.observation_space, self.action_space = _spaces(self.spec_info, path_points)

    def reset(self, seed=None, options=None):
        if _gym is not None:
            super().reset(seed=seed)
        obs, info = self._core.reset(seed)
        self._started = True
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self._core.step(action)
        if self._reward_fn is not None:
            reward = float(self._reward_fn(obs, info))
        return obs, reward, terminated, truncated, info

    def render(self):
        if not self._started:
            raise RuntimeError("call reset() before render()")
        w, h = self._render_size
        return self._core.render(w, h, self._camera)

    def close(self):
        pass

    @property
    def seed_of_episode(self):
        return self._core.seed


class VectorEnv:
    """n environments of one configuration, stepped in C++ threads with the GIL released, each
    reset when its episode ends (docs/python.md#vectorenv). Observations, rewards and flags are
    stacked along a first axis of size n; info["final_observation"] and info["final_info"] hold
    an ended episode's last observation and metrics, as Gymnasium's vector environments do."""

    def __init__(self, n, scenario, variant=None, agent="robot", action="velocity", sets=None, reward=None,
                 max_others=None, threads=None, path_points=1):
        if callable(reward):
            raise ValueError("VectorEnv: reward is a dict of term weights (a callable needs Env)")
        self._core = _core.VectorEnv(int(n), os.fspath(scenario), variant or "", agent, action, _sets(sets),
                                     -1 if max_others is None else int(max_others), dict(reward or {}),
                                     0 if threads is None else int(threads))
        self.num_envs = int(n)
        self.spec_info = self._core.spec()
        self.single_observation_space, self.single_action_space = _spaces(self.spec_info, path_points)

    def reset(self, seed=None, options=None):
        return self._core.reset(seed)

    def step(self, actions):
        return self._core.step(actions)

    def close(self):
        pass


def _sets(sets):
    if sets is None:
        return []
    if isinstance(sets, dict):
        return ["%s=%s" % (k, _yaml(v)) for k, v in sets.items()]
    return list(sets)


def _yaml(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_yaml(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join("%s: %s" % (k, _yaml(x)) for k, x in v.items()) + "}"
    return str(v)


def run(scenario, trials=None, jobs=1, sets=None, out=None, overwrite=False, report=None):
    """Runs a scenario or sweep as `hrisim run` does and returns trials.csv's rows (a list of
    dicts, numbers as floats); with `out`, the usual files stay there (trials.csv, summary.csv,
    manifest.yaml). With a dict `report`, it receives the runner's timings (wall_s,
    trial_wall_s: the trials' own, sim_s)."""
    target = out if out is not None else tempfile.mkdtemp(prefix="hrisim-run-")
    try:
        r = _core.run(os.fspath(scenario), trials, int(jobs), _sets(sets), os.fspath(target),
                      bool(overwrite or out is None))
        if report is not None:
            report.update(r)
        with open(os.path.join(target, "trials.csv"), newline="") as f:
            return [{k: _number(v, k) for k, v in row.items()} for row in csv.DictReader(f)]
    finally:
        if out is None:
            shutil.rmtree(target, ignore_errors=True)


def _number(text, column=None):
    if text == "":
        return math.nan
    if column == "seed":  # 64 bits: beyond a double's 53
        return int(text)
    try:
        return float(text)
    except ValueError:
        return text


def load_results(directory):
    """trials.csv of a run directory as numpy columns: floats (NaN for an empty cell) where every
    value is a number, strings otherwise; `seed` as uint64."""
    path = os.path.join(os.fspath(directory), "trials.csv")
    if os.path.isdir(os.fspath(directory)) is False and os.path.isfile(os.fspath(directory)):
        path = os.fspath(directory)
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    columns = {}
    for i, name in enumerate(header):
        values = [r[i] if i < len(r) else "" for r in rows]
        if name == "seed":  # 64 bits: beyond a double's 53
            columns[name] = np.array([int(v) for v in values], dtype=np.uint64)
            continue
        try:
            columns[name] = np.array([math.nan if v == "" else float(v) for v in values], dtype=np.float64)
        except ValueError:
            columns[name] = np.array(values, dtype=str)
    return columns


__all__ = ["Env", "VectorEnv", "run", "load_results", "ConfigError", "DEFAULT_REWARD", "Box", "Dict"]
