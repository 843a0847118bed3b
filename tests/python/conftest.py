"""Shared by the Python package's tests (tests/python/CMakeLists.txt runs each file under CTest,
label python, with PYTHONPATH=build/python and ROTORLAB_CLI=build/bin/rotorlab)."""

import csv
import math
import os
import subprocess

import numpy as np
import pytest

import rotorlab

CLI = os.environ.get("ROTORLAB_CLI", "build/bin/rotorlab")


def run_cli(*args, check=True):
    """Runs the rotorlab CLI; returns the CompletedProcess."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"rotorlab {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}")
    return p


def cli_error(*args):
    """The CLI's one line on stderr for bad input (exit 2)."""
    p = run_cli(*args, check=False)
    assert p.returncode == 2, (p.returncode, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    return lines[0]


def read_log_csv(path):
    """log.csv as column -> float64 array (the CLI writes shortest round-trip numbers)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]], dtype=np.float64)
    return {name: data[:, j] for j, name in enumerate(header)}


def same_bits(a, b):
    """Equal to the bit, NaN where NaN."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def same_metric(a, b):
    if a is None or b is None:
        return a is None and b is None
    return a == b or (math.isnan(a) and math.isnan(b))


class PythonPd:
    """A cascaded PD in Python: docs/extending-controller.md's CustomPdLaw, line for line."""

    def __init__(self, kp=2.56, kd=3.2, att_kp=196.0, att_kd=25.2, max_tilt=0.5):
        self.kp, self.kd, self.att_kp, self.att_kd, self.max_tilt = kp, kd, att_kp, att_kd, max_tilt
        self.resets = 0

    def reset(self, scenario):
        self.m = scenario.get("airframe.mass_kg")
        self.g = scenario.get("airframe.gravity_mps2")
        self.J = scenario.get("airframe.inertia_kgm2")
        self.resets += 1

    def compute(self, obs):
        p, v, eta, w = obs["position"], obs["velocity"], obs["euler"], obs["body_rates"]
        pr, vr, ar = obs["position_ref"], obs["velocity_ref"], obs["acceleration_ref"]
        a = [ar[i] + self.kp * (pr[i] - p[i]) + self.kd * (vr[i] - v[i]) for i in range(3)]
        phi, theta, psi = eta
        clamp = lambda x: min(max(x, -self.max_tilt), self.max_tilt)
        theta_d = clamp((a[0] * math.cos(psi) + a[1] * math.sin(psi)) / self.g)
        phi_d = clamp((a[0] * math.sin(psi) - a[1] * math.cos(psi)) / self.g)
        tilt = max(math.cos(phi) * math.cos(theta), 0.5)
        u1 = self.m * max(a[2] + self.g, 0.0) / tilt
        e_psi = obs["yaw_ref"] - psi
        e_psi = math.atan2(math.sin(e_psi), math.cos(e_psi))
        e = (phi_d - phi, theta_d - theta, e_psi)
        tau = [self.J[i] * (self.att_kp * e[i] - self.att_kd * w[i]) for i in range(3)]
        return (u1, tau[0], tau[1], tau[2])


@pytest.fixture
def short_s0():
    """S0 cut to 10 s (the tests' runs stay short)."""
    return rotorlab.load_scenario("s0-nominal", {"horizon_s": 10})
