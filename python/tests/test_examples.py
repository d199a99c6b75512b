"""The examples in examples/python run and make what they say."""
import os
import subprocess
import tempfile

import numpy

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "..", "examples", "python")


def run(script, *args):
    p = subprocess.run(["/usr/bin/python3", os.path.join(EXAMPLES, script), *args], capture_output=True, text=True,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_the_walking_speed_sweep_plots_one_line_per_controller():
    out = tempfile.mkdtemp(prefix="mrknee_py_example_")
    text = run("walking_speed_sweep.py", "--out", out)
    table = text[text.index("RMS knee error over the evaluated stride"):]
    for controller in ("fsm", "pd-ct", "sosmc"):
        assert controller in table
    for speed in ("0.9", "1.3", "1.7"):
        assert "\n" + speed in table
    assert os.path.exists(os.path.join(out, "sweep", "results.csv"))
    from PIL import Image

    figure = numpy.asarray(Image.open(os.path.join(out, "knee_error_vs_speed.png")).convert("RGB"))
    assert figure.shape == (400, 1000, 3)
    assert (figure != 255).any(axis=2).mean() > 0.05  # axes, lines and labels drawn


def test_the_swing_strobe_is_saved_as_a_png():
    out = os.path.join(tempfile.mkdtemp(prefix="mrknee_py_example_"), "strobe.png")
    text = run("swing_strobe.py", "--out", out, "--instants", "6")
    assert "image 960 x 540, uint8" in text
    from PIL import Image

    image = numpy.asarray(Image.open(out).convert("RGB"))
    assert image.shape == (540, 960, 3)
    assert 0.02 < (image != 255).any(axis=2).mean() < 0.8


def test_the_python_pd_is_the_built_in_pd():
    text = run("python_pd.py")
    assert "largest metric difference 0\n" in text, text
    assert "differencing pd: swing RMS" in text
    assert "differencing pd at 1000 Hz: swing RMS" in text  # and equal to the run alone, or the example exits 1
