"""VecEnv: equal to N single environments, independent of the thread count, autoreset,
preallocated arrays, bad actions."""

import tracemalloc

import numpy as np
import pytest

import rotorlab
import rotorlab.env
from conftest import same_bits

N = 5


@pytest.fixture
def scenario():
    return rotorlab.load_scenario("s1-paper", {"horizon_s": 0.3})


def actions_at(k, hover):
    a = np.tile([hover, 0.0, 0.0, 0.0], (N, 1))
    a[:, 1] = 1e-4 * np.sin(k + np.arange(N))
    return a


def test_equals_n_single_envs_across_autoreset(scenario):
    vec = rotorlab.env.VecEnv(scenario, N, threads=2)
    singles = [rotorlab.env.QuadrotorEnv(scenario) for _ in range(N)]
    hover = scenario.get("airframe.mass_kg") * scenario.get("airframe.gravity_mps2")
    obs, _ = vec.reset(seed=10)
    for i, e in enumerate(singles):
        o, info = e.reset(seed=10 + i)
        assert same_bits(obs[i], o) and info["seed"] == 10 + i
    episodes = [0] * N
    for k in range(75):  # 30 steps per episode: two autoresets
        a = actions_at(k, hover)
        obs, rew, term, trunc, info = vec.step(a)
        for i, e in enumerate(singles):
            o, r, te, tr, inf = e.step(a[i])
            assert rew[i] == r and term[i] == te and trunc[i] == tr
            assert same_bits(info["truth"][i], inf["truth"])
            if te or tr:
                assert info["_final_observation"][i]
                assert same_bits(info["final_observation"][i], o)
                episodes[i] += 1
                o, _ = e.reset(seed=10 + i + episodes[i] * N)
            else:
                assert not info["_final_observation"][i]
            assert same_bits(obs[i], o), (k, i)
    assert episodes == [2] * N
    assert list(vec.seeds) == [10 + i + 2 * N for i in range(N)]


def run(scenario, threads, steps=40):
    vec = rotorlab.env.VecEnv(scenario, N, threads=threads)
    hover = scenario.get("airframe.mass_kg") * scenario.get("airframe.gravity_mps2")
    vec.reset(seed=3)
    out = []
    for k in range(steps):
        obs, rew, *_ = vec.step(actions_at(k, hover))
        out.append(np.concatenate([obs.ravel(), rew]))
    return np.array(out)


def test_independent_of_threads(scenario):
    one = run(scenario, 1)
    assert rotorlab.env.VecEnv(scenario, N, threads=3).threads == 3
    assert same_bits(one, run(scenario, 2)) and same_bits(one, run(scenario, 3))
    assert rotorlab.env.VecEnv(scenario, 2, threads=8).threads == 2  # never more than envs


def test_preallocated_arrays_and_no_allocation_per_step(scenario):
    vec = rotorlab.env.VecEnv(scenario, N, threads=2)
    obs0, info0 = vec.reset(seed=1)
    hover = scenario.get("airframe.mass_kg") * scenario.get("airframe.gravity_mps2")
    vec.actions[:] = [hover, 0, 0, 0]
    first = vec.step(vec.actions)
    assert first[0] is obs0 and first[4] is info0
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    for _ in range(200):
        result = vec.step(vec.actions)
    after = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    assert result is first
    assert after - before == 0
    assert obs0.shape == (N, 28) and obs0.dtype == np.float64
    assert result[1].shape == (N,) and result[2].dtype == np.bool_


def test_bad_actions(scenario):
    vec = rotorlab.env.VecEnv(scenario, N)
    obs, _ = vec.reset(seed=1)
    before = obs.copy()
    for bad, message in [(np.zeros((N, 3)), r"actions: shape \(5, 3\) is wrong; expected \(5, 4\)"),
                         (np.zeros((N, 4), dtype=np.float32), r"actions: dtype float32; expected float64"),
                         ([[0] * 4] * N, r"actions: a list is not a float64 array")]:
        with pytest.raises(ValueError, match=message):
            vec.step(bad)
    a = np.full((N, 4), 14.0)
    a[3, 2] = np.inf
    with pytest.raises(ValueError, match=r"actions\[3, 2\]: inf is not finite; nothing was integrated"):
        vec.step(a)
    assert same_bits(obs, before)
    with pytest.raises(ValueError, match="num_envs: 0 must be at least 1"):
        rotorlab.env.VecEnv(scenario, 0)
    with pytest.raises(ValueError, match="threads: -1"):
        rotorlab.env.VecEnv(scenario, 2, threads=-1)
    fresh = rotorlab.env.VecEnv(scenario, 2)
    with pytest.raises(RuntimeError, match="before reset"):
        fresh.step(np.zeros((2, 4)))
