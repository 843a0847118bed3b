"""simulate(): the same numbers as the CLI's log.csv and summary.json."""

import json

import numpy as np
import pytest

import rotorlab
from conftest import read_log_csv, run_cli, same_bits, same_metric

# Timing and the caller's name for the scenario differ between two executions by nature.
MEASURED = {"wall_time_s", "real_time_factor", "controller_compute_time", "scenario_file"}


def compare_with_cli(tmp_path, result, *cli_args):
    out = tmp_path / "cli"
    run_cli("simulate", *cli_args, "--out", out)
    cli_log = read_log_csv(out / "log.csv")
    assert list(result.log) == list(cli_log)
    for name, column in cli_log.items():
        assert same_bits(result.log[name], column), name
    summary = json.loads((out / "summary.json").read_text())
    assert set(result.summary) == set(summary)
    for key, value in summary.items():
        if key not in MEASURED:
            assert result.summary[key] == value or key == "metrics", key
    assert set(result.metrics) == set(summary["metrics"])
    for name, value in summary["metrics"].items():
        assert same_metric(result.metrics[name], value), name
    assert result.summary["controller_compute_time"]["calls"] == summary["controller_compute_time"]["calls"]
    return out


def test_s1_matches_the_cli(tmp_path):
    r = rotorlab.simulate(rotorlab.load_scenario("s1-paper", {"horizon_s": 30}), seed=2)
    assert r.status == "completed" and not r.diverged
    assert r.metrics["rmse_pos_m"] is not None
    compare_with_cli(tmp_path, r, "s1-paper", "--set", "horizon_s=30", "--seed", "2")


def test_controller_switch_matches_the_cli(tmp_path):
    r = rotorlab.simulate("s1-paper", controller="smc", seed=3)
    assert r.summary["controller"] == "smc"
    compare_with_cli(tmp_path, r, "s1-paper", "--controller", "smc", "--seed", "3")


def test_out_writes_the_clis_files(tmp_path):
    s = rotorlab.load_scenario("s2-wind", {"horizon_s": 5})
    r = rotorlab.simulate(s, controller="fsmc", out=tmp_path / "py")
    cli = compare_with_cli(tmp_path, r, "s2-wind", "--set", "horizon_s=5", "--controller", "fsmc")
    assert (tmp_path / "py" / "log.csv").read_bytes() == (cli / "log.csv").read_bytes()
    assert (tmp_path / "py" / "scenario.yaml").read_bytes() == (cli / "scenario.yaml").read_bytes()
    written = json.loads((tmp_path / "py" / "summary.json").read_text())
    assert written["metrics"] == json.loads((cli / "summary.json").read_text())["metrics"]


def test_same_seed_same_bits_and_read_only_views(short_s0):
    a = rotorlab.simulate(short_s0, seed=5)
    b = rotorlab.simulate(short_s0, seed=5)
    c = rotorlab.simulate(short_s0, seed=6)
    for k in a.log:
        assert same_bits(a.log[k], b.log[k]), k
    assert not same_bits(a.log["x_hat"], c.log["x_hat"])  # the sensor noise follows the seed
    x = a.log["x"]
    assert x.dtype == np.float64 and x.ndim == 1 and len(x) == 10001
    with pytest.raises(ValueError):
        x[0] = 1.0
    del a  # the arrays keep the log alive
    assert np.isfinite(x).all()


def test_bad_seed():
    with pytest.raises(rotorlab.ConfigError, match="--seed: seed: -1 must be a non-negative integer"):
        rotorlab.simulate("s0-nominal", seed=-1)
    with pytest.raises(rotorlab.ConfigError):
        rotorlab.simulate("s0-nominal", seed=1.5)


def test_to_pandas(short_s0):
    pandas = pytest.importorskip("pandas")
    r = rotorlab.simulate(short_s0)
    df = r.log.to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == list(r.log)
