"""eom.simulate and eom.gait against the command line's eom simulate and
eom gait; hybrid systems pickle with their gains; with_parameters."""
import pickle

import numpy as np
import pytest

import eom
from conftest import cli_json, example

WALKING = example("three_link_walking.yaml")


def test_gait_equals_the_command_lines():
    g = eom.gait(WALKING)
    ref = cli_json("gait", WALKING)
    np.testing.assert_allclose(g.z, ref["fixed_point"], atol=1e-12)
    assert g.period == pytest.approx(ref["period"], abs=1e-12)
    assert g.speed == pytest.approx(0.920635, abs=1e-6)  # the walking issue's figure
    assert g.spectral_radius == pytest.approx(0.8566, abs=1e-4)
    np.testing.assert_allclose(np.sort(np.abs(g.eigenvalues)), np.sort([abs(complex(*e)) for e in ref["eigenvalues"]]), atol=1e-9)
    assert g.stable and g.section == ref["section"]


def test_simulation_equals_the_command_lines():
    run = eom.simulate(WALKING, steps=3)
    ref = cli_json("simulate", WALKING, "--steps", "3")
    assert len(run.events) == 3
    np.testing.assert_allclose([e.t for e in run.events], [e["t"] for e in ref["steps"]], atol=1e-12)
    np.testing.assert_allclose(run.events[0].q, ref["steps"][0]["q"], atol=1e-12)
    np.testing.assert_allclose(run.events[0].qd_minus, ref["steps"][0]["qd_minus"], atol=1e-12)
    assert len(run.t) == ref["samples"] and run.t_final == pytest.approx(ref["t_final"], abs=1e-12)
    assert run.q.shape == (len(run.t), 5) and run.u.shape == (len(run.t), 2)
    assert np.isfinite(run.y).all() and np.abs(run.y).max() < 1e-6  # the HZD outputs stay on the zero dynamics
    # each impact: the relabelled state starts the next step
    e = run.events[0]
    k = int(np.searchsorted(run.t, e.t, side="right"))
    assert run.domain[k] == e.to_domain


def test_hybrid_systems_pickle_with_their_gains():
    system = eom.load_hybrid(WALKING)
    system.set_controller_gains(0, epsilon=0.25)
    copy = pickle.loads(pickle.dumps(system))
    assert copy.controller(0)["epsilon"] == 0.25
    assert len(pickle.dumps(system)) < 20000  # the two files' text, not a model dump
    a, b = eom.gait(system), eom.gait(copy)
    np.testing.assert_array_equal(a.z, b.z)  # the same numbers: the same sources, the same gains
    assert a.spectral_radius == b.spectral_radius
    assert a.spectral_radius > 1  # a slow controller (epsilon 0.25) destabilises the gait


def test_with_parameters_redesigns_for_the_new_model():
    system = eom.load_hybrid(WALKING)
    heavy = system.with_parameters({"m_torso": 20})
    assert heavy.model.total_mass() == pytest.approx(system.model.total_mass() + 10)
    assert heavy.parameters == {"m_torso": 20}
    # impact invariance chose new Bezier coefficients for the heavier torso
    assert not np.allclose(heavy.controller()["bezier_alpha"], system.controller()["bezier_alpha"])
    g = eom.gait(heavy)
    assert g.stable and g.spectral_radius == pytest.approx(0.865, abs=2e-3)


def test_bad_input_raises():
    with pytest.raises(eom.InputError, match="missing.yaml"):
        eom.load_hybrid("missing.yaml")
    system = eom.load_hybrid(WALKING)
    with pytest.raises(eom.ArgumentError, match="did you mean 'epsilon'"):
        system.set_controller_gains(0, epsilonn=0.1)
    with pytest.raises(eom.ArgumentError, match="positive"):
        system.set_controller_gains(0, epsilon=-1)
    with pytest.raises(eom.ArgumentError, match="no domain"):
        system.controller("double_support")
    with pytest.raises(eom.ArgumentError, match="q0 has 2 values"):
        eom.simulate(system, q0=[0, 0])
    with pytest.raises(eom.InputError, match="m_torsoo"):
        system.with_parameters({"m_torsoo": 3})
    fall = system.with_parameters({"m_torso": 3})
    with pytest.raises((eom.ArgumentError, eom.IntegrationError)):
        eom.gait(fall)  # no gait: it falls
