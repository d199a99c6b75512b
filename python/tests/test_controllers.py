"""Bring your own controller (issue 26): a Python function or object in the
sampled loop (simulate's and sweep's controller=), and the C plugin through the
scenario keys."""
import csv
import math
import os
import threading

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
             "body_weight_n", "gait_event", "damper_state", "shank_rad", "shank_d"}
    assert names <= set(dir(seen[0]))
    assert seen[0].t_s == 0.0 and seen[1].t_s == pytest.approx(1e-3, abs=1e-12)
    assert seen[5].shank_rad == seen[5].thigh_rad - seen[5].knee_rad
    assert not seen[5].has_load  # the bench has no pylon


def test_the_measurement_carries_the_bouc_wen_state_the_built_in_laws_inverse_reads():
    states = []

    def f(m):
        states.append((m.damper_state.y_mm, m.damper_state.z_mm))
        return 0.5

    sc = mrknee.Scenario({"damper.model": "bouc-wen", "sim.cycles": 1, "sim.eval_cycles": 1})
    r = mrknee.simulate(sc, controller=f)
    # The run starts the states as a fresh damper test (actuators/damper_element.h):
    # y at the piston, x = length - damper.ref_length_mm, and z = 0.
    x0 = r.timeseries["damper_length_mm"][0] - sc["damper.ref_length_mm"]
    assert states[0][0] == pytest.approx(x0, abs=1e-9) and states[0][1] == 0.0
    assert max(abs(z) for _, z in states) > 0.0  # the hysteresis variable moves
    states.clear()
    mrknee.simulate(mrknee.Scenario({"sim.cycles": 1, "sim.eval_cycles": 1}), controller=f)
    assert set(states) == {(0.0, 0.0)}  # a law without memory: zero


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


# ---- sweep(controller=): every condition with its own copy of the controller ----

# One bench cycle at three sample rates: three short runs, told apart by m.dt_s.
RATES = {"set": {"sim.cycles": 1, "sim.eval_cycles": 1}, "grid": {"controller.rate_hz": [500, 1000, 2000]}}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_a_sweep_with_a_python_pd_gives_the_built_in_pds_metrics(tmp_path):
    builtin = dict(RATES, set=dict(RATES["set"], **{"controller.type": "pd"}))
    mrknee.sweep(builtin, jobs=2, out=tmp_path / "pd", plots=False)
    mrknee.sweep(RATES, jobs=2, out=tmp_path / "python", plots=False, controller=pd)
    want, got = read_csv(tmp_path / "pd" / "results.csv"), read_csv(tmp_path / "python" / "results.csv")
    assert [r["status"] for r in want] == ["ok"] * 3 and [r["status"] for r in got] == ["ok"] * 3
    # The file says what ran: one more column, after the swept keys.
    assert list(got[0]) == list(want[0])[:2] + ["controller"] + list(want[0])[2:]
    assert {r["controller"] for r in got} == {"Python controller"}
    numbers = [k for k in want[0] if k not in ("condition", "status", "error") and want[0][k] != ""]
    assert "swing_rms_error_deg" in numbers
    # As for simulate: the same doubles in the same order, so equal to the bit
    # in practice; 1e-9 is the bound.
    for w, g in zip(want, got):
        for k in numbers:
            assert float(g[k]) == pytest.approx(float(w[k]), rel=0, abs=1e-9), (w["condition"], k)
    # A directory holds the conditions of one controller: the built-in sweep's is refused.
    with pytest.raises(mrknee.InputError, match="holds the results of a different sweep"):
        mrknee.sweep(RATES, out=tmp_path / "python", resume=True, plots=False)


FIRST_SAMPLES = []  # per copy: (its calls before its first sample, its resets then); appended under the GIL


class SampleClock:
    """Counts its samples in self and refuses a sample that is not the next of
    its own run: a copy shared by two runs, at once or one after the other,
    sees a second clock."""

    def __init__(self):
        self.calls = 0
        self.resets = 0

    def reset(self):
        self.resets += 1

    def __call__(self, m):
        if self.calls == 0 or m.t_s == 0:
            FIRST_SAMPLES.append((self.calls, self.resets))
        if abs(m.t_s - self.calls * m.dt_s) > 1e-9:
            raise RuntimeError("sample %d at t = %r s: another run's" % (self.calls, m.t_s))
        self.calls += 1
        return 0.0


def test_each_condition_runs_its_own_fresh_copy_and_the_callers_object_is_untouched(tmp_path):
    FIRST_SAMPLES.clear()
    c = SampleClock()
    t = mrknee.sweep(RATES, jobs=2, out=tmp_path / "s", plots=False, table="numpy", controller=c)
    assert list(t["status"]) == ["ok"] * 3, list(t["error"])
    assert FIRST_SAMPLES == [(0, 1)] * 3  # three copies, each at zero, each reset once before its run
    assert (c.calls, c.resets) == (0, 0)


def fails_at_two_rates(m):
    """NaN in the 500 Hz condition and an exception in the 2 kHz one, from 0.25 s on."""
    if m.t_s < 0.25:
        return 0.0
    if m.dt_s > 1.5e-3:
        return math.nan
    if m.dt_s < 0.75e-3:
        raise ZeroDivisionError("boom")
    return 0.0


def test_a_controller_that_fails_in_one_condition_fails_that_condition_alone(tmp_path):
    t = mrknee.sweep(RATES, jobs=2, out=tmp_path / "s", plots=False, table="numpy", controller=fails_at_two_rates)
    assert list(t["status"]) == ["failed", "ok", "failed"]
    assert not math.isnan(t["swing_rms_error_deg"][1]) and math.isnan(t["swing_rms_error_deg"][0])
    # The failure text is simulate's for the same scenario, as for any failing simulation in a sweep.
    for condition, rate, words in ((0, 500, "returned nan A"), (2, 2000, "ZeroDivisionError: boom")):
        sc = mrknee.Scenario(dict(RATES["set"], **{"controller.rate_hz": rate}))
        with pytest.raises(mrknee.SimulationError) as e:
            mrknee.simulate(sc, controller=fails_at_two_rates)
        assert words in str(e.value) and "at t = 0.25 s: the controller failed" in str(e.value)
        # (Its first line: pybind11 adds the Python stack, which differs below the controller's frame.)
        assert t["error"][condition].split("\n")[0] == "simulation failed " + str(e.value).split("\n")[0]


def test_resume_and_shards_with_a_controller_give_the_uninterrupted_sweeps_file(tmp_path):
    whole = tmp_path / "whole"
    mrknee.sweep(RATES, jobs=2, out=whole, plots=False, controller=SampleClock())

    def stop(done, total, ok):
        raise KeyboardInterrupt("enough")

    with pytest.raises(KeyboardInterrupt):
        mrknee.sweep(RATES, jobs=1, out=tmp_path / "stopped", plots=False, controller=SampleClock(), progress=stop)
    assert os.listdir(tmp_path / "stopped" / "conditions") == ["0.json"]
    mrknee.sweep(RATES, jobs=2, out=tmp_path / "stopped", resume=True, plots=False, controller=SampleClock())
    expected = (whole / "results.csv").read_bytes()
    assert (tmp_path / "stopped" / "results.csv").read_bytes() == expected
    for k in (1, 2):
        mrknee.sweep(RATES, out=tmp_path / "shards" / str(k), shard="%d/2" % k, plots=False, controller=SampleClock())
    mrknee.merge([tmp_path / "shards" / "1", tmp_path / "shards" / "2"], table="numpy")
    assert (tmp_path / "shards" / "results.csv").read_bytes() == expected


def test_a_sweeps_controller_that_is_not_callable_or_not_copyable_is_refused_up_front(tmp_path):
    with pytest.raises(mrknee.InputError, match="controller: expected a callable f\\(m\\) or None, found 3.0"):
        mrknee.sweep(RATES, out=tmp_path / "a", controller=3.0)
    unpicklable = SampleClock()
    unpicklable.lock = threading.Lock()
    with pytest.raises(mrknee.InputError, match="controller: copy.deepcopy.*sweep\\(\\) runs a copy per condition"):
        mrknee.sweep(RATES, out=tmp_path / "b", controller=unpicklable)
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()
