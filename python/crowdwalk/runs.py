"""One run from Python: crowdwalk.run(scenario, strategy=..., seed=...) and its Run (the summary
as a dict, the CSV tables as numpy columns or pandas DataFrames)."""

import json

from . import _crowdwalk

try:  # optional: tables become DataFrames when pandas is installed
    import pandas as _pandas
except ImportError:  # pragma: no cover - depends on the machine
    _pandas = None


def as_table(columns, frame=None):
    """{column: numpy array} as a pandas DataFrame when pandas is importable (or frame=True), else as it is."""
    if frame is None:
        frame = _pandas is not None
    if not frame:
        return columns
    if _pandas is None:
        raise ImportError("crowdwalk: frame=True needs pandas (Debian: apt-get install python3-pandas)")
    return _pandas.DataFrame(columns, copy=False)


class Run:
    """A finished run: what `crowdwalk run SCENARIO --out DIR` writes, in memory.

    summary: summary.json as a dict (every field, as the CLI writes it, less its "rows");
    trace, people, plan, footsteps: the CSV files as {column: numpy array} (a DataFrame with
    pandas), columns named and ordered as in the files (doc/scenario-format.md); numbers are
    float64 (empty cells NaN), text columns arrays of str. write(dir) writes the CLI's files."""

    def __init__(self, data, frame=None):
        self._data = data
        self._frame = frame
        self._tables = {}
        self.summary = json.loads(data.summary_json())

    @property
    def scenario(self):
        return self._data.scenario

    def table(self, name):
        if name not in self._tables:
            self._tables[name] = as_table(self._data.table(name), self._frame)
        return self._tables[name]

    trace = property(lambda self: self.table("trace"))
    people = property(lambda self: self.table("people"))
    plan = property(lambda self: self.table("plan"))
    footsteps = property(lambda self: self.table("footsteps"))

    def write(self, directory, viewer_data=True):
        """Writes trace.csv, summary.json, footsteps.csv (and people.csv, plan.csv) atomically."""
        self._data.write(directory, viewer_data)

    def __repr__(self):
        s = self.summary
        return f"<crowdwalk.Run {s['outcome']} at t = {s['end_time']} s, {s['cycles']} cycles, strategy {s['strategy']}>"


def run(scenario, strategy=None, seed=None, frame=None):
    """Runs a Scenario (or a scenario file's path) as `crowdwalk run` does: strategy overrides
    strategy.name (a strategy then drives the robot), seed overrides simulation.seed. Returns a Run.
    Bad input raises crowdwalk.Error with the CLI's message."""
    if not isinstance(scenario, _crowdwalk.Scenario):
        scenario = _crowdwalk.Scenario.load(scenario)
    return Run(_crowdwalk._run(scenario, strategy, seed), frame)
