"""Walking results from Python (issue 25, item 1): to_pandas() gives
timeseries.csv's table, gait_event an aligned column, for a complete walk and
for the partial result of one that fell. (Main already passes these: since
issue 24, Result.timeseries comes from the file's own column table,
io/timeseries_columns.h, whose gait_event has a cell per row; they keep it so.)"""
import os
import tempfile

import pandas
import pytest

import mrknee


def _walk(**keys):
    sc = mrknee.Scenario()
    sc["mode"] = "walk"
    sc["sim.cycles"] = 3
    sc["sim.eval_cycles"] = 1
    for k, v in keys.items():
        sc[k.replace("__", ".")] = v
    return sc


def test_a_walks_to_pandas_is_its_timeseries_csv():
    r = mrknee.simulate(_walk())
    df = r.to_pandas()
    out = tempfile.mkdtemp(prefix="mrknee_py_walk_")
    r.save(out + "/run", plots=False)
    csv = pandas.read_csv(out + "/run/timeseries.csv", keep_default_na=False)
    assert list(df.columns) == list(csv.columns)
    assert len(df) == len(csv) == len(r.timeseries["time_s"])
    assert list(df["gait_event"]) == list(csv["gait_event"])
    assert df["gait_event"].nunique() > 1  # the load sensor's events, not one constant
    # The file's 6 decimals of the run's doubles (io/timeseries_columns.cpp).
    assert (df["hip_x_m"] - csv["hip_x_m"]).abs().max() <= 5e-7


def test_a_fallen_walks_partial_result_to_pandas():
    with pytest.raises(mrknee.SimulationError) as e:
        mrknee.simulate(_walk(terrain__type="obstacle"))  # README: falls in its second stride
    r = e.value.result
    df = r.to_pandas()
    assert len(df) == len(r.timeseries["time_s"])
    assert "gait_event" in df.columns and df["gait_event"].map(type).eq(str).all()
    out = tempfile.mkdtemp(prefix="mrknee_py_fell_")
    r.save(out + "/run", plots=False)
    csv = pandas.read_csv(out + "/run/timeseries.csv", keep_default_na=False)
    assert len(df) == len(csv)
    assert list(df["gait_event"]) == list(csv["gait_event"].astype(str))
