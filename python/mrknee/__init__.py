"""mrknee: a simulator of magnetorheological (MR) prosthetic knees.

    import mrknee
    sc = mrknee.Scenario()               # the seed's bench test (Zuo et al. 2021)
    sc["controller.type"] = "pd"
    result = mrknee.simulate(sc)         # releases the GIL: threads can run several
    result.metrics["swing_rms_error_deg"], result.timeseries["knee_deg"]

The same validation, run and outputs as the command line (`mrknee simulate`).
Beside runs: sweep() and merge() (`mrknee sweep`, `mrknee merge`), gait()
(`mrknee gait show`), damper_force() and damper_current() (the damper law and
its inverse, over numpy arrays), geometry() and geometry_variants() (the
linkage, `mrknee geometry`) and render() (`mrknee render`, as an image array).
"""
import copy as _copy
import csv as _csv
import io as _io
import json
import operator as _operator
import os as _os
import warnings as _warnings

import numpy as _np

from . import _mrknee
from ._mrknee import DamperState, InputError, Measurement, Scenario, _simulate

__all__ = ["Scenario", "Measurement", "DamperState", "InputError", "SimulationError", "Result", "simulate", "sweep", "merge", "Gait", "gait",
           "damper_force", "damper_current", "geometry", "geometry_variants", "render"]


class Result:
    """A run: .timeseries (numpy arrays by timeseries.csv's column names),
    .metrics (metrics.json as a dict), .run (run.json's facts), .save(dir)."""

    def __init__(self, sim):
        self._sim = sim
        self.timeseries = sim.timeseries
        self.metrics = json.loads(sim.metrics_json)
        self.run = json.loads(sim.run_json)
        self.scenario = sim.scenario
        self.complete = sim.complete
        self.failure = sim.failure

    def to_pandas(self):
        """The time series as a pandas DataFrame (needs pandas)."""
        import pandas

        return pandas.DataFrame(self.timeseries)

    def save(self, dir, overwrite=False, plots=True):
        """Write the run directory `mrknee simulate --out dir` writes; an
        existing dir is refused (InputError) unless overwrite=True."""
        self._sim.save(_os.fspath(dir), bool(overwrite), bool(plots))


class SimulationError(RuntimeError):
    """The simulation failed (a fall, a stroke limit as an error, divergence);
    .result holds the time series up to the failure."""

    def __init__(self, result):
        super().__init__(result.failure)
        self.result = result


def simulate(scenario, controller=None):
    """Run a scenario; returns a Result, or raises SimulationError (with the
    partial result) or InputError (bad input, naming the key).

    controller: a callable f(m) in place of the scenario's controller.type,
    called at every controller sample with an mrknee.Measurement (t_s, knee_rad,
    shank_rad, shank_ref_rad, damper_state for Bouc-Wen, ...); it returns the
    coil current (A, a float) or {"torque_nm": x}, a wanted torque the
    scenario's inverse turns into a current as for the built-in torque laws. An object's optional reset() is called before
    the run. An exception or a NaN ends the run: SimulationError with the time."""
    sim, warns = _simulate(scenario, controller)
    for w in warns:
        _warnings.warn(w)
    result = Result(sim)
    if not result.complete:
        raise SimulationError(result)
    return result


def _check_copyable(controller):
    """Refuses, before any work, a sweep's controller that copy.deepcopy cannot
    copy (each condition runs a copy); _sweep refuses one that is not callable."""
    if not callable(controller):
        return
    try:
        _copy.deepcopy(controller)
    except Exception as e:
        raise InputError("controller: copy.deepcopy(%r) failed (%s: %s); sweep() runs a copy per condition"
                         % (controller, type(e).__name__, e)) from e


def _check_table(table):
    """Refuses a table argument before any work is done."""
    if table not in ("auto", "pandas", "numpy"):
        raise InputError("table: expected auto, pandas or numpy, found " + repr(table))


def _jsonable(value):
    """numpy scalars and arrays in a sweep dict, as the Python numbers and lists
    json writes (json.dumps' default= hook; anything else is refused by name)."""
    if isinstance(value, (_np.generic, _np.ndarray)):
        return value.tolist()
    raise InputError("spec: a value of type %s is not a number, a bool, a string or a list: %r"
                     % (type(value).__name__, value))


def _table(csv_text, table="auto"):
    """A CSV's columns: int64 where every cell is an integer, float64 where every
    cell is a number or empty (NaN), else an array of str; as a pandas DataFrame
    (table "pandas", or "auto" when pandas imports) or a dict of numpy arrays
    (table "numpy")."""
    _check_table(table)
    rows = list(_csv.reader(_io.StringIO(csv_text)))
    names, body = rows[0], rows[1:]
    columns = {}
    for c, name in enumerate(names):
        cells = [r[c] if c < len(r) else "" for r in body]
        try:
            columns[name] = _np.array([int(x) for x in cells], dtype=_np.int64)
            continue
        except ValueError:
            pass
        try:
            columns[name] = _np.array([float(x) if x != "" else _np.nan for x in cells], dtype=_np.float64)
        except ValueError:
            columns[name] = _np.array(cells, dtype=str)
    if table == "numpy":
        return columns
    try:
        import pandas
    except ImportError:
        if table == "pandas":
            raise
        return columns
    return pandas.DataFrame(columns)


def sweep(spec, jobs=None, out=None, shard=None, resume=False, force=False, keep_runs=False, plots=True,
          progress=None, table="auto", allow_large=False, controller=None):
    """Run a sweep as `mrknee sweep` does and return its results table.

    spec: a sweep file's path (str or os.PathLike), a sweep's YAML text (a str
    with a newline), or a dict of the same (base:, set:, grid:/list:/random:);
    the `base:` of text or a dict is relative to the working directory.
    out: the sweep directory (sweep.yaml, conditions/, results.csv, plots/);
    default runs/sweep-<file stem> (runs/sweep-python for text or a dict), as
    the command line. An `out` holding a sweep already is refused (InputError)
    unless resume=True (run only the conditions it lacks) or force=True.
    jobs: parallel runs (default: the hardware threads). shard: "K/N" or (K, N),
    1-based, runs the conditions with id % N == K-1 (default: from
    SLURM_ARRAY_TASK_* when set); merge() combines shard directories.
    progress: called as progress(done, total, ok) after each condition, from the
    worker threads, one call at a time; an exception it raises stops the sweep
    (the finished conditions stay, so resume=True continues) and propagates.
    The GIL is released while conditions run. A sweep of more than 100,000
    conditions is refused unless allow_large=True. Every argument is checked
    before anything runs. Values in a dict may be numpy scalars or arrays.

    controller: a callable f(m) in place of every condition's controller.type,
    called at every controller sample as simulate(sc, controller=f) calls it.
    Each condition runs its own copy.deepcopy(f), made just before its run
    (a plain function copies to itself, having no state): a stateful object
    is never shared by two conditions, whichever jobs run them, and f itself
    is never called or changed. A copy's reset(), if it has one, is called
    before its run. Only the calls into Python hold the GIL, so jobs > 1 still
    overlaps the simulations (though Python's own work does not overlap). An
    exception or a NaN from a copy fails its condition alone (status failed,
    the time and message in error), as a failing simulation does. results.csv
    gets a column `controller` ("Python controller") after the swept keys, and
    the sweep's hash says it too, so a sweep with a controller and one without
    never share a directory. resume=True cannot tell whether f is the function
    the finished conditions ran: resuming with another mixes the two.

    Returns results.csv of `out` as a table: a pandas DataFrame when pandas is
    installed (table="auto" or "pandas"), else (or with table="numpy") a dict of
    numpy arrays by column: condition, the swept keys, the metrics (NaN where
    absent), status (ok, stroke-limit, trips, fell, failed, invalid) and error. A
    failed or invalid condition is a row, not an exception. Warnings (plots
    not made) go through warnings.warn.
    """
    _check_table(table)
    if progress is not None and not callable(progress):
        raise InputError("progress: expected a callable progress(done, total, ok), found " + repr(progress))
    _check_copyable(controller)
    r = _mrknee._SweepRequest()
    r.resume_option, r.force_option, r.allow_large_option = "resume=True", "force=True", "allow_large=True"
    if isinstance(spec, dict):
        r.text, r.origin = json.dumps(spec, default=_jsonable) + "\n", "python"
    elif isinstance(spec, str) and "\n" in spec:
        r.text, r.origin = spec, "python"
    elif isinstance(spec, (str, _os.PathLike)):
        r.path = _os.fspath(spec)
    else:
        raise InputError("spec: expected a sweep file's path, its YAML text or a dict, found " + type(spec).__name__)
    r.base_dir = _os.getcwd()
    if out is not None:
        r.out_dir = _os.fspath(out)
    if jobs is not None:
        try:
            n = _operator.index(jobs)  # int and numpy integers, not 2.5 or True
        except TypeError:
            n = 0
        if isinstance(jobs, bool) or n < 1:
            raise InputError("jobs: expected a positive integer, found " + repr(jobs))
        r.jobs = n
    if shard is not None:
        r.shard = shard if isinstance(shard, str) else "%d/%d" % tuple(shard)
    r.resume, r.force, r.keep_runs, r.plots = bool(resume), bool(force), bool(keep_runs), bool(plots)
    r.allow_large = bool(allow_large)
    csv_text, _summary, warns = _mrknee._sweep(r, progress, controller)
    for w in warns:
        _warnings.warn(w)
    return _table(csv_text, table)


def merge(dirs, out=None, table="auto"):
    """Merge the shard directories of one sweep (each an `out` of sweep()) into
    the results.csv one unsharded sweep would have written, byte for byte, as
    `mrknee merge` does; out: the file (default results.csv in the first
    directory's parent). Returns the table as sweep() does. InputError for
    shards of different sweeps or missing conditions. dirs: one directory (str
    or os.PathLike) or a sequence of them."""
    _check_table(table)
    if isinstance(dirs, (str, bytes, _os.PathLike)):
        dirs = [dirs]  # one directory, not its characters
    out_file, warns = _mrknee._merge([_os.fsdecode(d) for d in dirs], "" if out is None else _os.fspath(out))
    for w in warns:
        _warnings.warn(w)
    with open(out_file) as f:
        return _table(f.read(), table)


class Gait:
    """A resolved reference gait (what `mrknee gait show` prints): name,
    stride_s, speed_mps, incline_deg, and numpy arrays over gait_percent of
    thigh_sagittal_deg (thigh from the downward vertical, forward positive),
    knee_flexion_deg and shank_deg (= thigh - knee), the column names of the
    command's CSV."""

    def __init__(self, d, percent):
        self.name, self.stride_s = d["name"], d["stride_s"]
        self.speed_mps, self.incline_deg = d["speed_mps"], d["incline_deg"]
        self.gait_percent = percent
        self.thigh_sagittal_deg = d["thigh_sagittal_deg"]
        self.knee_flexion_deg = d["knee_flexion_deg"]
        self.shank_deg = d["shank_deg"]

    def columns(self):
        """The curves as a dict of numpy arrays, in the command's column order."""
        return {"gait_percent": self.gait_percent, "thigh_sagittal_deg": self.thigh_sagittal_deg,
                "knee_flexion_deg": self.knee_flexion_deg, "shank_deg": self.shank_deg}

    def to_pandas(self):
        """The curves as a pandas DataFrame (needs pandas)."""
        import pandas

        return pandas.DataFrame(self.columns())


def gait(name, speed=1.16, incline=0.0, extrapolate=False, cycle=0.0, percent=None):
    """A reference gait resolved as a walking scenario resolves it (`mrknee gait
    show NAME --speed V --incline A`): name is a built-in (`mrknee gait list`),
    zuo2021-table2, library (interpolated at speed m/s and incline deg; outside
    the data an InputError unless extrapolate=True clamps it with a warning), or
    a gait file (cycle: a gait-percent file's stride time, s). percent: the gait
    percents to evaluate at (default 0, 1, ..., 100, as the command)."""
    pct = _np.arange(101, dtype=_np.float64) if percent is None else _np.asarray(percent, dtype=_np.float64)
    d, warning = _mrknee._gait(_os.fspath(name), float(speed), float(incline), bool(extrapolate), float(cycle),
                               pct.ravel())
    if warning:
        _warnings.warn(warning)
    g = Gait(d, pct)
    for k in ("thigh_sagittal_deg", "knee_flexion_deg", "shank_deg"):
        setattr(g, k, getattr(g, k).reshape(pct.shape))
    return g


def _broadcast(*arrays):
    b = _np.broadcast_arrays(*[_np.asarray(a, dtype=_np.float64) for a in arrays])
    return b[0].shape, [_np.ascontiguousarray(x).ravel() for x in b]


def damper_force(current_a, x_mm, v_mm_s, scenario=None):
    """The damper law's force (N, + resisting lengthening) at coil current (A),
    piston displacement x (mm from the reference length damper.ref_length_mm)
    and lengthening rate v (mm/s), broadcast over numpy arrays; the law and its
    parameters are the scenario's damper.* keys (default: the seed's adjustable
    sigmoid, Zuo et al. 2021 Table 4). Bouc-Wen has memory: InputError."""
    shape, (i, x, v) = _broadcast(current_a, x_mm, v_mm_s)
    f = _mrknee._damper_forces(Scenario() if scenario is None else scenario, i, x, v)
    return f.reshape(shape)


def damper_current(force_n, x_mm, v_mm_s, scenario=None):
    """The law's inverse, as the controllers use it (controller.inverse exact):
    the current in [0, damper.i_max_a] giving the force (N) at x (mm) and v
    (mm/s), broadcast over numpy arrays. Returns (current_a, reachable):
    reachable is False where no current gives the force (an MR damper only
    dissipates: 0 A for a force on the side no current reaches, i_max beyond
    the force of i_max)."""
    shape, (f, x, v) = _broadcast(force_n, x_mm, v_mm_s)
    i, ok = _mrknee._damper_currents(Scenario() if scenario is None else scenario, f, x, v)
    return i.reshape(shape), ok.reshape(shape)


def geometry(scenario=None, knee_deg=None):
    """The scenario's hinge linkage (linkage.* keys; default the seed's, |CB| 45
    mm, |CD| 240 mm) at each knee flexion (deg; default 0 to 120 in 0.5 deg
    steps): a dict of numpy arrays knee_deg, damper_length_mm (|BD|) and
    moment_arm_mm (dl/dphi: the knee torque per newton of damper force, in mm)."""
    k = _np.arange(0.0, 120.25, 0.5) if knee_deg is None else _np.asarray(knee_deg, dtype=_np.float64)
    d = _mrknee._linkage(Scenario() if scenario is None else scenario, _np.ascontiguousarray(k).ravel())
    return {name: a.reshape(k.shape) for name, a in d.items()}


def geometry_variants(variants=None, table="auto"):
    """The geometry comparison of `mrknee geometry`: variants is a variants file
    (path), a Scenario (one variant), or None (the seed's linkage). Returns
    (summary, curves), the tables of its geometry.csv (a row per variant:
    stroke needed and available, moment arms at 10/30/60 deg, largest braking
    torques at 0 A and Imax, toggle) and curves.csv (long format: variant,
    x_name, x, y_name, y), as sweep() returns tables. The GIL is released."""
    _check_table(table)
    if variants is None or isinstance(variants, (str, _os.PathLike)):
        summary, curves, warns = _mrknee._geometry_file("" if variants is None else _os.fspath(variants))
    else:
        summary, curves, warns = _mrknee._geometry_scenario(variants)
    for w in warns:
        _warnings.warn(w)
    return _table(summary, table), _table(curves, table)


def render(result, at_percent=None, strobe=0, from_percent=None, to_percent=None, cycle=0, width=1280, height=720,
           samples=4, view="side", background="#ffffff", overlay=True, ghost=True, markers=True):
    """A picture of a run, as `mrknee render` draws it (OSMesa, headless), as a
    numpy array of shape (height, width, 3), dtype uint8, rows from the top.

    One frame at at_percent of the cycle (1-based cycle, 0 = the last; default
    the cycle's peak knee flexion), or with strobe=N one picture of N instants
    from from_percent (default toe-off; walking: 0) to to_percent (default 100),
    older instants fading. view: side, front, back, top or iso. overlay: the
    text (time, gait percent, knee angle, current); ghost: the translucent
    reference leg; markers: walking's ground reaction arrow and hip dot.
    result: a Result of simulate() (or SimulationError.result). The GIL is
    released while drawing."""
    r = _mrknee._RenderRequest()
    r.at_percent = -1.0 if at_percent is None else float(at_percent)
    r.strobe = int(strobe)
    r.from_percent = -1.0 if from_percent is None else float(from_percent)
    r.to_percent = -1.0 if to_percent is None else float(to_percent)
    r.cycle, r.width, r.height, r.samples = int(cycle), int(width), int(height), int(samples)
    r.view, r.background = view, background
    r.overlay, r.ghost, r.markers = bool(overlay), bool(ghost), bool(markers)
    return _mrknee._render(result._sim, r)
