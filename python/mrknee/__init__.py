"""mrknee: a simulator of magnetorheological (MR) prosthetic knees.

    import mrknee
    sc = mrknee.Scenario()               # the seed's bench test (Zuo et al. 2021)
    sc["controller.type"] = "pd"
    result = mrknee.simulate(sc)         # releases the GIL: threads can run several
    result.metrics["swing_rms_error_deg"], result.timeseries["knee_deg"]

The same validation, run and outputs as the command line (`mrknee simulate`).
"""
import json
import warnings as _warnings

from ._mrknee import InputError, Scenario, _simulate

__all__ = ["Scenario", "InputError", "SimulationError", "Result", "simulate"]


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
        """Write the run directory `mrknee simulate --out dir` writes."""
        self._sim.save(str(dir), overwrite, plots)


class SimulationError(RuntimeError):
    """The simulation failed (a fall, a stroke limit as an error, divergence);
    .result holds the time series up to the failure."""

    def __init__(self, result):
        super().__init__(result.failure)
        self.result = result


def simulate(scenario):
    """Run a scenario; returns a Result, or raises SimulationError (with the
    partial result) or InputError (bad input, naming the key)."""
    sim, warns = _simulate(scenario)
    for w in warns:
        _warnings.warn(w)
    result = Result(sim)
    if not result.complete:
        raise SimulationError(result)
    return result
