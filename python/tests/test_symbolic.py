"""eom.derive: SymPy matrices equal to the command line's closed forms and
to the numeric library; eom.codegen's header."""
import json
import os
import subprocess

import numpy as np
import pytest
import sympy

import eom
from conftest import EOM, cli_json, example, robot


def cli_sympy(*args):
    return json.loads(subprocess.run([EOM, "derive", *args, "--format", "json"], capture_output=True, text=True, check=True).stdout)


def test_closed_forms_are_the_command_lines():
    path = example("three_link.yaml")
    eq = eom.derive(path, only=["D", "C", "G"])
    ref = cli_sympy(path, "--only", "D,C,G")
    assert eq.json == json.dumps(ref, indent=2) or json.loads(eq.json) == ref  # the very document the CLI writes
    names = {n: sympy.Symbol(n) for n in ref["coordinates"] + ref["velocities"]}
    for term in ["D", "C", "G"]:
        expected = sympy.Matrix([[sympy.sympify(e, locals=names) for e in row] for row in ref[term]]) \
            if isinstance(ref[term][0], list) else sympy.Matrix([sympy.sympify(e, locals=names) for e in ref[term]])
        assert isinstance(eq[term], sympy.MatrixBase)
        assert sympy.simplify(eq[term] - expected) == sympy.zeros(*expected.shape)
    assert [str(s) for s in eq.q] == ref["coordinates"]


def test_closed_forms_equal_the_numbers(rng):
    path = example("three_link.yaml")
    eq = eom.derive(path, only=["D", "Cqd", "G"])
    model = eom.load_model(path)
    data = eom.Data(model)
    f = sympy.lambdify(eq.q + eq.qd, [eq["D"], eq["Cqd"], eq["G"]], "numpy")
    for _ in range(5):
        q, qd = rng.uniform(-2, 2, 5), rng.uniform(-1, 1, 5)
        D, Cqd, G = f(*q, *qd)
        np.testing.assert_allclose(np.array(D, dtype=float), eom.compute_mass_matrix(model, data, q), atol=1e-12)
        np.testing.assert_allclose(np.array(Cqd, dtype=float).ravel(), eom.compute_coriolis_vector(model, data, q, qd), atol=1e-12)
        np.testing.assert_allclose(np.array(G, dtype=float).ravel(), eom.compute_gravity(model, data, q), atol=1e-11)


@pytest.mark.parametrize("path", [example("three_link.yaml"), example("two_link_arm.yaml")])
def test_closed_form_partials_equal_the_analytic_ones(path, rng):
    # eom derive --only dtau_dq,...: GiNaC's derivatives of the closed forms = the recursive partials;
    # the forward dynamics' (adj D / det D), at qdd the forward dynamics' = the library's at tau = ID(q, qd, qdd)
    terms = ["dtau_dq", "dtau_dv", "dG_dq", "dCqd_dq", "dCqd_dv", "dqdd_dq", "dqdd_dv", "dqdd_dtau"]
    eq = eom.derive(path, only=terms)
    model = eom.load_model(path)
    data = eom.Data(model)
    f = sympy.lambdify(eq.q + eq.qd + eq.qdd, [eq[t] for t in terms], "numpy")
    n = model.nv
    for _ in range(3):
        q, qd, qdd = rng.uniform(-2, 2, n), rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
        closed = [np.array(m, dtype=float) for m in f(*q, *qd, *qdd)]
        dq, dv = (x.copy() for x in eom.compute_inverse_dynamics_derivatives(model, data, q, qd, qdd))
        np.testing.assert_allclose(closed[0], dq, atol=1e-11)
        np.testing.assert_allclose(closed[1], dv, atol=1e-11)
        np.testing.assert_allclose(closed[2], eom.compute_gravity_derivatives(model, data, q), atol=1e-11)
        cq, cv = (x.copy() for x in eom.compute_coriolis_vector_derivatives(model, data, q, qd))
        np.testing.assert_allclose(closed[3], cq, atol=1e-11)
        np.testing.assert_allclose(closed[4], cv, atol=1e-11)
        assert np.abs(dq).max() > 0.1  # a state where the partials are not zero
        tau = eom.compute_inverse_dynamics(model, data, q, qd, qdd).copy()
        forward = [x.copy() for x in eom.compute_forward_dynamics_derivatives(model, data, q, qd, tau)]
        for got, expected in zip(closed[5:], forward):
            np.testing.assert_allclose(got, expected, atol=1e-10 * (1 + np.abs(expected).max()))


def test_kept_symbols_and_the_recursive_form_of_a_urdf_robot(rng):
    arm = eom.derive(example("two_link_arm.yaml"), only=["D"], keep_symbolic=["m2", "l1"])
    assert {str(s) for s in arm.parameters} == {"m2", "l1"}
    assert sympy.Symbol("m2") in arm["D"].free_symbols
    # UR5's recursive form: intermediates put back give the numeric D
    path = robot("ur5.urdf")
    eq = eom.derive(path, form="recursive", only=["D", "G"])
    assert len(eq.intermediates) > 10 and eq.notes  # the snapped-angle notes come back too
    model = eom.load_model(path)
    q = rng.uniform(-2, 2, model.nq)
    at = dict(zip(eq.q, q))
    values = {}
    for name, value in eq.intermediates:
        values[name] = float(value.subs(at).subs(values))
    D = np.array(eq["D"].subs(at).subs(values), dtype=float)
    np.testing.assert_allclose(D, eom.compute_mass_matrix(model, eom.Data(model), q), atol=1e-10)


def test_regressor_and_base_parameters():
    eq = eom.derive(example("two_link_arm.yaml"), regressor=True, base_parameters=True)
    # Khalil and Dombre's grouping: link 2's mass joins link 1's first moment (l1 = 1 m), 6 base parameters
    assert eq["beta"].shape == (6, 1) and eq["Y_base"].shape == (2, 6)
    assert sympy.simplify(eq["beta"][0] - sympy.Symbol("mx_link1") - sympy.Symbol("m_link2")) == 0
    y = eom.derive(example("two_link_arm.yaml"), regressor=True)
    assert y["Y"].shape == (2, 20) and y["pi"].shape == (20, 1)


def test_bad_requests_raise():
    with pytest.raises(eom.ArgumentError, match="did you mean 'D'"):
        eom.derive(example("three_link.yaml"), only=["DD"])
    with pytest.raises(eom.ArgumentError):
        eom.derive(example("three_link.yaml"), form="newton")
    with pytest.raises(eom.InputError, match="work budget"):
        eom.derive(robot("panda.urdf"), only=["D"], budget=1e4)
    with pytest.raises(eom.InputError, match="no-such"):
        eom.derive("no-such.yaml")
    with pytest.raises(eom.ArgumentError, match="at most 6 velocities"):
        eom.derive(robot("panda.urdf"), only=["dqdd_dtau"])


def test_codegen_forward_dynamics_partials_compile_and_agree(tmp_path, rng):
    # only= writes just the forward-dynamics partials; they equal the library's
    model = eom.load_model(example("two_link_arm.yaml"))
    header = eom.codegen(model, "arm", only=["forward_dynamics_derivatives"])
    assert "forward_dynamics_derivatives" in header and "inline void mass_matrix" not in header
    (tmp_path / "arm.hpp").write_text(header)
    q, v, tau = rng.uniform(-1, 1, 2), rng.uniform(-1, 1, 2), rng.uniform(-1, 1, 2)
    (tmp_path / "main.cpp").write_text(
        '#include "arm.hpp"\n#include <cstdio>\nint main() { double q[2] = {%r, %r}, v[2] = {%r, %r}, tau[2] = {%r, %r};\n'
        '  double out[14];\n  eom_generated::arm::forward_dynamics_derivatives(q, v, tau, out, out + 2, out + 6, out + 10);\n'
        '  for (double d : out) std::printf("%%.17g\\n", d); }\n' % (tuple(q) + tuple(v) + tuple(tau)))
    subprocess.run(["g++", "-std=c++17", "-I/usr/include/eigen3", "-o", str(tmp_path / "main"), str(tmp_path / "main.cpp")], check=True)
    out = np.array([float(x) for x in subprocess.run([str(tmp_path / "main")], capture_output=True, text=True, check=True).stdout.split()])
    data = eom.Data(model)
    eom.compute_forward_dynamics_derivatives(model, data, q, v, tau)
    np.testing.assert_allclose(out[:2], data.qdd, atol=1e-12)
    for k, name in enumerate(["dqdd_dq", "dqdd_dv", "dqdd_dtau"]):
        np.testing.assert_allclose(out[2 + 4 * k:6 + 4 * k].reshape(2, 2, order="F"), getattr(data, name), atol=1e-10)
    with pytest.raises(eom.ArgumentError, match="did you mean 'mass_matrix'"):
        eom.codegen(model, "arm", only=["mass_matrx"])


def test_codegen_impact_compiles_and_agrees(tmp_path, rng):
    # contacts=: the biped's impact on foot 2 (restitution 0.2), compiled, equals eom.compute_impact
    model = eom.load_model(example("three_link.yaml"))
    header = eom.codegen(model, "biped", only=["impact"], contacts=["foot2"], restitution=0.2)
    (tmp_path / "biped.hpp").write_text(header)
    q, v = rng.uniform(-1, 1, 5), rng.uniform(-1, 1, 5)
    (tmp_path / "main.cpp").write_text(
        '#include "biped.hpp"\n#include <cstdio>\nint main() { double q[5] = {%r, %r, %r, %r, %r}, v[5] = {%r, %r, %r, %r, %r};\n'
        '  double out[7];\n  eom_generated::biped::impact(q, v, out, out + 5);\n'
        '  for (double d : out) std::printf("%%.17g\\n", d); }\n' % (tuple(q) + tuple(v)))
    subprocess.run(["g++", "-std=c++17", "-I/usr/include/eigen3", "-o", str(tmp_path / "main"), str(tmp_path / "main.cpp")], check=True)
    out = np.array([float(x) for x in subprocess.run([str(tmp_path / "main")], capture_output=True, text=True, check=True).stdout.split()])
    data = eom.Data(model)
    v_plus = eom.compute_impact(model, data, q, v, ["foot2"], restitution=0.2)
    np.testing.assert_allclose(out[:5], v_plus, atol=1e-12)
    np.testing.assert_allclose(out[5:], data.contact_impulse[2:4], atol=1e-12)


def test_codegen_header_compiles_and_runs(tmp_path, rng):
    model = eom.load_model(example("two_link_arm.yaml"))
    header = eom.codegen(model, "arm")
    (tmp_path / "arm.hpp").write_text(header)
    q = rng.uniform(-1, 1, 2)
    (tmp_path / "main.cpp").write_text(
        '#include "arm.hpp"\n#include <cstdio>\nint main() { double q[2] = {%r, %r}, D[4];\n'
        '  eom_generated::arm::mass_matrix(q, D);\n  for (double d : D) std::printf("%%.17g\\n", d); }\n' % tuple(q))
    subprocess.run(["g++", "-std=c++17", "-I/usr/include/eigen3", "-o", str(tmp_path / "main"), str(tmp_path / "main.cpp")], check=True)
    out = subprocess.run([str(tmp_path / "main")], capture_output=True, text=True, check=True).stdout.split()
    D = np.array([float(x) for x in out]).reshape(2, 2, order="F")
    np.testing.assert_allclose(D, eom.compute_mass_matrix(model, eom.Data(model), q), atol=1e-12)
