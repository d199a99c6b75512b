"""Sweeps, gaits, damper laws, geometry and pictures from Python against the
command line's outputs (`mrknee sweep`, `gait show`, `damper curve`, `geometry`,
`render`) and the library's own values."""
import csv
import io
import os
import subprocess
import tempfile

import numpy
import pytest

import mrknee

BINARY = os.environ["MRKNEE_BINARY"]
SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

# Two controllers at two sample rates, one cycle each: 4 short runs.
SWEEP = {"set": {"sim.cycles": 1, "sim.eval_cycles": 1},
         "grid": {"controller.type": ["pd", "sosmc"], "controller.rate_hz": [500, 1000]}}
SWEEP_YAML = ("set: {sim.cycles: 1, sim.eval_cycles: 1}\n"
              "grid:\n  controller.type: [pd, sosmc]\n  controller.rate_hz: [500, 1000]\n")


def cli(*args, cwd=None):
    p = subprocess.run([BINARY, *args], capture_output=True, text=True, cwd=cwd)
    return p


def sweep_file(tmp):
    path = os.path.join(tmp, "rates.yaml")
    with open(path, "w") as f:
        f.write(SWEEP_YAML)
    return path


def read(path):
    with open(path, "rb") as f:
        return f.read()


def test_a_sweep_from_python_equals_the_command_lines_results_csv():
    tmp = tempfile.mkdtemp(prefix="mrknee_py_sweep_")
    path = sweep_file(tmp)
    p = cli("sweep", path, "--jobs", "2", "--quiet", "--no-plots", "--out", tmp + "/cli")
    assert p.returncode == 0, p.stderr
    expected = read(tmp + "/cli/results.csv")
    table = mrknee.sweep(path, jobs=2, out=tmp + "/file", plots=False, table="numpy")
    assert read(tmp + "/file/results.csv") == expected
    # The same sweep given as a dict writes the same file.
    mrknee.sweep(SWEEP, jobs=1, out=tmp + "/dict", plots=False)
    assert read(tmp + "/dict/results.csv") == expected
    # The table holds the file's values: numbers exactly, text as text.
    rows = list(csv.DictReader(io.StringIO(expected.decode())))
    assert list(table.keys()) == list(rows[0].keys())
    assert list(table["controller.type"]) == ["pd", "pd", "sosmc", "sosmc"]
    assert table["condition"].dtype == numpy.int64
    for name in ("swing_rms_error_deg", "rms_error_deg", "controller.rate_hz"):
        assert numpy.array_equal(table[name], numpy.array([float(r[name]) for r in rows])), name
    assert numpy.isnan(table["min_toe_clearance_mm"]).all()  # walking's metrics: empty on the bench
    assert list(table["status"]) == ["ok"] * 4
    frame = mrknee.sweep(path, out=tmp + "/file", resume=True, plots=False, table="pandas")
    assert list(frame["swing_rms_error_deg"]) == list(table["swing_rms_error_deg"])


def test_shards_merge_to_the_whole_and_resume_runs_only_what_is_missing():
    tmp = tempfile.mkdtemp(prefix="mrknee_py_shards_")
    whole = mrknee.sweep(SWEEP, out=tmp + "/whole", plots=False, table="numpy")
    for k in (1, 2):
        part = mrknee.sweep(SWEEP, out=tmp + "/out/%d" % k, shard=(k, 2), plots=False, table="numpy")
        assert list(part["condition"]) == [c for c in range(4) if c % 2 == k - 1]
    merged = mrknee.merge([tmp + "/out/1", tmp + "/out/2"], table="numpy")
    assert read(tmp + "/out/results.csv") == read(tmp + "/whole/results.csv")
    assert numpy.array_equal(merged["swing_rms_error_deg"], whole["swing_rms_error_deg"])
    with pytest.raises(mrknee.InputError, match="conditions are missing"):
        mrknee.merge([tmp + "/out/1"], out=tmp + "/half.csv")
    assert not os.path.exists(tmp + "/half.csv")

    # A progress callback that raises stops the sweep after the condition it was told of.
    def stop(done, total, ok):
        assert total == 4 and ok
        raise KeyboardInterrupt("enough")

    with pytest.raises(KeyboardInterrupt, match="enough"):
        mrknee.sweep(SWEEP, out=tmp + "/stopped", jobs=1, plots=False, progress=stop)
    assert os.listdir(tmp + "/stopped/conditions") == ["0.json"]
    # The directory holds a sweep: refused without resume or force, as the command line refuses it.
    with pytest.raises(mrknee.InputError, match="holds a sweep already"):
        mrknee.sweep(SWEEP, out=tmp + "/stopped", plots=False)
    calls = []
    mrknee.sweep(SWEEP, out=tmp + "/stopped", resume=True, plots=False, progress=lambda *a: calls.append(a))
    assert [c[:2] for c in calls] == [(1, 3), (2, 3), (3, 3)]
    assert read(tmp + "/stopped/results.csv") == read(tmp + "/whole/results.csv")


def test_bad_sweeps_raise_input_error_naming_the_key_and_write_nothing():
    tmp = tempfile.mkdtemp(prefix="mrknee_py_bad_")
    with pytest.raises(mrknee.InputError, match=r"key controller\.typo: unknown key \(did you mean controller\.type\?\)"):
        mrknee.sweep({"grid": {"controller.typo": ["pd"]}}, out=tmp + "/a")
    with pytest.raises(mrknee.InputError, match=r"rates\.yaml:4: key controller\.rate_hz: expected a number in \[1, 100000\], found -5"):
        path = sweep_file(tmp)
        with open(path, "w") as f:
            f.write(SWEEP_YAML.replace("500", "-5"))
        mrknee.sweep(path, out=tmp + "/b")
    with pytest.raises(mrknee.InputError, match="--shard 3/2"):
        mrknee.sweep(SWEEP, out=tmp + "/c", shard="3/2")
    with pytest.raises(mrknee.InputError, match="jobs"):
        mrknee.sweep(SWEEP, out=tmp + "/d", jobs=0)
    assert sorted(os.listdir(tmp)) == ["rates.yaml"]


def test_gait_equals_gait_show():
    for name, speed, incline in (("library", 1.3, 5.0), ("camargo2021-normal", 1.16, 0.0)):
        p = cli("gait", "show", name, "--speed", str(speed), "--incline", str(incline))
        assert p.returncode == 0, p.stderr
        rows = list(csv.DictReader(io.StringIO(p.stdout)))
        g = mrknee.gait(name, speed=speed, incline=incline)
        assert list(g.columns().keys()) == list(rows[0].keys())
        for column, values in g.columns().items():
            printed = numpy.array([float(r[column]) for r in rows])
            assert numpy.abs(values - printed).max() <= 5e-5, column  # printed with 4 decimals
        assert p.stderr.startswith("%s: stride %.3f s" % (g.name, g.stride_s))
    at = mrknee.gait("library", speed=1.3, percent=numpy.array([[10.0, 62.5]]))
    assert at.knee_flexion_deg.shape == (1, 2)
    # In gait()'s words (issue 25): its argument, not a scenario key or a function of the library.
    with pytest.raises(mrknee.InputError, match=r"^library: speed 3 m/s is outside the data range") as e:
        mrknee.gait("library", speed=3.0)
    assert "gaitFor" not in str(e.value) and "key gait." not in str(e.value)


def damper_curve(*args):
    p = cli("damper", "curve", "--currents", "0,0.8,2", "--cycles", "1", "--samples", "40", *args)
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader(io.StringIO(p.stdout)))
    return {k: numpy.array([float(r[k]) for r in rows]) for k in rows[0]}


@pytest.mark.parametrize("model", ["sigmoid", "bingham"])
def test_damper_force_equals_damper_curve_and_its_inverse_returns_the_current(model):
    c = damper_curve("--model", model)
    sc = mrknee.Scenario()
    sc["damper.model"] = model
    f = mrknee.damper_force(c["current_A"], c["displacement_mm"], c["velocity_mm_s"], sc)
    # The command prints x and v with 9 significant digits, and evaluates at the unrounded ones.
    assert numpy.allclose(f, c["force_N"], rtol=1e-6, atol=1e-6)
    assert not numpy.allclose(mrknee.damper_force(c["current_A"], c["displacement_mm"], c["velocity_mm_s"]), f) \
        or model == "sigmoid"
    # Broadcasting: one displacement and velocity, several currents.
    i = numpy.linspace(0.1, 1.9, 7)
    f = mrknee.damper_force(i, 5.0, 80.0, sc)
    assert f.shape == (7,) and numpy.all(numpy.diff(f) > 0)  # more current, more force when lengthening
    back, reachable = mrknee.damper_current(f, 5.0, 80.0, sc)
    assert numpy.allclose(back, i, atol=1e-9) and reachable.all()
    beyond, reachable = mrknee.damper_current(f[-1] * 10, 5.0, 80.0, sc)
    assert beyond == sc["damper.i_max_a"] and not reachable


def test_damper_bad_input_raises_input_error():
    sc = mrknee.Scenario()
    sc["damper.model"] = "bouc-wen"
    with pytest.raises(mrknee.InputError, match="damper.model"):
        mrknee.damper_force(1.0, 0.0, 10.0, sc)
    with pytest.raises(ValueError):
        mrknee.damper_force([1.0, 2.0], [0.0, 1.0, 2.0], 10.0)  # shapes that do not broadcast


def test_geometry_equals_the_geometry_command():
    tmp = tempfile.mkdtemp(prefix="mrknee_py_geo_")
    variants = os.path.join(SOURCE, "examples", "geometry", "variants.yaml")
    p = cli("geometry", variants, "--quiet", "--force", "--out", tmp)  # mkdtemp made it: --force writes into it
    assert p.returncode == 0, p.stderr
    with pytest.warns(UserWarning, match="long-knee-link"):
        summary, curves = mrknee.geometry_variants(variants, table="numpy")
    rows = list(csv.DictReader(open(tmp + "/geometry.csv")))
    assert list(summary["name"]) == [r["name"] for r in rows]
    for column in ("stroke_needed_mm", "moment_arm_30deg_mm", "max_braking_torque_imax_Nm"):
        assert numpy.array_equal(summary[column], [float(r[column]) for r in rows]), column
    assert len(curves["y"]) == sum(1 for _ in open(tmp + "/curves.csv")) - 1
    # The linkage of the seed at 10, 30, 60 deg: the arms the command's table gives (4 decimals).
    g = mrknee.geometry(knee_deg=[10.0, 30.0, 60.0])
    seed = rows[0]
    for k, deg in enumerate((10, 30, 60)):
        assert abs(g["moment_arm_mm"][k] - float(seed["moment_arm_%ddeg_mm" % deg])) <= 5e-5
    # d = lCD lCB sin(psi) / l (seed eq. 11) and the law of cosines (eq. 3).
    d = mrknee.geometry()
    psi = numpy.radians(d["knee_deg"])
    length = numpy.sqrt(45.0 ** 2 + 240.0 ** 2 - 2 * 45.0 * 240.0 * numpy.cos(psi))
    assert numpy.allclose(d["damper_length_mm"], length, atol=1e-9)
    assert numpy.allclose(d["moment_arm_mm"], 45.0 * 240.0 * numpy.sin(psi) / length, atol=1e-9)


def test_render_returns_the_command_lines_picture():
    sc = mrknee.Scenario()
    sc["sim.cycles"] = 1
    sc["sim.eval_cycles"] = 1
    r = mrknee.simulate(sc)
    img = mrknee.render(r, strobe=5, width=320, height=180)
    assert img.shape == (180, 320, 3) and img.dtype == numpy.uint8
    drawn = (img != 255).any(axis=2).mean()  # white background
    assert 0.02 < drawn < 0.8
    # The command line's strobe of the same scenario, pixel for pixel.
    tmp = tempfile.mkdtemp(prefix="mrknee_py_render_")
    p = cli("render", "--set", "sim.cycles=1", "--set", "sim.eval_cycles=1", "--strobe", "5", "--width", "320",
            "--height", "180", "--quiet", "--out", tmp + "/strobe.png", cwd=tmp)
    assert p.returncode == 0, p.stderr
    from PIL import Image

    assert numpy.array_equal(numpy.asarray(Image.open(tmp + "/strobe.png").convert("RGB")), img)
    frame = mrknee.render(r, at_percent=70, width=200, height=100, overlay=False, ghost=False)
    assert frame.shape == (100, 200, 3) and (frame != 255).any()
    with pytest.raises(mrknee.InputError, match="at_percent"):
        mrknee.render(r, at_percent=150)
    with pytest.raises(mrknee.InputError, match="camera view|view"):
        mrknee.render(r, view="sideways")
