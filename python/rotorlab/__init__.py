"""rotorlab from Python: scenarios, runs and experiments as NumPy arrays, Python controllers in
the loop, and Gymnasium-style environments (rotorlab.env). The guide is docs/python.md.

    import rotorlab
    result = rotorlab.simulate("s1-paper", controller="dlsdf", seed=1)
    result.log["x"], result.metrics["rmse_pos_m"]
"""

import numbers as _numbers
import sys as _sys


def _import_numpy():
    # The extension was built against a NumPy that the interpreter running it may lack (another
    # CPython of the same version, e.g. one from pyenv): fall back to the one found at build time.
    try:
        import numpy
        return numpy
    except ImportError:
        from . import _build_info
        if _build_info.NUMPY_PATH and _build_info.NUMPY_PATH not in _sys.path:
            _sys.path.append(_build_info.NUMPY_PATH)
        import numpy
        return numpy


_np = _import_numpy()

from . import _rotorlab  # noqa: E402
from ._rotorlab import ConfigError, ControllerError  # noqa: E402

__version__ = _rotorlab.__version__

__all__ = [
    "__version__", "ConfigError", "ControllerError", "Scenario", "Result", "Log",
    "ExperimentResult", "load_scenario", "simulate", "run_experiment", "load_plugin", "report",
    "scenario_names", "experiment_names", "controller_names",
]


def _yaml_value(value):
    """A Python value as the YAML text of a --set override."""
    if value is None:
        return "null"
    if isinstance(value, bool) or isinstance(value, _np.bool_):
        return "true" if value else "false"
    if isinstance(value, _numbers.Integral):
        return str(int(value))
    if isinstance(value, _numbers.Real):
        v = float(value)
        if v != v:
            return ".nan"
        if v in (float("inf"), float("-inf")):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(value, str):
        return value
    if isinstance(value, _np.ndarray):
        return _yaml_value(value.tolist())
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_yaml_value(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    raise ConfigError(f"overrides: a {type(value).__name__} cannot be a scenario value")


def _override_list(overrides, what="overrides"):
    if overrides is None:
        return []
    if not isinstance(overrides, dict):
        raise ConfigError(f"{what}: expected a dict of dotted keys to values, "
                          f"got a {type(overrides).__name__}")
    out = []
    for key, value in overrides.items():
        if not isinstance(key, str):
            raise ConfigError(f"{what}: key {key!r} is not a string")
        out.append(f"{key}={_yaml_value(value)}")
    return out


class Scenario:
    """A resolved scenario (read-only). load_scenario() makes one."""

    __slots__ = ("_core", "_dict")

    def __init__(self, *args, **kwargs):
        raise TypeError("use rotorlab.load_scenario(name_or_path, overrides)")

    @classmethod
    def _from_core(cls, core):
        self = object.__new__(cls)
        self._core = core
        self._dict = None
        return self

    @property
    def name(self):
        """The scenario's `name`."""
        return self._core.name

    @property
    def source(self):
        """What it was loaded from: a path or a shipped scenario's name."""
        return self._core.source

    @property
    def overrides(self):
        """The overrides applied, as --set texts."""
        return list(self._core.overrides)

    @property
    def seed(self):
        return self._core.seed

    @property
    def controller(self):
        """The controller's name (`controller.name`)."""
        return self._core.controller

    def to_dict(self):
        """Every key with its resolved value, as nested dicts and lists."""
        if self._dict is None:
            self._dict = self._core.to_dict()
        import copy
        return copy.deepcopy(self._dict)

    def to_yaml(self):
        """The resolved scenario as YAML: what `rotorlab simulate` writes as scenario.yaml."""
        return self._core.to_yaml()

    def get(self, key):
        """The resolved value of a dotted key: "airframe.mass_kg", "disturbances.0.start_s" or
        "disturbances[0].start_s", "controller.name". Vectors come back as lists."""
        if self._dict is None:
            self._dict = self._core.to_dict()
        node = self._dict
        path = ""
        for part in key.replace("[", ".").replace("]", "").split("."):
            if isinstance(node, dict) and part in node:
                node = node[part]
            elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
                node = node[int(part)]
            else:
                where = f"{path}: " if path else ""
                if isinstance(node, dict):
                    valid = ", ".join(node)
                    raise KeyError(f"{key}: {where}no key '{part}'; valid keys: {valid}")
                if isinstance(node, list):
                    raise KeyError(f"{key}: {where}index '{part}' out of range (0..{len(node) - 1})"
                                   if node else f"{key}: {where}the list is empty")
                raise KeyError(f"{key}: {where}is a value, not a section")
            path = f"{path}.{part}" if path else part
        import copy
        return copy.deepcopy(node)

    def __repr__(self):
        return (f"<rotorlab.Scenario {self.name!r} from {self.source!r}, "
                f"controller {self.controller!r}, seed {self.seed}>")


def load_scenario(name_or_path, overrides=None):
    """A scenario file or a shipped scenario's name (rotorlab.scenario_names()), with `overrides`
    (dotted key -> value) applied and checked exactly like the CLI's --set."""
    if isinstance(name_or_path, Scenario):
        if overrides:
            return Scenario._from_core(_rotorlab.load_scenario(
                name_or_path.source, name_or_path.overrides + _override_list(overrides)))
        return name_or_path
    return Scenario._from_core(_rotorlab.load_scenario(str(name_or_path),
                                                       _override_list(overrides)))


class Log(dict):
    """log.csv as arrays: column name -> 1-D float64 array (read-only views of the run's log)."""

    @property
    def columns(self):
        return list(self.keys())

    def to_pandas(self):
        """A pandas DataFrame of the log (needs pandas)."""
        import pandas
        return pandas.DataFrame({k: _np.asarray(v) for k, v in self.items()})


class Result:
    """One run: `log` (log.csv's columns), `metrics` (summary.json's), `summary` (all of
    summary.json), `status` ("completed", "diverged" or "battery_empty"), `scenario` (what
    ran)."""

    def __init__(self, log, summary, scenario_yaml, scenario):
        self.log = Log(log)
        self.summary = summary
        self.metrics = dict(summary["metrics"])
        self.status = summary["exit_status"]
        self.scenario = scenario
        self.scenario_yaml = scenario_yaml

    @property
    def diverged(self):
        return self.status == "diverged"

    def __repr__(self):
        return (f"<rotorlab.Result {self.summary['scenario']!r} with "
                f"{self.summary['controller']!r}, seed {self.summary['seed']}: {self.status} at "
                f"t = {self.summary['end_time_s']:.3f} s>")


def _controller_label(obj):
    return type(obj).__name__


def simulate(scenario, controller=None, seed=None, out=None):
    """Runs one scenario, as `rotorlab simulate` does, and returns a Result.

    scenario: a Scenario, a shipped scenario's name or a path. controller: None (the scenario's
    own), a registered name (rotorlab.controller_names(), which starts from that controller's
    defaults like --controller), or a Python object with compute(obs) -> 4 floats (and optionally
    reset(scenario)). seed: replaces the scenario's. out: a folder to write log.csv, summary.json
    and scenario.yaml into (written only after the run succeeded).
    """
    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    obj = None
    label = ""
    if isinstance(controller, str):
        sc = Scenario._from_core(sc._core.with_controller(controller))
    elif controller is not None:
        obj = controller
        label = _controller_label(controller)
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, _numbers.Integral)):
        raise ConfigError(f"--seed: seed: {seed!r} must be a non-negative integer")
    log, summary, yaml = _rotorlab.simulate(sc._core, obj, label,
                                            None if seed is None else int(seed),
                                            None if out is None else str(out))
    return Result(log, summary, yaml, sc)


def _parse_metrics_csv(text):
    import csv
    import io
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    table = {}
    for j, name in enumerate(header):
        values = [r[j] for r in body]
        try:
            table[name] = _np.array([float(v) if v != "" else _np.nan for v in values],
                                    dtype=_np.float64)
        except ValueError:
            table[name] = _np.array(values, dtype=str)
    return table


class MetricsTable(dict):
    """metrics.csv as arrays: column -> 1-D array (float64 for numbers, NaN where a metric is
    undefined; str for labels and statuses), one entry per run in run order."""

    @property
    def columns(self):
        return list(self.keys())

    def to_pandas(self):
        import pandas
        return pandas.DataFrame(dict(self))


class ExperimentResult:
    """An experiment's runs: `metrics` (metrics.csv's columns), `summary` (summary.json), `out`
    (the folder written, or None)."""

    def __init__(self, raw):
        self.metrics = MetricsTable(_parse_metrics_csv(raw["metrics_csv"]))
        self.summary = raw["summary"]
        self.out = raw.get("out")
        self.runs = raw["runs"]

    def __repr__(self):
        name = self.summary["experiment"] if self.summary else "?"
        return f"<rotorlab.ExperimentResult {name!r}: {len(self.metrics.get('seed', []))} runs>"


def run_experiment(name_or_path, seeds=None, jobs=None, overrides=None, out=None,
                   controllers=None, overwrite=False):
    """Runs an experiment, as `rotorlab run` does, and returns an ExperimentResult.

    seeds: N (seeds 1..N, like --seeds N) or a list of seeds. jobs: worker threads (default all
    cores). overrides: dotted key -> value for every run (--set). out: a folder to write what
    `rotorlab run --out` writes (refused if it holds an experiment, unless overwrite=True).
    controllers: extra labels added to every study, label -> registered name or Python controller
    (each run gets its own copy.deepcopy of the object).
    A Python controller that fails ends its run; the other runs finish (and are written to out),
    then ControllerError is raised with .failures and .result (the finished runs' metrics).
    """
    seed_count = None
    seed_list = None
    if seeds is not None:
        if isinstance(seeds, bool):
            raise ConfigError(f"--seeds: seeds: {seeds!r} must be at least 1")
        if isinstance(seeds, _numbers.Integral):
            seed_count = int(seeds)
        else:
            try:
                seed_list = list(seeds)
            except TypeError:
                raise ConfigError(f"seeds: expected a count or a list of seeds, got a "
                                  f"{type(seeds).__name__}") from None
            for i, s in enumerate(seed_list):
                if isinstance(s, bool) or not isinstance(s, _numbers.Integral) or s < 1:
                    raise ConfigError(f"seeds: seeds[{i}]: {s!r} must be an integer, at least 1")
            seed_list = [int(s) for s in seed_list]
    if jobs is None:
        jobs = 0
    if isinstance(jobs, bool) or not isinstance(jobs, _numbers.Integral):
        raise ConfigError(f"--jobs: jobs: {jobs!r} must be an integer (0 = all cores)")
    extra = []
    if controllers is not None:
        if not isinstance(controllers, dict):
            raise ConfigError("controllers: expected a dict of label -> controller name or "
                              f"Python controller, got a {type(controllers).__name__}")
        for label, c in controllers.items():
            extra.append((str(label), c))
    raw = _rotorlab.run_experiment(str(name_or_path), seed_count, seed_list, int(jobs),
                                   _override_list(overrides), None if out is None else str(out),
                                   bool(overwrite), extra)
    result = ExperimentResult(raw)
    if raw["failures"]:
        failures = [tuple(f) for f in raw["failures"]]
        first = failures[0]
        kept = f"; {len(result.metrics.get('seed', []))} of {raw['runs']} runs kept"
        if result.out:
            kept += f" in {result.out}/runs"
        error = ControllerError(
            f"{len(failures)} run(s) failed; first: {first[0]}/{first[1]}/seed-{first[2]}: "
            f"{first[3]}{kept}")
        error.failures = failures
        error.result = result
        raise error
    return result


def load_plugin(path):
    """Loads a rotorlab plugin (a shared library with ROTORLAB_PLUGIN) into this process, like the
    CLI's --plugin; returns the kinds it registered ("controller custom_pd", ...)."""
    return list(_rotorlab.load_plugin(str(path)))


def report(dir, jobs=None, viewer=True):
    """Draws the figures and report.html of a complete experiment folder (`rotorlab report DIR`),
    including runs of Python controllers; returns report.html's path. Needs gnuplot."""
    return _rotorlab.report(str(dir), 0 if jobs is None else int(jobs), bool(viewer))


def scenario_names():
    """The shipped scenarios (`rotorlab list scenarios`)."""
    return list(_rotorlab.scenario_names())


def experiment_names():
    """The built-in experiments."""
    return list(_rotorlab.experiment_names())


def controller_names():
    """The registered controllers (plugins' included), `python` among them."""
    return list(_rotorlab.controller_names())


from . import env  # noqa: E402,F401
