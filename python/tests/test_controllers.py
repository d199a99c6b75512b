"""Bring your own controller (issue 26): a Python function or object in the
sampled loop (simulate's controller=), and the C plugin through the scenario keys."""
import math
import os

import pytest

import mrknee

BINARY = os.environ["MRKNEE_BINARY"]
# The example plugin (examples/plugin/CMakeLists.txt) beside the build's program.
SOSMC_PLUGIN = os.path.join(os.path.dirname(BINARY), "examples", "plugin", "libmrknee_sosmc_plugin.so")


def pd(m, kp=30.0, kd=1.0):
    """controllers/tracking_laws.cpp's PdLaw with the default gains (biomech/scenario.h)."""
    return {"torque_nm": kp * (m.shank_ref_rad - m.shank_rad) + kd * (m.shank_ref_d - m.shank_d)}


def test_a_python_pd_gives_the_built_in_pds_metrics():
    sc = mrknee.Scenario({"controller.type": "pd"})
    builtin = mrknee.simulate(sc)
    mine = mrknee.simulate(mrknee.Scenario(), controller=pd)
    assert builtin.metrics.keys() == mine.metrics.keys()
    # Python's floats are the same IEEE doubles and the same two products and a
    # sum, so the runs agree to the bit; 1e-9 is the bound.
    for k, v in builtin.metrics.items():
        if isinstance(v, float):
            assert mine.metrics[k] == pytest.approx(v, rel=0, abs=1e-9), k
        else:
            assert mine.metrics[k] == v, k
    assert (mine.timeseries["current_cmd_A"] == builtin.timeseries["current_cmd_A"]).all()


def test_a_current_is_clamped_and_recorded_as_a_built_in_current_laws():
    builtin = mrknee.simulate(mrknee.Scenario({"controller.type": "constant", "controller.constant.current_a": 0.5}))
    mine = mrknee.simulate(mrknee.Scenario(), controller=lambda m: 0.5)
    assert mine.metrics == builtin.metrics
    over = mrknee.simulate(mrknee.Scenario(), controller=lambda m: 7.0)  # a 2 A coil
    assert set(over.timeseries["current_cmd_A"]) == {2.0}


class Counter:
    """A stateful controller: samples since the last reset()."""

    def __init__(self):
        self.samples = 0
        self.resets = 0

    def reset(self):
        self.samples = 0
        self.resets += 1

    def __call__(self, m):
        self.samples += 1
        return 0.0


def test_an_objects_reset_comes_before_each_run():
    c = Counter()
    mrknee.simulate(mrknee.Scenario(), controller=c)
    r = mrknee.simulate(mrknee.Scenario(), controller=c)
    assert c.resets == 2
    assert c.samples == len(r.timeseries["time_s"])  # the second run's samples alone


def test_the_measurement_has_the_structs_fields():
    seen = []

    def f(m):
        seen.append(m)  # a copy: it stays as it was at its sample
        return 0.0

    mrknee.simulate(mrknee.Scenario(), controller=f)
    names = {"t_s", "dt_s", "gait_percent", "thigh_rad", "thigh_d", "thigh_dd", "knee_rad", "knee_d", "shank_ref_rad",
             "shank_ref_d", "shank_ref_dd", "hip_ax", "hip_ay", "has_load", "pylon_axial_n", "pylon_moment_nm",
             "body_weight_n", "gait_event", "shank_rad", "shank_d"}
    assert names <= set(dir(seen[0]))
    assert seen[0].t_s == 0.0 and seen[1].t_s == pytest.approx(1e-3, abs=1e-12)
    assert seen[5].shank_rad == seen[5].thigh_rad - seen[5].knee_rad
    assert not seen[5].has_load  # the bench has no pylon


@pytest.mark.parametrize("fails_with, words", [
    (lambda m: (_ for _ in ()).throw(ZeroDivisionError("boom")), "ZeroDivisionError: boom"),
    (lambda m: math.nan, "returned nan A"),
    (lambda m: {"torque_nm": math.nan}, "returned nan N m"),
    (lambda m: "0.5", "expected a float"),
    (lambda m: {"current": 1.0}, "expected a float"),
])
def test_a_failing_controller_ends_the_run_with_its_time_and_the_partial_result(fails_with, words):
    def f(m):
        return fails_with(m) if m.t_s >= 0.5 else 0.0

    with pytest.raises(mrknee.SimulationError) as e:
        mrknee.simulate(mrknee.Scenario(), controller=f)
    assert "at t = 0.5 s: the controller failed" in str(e.value)
    assert words in str(e.value)
    r = e.value.result
    assert not r.complete
    assert len(r.timeseries["time_s"]) == 500  # 0 to 0.499 s at 1 kHz


def test_a_controller_that_is_not_callable_is_refused_up_front():
    with pytest.raises(mrknee.InputError, match="controller: expected a callable"):
        mrknee.simulate(mrknee.Scenario(), controller=3.0)


def test_the_c_plugin_runs_from_python_as_the_built_in_sosmc():
    builtin = mrknee.simulate(mrknee.Scenario())
    sc = mrknee.Scenario({"controller.type": "plugin", "controller.plugin.path": SOSMC_PLUGIN})
    assert mrknee.simulate(sc).metrics == builtin.metrics
    sc["controller.plugin.path"] = SOSMC_PLUGIN + ".missing"
    with pytest.raises(mrknee.InputError, match="controller.plugin.path"):
        mrknee.simulate(sc)
