"""Sweeps from Python: run a sweep file into a folder as `crowdwalk sweep` does, and read a
complete sweep folder (manifest.json + runs.csv, checked against each other) into arrays."""

import json

from . import _crowdwalk
from .runs import as_table


class Sweep:
    """A complete sweep folder: manifest (manifest.json as a dict) and runs (runs.csv as
    {column: numpy array}, a DataFrame with pandas; one row per run, doc/runs-columns.md)."""

    def __init__(self, directory, frame=None):
        manifest, runs = _crowdwalk._read_sweep(directory)
        self.directory = directory
        self.manifest = json.loads(manifest)
        self.runs = as_table(runs, frame)

    def __repr__(self):
        return f"<crowdwalk.Sweep {self.directory}: {self.manifest['shard_runs']} runs>"


def read_sweep(directory, frame=None):
    """Reads a complete sweep folder; crowdwalk.Error when runs.csv is not the one its manifest recorded."""
    return Sweep(directory, frame)


def sweep(file, out, jobs=0, frame=None):
    """Runs the sweep file's grid into the folder `out` (resuming one interrupted there) on `jobs`
    threads (0: one per core), as `crowdwalk sweep FILE --out OUT --jobs J`; returns read_sweep(out)."""
    _crowdwalk._sweep(file, out, jobs)
    return Sweep(out, frame)
