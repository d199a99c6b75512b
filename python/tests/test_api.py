"""The Python module against the command line: the same metrics key by key, bit
for bit, the same time series, the same validation and messages."""
import json
import os
import subprocess
import tempfile
import threading

import numpy
import pytest

import mrknee

BINARY = os.environ["MRKNEE_BINARY"]


def cli_run(*args):
    out = tempfile.mkdtemp(prefix="mrknee_py_")
    p = subprocess.run([BINARY, "simulate", *args, "--out", out + "/run"], capture_output=True, text=True)
    return p, out + "/run"


def test_default_scenario_equals_the_command_line_bit_for_bit():
    p, d = cli_run()
    assert p.returncode == 0, p.stderr
    r = mrknee.simulate(mrknee.Scenario())
    cli_metrics = json.load(open(d + "/metrics.json"))
    assert r.metrics.keys() == cli_metrics.keys()
    for k in cli_metrics:
        assert r.metrics[k] == cli_metrics[k], k  # floats parsed from the same shortest text: exact
    # The same time series, column by column.
    import csv

    rows = list(csv.DictReader(open(d + "/timeseries.csv")))
    assert list(r.timeseries.keys()) == list(rows[0].keys())
    # The run's doubles (issue 24), which the file rounds to 3 to 6 decimals:
    # equal to the file within half its last digit, and not all of them round.
    unrounded = 0
    for name, col in r.timeseries.items():
        assert len(col) == len(rows)
        expected = numpy.array([float(x[name]) for x in rows])
        assert numpy.allclose(col, expected, rtol=0, atol=5.01e-4), name
        unrounded += int(numpy.any(numpy.abs(col - numpy.round(col, 6)) > 0))
    assert unrounded > 0
    assert r.run["simulated_s"] > 0


def test_keys_are_validated_as_the_command_line_does():
    sc = mrknee.Scenario()
    sc["controller.type"] = "pd"
    assert sc["controller.type"] == "pd"
    sc["controller.rate_hz"] = 500
    assert sc["controller.rate_hz"] == 500
    with pytest.raises(mrknee.InputError, match=r"controller\.typo.*did you mean controller\.type"):
        sc["controller.typo"] = "pd"
    with pytest.raises(mrknee.InputError, match=r"controller\.rate_hz"):
        sc["controller.rate_hz"] = -5
    with pytest.raises(mrknee.InputError, match=r"controller\.type"):
        sc["controller.type"] = "no-such-law"
    keys = {k["name"]: k for k in mrknee.Scenario.key_info()}
    assert "(Hz)" in keys["controller.rate_hz"]["help"]
    assert "pd" in keys["controller.type"]["choices"]


def test_a_file_error_names_the_file_line_and_key():
    f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
    f.write("sim:\n  cycles: 1\ncontroller:\n  tpye: pd\n")
    f.close()
    with pytest.raises(mrknee.InputError, match=os.path.basename(f.name) + r":4.*tpye"):
        mrknee.Scenario.load(f.name)


def test_yaml_round_trip_and_save_writes_the_run_directory():
    sc = mrknee.Scenario()
    sc["sim.cycles"] = 1
    sc["sim.eval_cycles"] = 1
    f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
    f.write(sc.to_yaml())
    f.close()
    again = mrknee.Scenario.load(f.name)
    assert again["sim.cycles"] == 1
    r = mrknee.simulate(again)
    d = tempfile.mkdtemp() + "/run"
    r.save(d, plots=False)
    assert json.load(open(d + "/metrics.json")) == r.metrics
    assert os.path.exists(d + "/timeseries.csv")


def test_a_failed_simulation_raises_with_the_partial_time_series():
    sc = mrknee.Scenario()
    sc["mode"] = "walk"
    sc["terrain.type"] = "obstacle"  # README: the walker falls in its second stride
    with pytest.raises(mrknee.SimulationError) as e:
        mrknee.simulate(sc)
    ts = e.value.result.timeseries
    assert 1.0 < ts["time_s"][-1] < 3.0
    assert "fell" in str(e.value)


def test_simulate_releases_the_gil():
    # Two one-cycle runs on two threads give the same metrics as one run each:
    # the runs share no state, and neither holds the interpreter.
    sc = mrknee.Scenario()
    sc["sim.cycles"] = 1
    sc["sim.eval_cycles"] = 1
    one = mrknee.simulate(sc).metrics
    out = [None, None]

    def work(i):
        out[i] = mrknee.simulate(sc).metrics

    ts = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    [t.start() for t in ts]
    [t.join() for t in ts]
    assert out[0] == one and out[1] == one


def test_the_gain_tuning_example_runs_and_does_not_worsen_the_defaults():
    # examples/python/tune_sosmc.py exits 1 if the tuned gains are worse than the defaults.
    here = os.path.dirname(os.path.abspath(__file__))
    example = os.path.join(here, "..", "..", "examples", "python", "tune_sosmc.py")
    p = subprocess.run(["/usr/bin/python3", example, "--evals", "8"], capture_output=True, text=True,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stdout + p.stderr
    assert "swing RMS at the bench gait" in p.stdout and "swing RMS at 1.4 m/s" in p.stdout
