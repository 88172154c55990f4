"""eom.optimize against the command line's eom optimize, warm starts, and
its result as NumPy arrays."""
import numpy as np
import pytest

import eom
from conftest import cli_json, example

KELLY = example("five_link_walking.yaml")


def test_optimize_equals_the_command_lines():
    opt = eom.optimize(KELLY, intervals=20)
    assert opt.converged, opt.status
    assert opt.cost == pytest.approx(263.70155, abs=1e-4)  # Kelly's J* is 263.69885; 20 intervals are 2.7e-3 above it
    phase = opt.phases[0]
    assert phase["q"].shape == (41, 7) and phase["u"].shape == (41, 4)
    assert phase["duration"] == pytest.approx(0.6)
    assert np.abs(phase["u"]).max() <= 100 + 1e-9
    ref = cli_json("optimize", KELLY)  # 100 intervals
    assert ref["cost"] == pytest.approx(263.69884582, rel=1e-6)


def test_a_warm_start_refines():
    coarse = eom.optimize(KELLY, intervals=10)
    fine = eom.optimize(KELLY, intervals=40, warm_start=coarse)
    cold = eom.optimize(KELLY, intervals=40)
    assert fine.converged and cold.converged
    assert fine.cost == pytest.approx(cold.cost, rel=1e-7)


def test_bad_input_raises():
    with pytest.raises(eom.InputError, match="no 'optimize:' section"):
        eom.optimize(example("compass_gait.yaml"))
    with pytest.raises(eom.ArgumentError, match="intervals"):
        eom.optimize(KELLY, intervals=0)


def test_rabbit_from_a_urdf_writes_a_controller_that_walks(tmp_path):
    import os
    from conftest import EXAMPLES, ROBOTS
    if not os.path.exists(os.path.join(ROBOTS, "rabbit.urdf")):
        pytest.skip("../shared/robots/rabbit.urdf is absent")
    system = eom.load_hybrid(os.path.join(EXAMPLES, "rabbit_walking.yaml"))
    path = str(tmp_path / "rabbit_gait.yaml")
    opt = eom.optimize(system, write_hybrid=path)
    assert opt.converged and opt.hybrid_file == path
    assert opt.speed == pytest.approx(0.75, abs=1e-8)
    assert 0.25 <= opt.duration <= 0.75 and opt.peak_torque <= 100 + 1e-6
    assert 0 < opt.cost_of_transport < 1
    g = eom.gait(path)
    assert g.period == pytest.approx(opt.duration, rel=5e-3) and g.stable
    # the file records the optimum; the gait says how far it is and why (the mesh of 10 intervals)
    assert g.optimum["intervals"] == 10 and g.optimum["period"] == pytest.approx(opt.duration, rel=1e-12)
    assert g.optimum["period_error"] == pytest.approx(abs(g.period - opt.duration) / opt.duration, rel=1e-9)
    assert not g.optimum["agrees"] and "10 intervals" in g.optimum["explanation"]
    assert eom.gait(os.path.join(EXAMPLES, "three_link_walking.yaml")).optimum is None
    # the file's own parameter: a slower gait, warm-started from this one
    slow = eom.optimize(system.with_parameters({"walking_speed": 0.6}), warm_start=opt)
    assert slow.converged and slow.speed == pytest.approx(0.6, abs=1e-8)
