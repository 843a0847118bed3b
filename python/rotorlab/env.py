"""Gymnasium-style environments on rotorlab's simulator (docs/python.md "Environments").

QuadrotorEnv: one simulation, one outer-loop (control) period per step, the action held over the
period's inner ticks. VecEnv: many independent simulations stepped in C++ worker threads with the
GIL released, into preallocated arrays.
"""

import numpy as np

from . import _rotorlab
from . import Scenario, load_scenario

try:  # Gymnasium's Env and Box when it is installed; the small compatible Box below otherwise
    import gymnasium as _gym
    from gymnasium.spaces import Box as _GymBox
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _GymBox = None

OBSERVATION_NAMES = tuple(_rotorlab.OBSERVATION_NAMES)
TRUTH_NAMES = tuple(_rotorlab.TRUTH_NAMES)
REFERENCE_NAMES = tuple(_rotorlab.REFERENCE_NAMES)

_ACTION_NAMES = {
    "thrust_torques": ("U1", "tau_x", "tau_y", "tau_z"),
    "rotor_speeds": ("Omega1", "Omega2", "Omega3", "Omega4"),
}


class Box:
    """A box in R^n, Gymnasium's Box in miniature: shape, low, high, dtype, sample(),
    contains(), seed()."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        self.shape = tuple(int(s) for s in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """Uniform in the box where it is bounded; normal (or shifted exponential) where not."""
        low, high = self.low, self.high
        out = np.empty(self.shape, dtype=self.dtype)
        both = np.isfinite(low) & np.isfinite(high)
        out[both] = self._rng.uniform(low[both], high[both])
        lo_only = np.isfinite(low) & ~np.isfinite(high)
        out[lo_only] = low[lo_only] + self._rng.exponential(size=lo_only.sum())
        hi_only = ~np.isfinite(low) & np.isfinite(high)
        out[hi_only] = high[hi_only] - self._rng.exponential(size=hi_only.sum())
        neither = ~np.isfinite(low) & ~np.isfinite(high)
        out[neither] = self._rng.normal(size=neither.sum())
        return out

    def contains(self, x):
        x = np.asarray(x)
        if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype, "same_kind"):
            return False
        return bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def _box(low, high):
    low = np.asarray(low, dtype=np.float64)
    high = np.asarray(high, dtype=np.float64)
    if _GymBox is not None:
        return _GymBox(low=low, high=high, dtype=np.float64)
    return Box(low, high, dtype=np.float64)


def _scenario(scenario):
    return scenario if isinstance(scenario, Scenario) else load_scenario(scenario)


def _default_reward(obs, action, info):
    e = info["truth"][0:3] - info["reference"][0:3]
    return -float(e @ e)


_EnvBase = _gym.Env if _gym is not None else object


class _Closing:
    """close() (nothing to release: the simulations go with the object) and `with` support."""

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class QuadrotorEnv(_Closing, _EnvBase):
    """One simulation as a Gymnasium-style environment.

    scenario: a Scenario, a name or a path (its sensors, estimator, observer, disturbances and
    horizon apply). action: "thrust_torques" (U1 [N], tau_x, tau_y, tau_z [N m], through the
    mixer) or "rotor_speeds" (Omega1..4 [rad/s]); either is clipped to the airframe's limits and
    info["clipped"] says when. reward: a callable (obs, action, info) -> float; default minus the
    squared true position error. seed: the first episode's seed (default the scenario's); each
    reset() without a seed takes the previous seed + 1.

    step(): one outer-loop (control) period, `periods` inner ticks with the action held.
    terminated on divergence (env.reason) or an empty battery, truncated at the scenario's
    horizon. obs is a
    float64 vector laid out as observation_names; info carries t, the truth (truth_names), the
    reference (reference_names) and clipped.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario, action="thrust_torques", reward=None, seed=None):
        if action not in _ACTION_NAMES:
            raise ValueError(f"action: unknown value {action!r}; valid values: "
                             f"{', '.join(_ACTION_NAMES)}")
        if reward is not None and not callable(reward):
            raise ValueError("reward: expected a callable (obs, action, info) -> float")
        if seed is not None and (isinstance(seed, bool) or int(seed) != seed or seed < 0):
            raise ValueError(f"seed: {seed!r} must be a non-negative integer")
        self.scenario = _scenario(scenario)
        self.action = action
        self._core = _rotorlab.EnvCore(self.scenario._core, action,
                                       None if seed is None else int(seed))
        self._reward = reward
        self.observation_names = OBSERVATION_NAMES
        self.truth_names = TRUTH_NAMES
        self.reference_names = REFERENCE_NAMES
        self.action_names = _ACTION_NAMES[action]
        low, high = self._core.bounds()
        self.action_space = _box(low, high)
        n = len(OBSERVATION_NAMES)
        self.observation_space = _box(np.full(n, -np.inf), np.full(n, np.inf))
        self.periods = self._core.periods
        self.control_period = self._core.control_period
        # The hot path without a Python frame of its own: the core's step is the env's.
        self.step = self._core.step if reward is None else self._step_with_reward

    def reset(self, seed=None, options=None):
        """Starts an episode: (obs, info). The same seed gives the same episode, bit for bit."""
        if seed is not None and (isinstance(seed, bool) or int(seed) != seed or seed < 0):
            raise ValueError(f"seed: {seed!r} must be a non-negative integer")
        obs, info = self._core.reset(None if seed is None else int(seed))
        info["seed"] = self._core.seed
        return obs, info

    def step(self, action):
        """(obs, reward, terminated, truncated, info) after one control period."""
        return self._core.step(action)

    def _step_with_reward(self, action):
        obs, _, terminated, truncated, info = self._core.step(action)
        return obs, float(self._reward(obs, action, info)), terminated, truncated, info

    @property
    def status(self):
        """"running", "completed" (truncated), "diverged" or "battery_empty" (terminated)."""
        return self._core.status

    @property
    def reason(self):
        """Why a terminated episode diverged (none while it did not)."""
        return self._core.reason

    @property
    def time(self):
        return self._core.time

    @property
    def unwrapped(self):
        return self

    def render(self):
        return None


class VecEnv(_Closing):
    """num_envs independent simulations of one scenario, stepped together.

    step(actions) takes a float64 array of shape (num_envs, 4) (or fill env.actions, the
    preallocated one, and pass it) and returns (obs, rewards, terminated, truncated, info): the
    same preallocated arrays every step, rewritten in place (copy what you keep). The environments
    run in `threads` C++ worker threads (default all cores) with the GIL released; the results do
    not depend on the thread count.

    reset(seed=s) seeds env i with s + i. A finished env (terminated or truncated) resets itself
    inside step(): obs holds the new episode's first observation, info["final_observation"] the
    finished episode's last one where info["_final_observation"] is True; its next seed is
    s + i + k * num_envs for its k-th new episode. The reward is minus the squared true position
    error; info["truth"] holds each env's truth (truth_names) after the step.
    """

    def __init__(self, scenario, num_envs, action="thrust_torques", threads=None):
        if action not in _ACTION_NAMES:
            raise ValueError(f"action: unknown value {action!r}; valid values: "
                             f"{', '.join(_ACTION_NAMES)}")
        self.scenario = _scenario(scenario)
        self.action = action
        self._core = _rotorlab.VecEnvCore(self.scenario._core, int(num_envs), action,
                                          0 if threads is None else int(threads))
        self.num_envs = self._core.num_envs
        self.threads = self._core.threads
        self.observation_names = OBSERVATION_NAMES
        self.truth_names = TRUTH_NAMES
        self.action_names = _ACTION_NAMES[action]
        low, high = self._core.bounds()
        self.single_action_space = _box(low, high)
        n = len(OBSERVATION_NAMES)
        self.single_observation_space = _box(np.full(n, -np.inf), np.full(n, np.inf))
        self.action_space = _box(np.tile(low, (self.num_envs, 1)),
                                 np.tile(high, (self.num_envs, 1)))
        self.observation_space = _box(np.full((self.num_envs, n), -np.inf),
                                      np.full((self.num_envs, n), np.inf))
        self.actions = self._core.actions
        self.step = self._core.step

    def reset(self, seed=None, options=None):
        """(obs, info); env i gets seed + i (seed default: the scenario's)."""
        if seed is None:
            seed = self.scenario.seed
        if isinstance(seed, bool) or int(seed) != seed or seed < 0:
            raise ValueError(f"seed: {seed!r} must be a non-negative integer")
        return self._core.reset(int(seed))

    @property
    def seeds(self):
        """Each env's current episode seed."""
        return self._core.seeds

