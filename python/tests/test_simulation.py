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


def test_with_bezier_replaces_a_domains_coefficients_and_survives_pickling():
    system = eom.load_hybrid(WALKING)
    alpha = np.array(system.controller()["bezier_alpha"])
    changed = alpha.copy()
    changed[0, 2] += 0.02  # the torso's third coefficient: impact invariance keeps it
    changed[1, -1] = np.pi - 0.21  # the swing leg lands at 2 pi - theta-: on the ground
    wide = system.with_bezier(0, alpha=changed, theta_minus=np.pi + 0.21)
    c = wide.controller()
    assert c["bezier_alpha"][0][2] == pytest.approx(changed[0, 2], abs=1e-15)
    assert c["theta_minus"] == pytest.approx(np.pi + 0.21, abs=1e-15)
    assert system.controller()["bezier_alpha"][0][2] == pytest.approx(alpha[0, 2])  # the source is unchanged
    again = pickle.loads(pickle.dumps(wide.with_parameters({"m_torso": 10})))  # both kinds of change kept
    assert again.controller()["theta_minus"] == pytest.approx(np.pi + 0.21, abs=1e-15)
    assert again.parameters == {"m_torso": 10}
    g = eom.gait(wide)
    assert g.period != pytest.approx(eom.gait(system).period, rel=1e-6)  # a different gait
    with pytest.raises(eom.ArgumentError, match="2 rows"):
        system.with_bezier(0, alpha=np.zeros((1, 4)))
    with pytest.raises(eom.ArgumentError, match="no domain"):
        system.with_bezier("double_support", theta_minus=3.3)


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
    with pytest.raises(eom.GaitError):
        eom.gait(fall)  # no gait: it falls


def test_gait_reports_the_orbits_forces_and_clearance():
    g = eom.gait(WALKING)
    ref = cli_json("gait", WALKING)
    assert g.min_normal_force == pytest.approx(ref["min_normal_force"], rel=1e-9) and g.min_normal_force > 100
    assert 0 < g.max_friction_ratio < 1 and g.max_friction_ratio == pytest.approx(ref["max_friction_ratio"], rel=1e-9)
    # the kneeless swing foot dips 1.4 mm at mid-stance, inside the file's stated 2 mm
    assert -0.002 < g.min_clearance < 0 and g.violations == [] and g.stable


def test_a_run_that_physics_forbids_raises_or_warns(tmp_path):
    # the stance knee... the hip motor pulls the stance foot off the ground: the ground cannot pull
    path = tmp_path / "pull.yaml"
    path.write_text("model: %s\nground: {friction: inf}\n"
                    "domains:\n  - {name: stance, contacts: [foot1], controller: {type: torque, u: ['-300', '0']}}\n"
                    "initial: {q: [0, 1, pi, pi, 0], qd: [0, 0, 0, 0, 0]}\n" % example("three_link.yaml"))
    with pytest.raises(eom.PhysicsError, match="foot1: the normal force would be -") as e:
        eom.simulate(str(path), tf=1)
    assert e.value.check == "lift_off" and e.value.subject == "foot1" and 0 < e.value.t < 0.1 and e.value.worst < 0
    with pytest.warns(RuntimeWarning, match="lift_off"):
        run = eom.simulate(str(path), tf=0.2, checks="warn")
    assert run.warnings[0]["check"] == "lift_off" and run.warnings[0]["worst"] < 0
    # the forces the ground applies are in the trajectory: normal (y) force negative past the lift-off
    assert run.contact_force.shape == (len(run.t), 4) and run.contact_force[:, 1].min() < 0
    assert run.contact_height.shape == (len(run.t), 2) and run.contact_name == ["foot1", "foot2"]
    run = eom.simulate(str(path), tf=0.2, checks={"lift_off": "off"})
    assert run.warnings == [] and run.end == "tf"


def test_a_contact_free_gait_returns_or_raises(tmp_path):
    # a pendulum swinging through a guard: no contacts held (it crashed the interpreter before)
    path = tmp_path / "pendulum.yaml"
    path.write_text("model: %s\ndomains:\n  - {name: swing}\n"
                    "transitions:\n  - {from: swing, guard: {expression: th1, direction: rising}}\n"
                    "initial: {q: [0, 1, 0.3, 0], qd: [0, 0, 0, 0]}\n" % example("compass_biped.yaml"))
    with pytest.raises(eom.GaitError):
        eom.gait(str(path))  # the free hip falls: no periodic orbit, one line why


def test_keywords_are_the_command_lines_and_wrong_types_are_type_errors():
    with pytest.warns(DeprecationWarning, match="'t_final' is now 'tf'"):
        old = eom.simulate(WALKING, t_final=0.3, sample_dt=0.1)
    new = eom.simulate(WALKING, tf=0.3, dt=0.1)
    np.testing.assert_array_equal(old.t, new.t)
    with pytest.raises(TypeError, match="q0 must be a sequence of numbers"):
        eom.simulate(WALKING, q0="upright")
    with pytest.raises(TypeError, match="tf must be a number"):
        eom.simulate(WALKING, tf="long")
    with pytest.raises(eom.ArgumentError, match="steps must be a whole number"):
        eom.simulate(WALKING, steps=2.5)
    with pytest.raises(eom.ArgumentError, match="tf must be a finite time >= 0"):
        eom.simulate(WALKING, tf=-1)
    with pytest.raises(eom.ArgumentError, match="samples, beyond the budget"):
        eom.simulate(WALKING, tf=10, dt=1e-12)
    with pytest.raises(eom.ArgumentError, match="unknown check 'slipp'"):
        eom.simulate(WALKING, checks={"slipp": "off"})


def test_errors_name_the_users_files_and_a_tampered_pickle_reads_nothing_else():
    system = eom.load_hybrid(WALKING)
    with pytest.raises(eom.InputError) as e:
        system.with_parameters({"m_torsoo": 3})
    assert "eom-hybrid-" not in str(e.value) and e.value.file in (WALKING, example("three_link.yaml"))
    state = list(system.__getstate__())
    text = bytes(state[3]).decode()
    assert "model: three_link.yaml" in text
    state[3] = text.replace("model: three_link.yaml", "model: /etc/passwd").encode()
    tampered = eom.HybridSystem.__new__(eom.HybridSystem)
    with pytest.raises(eom.InputError, match="must be the one this system carries"):
        tampered.__setstate__(tuple(state))
