"""Issue 25 from Python: a Scenario that behaves as a mapping (item 14), numpy
and float values (15), merge of one directory (16), the damper laws' argument
checks (17), and messages in Python's words, every argument checked before any
work (8, 10). Each test failed on main before its change."""
import copy
import os
import pathlib
import pickle
import tempfile

import numpy
import pytest

import mrknee

ONE_CYCLE = {"sim.cycles": 1, "sim.eval_cycles": 1}


# ---- 14. Scenario as a mapping -------------------------------------------------------

def test_a_scenario_is_a_mapping_of_its_keys():
    sc = mrknee.Scenario()
    names = list(sc)
    assert names == mrknee.Scenario.keys() and len(sc) == len(names) > 100
    assert "controller.type" in sc and "controller.typo" not in sc and 3 not in sc
    assert sc.get("controller.type") == "sosmc" and sc.get("no.such.key", 7) == 7
    d = dict(sc)
    assert d["controller.type"] == "sosmc" and len(d) == len(sc)
    assert dict(sc.items()) == d and list(sc.values()) == [d[k] for k in names]
    assert mrknee.Scenario(d) == sc


def test_equality_copy_deepcopy_and_pickle():
    sc = mrknee.Scenario({"controller.type": "pd", "controller.rate_hz": 500})
    assert sc == mrknee.Scenario({"controller.rate_hz": 500, "controller.type": "pd"})
    assert sc != mrknee.Scenario()
    for other in (copy.copy(sc), copy.deepcopy(sc), pickle.loads(pickle.dumps(sc))):
        assert other == sc and other is not sc
        assert other.to_yaml() == sc.to_yaml()
    c = copy.copy(sc)
    c["controller.type"] = "smc"  # a copy, not a view
    assert sc["controller.type"] == "pd"
    with pytest.raises(TypeError):
        hash(sc)  # mutable, as dict


def test_repr_shows_what_differs_from_the_default():
    assert repr(mrknee.Scenario()) == "mrknee.Scenario()"
    sc = mrknee.Scenario()
    sc["controller.type"] = "pd"
    assert repr(sc) == "mrknee.Scenario({'controller.type': 'pd'})"


def test_load_takes_a_path_and_key_info_names_its_fields_as_the_readme():
    f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
    f.write("controller:\n  type: pd\n")
    f.close()
    assert mrknee.Scenario.load(pathlib.Path(f.name))["controller.type"] == "pd"
    info = {k["name"]: k for k in mrknee.Scenario.key_info()}
    assert set(info) == set(mrknee.Scenario.keys())
    assert info["controller.rate_hz"]["kind"] == "real" and "(Hz)" in info["controller.rate_hz"]["help"]
    assert "pd" in info["controller.type"]["choices"]


def test_input_error_has_a_docstring():
    assert mrknee.InputError.__doc__ and "key" in mrknee.InputError.__doc__
    assert issubclass(mrknee.InputError, ValueError)


# ---- 15. Values --------------------------------------------------------------------

def test_numpy_values_and_whole_floats_are_taken_and_none_is_refused_by_key():
    sc = mrknee.Scenario()
    sc["sim.cycles"] = 2.0
    assert sc["sim.cycles"] == 2
    sc["sim.cycles"] = numpy.int64(3)
    assert sc["sim.cycles"] == 3
    sc["controller.rate_hz"] = numpy.float32(500.0)
    assert sc["controller.rate_hz"] == 500.0
    sc["foot.heel_mm"] = numpy.array([-10.0, -60.0])
    assert sc["foot.heel_mm"] == [-10.0, -60.0]
    with pytest.raises(mrknee.InputError, match=r"key sim\.cycles: expected an integer"):
        sc["sim.cycles"] = 2.5
    with pytest.raises(mrknee.InputError, match=r"key controller\.rate_hz: expected a value, found None"):
        sc["controller.rate_hz"] = None


def test_numpy_values_in_a_sweep_dict():
    out = tempfile.mkdtemp(prefix="mrknee_py_np_") + "/s"
    spec = {"set": {"sim.cycles": numpy.int64(1), "sim.eval_cycles": 1.0},
            "grid": {"controller.rate_hz": numpy.array([500.0, 1000.0], dtype=numpy.float32),
                     "controller.type": ["pd"]}}
    t = mrknee.sweep(spec, out=out, jobs=numpy.int64(1), plots=False, table="numpy")
    assert list(t["controller.rate_hz"]) == [500.0, 1000.0]
    assert list(t["status"]) == ["ok", "ok"]
    with pytest.raises(mrknee.InputError, match=r"key controller\.rate_hz"):
        mrknee.sweep({"grid": {"controller.rate_hz": [None]}}, out=out + "-none", plots=False)
    assert not os.path.exists(out + "-none")


# ---- 16. merge of one directory ------------------------------------------------------

def test_merge_of_one_directory_given_as_a_string():
    tmp = tempfile.mkdtemp(prefix="mrknee_py_merge_")
    spec = {"set": ONE_CYCLE, "grid": {"controller.type": ["pd", "smc"]}}
    for k in (1, 2):
        mrknee.sweep(spec, out=tmp + "/s%d" % k, shard=(k, 2), plots=False)
    mrknee.sweep(spec, out=tmp + "/whole", plots=False)
    # One directory holding every condition: a str is that directory, not its characters.
    t = mrknee.merge(tmp + "/whole", out=tmp + "/one.csv", table="numpy")
    assert list(t["controller.type"]) == ["pd", "smc"]
    both = mrknee.merge([tmp + "/s1", pathlib.Path(tmp + "/s2")], out=tmp + "/both.csv", table="numpy")
    assert list(both["controller.type"]) == ["pd", "smc"]


# ---- 17. The damper laws' arguments ---------------------------------------------------

def test_damper_force_refuses_a_current_outside_the_coil_range_and_nan():
    i_max = mrknee.Scenario()["damper.i_max_a"]
    assert numpy.isfinite(mrknee.damper_force(i_max, 0.0, 10.0))
    with pytest.raises(mrknee.InputError, match=r"current_a: expected 0 to 2 A \(damper\.i_max_a\), found 2\.5 at index 1"):
        mrknee.damper_force([1.0, 2.5], 0.0, 10.0)
    with pytest.raises(mrknee.InputError, match=r"current_a"):
        mrknee.damper_force(-0.1, 0.0, 10.0)
    with pytest.raises(mrknee.InputError, match=r"v_mm_s: expected finite numbers, found nan at index 0"):
        mrknee.damper_force(1.0, 0.0, numpy.nan)
    with pytest.raises(mrknee.InputError, match=r"force_n: expected finite numbers"):
        mrknee.damper_current(numpy.nan, 0.0, 10.0)


def test_a_force_made_at_imax_is_reachable():
    # Over the stroke and velocities of the bench (MODEL.md: about +-25 mm, +-300 mm/s),
    # the force of Imax inverts to Imax and is reachable: no rounding above it.
    for model in ("sigmoid", "bingham"):
        sc = mrknee.Scenario({"damper.model": model})
        i_max = sc["damper.i_max_a"]
        x, v = numpy.meshgrid(numpy.linspace(-25, 25, 41), numpy.linspace(-300, 300, 61))
        x, v = x.ravel(), v.ravel()
        v = v[v != 0]  # at rest no current moves the force: 0 A is its answer
        x = x[: v.size]
        f = mrknee.damper_force(numpy.full(v.shape, i_max), x, v, sc)
        current, reachable = mrknee.damper_current(f, x, v, sc)
        assert reachable.all(), (model, x[~reachable][:3], v[~reachable][:3])
        assert numpy.allclose(current, i_max, rtol=1e-9), model


# ---- 8 and 10. Python's words, arguments before work ------------------------------------

def test_messages_speak_python_not_the_command_line():
    sc = mrknee.Scenario()
    with pytest.raises(mrknee.InputError) as e:
        sc["walk.body_mass_kg"] = ""
    assert "empty value" in str(e.value) and "section" not in str(e.value) and "--set" not in str(e.value)
    with pytest.raises(mrknee.InputError) as e:
        sc["name"] = ""
    assert "key name" in str(e.value) and "section" not in str(e.value) and "--set" not in str(e.value)
    with pytest.raises(mrknee.InputError) as e:
        sc["controller.rate_hz"] = -5
    assert str(e.value).startswith("key controller.rate_hz:"), str(e.value)


def test_save_over_a_directory_raises_input_error_in_python_words():
    r = mrknee.simulate(mrknee.Scenario(ONE_CYCLE))
    d = tempfile.mkdtemp(prefix="mrknee_py_save_")
    with pytest.raises(mrknee.InputError, match=r"overwrite=True") as e:
        r.save(d, plots=False)
    assert "--force" not in str(e.value)
    r.save(pathlib.Path(d), overwrite=True, plots=False)
    assert os.path.exists(d + "/metrics.json")
    with pytest.raises(mrknee.InputError) as e:
        mrknee.render(r, cycle=10)
    assert "--cycle" not in str(e.value) and "cycle 10" in str(e.value)


def test_sweep_arguments_are_checked_before_it_runs():
    out = tempfile.mkdtemp(prefix="mrknee_py_args_") + "/s"
    spec = {"set": ONE_CYCLE, "grid": {"controller.type": ["pd"]}}
    with pytest.raises(mrknee.InputError, match="table"):
        mrknee.sweep(spec, out=out, plots=False, table="polars")
    assert not os.path.exists(out)  # nothing ran, so the corrected call is not "holds a sweep already"
    mrknee.sweep(spec, out=out, plots=False, table="numpy")
    with pytest.raises(mrknee.InputError) as e:
        mrknee.sweep(spec, out=out, plots=False)
    assert "resume=True" in str(e.value) and "force=True" in str(e.value) and "--resume" not in str(e.value)
    with pytest.raises(mrknee.InputError, match=r"allow_large=True"):
        mrknee.sweep({"grid": {"controller.rate_hz": {"from": 100, "to": 1099, "step": 1},
                               "nominal.shank_mass_factor": {"from": 0.5, "to": 1.499, "step": 0.001}}},
                     out=out + "-large", plots=False)
    with pytest.raises(mrknee.InputError, match="table"):
        mrknee.merge(out, table="polars")
