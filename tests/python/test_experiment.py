"""run_experiment(): the CLI's files, Python controllers beside registered ones, failures."""

import json
import re

import numpy as np
import pytest

import rotorlab
from conftest import PythonPd, cli_error, run_cli, same_bits

EXPERIMENT = """name: py-exp
seeds: [1, 2]
set: [horizon_s=4]
scenarios: [s1-paper, s0-nominal]
controllers: [dlsdf]
"""


@pytest.fixture
def exp_file(tmp_path):
    p = tmp_path / "exp.yaml"
    p.write_text(EXPERIMENT)
    return p


def metrics_equal(a, b):
    assert list(a) == list(b)
    for k in a:
        if a[k].dtype.kind == "f":
            assert same_bits(a[k], b[k]), k
        else:
            assert (a[k] == b[k]).all(), k


def test_registered_extra_label_writes_what_rotorlab_run_writes(tmp_path, exp_file):
    both = tmp_path / "both.yaml"
    both.write_text(EXPERIMENT.replace("controllers: [dlsdf]", "controllers: [dlsdf, smc]"))
    run_cli("run", both, "--out", tmp_path / "cli", "--jobs", "2", "--quiet")
    r = rotorlab.run_experiment(exp_file, controllers={"smc": "smc"}, out=tmp_path / "py", jobs=2)
    assert (tmp_path / "py/metrics.csv").read_bytes() == (tmp_path / "cli/metrics.csv").read_bytes()
    # summary.md's and summary.json's measured controller cost and wall time are never equal
    # between two executions; everything else is the same.
    def unmeasured(text):
        lines = [line for line in text.splitlines() if "µs" not in line]
        return re.sub(r"\| [0-9.]+ [\[(]p99 [0-9.]+[\])] \|", "| T |", "\n".join(lines))

    md = [unmeasured((tmp_path / d / "summary.md").read_text()) for d in ("py", "cli")]
    assert md[0] == md[1] and "| T |" in md[0]
    summaries = [json.loads((tmp_path / d / "summary.json").read_text()) for d in ("py", "cli")]
    methods = []
    for s in summaries:
        methods.append([g.pop("timing")["method"] for g in s["groups"]])
    assert methods[0] == methods[1] == ["replay"] * 4  # the CLI's timing pass, in both
    assert summaries[0] == summaries[1]
    for run in ("s1-paper/smc/seed-2", "s0-nominal/dlsdf/seed-1"):
        for f in ("scenario.yaml",):
            assert (tmp_path / "py/runs" / run / f).read_bytes() == (tmp_path / "cli/runs" / run / f).read_bytes()
        a = json.loads((tmp_path / "py/runs" / run / "result.json").read_text())
        b = json.loads((tmp_path / "cli/runs" / run / "result.json").read_text())
        assert a["metrics"] == b["metrics"]
    assert (tmp_path / "py/runs/s1-paper/smc/seed-1/trace.csv").read_bytes() == \
        (tmp_path / "cli/runs/s1-paper/smc/seed-1/trace.csv").read_bytes()
    m_py = json.loads((tmp_path / "py/manifest.json").read_text())
    m_cli = json.loads((tmp_path / "cli/manifest.json").read_text())
    assert m_py["config_hash"] == m_cli["config_hash"] and m_py["status"] == "complete"
    assert r.summary == json.loads((tmp_path / "py/summary.json").read_text())
    # metrics as arrays, one entry per run in run order
    assert list(r.metrics["controller"]) == ["dlsdf", "dlsdf", "smc", "smc"] * 2
    assert r.metrics["seed"].dtype == np.float64 and r.metrics["scenario"].dtype.kind == "U"


def test_python_controller_in_an_experiment_does_not_depend_on_jobs(tmp_path, exp_file):
    pd = PythonPd()
    one = rotorlab.run_experiment(exp_file, controllers={"mine": pd}, jobs=1)
    two = rotorlab.run_experiment(exp_file, controllers={"mine": pd}, jobs=2,
                                  out=tmp_path / "out")
    metrics_equal(one.metrics, two.metrics)
    assert pd.resets == 0  # every run flew its own copy
    labels = list(one.metrics["controller"])
    assert labels.count("mine") == 4 and labels.count("dlsdf") == 4
    methods = {(g["scenario"], g["controller"]): g["timing"]["method"] for g in one.summary["groups"]}
    # The timing pass replays registered controllers; a Python one keeps its in-loop timing.
    assert methods[("s1-paper", "mine")] == "in-loop" and methods[("s1-paper", "dlsdf")] == "replay"
    yaml = (tmp_path / "out/runs/s0-nominal/mine/seed-1/scenario.yaml").read_text()
    assert "name: python" in yaml and 'class: "conftest.PythonPd"' in yaml
    # The runs' records treat it like a built-in: its timing is measured.
    rec = json.loads((tmp_path / "out/runs/s1-paper/mine/seed-2/result.json").read_text())
    assert rec["controller"] == "mine" and rec["controller_compute_time"]["calls"] > 0
    # The Table 6 column says which timing each group has.
    md = (tmp_path / "out/summary.md").read_text()
    assert "(in-loop mean; p99" in md and "[p99" in md


class FailsOnSeed2(PythonPd):
    def reset(self, scenario):
        super().reset(scenario)
        self.seed = scenario.seed

    def compute(self, obs):
        if self.seed == 2 and obs["t"] > 1.0:
            raise RuntimeError("gain table exhausted")
        return super().compute(obs)


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_failing_run_keeps_the_others(tmp_path, exp_file, jobs):
    out = tmp_path / "out"
    with pytest.raises(rotorlab.ControllerError) as e:
        rotorlab.run_experiment(exp_file, controllers={"mine": FailsOnSeed2()}, jobs=jobs, out=out)
    msg = str(e.value)
    assert "2 run(s) failed" in msg and "controller 'mine': RuntimeError: gain table exhausted" in msg
    assert e.value.failures == [("s1-paper", "mine", 2, "controller 'mine': RuntimeError: gain table exhausted"),
                                ("s0-nominal", "mine", 2, "controller 'mine': RuntimeError: gain table exhausted")]
    kept = e.value.result.metrics
    assert len(kept["seed"]) == 6
    assert sorted(p.parent.name + "/" + p.parent.parent.name for p in (out / "runs").rglob("result.json")) == \
        sorted(["seed-1/dlsdf", "seed-2/dlsdf", "seed-1/mine"] * 2)
    assert not (out / "runs/s1-paper/mine/seed-2").exists()
    assert not (out / "metrics.csv").exists()
    assert json.loads((out / "manifest.json").read_text())["status"] == "failed"


def test_bad_input(tmp_path, exp_file):
    for kwargs, flags in [({"seeds": 0}, ["--seeds", "0"]), ({"jobs": -1}, ["--jobs", "-1"]),
                          ({"overrides": {"airframe.mass_kg": -1}}, ["--set", "airframe.mass_kg=-1"])]:
        with pytest.raises(rotorlab.ConfigError) as e:
            rotorlab.run_experiment(exp_file, **kwargs)
        assert str(e.value) == cli_error("run", exp_file, "--out", tmp_path / "never", *flags)
    with pytest.raises(rotorlab.ConfigError, match="controllers: controllers.dlsdf: 'dlsdf' is already"):
        rotorlab.run_experiment(exp_file, controllers={"dlsdf": PythonPd()})
    with pytest.raises(rotorlab.ConfigError, match="controllers.x: unknown controller 'nope'"):
        rotorlab.run_experiment(exp_file, controllers={"x": "nope"})
    with pytest.raises(rotorlab.ConfigError, match="label 'a b' must be letters"):
        rotorlab.run_experiment(exp_file, controllers={"a b": "pd"})
    with pytest.raises(rotorlab.ConfigError, match="seeds\\[1\\]: 0 must be"):
        rotorlab.run_experiment(exp_file, seeds=[1, 0])
    with pytest.raises(rotorlab.ConfigError, match="seed 3 is listed twice"):
        rotorlab.run_experiment(exp_file, seeds=[3, 3])
    with pytest.raises(rotorlab.ConfigError, match="cannot read"):
        rotorlab.run_experiment(tmp_path / "missing.yaml")
    assert not (tmp_path / "never").exists()


def test_seeds_and_out_folder_rules(tmp_path, exp_file):
    r = rotorlab.run_experiment(exp_file, seeds=[5, 7], out=tmp_path / "o")
    assert sorted(set(r.metrics["seed"])) == [5.0, 7.0]
    with pytest.raises(rotorlab.ConfigError, match="already holds an experiment"):
        rotorlab.run_experiment(exp_file, out=tmp_path / "o")
    r = rotorlab.run_experiment(exp_file, seeds=1, out=tmp_path / "o", overwrite=True)
    assert sorted(set(r.metrics["seed"])) == [1.0]
    assert not (tmp_path / "o/runs/s1-paper/dlsdf/seed-5").exists()


def test_out_is_a_folder_rotorlab_owns(tmp_path, exp_file, short_s0):
    # A folder of the user's files is refused, even with overwrite=True, and left as it was
    # (docs/experiment-output.md "Folders rotorlab owns"); so is one of another kind.
    mine = tmp_path / "mine"
    (mine / "runs").mkdir(parents=True)
    (mine / "runs" / "flight1.csv").write_text("t,x\n")
    for overwrite in (False, True):
        with pytest.raises(rotorlab.ConfigError, match="not a rotorlab output folder"):
            rotorlab.run_experiment(exp_file, seeds=1, out=mine, overwrite=overwrite)
        with pytest.raises(rotorlab.ConfigError, match="not a rotorlab output folder"):
            rotorlab.simulate(short_s0, out=mine)
    assert (mine / "runs" / "flight1.csv").read_text() == "t,x\n"
    assert not (mine / ".rotorlab").exists()
    rotorlab.simulate(short_s0, out=tmp_path / "run")
    with pytest.raises(rotorlab.ConfigError, match="holds a single run"):
        rotorlab.run_experiment(exp_file, seeds=1, out=tmp_path / "run")
    r = rotorlab.run_experiment(exp_file, seeds=1, out=tmp_path / "o")
    manifest = json.loads((tmp_path / "o/manifest.json").read_text())
    assert manifest["files"]["metrics.csv"]["rows"] == len(r.metrics["seed"])


def test_report_of_a_python_controller(tmp_path, exp_file):
    out = tmp_path / "out"
    rotorlab.run_experiment(exp_file, controllers={"mine": PythonPd()}, out=out, seeds=[1])
    html = rotorlab.report(out, viewer=False)
    text = open(html).read()
    assert "mine" in text and "dlsdf" in text
    assert any(out.glob("figures/*.png"))
    assert "does not read back" not in text


def test_ctrl_c_stops_the_experiment_and_keeps_the_finished_runs(tmp_path, exp_file):
    import os
    import signal
    import subprocess
    import sys
    import time

    script = tmp_path / "slow.py"
    script.write_text(f"""
import os, time, rotorlab
class Slow:
    def compute(self, obs):
        if obs["t"] == 0.0:
            open({str(tmp_path / "started")!r}, "a").close()
        time.sleep(0.0002)
        return (27.0, 0.0, 0.0, 0.0)
try:
    rotorlab.run_experiment({str(exp_file)!r}, controllers={{"slow": Slow()}}, jobs=1,
                            out={str(tmp_path / "out")!r})
except KeyboardInterrupt:
    print("interrupted")
""")
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True,
                         env=os.environ.copy())
    deadline = time.time() + 120
    while not (tmp_path / "started").exists() and time.time() < deadline and p.poll() is None:
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=120)
    assert out.strip() == "interrupted"
    manifest = json.loads((tmp_path / "out/manifest.json").read_text())
    assert manifest["status"] == "interrupted"
    done = list((tmp_path / "out/runs").rglob("result.json"))
    assert manifest["runs_done"] == len(done) < 8
    assert not (tmp_path / "out/metrics.csv").exists()


def test_a_controller_that_cannot_be_copied_fails_its_runs(exp_file):
    class NoCopy(PythonPd):
        def __deepcopy__(self, memo):
            raise TypeError("holds a socket")

    with pytest.raises(rotorlab.ControllerError) as e:
        rotorlab.run_experiment(exp_file, controllers={"nocopy": NoCopy()}, jobs=2)
    assert len(e.value.failures) == 4
    assert all(f[3] == "controller 'nocopy': TypeError: holds a socket" for f in e.value.failures)
    assert len(e.value.result.metrics["seed"]) == 4  # dlsdf's runs


def test_tuned_studies_are_left_to_the_cli():
    with pytest.raises(rotorlab.ConfigError, match="is tuned before it runs"):
        rotorlab.run_experiment("reproduce")
