"""Python controllers in the loop: the observation, timing, reset, and every way of failing."""

import math

import numpy as np
import pytest

import rotorlab
from conftest import PythonPd, same_bits


class Recorder:
    """Returns hover thrust and records what it saw."""

    def __init__(self):
        self.seen = []

    def reset(self, scenario):
        self.u1 = scenario.get("airframe.mass_kg") * scenario.get("airframe.gravity_mps2")

    def compute(self, obs):
        self.seen.append(obs)
        return [self.u1, 0.0, 0.0, 0.0]


def test_python_pd_flies_s0():
    pd = PythonPd()
    r = rotorlab.simulate(rotorlab.load_scenario("s0-nominal", {"horizon_s": 30}), controller=pd)
    assert r.status == "completed"
    assert pd.resets == 1
    assert r.summary["controller"] == "python"
    # e(0) = (2, 0, 1) m: converged onto the helix after the transient.
    e = np.sqrt((r.log["x"] - r.log["x_ref"]) ** 2 + (r.log["y"] - r.log["y_ref"]) ** 2 +
                (r.log["z"] - r.log["z_ref"]) ** 2)
    assert e[0] > 2.0
    assert e[-5000:].max() < 0.15
    assert r.metrics["rmse_pos_m"] < 1.0
    t = r.summary["controller_compute_time"]
    assert t["calls"] > 14000 and t["mean_us"] > 0  # timed like any controller (M9)
    # The resolved scenario records the Python class.
    assert 'class: "conftest.PythonPd"' in r.scenario_yaml


def test_observation_contents(short_s0):
    rec = Recorder()
    r = rotorlab.simulate(short_s0, controller=rec)
    assert len(rec.seen) == 5000  # 500 Hz for 10 s
    obs = rec.seen[1234]
    assert set(obs) == {"t", "outer_tick", "position", "velocity", "euler", "body_rates",
                        "position_ref", "velocity_ref", "acceleration_ref", "yaw_ref",
                        "disturbance_estimate", "truth"}
    assert set(obs["truth"]) == {"position", "velocity", "euler", "body_rates"}
    for k in ("position", "velocity", "euler", "body_rates", "position_ref", "velocity_ref",
              "acceleration_ref"):
        assert obs[k].dtype == np.float64 and obs[k].shape == (3,), k
    assert obs["disturbance_estimate"].shape == (6,)
    assert isinstance(obs["t"], float) and isinstance(obs["yaw_ref"], float)
    # Inner ticks at 500 Hz, the outer loop due every fifth.
    assert obs["t"] == pytest.approx(1234 * 0.002)
    assert [o["outer_tick"] for o in rec.seen[:10]] == [True] + [False] * 4 + [True] + [False] * 4
    # Fresh arrays every call: what a controller keeps stays as it was.
    assert not same_bits(rec.seen[10]["truth"]["position"], rec.seen[4000]["truth"]["position"])
    # The truth is the logged state at the same instant; the state seen is the estimator's.
    row = round(obs["t"] * 1000)
    assert obs["truth"]["position"].tolist() == [r.log["x"][row], r.log["y"][row], r.log["z"][row]]
    assert obs["truth"]["euler"][0] == r.log["phi"][row]
    assert obs["position"].tolist() == [r.log["x_hat"][row], r.log["y_hat"][row], r.log["z_hat"][row]]
    assert obs["position_ref"].tolist() == [r.log["x_ref"][row], r.log["y_ref"][row], r.log["z_ref"][row]]


def test_truth_state_source_sees_the_truth():
    s = rotorlab.load_scenario("s0-nominal", {"horizon_s": 1, "estimation.state_source": "truth"})
    rec = Recorder()
    rotorlab.simulate(s, controller=rec)
    for o in rec.seen[::50]:
        assert same_bits(o["position"], o["truth"]["position"])
        assert same_bits(o["body_rates"], o["truth"]["body_rates"])


class Failing:
    def __init__(self, after=100, mode="raise"):
        self.after, self.mode, self.calls = after, mode, 0

    def compute(self, obs):
        self.calls += 1
        if self.calls <= self.after:
            return (14.0, 0.0, 0.0, 0.0)
        if self.mode == "raise":
            return 1 / 0
        if self.mode == "short":
            return (1.0, 2.0, 3.0)
        if self.mode == "matrix":
            return np.zeros((2, 2))
        if self.mode == "none":
            return None
        if self.mode == "nan":
            return np.array([14.0, math.nan, 0.0, 0.0])
        if self.mode == "text":
            return "four"
        raise AssertionError(self.mode)


@pytest.mark.parametrize("mode, message", [
    ("raise", r"controller 'Failing': ZeroDivisionError: division by zero"),
    ("short", r"controller 'Failing': compute\(\) returned 3 values; expected 4"),
    ("matrix", r"controller 'Failing': compute\(\) returned an array of shape \(2, 2\); expected shape \(4,\)"),
    ("none", r"controller 'Failing': compute\(\) returned None; expected a sequence of 4"),
    ("nan", r"controller 'Failing': compute\(\) returned a non-finite command \(14, nan, 0, 0\)"),
    ("text", r"controller 'Failing': compute\(\) returned .*expected"),
])
def test_failures_end_the_run_and_write_nothing(tmp_path, short_s0, mode, message):
    out = tmp_path / "out"
    with pytest.raises(rotorlab.ControllerError, match=message) as e:
        rotorlab.simulate(short_s0, controller=Failing(mode=mode), out=out)
    assert "nothing written" in str(e.value)
    assert not out.exists()
    if mode == "raise":
        assert isinstance(e.value.__cause__, ZeroDivisionError)


def test_reset_failure_and_missing_compute(short_s0):
    class BadReset:
        def reset(self, scenario):
            raise KeyError("no such gain")

        def compute(self, obs):
            return (0, 0, 0, 0)

    with pytest.raises(rotorlab.ControllerError, match="controller 'BadReset': KeyError"):
        rotorlab.simulate(short_s0, controller=BadReset())
    with pytest.raises(rotorlab.ConfigError, match="has no compute"):
        rotorlab.simulate(short_s0, controller=object())


def test_divergence_is_a_result_not_an_error(short_s0):
    class Tumble:
        def compute(self, obs):
            return (14.0, 0.05, 0.0, 0.0)

    r = rotorlab.simulate(short_s0, controller=Tumble())
    assert r.status == "diverged"
    assert r.summary["divergence_reason"] == "tilt_exceeded"


def test_numpy_and_list_outputs_are_the_same(short_s0):
    class AsArray(PythonPd):
        def compute(self, obs):
            return np.array(super().compute(obs))

    a = rotorlab.simulate(short_s0, controller=PythonPd())
    b = rotorlab.simulate(short_s0, controller=AsArray())
    for k in a.log:
        assert same_bits(a.log[k], b.log[k]), k


def test_what_a_controller_keeps_never_changes(short_s0):
    """The module reuses only the dicts and arrays a controller kept no reference to."""

    class Keeper:
        def __init__(self):
            self.kept, self.copies, self.views, self.truths = [], [], [], []

        def compute(self, obs):
            n = len(self.copies)
            if n % 7 == 0:
                self.kept.append(obs["position"])        # an array
                self.copies.append(obs["position"].copy())
            else:
                self.copies.append(None)
            if n % 11 == 0:
                self.views.append((obs["velocity"][1:], obs["velocity"][1:].copy()))  # a view
            if n % 13 == 0:
                self.truths.append((obs["truth"], {k: v.copy() for k, v in obs["truth"].items()}))
            if n % 17 == 0 and n % 13 != 0:
                obs["position"] = None                    # its own dict: changed at will
                del obs["truth"]["euler"]
            return (14.0, 0.0, 0.0, 0.0)

    k = Keeper()
    rotorlab.simulate(short_s0, controller=k)
    assert [same_bits(a, c) for a, c in zip(k.kept, [c for c in k.copies if c is not None])] == \
        [True] * len(k.kept)
    assert all(same_bits(v, c) for v, c in k.views)
    for truth, copy in k.truths:
        assert set(truth) == set(copy) and all(same_bits(truth[x], copy[x]) for x in copy)
    assert not same_bits(k.kept[1], k.kept[-1])


def test_every_call_sees_a_whole_observation(short_s0):
    class Vandal:
        def __init__(self):
            self.ok = 0

        def compute(self, obs):
            assert len(obs) == 12 and len(obs["truth"]) == 4
            assert all(isinstance(obs[k], np.ndarray) for k in ("position", "euler"))
            obs.clear()
            self.ok += 1
            return (14.0, 0.0, 0.0, 0.0)

    v = Vandal()
    rotorlab.simulate(short_s0, controller=v)
    assert v.ok == 5000
