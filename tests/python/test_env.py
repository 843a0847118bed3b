"""QuadrotorEnv: the Gymnasium contract (without Gymnasium installed), determinism, bad actions,
and agreement with simulate()."""

import math

import numpy as np
import pytest

import rotorlab
import rotorlab.env
from conftest import same_bits


@pytest.fixture
def env():
    return rotorlab.env.QuadrotorEnv(rotorlab.load_scenario("s1-paper", {"horizon_s": 2}))


def hover(env):
    s = env.scenario
    return np.array([s.get("airframe.mass_kg") * s.get("airframe.gravity_mps2"), 0.0, 0.0, 0.0])


def test_contract(env):
    obs, info = env.reset(seed=1)
    assert obs.dtype == np.float64 and obs.shape == (len(env.observation_names),) == (28,)
    assert env.observation_names[:3] == ("x", "y", "z") and env.observation_names[-1] == "dhat_psi"
    assert env.observation_space.shape == obs.shape and env.observation_space.contains(obs)
    a = env.action_space
    assert a.shape == (4,) and a.dtype == np.float64 and (a.low < a.high).all()
    assert a.low[0] >= 0 and a.high[0] > hover(env)[0]
    for _ in range(20):
        assert a.contains(a.sample())
    assert not a.contains(a.high + 1) and not a.contains(np.zeros(3))
    try:
        import gymnasium  # noqa: F401
    except ImportError:
        assert isinstance(a, rotorlab.env.Box)
    assert set(info) >= {"t", "truth", "reference", "clipped", "seed"}
    assert info["t"] == 0.0 and info["seed"] == 1
    obs2, reward, terminated, truncated, info = env.step(hover(env))
    assert obs2.shape == obs.shape and isinstance(reward, float)
    assert terminated is False and truncated is False and info["clipped"] is False
    assert info["t"] == pytest.approx(0.01)  # one outer (control) period, 5 inner ticks
    e = info["truth"][:3] - info["reference"][:3]
    assert reward == -float(e @ e)
    assert env.periods == 5 and env.control_period == 0.01
    # Observation layout: the reference block is the reference.
    i = env.observation_names.index("x_ref")
    assert same_bits(obs2[i:i + 3], info["reference"][:3])
    env.close()


def test_same_seed_same_trajectory(env):
    def episode(seed):
        obs, _ = env.reset(seed=seed)
        rows = [obs]
        for k in range(100):
            obs, *_ = env.step(hover(env) + [0.0, 1e-4 * math.sin(k), 0.0, 0.0])
            rows.append(obs)
        return np.array(rows)

    a, b, c = episode(4), episode(4), episode(5)
    assert same_bits(a, b)
    assert not same_bits(a, c)
    env.reset()  # no seed: the previous one + 1
    assert env.reset()[1]["seed"] == 7


def test_truncated_at_the_horizon_and_clipping(env):
    env.reset(seed=1)
    big = hover(env) * 100
    for k in range(200):
        obs, r, terminated, truncated, info = env.step(big if k == 0 else hover(env))
        if k == 0:
            assert info["clipped"] is True
        if truncated or terminated:
            break
    assert truncated and not terminated and k == 199 and env.status == "completed"
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(hover(env))


def test_terminated_on_divergence(env):
    env.reset(seed=1)
    for _ in range(200):
        obs, r, terminated, truncated, info = env.step(hover(env) + [0, 0.05, 0, 0])
        if terminated:
            break
    assert terminated and not truncated
    assert env.status == "diverged" and env.reason == "tilt_exceeded"


@pytest.mark.parametrize("action, message", [
    (np.zeros(3), r"action: shape \(3,\) is wrong; expected \(4,\)"),
    (np.zeros((1, 4)), r"action: shape \(1, 4\) is wrong"),
    (np.array([1, 0, 0, 0], dtype=complex), r"action: dtype complex128 is not a real number type"),
    (np.array(["a", "b", "c", "d"]), r"action: dtype <U1 is not a real number type"),
    (np.array([14.0, np.nan, 0, 0]), r"action\[1\]: nan is not finite"),
    ([14.0, math.inf, 0, 0], r"action\[1\]: inf is not finite"),
    ([14.0, "x", 0, 0], r"action\[1\]: str is not a real number"),
    ((1, 2), r"action: 2 values; expected 4"),
    ("abcd", r"action: a str is not an array of 4 numbers"),
])
def test_bad_actions_raise_and_integrate_nothing(env, action, message):
    env.reset(seed=1)
    t0 = env.time
    with pytest.raises(ValueError, match=message):
        env.step(action)
    assert env.time == t0


def test_other_dtypes_and_sequences_are_accepted(env):
    env.reset(seed=2)
    a = env.step(hover(env))[0]
    env.reset(seed=2)
    b = env.step(list(hover(env)))[0]
    env.reset(seed=2)
    c = env.step(np.array([hover(env)[0], 0, 0, 0], dtype=object).astype(np.float64))[0]
    env.reset(seed=2)
    u = env.step(np.array([2, 0, 0, 0]))[0]  # integers are numbers too
    env.reset(seed=2)
    v = env.step([2.0, 0.0, 0.0, 0.0])[0]
    assert same_bits(a, b) and same_bits(a, c) and same_bits(u, v)


def test_rotor_speed_action():
    env = rotorlab.env.QuadrotorEnv("s0-nominal", action="rotor_speeds", seed=3)
    obs, info = env.reset()
    omega = info["truth"][12:16]
    assert env.action_names == ("Omega1", "Omega2", "Omega3", "Omega4")
    assert (env.action_space.low <= omega).all() and (omega <= env.action_space.high).all()
    for _ in range(50):
        obs, r, term, trunc, info = env.step(omega)
    assert not term and abs(info["truth"][2]) < 0.1  # the hover speeds hold it roughly in place


def test_custom_reward_and_bad_arguments():
    seen = []

    def reward(obs, action, info):
        seen.append(info["t"])
        return 1.5

    env = rotorlab.env.QuadrotorEnv("s0-nominal", reward=reward)
    env.reset(seed=1)
    assert env.step(hover(env))[1] == 1.5 and seen == [pytest.approx(0.01)]
    with pytest.raises(ValueError, match="action: unknown value 'torque'"):
        rotorlab.env.QuadrotorEnv("s0-nominal", action="torque")
    with pytest.raises(ValueError, match="reward: expected a callable"):
        rotorlab.env.QuadrotorEnv("s0-nominal", reward=3)
    with pytest.raises(rotorlab.ConfigError):
        rotorlab.env.QuadrotorEnv("no-such")
    with pytest.raises(RuntimeError, match="before reset"):
        rotorlab.env.QuadrotorEnv("s0-nominal").step(hover(env))


def test_env_flies_like_simulate_with_the_same_commands():
    # A held command through the env equals a Python controller returning it on every inner tick.
    s = rotorlab.load_scenario("s1-paper", {"horizon_s": 1})
    env = rotorlab.env.QuadrotorEnv(s)
    u = hover(env) + [0.0, 2e-4, -1e-4, 0.0]

    class Hold:
        def compute(self, obs):
            return tuple(u)

    r = rotorlab.simulate(s, controller=Hold())
    env.reset()
    for k in range(1, 100):
        obs, _, _, _, info = env.step(u)
        row = 10 * k
        assert info["truth"][:3].tolist() == [r.log["x"][row], r.log["y"][row], r.log["z"][row]]
        assert info["truth"][6] == r.log["phi"][row]
        i = env.observation_names.index("x")
        assert obs[i] == r.log["x_hat"][row]
