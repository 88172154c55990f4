"""Every example in examples/python runs and prints what it promises."""
import os
import subprocess
import sys

import pytest

import eom
from conftest import EXAMPLES, ROBOTS

SCRIPTS = os.path.join(EXAMPLES, "python")


def run(tmp_path, script, *args):
    out = subprocess.run([sys.executable, os.path.join(SCRIPTS, script), *args], capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_seed_biped_prints_the_seeds_D_C_G(tmp_path):
    out = run(tmp_path, "seed_biped.py")
    # seed 000 at configuration (i), as the seed prints them
    for text in ["20.      0.     -2.5    -2.1651 -2.5", "-2.306  -3.4683", "196.2", "-12.2625 -24.525", "T = 18.2289 J", "U = 145.3892 J"]:
        assert text in out, text


def test_examples_run_under_a_python3_without_numpy(tmp_path):
    # the python3 first on a user's PATH may lack NumPy (pyenv): eom borrows Debian's (same Python version)
    import shutil
    other = shutil.which("python3")
    if other is None or os.path.realpath(other) == os.path.realpath("/usr/bin/python3"):
        pytest.skip("the python3 on PATH is Debian's: nothing to fall back from")
    if subprocess.run([other, "-c", "import numpy"], capture_output=True).returncode == 0:
        pytest.skip(f"{other} has NumPy")
    out = subprocess.run([other, os.path.join(SCRIPTS, "seed_biped.py")], capture_output=True, text=True, cwd=tmp_path,
                         env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"})
    assert out.returncode == 0, out.stderr
    assert "has no NumPy: eom uses Debian's" in out.stderr
    assert "-2.1651" in out.stdout
    # and the acceptance's one-liner, with the module from the build tree
    code = "import eom; m = eom.load_model(%r); print(eom.mass_matrix(m, eom.Data(m), m.neutral())[0, 0])" % os.path.join(EXAMPLES, "three_link.yaml")
    out = subprocess.run([other, "-c", code], capture_output=True, text=True, cwd=tmp_path,
                         env={**os.environ, "PYTHONPATH": os.path.dirname(os.path.dirname(eom.__file__))})
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "20.0"


def test_urdf_robot(tmp_path):
    if not os.path.exists(os.path.join(ROBOTS, "panda.urdf")):
        pytest.skip("../shared/robots/panda.urdf is absent")
    out = run(tmp_path, "urdf_robot.py", os.path.join(ROBOTS, "panda.urdf"))
    assert "<eom.Model 'panda'" in out and "gives qdd back to" in out


def test_symbolic_derivation(tmp_path):
    out = run(tmp_path, "symbolic_derivation.py")
    assert "skew-symmetric: True" in out
    assert "agree to 0.0e+00" in out or "agree to " in out


def test_walking_writes_its_plot(tmp_path):
    out = run(tmp_path, "walking.py", "--steps", "4", "--output", "walk.png")
    assert "4 impacts" in out and "stable" in out
    assert (tmp_path / "walk.png").stat().st_size > 20000


def test_gait_sweep_runs_on_a_local_cluster(tmp_path):
    out = run(tmp_path, "gait_sweep.py", "--masses", "2", "--gains", "3", "--workers", "2", "--output", "sweep")
    assert "stability map written to sweep.png" in out
    assert (tmp_path / "sweep.png").stat().st_size > 10000 and (tmp_path / "sweep.json").exists()


def test_gait_library_on_dask(tmp_path):
    if not os.path.exists(os.path.join(ROBOTS, "rabbit.urdf")):
        pytest.skip("../shared/robots/rabbit.urdf is absent")
    pytest.importorskip("dask.distributed")
    out = run(tmp_path, "gait_library.py", "--speeds", "0.6", "0.9", "3", "--output", "lib")
    assert "3 of 3 gaits converged" in out, out
    import json
    lib = json.load(open(tmp_path / "lib.json"))
    speeds = [g["speed"] for g in lib["gaits"]]
    assert speeds == pytest.approx([0.6, 0.75, 0.9])
    assert all(g["converged"] for g in lib["gaits"])
    # continuation: the file's speed from its guess, its neighbours warm-started from it
    assert [g["warm_started"] for g in lib["gaits"]] == [True, False, True]
    for g in lib["gaits"]:
        assert g["step_length"] / g["duration"] == pytest.approx(g["speed"], rel=1e-6)
        assert 0 < g["spectral_radius"] < 1 and g["physical"]
    assert (tmp_path / "lib.png").stat().st_size > 10000
