"""The module itself: import, version, names, scenarios, overrides, bad input, plugins."""

import os
import subprocess
import sys

import pytest

import rotorlab
from conftest import CLI, cli_error, run_cli


def test_version_is_the_clis():
    out = run_cli("--version").stdout.split()
    assert out[0] == "rotorlab"
    assert rotorlab.__version__ == out[1]


def test_imports_from_the_repository_root_without_library_path():
    env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    build = os.environ.get("ROTORLAB_BUILD_DIR", "build")
    env["PYTHONPATH"] = os.path.join(build, "python")
    p = subprocess.run([sys.executable, "-c", "import rotorlab, rotorlab.env; print(rotorlab.__version__)"],
                       env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == rotorlab.__version__


def test_names():
    assert "s1-paper" in rotorlab.scenario_names()
    assert "reproduce" in rotorlab.experiment_names()
    names = rotorlab.controller_names()
    assert {"dlsdf", "smc", "fsmc", "pd", "python"} <= set(names)


def test_scenario_get_and_yaml_match_the_cli(tmp_path):
    s = rotorlab.load_scenario("s1-paper")
    assert s.name == "s1-paper"
    assert s.controller == "dlsdf"
    assert isinstance(s.get("airframe.mass_kg"), float)
    inertia = s.get("airframe.inertia_kgm2")
    assert isinstance(inertia, list) and len(inertia) == 3
    assert s.get("rates.physics_hz") == 1000
    assert s.get("controller.name") == "dlsdf"
    assert s.get("disturbances.0.type") == s.get("disturbances[0].type")
    assert isinstance(s.get("disturbances"), list)
    run_cli("simulate", "s1-paper", "--set", "horizon_s=1", "--out", tmp_path / "cli")
    cli_yaml = (tmp_path / "cli" / "scenario.yaml").read_text()
    assert rotorlab.load_scenario("s1-paper", {"horizon_s": 1}).to_yaml() == cli_yaml
    # A mutated copy never changes the scenario.
    d = s.to_dict()
    d["airframe"]["mass_kg"] = -5
    assert s.get("airframe.mass_kg") > 0


def test_get_unknown_key_names_the_valid_ones():
    s = rotorlab.load_scenario("s0-nominal")
    with pytest.raises(KeyError, match="valid keys: .*mass_kg"):
        s.get("airframe.mass")
    with pytest.raises(KeyError, match="out of range|empty"):
        s.get("disturbances.3")


def test_overrides_are_checked_like_set(tmp_path):
    s = rotorlab.load_scenario("s1-paper", {"airframe.mass_kg": 2.5, "trajectory.radius_m": 3,
                                            "initial.position_m": [0.5, 0, 1]})
    assert s.get("airframe.mass_kg") == 2.5
    assert s.get("trajectory.radius_m") == 3.0
    assert s.get("initial.position_m") == [0.5, 0.0, 1.0]
    for key, value, text in [("airframe.mass_kg", -1, "-1"),
                             ("airframe.mass", 1, "1"),
                             ("estimation.observer.kind", "esso", "esso"),
                             ("initial.position_m", [1, 2], "[1, 2]")]:
        with pytest.raises(rotorlab.ConfigError) as e:
            rotorlab.load_scenario("s1-paper", {key: value})
        assert str(e.value) == cli_error("simulate", "s1-paper", "--set", f"{key}={text}",
                                         "--out", tmp_path / "never")
        assert not (tmp_path / "never").exists()
    assert issubclass(rotorlab.ConfigError, ValueError)


def test_bad_files_and_names(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nairframe: {mass_kg: -3}\n")
    with pytest.raises(rotorlab.ConfigError) as e:
        rotorlab.load_scenario(str(bad))
    assert str(e.value) == cli_error("validate", bad)
    with pytest.raises(rotorlab.ConfigError, match="cannot read"):
        rotorlab.load_scenario("no-such-scenario")
    with pytest.raises(rotorlab.ConfigError) as e:
        rotorlab.simulate("s0-nominal", controller="nope")
    # The same line, with the one kind the Python process has beyond the CLI's.
    assert str(e.value).replace(", python)", ")") == cli_error(
        "simulate", "s0-nominal", "--controller", "nope", "--out", tmp_path / "never")
    with pytest.raises(rotorlab.ConfigError, match="overrides: expected a dict"):
        rotorlab.load_scenario("s0-nominal", ["horizon_s=1"])


def test_plugins_register_into_the_same_registry():
    build = os.environ.get("ROTORLAB_BUILD_DIR", "build")
    plugin = os.path.join(build, "tests", "plugins", "librotorlab_test_plugin.so")
    if not os.path.exists(plugin):
        # Under CTest (which sets ROTORLAB_BUILD_DIR) the plugin is part of the same build.
        assert "ROTORLAB_BUILD_DIR" not in os.environ, f"{plugin} is missing"
        pytest.skip("the test plugin is built with the tests")
    # In a fresh interpreter: a plugin stays loaded for the life of the process.
    code = f"""
import rotorlab
kinds = rotorlab.load_plugin({plugin!r})
assert "controller test_scaled_pd" in kinds, kinds
assert "test_scaled_pd" in rotorlab.controller_names()
r = rotorlab.simulate("s0-nominal", controller="test_scaled_pd", seed=1)
assert r.status == "completed" and r.summary["controller"] == "test_scaled_pd"
try:
    rotorlab.load_plugin("/nonexistent.so")
except rotorlab.ConfigError as e:
    assert "/nonexistent.so" in str(e)
else:
    raise AssertionError("no error")
"""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
