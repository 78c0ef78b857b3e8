# SPDX-License-Identifier: Apache-2.0
"""hydrosim from Python: scenario runs with their results as numpy arrays, controllers written in
Python, compare and sweep (docs/python.md).

    import hydrosim
    s = hydrosim.load("scenarios/normal_pi.xml", set={"controller.law.kp": 2000})
    r = s.run()
    r["t"], r["e"]          # numpy arrays over the run's memory, no copy
    r.indexes["Me_mm"]      # the worst actuator's indexes, as summary.json gives them

Units are SI in every column and value (m, s, Pa, V), as in timeseries.csv and summary.json.
Errors are hydrosim's own messages: InputError (a bad file or set, with file and line),
SimulationError (a run that stopped, with time_s and reason), OutputError.
"""
import json as _json
import os as _os

from . import _hydrosim as _core
from ._hydrosim import (  # noqa: F401  (the package's interface)
    Adaptation,
    Blocks,
    Controller,
    InputError,
    LoadSample,
    Measurements,
    OutputError,
    PressureChannelIdentifier,
    ReferenceSample,
    SimulationError,
    StateEstimator,
)

for _type in (Adaptation, Blocks, Controller, InputError, LoadSample, Measurements, OutputError,
              PressureChannelIdentifier, ReferenceSample, SimulationError, StateEstimator):
    _type.__module__ = "hydrosim"  # as users name them: hydrosim.InputError

__all__ = [
    "load", "run", "compare", "sweep", "Scenario", "Result", "Blocks", "Measurements", "ReferenceSample",
    "LoadSample", "Controller", "StateEstimator", "Adaptation", "PressureChannelIdentifier", "InputError",
    "SimulationError", "OutputError",
]

__version__ = _core.version

#: The scenarios that came with this build (the source tree's), used by compare() by default.
SCENARIOS_DIR = _core.scenarios_dir


def _value_text(v):
    # --set takes text; a float's repr is its shortest exact spelling, so no digit is lost.
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _set_lines(set):
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{k}={_value_text(v)}" for k, v in set.items()]
    if isinstance(set, str):
        return [set]
    return [str(s) for s in set]


def _table(columns):
    """A pandas.DataFrame when pandas is installed, else the dict of numpy arrays itself."""
    import numpy as np

    arrays = {}
    for name, values in columns.items():
        try:
            arrays[name] = np.asarray(values, dtype=float)
        except (TypeError, ValueError):
            arrays[name] = np.asarray(values, dtype=object)
    try:
        import pandas
    except ImportError:
        return arrays
    return pandas.DataFrame(arrays)


class Result:
    """One run: every timeseries.csv column as a read-only numpy array (a view of the run's
    memory, which it keeps alive), summary.json as a dict, and the run's table as text."""

    def __init__(self, output):
        self._output = output
        self.columns = list(output.columns)
        self._index = {name: k for k, name in enumerate(self.columns)}
        self.summary = _json.loads(output.summary_json)
        self.table = output.table

    @property
    def rows(self):
        return self._output.rows

    def __getitem__(self, column):
        k = self._index.get(column)
        if k is None:
            raise KeyError(f"no column {column!r}; the columns are {', '.join(self.columns)}")
        return self._output.column(k)

    def __contains__(self, column):
        return column in self._index

    @property
    def arrays(self):
        """Every column by name."""
        return {name: self._output.column(k) for k, name in enumerate(self.columns)}

    @property
    def indexes(self):
        """The worst actuator's tracking indexes over the last reference period (summary.json's "worst")."""
        return dict(self.summary["worst"])

    @property
    def actuators(self):
        """Per actuator, its part of summary.json (controller, indexes, masses)."""
        return {name: dict(a) for name, a in self.summary["actuators"].items()}

    def to_frame(self):
        """The columns as a pandas.DataFrame (a dict of arrays without pandas)."""
        return _table(self.arrays)

    def __repr__(self):
        me = self.indexes.get("Me_mm")
        return f"<hydrosim.Result {self.summary.get('scenario')!r}: {self.rows} rows, worst Me {me} mm>"


class Scenario:
    """A scenario file as `hydrosim run` loads it (bench or mechanism), ready to run any number of
    times. Actuators are named as in summary.json (the bench's one is "cylinder")."""

    def __init__(self, path, set=None):
        self._core = _core.LoadedScenario(_os.fspath(path), _set_lines(set))

    @property
    def name(self):
        return self._core.name

    @property
    def source_file(self):
        return self._core.source_file

    @property
    def kind(self):
        return "mechanism" if self._core.mechanism else "bench"

    @property
    def actuators(self):
        return list(self._core.actuators)

    @property
    def duration_s(self):
        return self._core.duration_s

    def _actuator(self, actuator):
        names = self.actuators
        if actuator is None:
            if len(names) != 1:
                raise ValueError(f"{self.name} has {len(names)} actuators ({', '.join(names)}): name one")
            return 0
        if isinstance(actuator, int):
            return actuator
        if actuator not in names:
            raise KeyError(f"{self.name} has no actuator {actuator!r}; it has {', '.join(names)}")
        return names.index(actuator)

    def controller_name(self, actuator=None):
        return self._core.controller_name(self._actuator(actuator))

    def sample_period_s(self, actuator=None):
        return self._core.sample_period_s(self._actuator(actuator))

    def design_mass_kg(self, actuator=None):
        """The mass [kg] a model-based controller of this actuator is designed for (the design
        model's default where the file's controller is a PI, which takes none)."""
        return self._core.design_mass_kg(self._actuator(actuator))

    def controller(self, actuator=None):
        """The file's controller of this actuator as a C++ object (update, reset, signal_values)."""
        return self._core.make_controller(self._actuator(actuator))

    def estimator(self, actuator=None):
        """The file's state estimator block (C++), None for a PI."""
        return self._core.make_estimator(self._actuator(actuator))

    def adaptation(self, actuator=None):
        """The file's adaptation block (C++), None where its friction model is fixed."""
        return self._core.make_adaptation(self._actuator(actuator))

    def run(self, controller=None, controllers=None):
        """Runs the scenario to its end and returns a Result; SimulationError where `hydrosim run`
        stops. controller= (one-actuator scenarios) or controllers={actuator: c} put other
        controllers in place of the file's: an object with update(t, measurements) -> command [V],
        a hydrosim C++ Controller, or Blocks(estimator=..., adaptation=...). The GIL is released
        while C++ integrates (a Python controller takes it at each sample)."""
        given = [None] * len(self.actuators)
        if controller is not None:
            if controllers is not None:
                raise ValueError("give controller= or controllers=, not both")
            given[self._actuator(None)] = controller
        for name, c in (controllers or {}).items():
            given[self._actuator(name)] = c
        return Result(self._core.run(given if any(g is not None for g in given) else []))

    def __repr__(self):
        return f"<hydrosim.Scenario {self.name!r} ({self.kind}, {', '.join(self.actuators)})>"


def load(path, set=None):
    """Loads and checks a scenario file; set={"controller.law.kp": 2000} as --set does."""
    return Scenario(path, set)


def run(path, set=None, **kwargs):
    """load(path, set).run(**kwargs)."""
    return load(path, set).run(**kwargs)


def _compare_rows(compare):
    rows = {"controller": [], "actuator": [], "status": []}
    keys = []
    for controller, c in compare["controllers"].items():
        places = list(c.get("actuators", {}).items()) + [("worst", c.get("worst", {}))]
        if c["status"] != "ok":
            places = [("worst", {})]
        for actuator, indexes in places:
            for k in indexes:
                if k not in keys:
                    keys.append(k)
                    rows[k] = [None] * len(rows["controller"])
            rows["controller"].append(controller)
            rows["actuator"].append(actuator)
            rows["status"].append(c["status"])
            for k in keys:
                rows[k].append(indexes.get(k, float("nan")))
    return rows


def compare(name, out=None, set=None, scenarios=None, jobs=None):
    """`hydrosim compare NAME` (normal, slow, boom, excavator, hexapod): the four controllers'
    files run side by side, their data written into out (default out/compare_NAME) as the
    command writes them, without the pictures. Returns the table, one row per controller and
    actuator (and each controller's worst), with compare.json's indexes. NAME may instead be a
    list of two or more scenario files, as `hydrosim compare A.xml B.xml` takes them (default out
    out/compare; each run's row under its scenario's name)."""
    jobs = jobs or min(4, _os.cpu_count() or 1)
    if isinstance(name, (list, tuple)):
        out = _os.fspath(out) if out is not None else _os.path.join("out", "compare")
        text = _core.compare_files_into([_os.fspath(f) for f in name], out, _set_lines(set), jobs)
        return _table(_compare_rows(_json.loads(text)))
    out = _os.fspath(out) if out is not None else _os.path.join("out", f"compare_{name}")
    scenarios = _os.fspath(scenarios) if scenarios is not None else SCENARIOS_DIR
    text = _core.compare_into(name, out, _set_lines(set), scenarios, jobs)
    return _table(_compare_rows(_json.loads(text)))


def sweep(path, out=None, jobs=None):
    """`hydrosim sweep PATH --out OUT` (default out/sweep_NAME, as the command's): the sweep's
    samples (resuming those already in out), then sweep.csv and sweep.json; returns sweep.csv as a
    table."""
    import csv

    out = _core.sweep_into(_os.fspath(path), _os.fspath(out) if out is not None else "",
                           jobs or min(4, _os.cpu_count() or 1))
    with open(_os.path.join(out, "sweep.csv"), newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        columns = {h: [] for h in header}
        for line in reader:
            for h, v in zip(header, line):
                columns[h].append(_number_or_text(v))
    return _table(columns)


def _number_or_text(v):
    try:
        return float(v)
    except ValueError:
        return v
