"""Every numeric binding against the C++ library's results, as `eom eval`
prints them (full precision JSON), on the seed's biped and two URDF robots
(Panda fixed, solo12 floating); identities; zero-copy views."""
import numpy as np
import pytest

import eom
from conftest import cli_json, example, numbers, random_state, robot

SEED_Q = np.array([0.5, np.sqrt(3) / 2, np.radians(150), np.radians(120), np.radians(30)])
SEED_QD = np.array([-0.8049, -0.4430, 0.0938, 0.9150, 0.9298])


def test_seed_biped_configuration_i_prints_the_seeds_numbers():
    # seed 000, problem 1.1 at configuration (i); MATLAB short format: half a unit of the 4th decimal
    model = eom.load_model(example("three_link.yaml"))
    data = eom.Data(model)
    D = eom.compute_mass_matrix(model, data, SEED_Q)
    np.testing.assert_allclose(D, [[20, 0, -2.5, -2.1651, -2.5], [0, 20, 0, -1.25, -2.5], [-2.5, 0, 1.75, 0, 1.75],
                                   [-2.1651, -1.25, 0, 1.75, 1.75], [-2.5, -2.5, 1.75, 1.75, 5.125]], atol=0.5e-4)
    C = eom.compute_coriolis_matrix(model, data, SEED_Q, SEED_QD)
    np.testing.assert_allclose(C[:2], [[0, 0, 0, -2.3060, -3.4682], [0, 0, 2.559, 3.9941, 4.54]], atol=0.5e-4)
    np.testing.assert_allclose(C[2:], 0, atol=1e-12)
    np.testing.assert_allclose(eom.compute_gravity(model, data, SEED_Q), [0, 196.2, 0, -12.2625, -24.525], atol=0.5e-4)
    assert abs(eom.compute_kinetic_energy(model, data, SEED_Q, SEED_QD) - 18.2289) < 0.5e-4
    assert abs(eom.compute_potential_energy(model, data, SEED_Q) - 145.3892) < 0.5e-4


CASES = [("three_link.yaml", False), ("panda.urdf", False), ("solo12.urdf", True)]


def load(name, floating):
    path = example(name) if name.endswith(".yaml") else robot(name)
    return path, eom.load_model(path, floating_base=floating)


@pytest.mark.parametrize("name,floating", CASES)
def test_terms_equal_the_command_lines(name, floating, rng):
    path, model = load(name, floating)
    data = eom.Data(model)
    q, qd, qdd = random_state(model, rng)
    u = rng.uniform(-1, 1, model.nu)
    args = ["eval", path, "--q", numbers(q), "--qd", numbers(qd)] + (["--floating-base"] if floating else [])
    ref = cli_json(*args, "--qdd", numbers(qdd))
    ref_fd = cli_json(*args, "--u", numbers(u))
    tol = dict(rtol=1e-12, atol=1e-11)
    np.testing.assert_allclose(eom.compute_mass_matrix(model, data, q), ref["D"], **tol)
    np.testing.assert_allclose(eom.compute_coriolis_matrix(model, data, q, qd), ref["C"], **tol)
    np.testing.assert_allclose(eom.compute_coriolis_vector(model, data, q, qd), ref["Cqd"], **tol)
    np.testing.assert_allclose(eom.compute_gravity(model, data, q), ref["G"], **tol)
    np.testing.assert_allclose(eom.compute_inverse_dynamics(model, data, q, qd, qdd), ref["tau"], **tol)
    np.testing.assert_allclose(eom.compute_forward_dynamics(model, data, q, qd, u), ref_fd["qdd"], rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(model.input_matrix, np.array(ref["B"]).reshape(model.nv, model.nu), **tol)
    assert eom.compute_kinetic_energy(model, data, q, qd) == pytest.approx(ref["T"], rel=1e-12, abs=1e-12)
    # the CLI keeps fixed-joint links as bodies (P, Pdot per URDF link); load_model lumps them by default
    whole = eom.load_model(path, floating_base=floating, lump_fixed_links=False)
    whole_data = eom.Data(whole)
    # (and the links welded to the world, whose potential energy is a constant lumping drops)
    assert eom.compute_potential_energy(whole, whole_data, q) == pytest.approx(ref["U"], rel=1e-12, abs=1e-11)
    eom.compute_forward_kinematics(whole, whole_data, q)
    np.testing.assert_allclose(whole_data.P, np.array(ref["P"]), **tol)
    eom.compute_velocities(whole, whole_data, q, qd)
    np.testing.assert_allclose(whole_data.Pdot, np.array(ref["Pdot"]), **tol)


@pytest.mark.parametrize("name,floating", CASES)
def test_identities_on_random_states(name, floating, rng):
    _, model = load(name, floating)
    data = eom.Data(model)
    for _ in range(5):
        q, qd, qdd = random_state(model, rng)
        D = eom.compute_mass_matrix(model, data, q).copy()
        assert np.allclose(D, D.T) and np.linalg.eigvalsh(D).min() > 0  # D symmetric positive definite
        tau = eom.compute_inverse_dynamics(model, data, q, qd, qdd).copy()
        C = eom.compute_coriolis_matrix(model, data, q, qd).copy()
        G = eom.compute_gravity(model, data, q).copy()
        np.testing.assert_allclose(D @ qdd + C @ qd + G, tau, rtol=1e-10, atol=1e-9)  # D qdd + C qd + G = RNEA
        np.testing.assert_allclose(eom.compute_forward_dynamics_tau(model, data, q, qd, tau), qdd, rtol=1e-8, atol=1e-8)  # FD o ID = id
        # Ddot - 2C skew, Ddot by central differences along qd on the manifold
        h = 1e-6
        Dp = eom.compute_mass_matrix(model, data, eom.integrate(model, q, qd, h)).copy()
        Dm = eom.compute_mass_matrix(model, data, eom.integrate(model, q, qd, -h)).copy()
        N = (Dp - Dm) / (2 * h) - 2 * C
        np.testing.assert_allclose(N + N.T, 0, atol=1e-6 * max(1, np.abs(D).max()))
        # T = 1/2 qd' D qd
        assert eom.compute_kinetic_energy(model, data, q, qd) == pytest.approx(0.5 * qd @ D @ qd, rel=1e-10)


@pytest.mark.parametrize("name,floating", CASES)
def test_jacobians_are_derivatives_of_the_poses(name, floating, rng):
    _, model = load(name, floating)
    data = eom.Data(model)
    q, qd, _ = random_state(model, rng)
    link = model.link_name[-1]
    J = eom.compute_link_jacobian(model, data, q, link).copy()
    h = 1e-6
    eom.compute_forward_kinematics(model, data, eom.integrate(model, q, qd, h))
    Xp = eom.link_pose(model, data, link)
    eom.compute_forward_kinematics(model, data, eom.integrate(model, q, qd, -h))
    Xm = eom.link_pose(model, data, link)
    np.testing.assert_allclose(J[:3] @ qd, (Xp[:3, 3] - Xm[:3, 3]) / (2 * h), atol=1e-7)
    # the point and frame Jacobians agree with the link Jacobian at the link origin
    np.testing.assert_allclose(eom.compute_point_jacobian(model, data, q, link, [0, 0, 0]), J, atol=1e-14)
    np.testing.assert_allclose(eom.compute_frame_jacobian(model, data, q, link), J, atol=1e-14)
    # the centre-of-mass Jacobian moves the centre of mass
    Jc = eom.compute_com_jacobian(model, data, q, link).copy()
    eom.compute_velocities(model, data, q, qd)
    np.testing.assert_allclose(Jc[:3] @ qd, data.link_com_vel_W[model.link_index(link)], atol=1e-12)


def test_integrate_and_difference_invert_each_other(rng):
    model = eom.load_model(robot("solo12.urdf"), floating_base=True)
    q0, v, _ = random_state(model, rng)
    q1 = eom.integrate(model, q0, v, 0.7)
    np.testing.assert_allclose(eom.difference(model, q0, q1), 0.7 * v, atol=1e-12)
    q, deviation = eom.normalize_configuration(model, np.r_[q0[:3], 2 * q0[3:7], q0[7:]])
    assert deviation == pytest.approx(1.0)
    np.testing.assert_allclose(q, q0, atol=1e-15)


def test_results_are_views_of_data_not_copies():
    model = eom.load_model(robot("panda.urdf"))
    data = eom.Data(model)
    q = model.neutral()
    D = eom.compute_mass_matrix(model, data, q)
    assert D is data.D  # the same view every time: no new array per call
    assert eom.compute_mass_matrix(model, data, q + 0.1) is D
    assert not D.flags.owndata and not D.flags.writeable
    before = D.copy()
    eom.compute_mass_matrix(model, data, q)  # the next call overwrites the view in place
    assert not np.array_equal(before, D)
    with pytest.raises(ValueError):
        D[0, 0] = 1.0
    # the view's memory is Data's: its address does not move between calls
    address = D.__array_interface__["data"][0]
    for name, f, extra in [("tau", eom.compute_inverse_dynamics, (q, q, q)), ("G", eom.compute_gravity, (q,)),
                           ("qdd", eom.compute_forward_dynamics_tau, (q, q, q)), ("Cqd", eom.compute_coriolis_vector, (q, q))]:
        out = f(model, data, *extra)
        assert out is getattr(data, name)
        assert out.__array_interface__["data"][0] == getattr(data, name).__array_interface__["data"][0]
    assert eom.compute_mass_matrix(model, data, q).__array_interface__["data"][0] == address
    # a view outlives its Data
    view = eom.compute_gravity(model, eom.Data(model), q)
    import gc
    gc.collect()
    assert np.isfinite(view).all() and view.shape == (model.nv,)


def test_float64_inputs_are_used_in_place_and_lists_converted():
    model = eom.load_model(example("three_link.yaml"))
    data = eom.Data(model)
    a = eom.compute_mass_matrix(model, data, SEED_Q).copy()
    b = eom.compute_mass_matrix(model, data, list(SEED_Q)).copy()
    c = eom.compute_mass_matrix(model, data, np.asfortranarray(SEED_Q[::-1][::-1]))
    strided = np.zeros(10)
    strided[::2] = SEED_Q
    d = eom.compute_mass_matrix(model, data, strided[::2]).copy()  # a strided view: converted, not misread
    ints = eom.compute_gravity(model, data, np.array([0, 1, 2, 3, 4])).copy()
    np.testing.assert_array_equal(ints, eom.compute_gravity(model, data, np.arange(5.0)))
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, c)
    np.testing.assert_array_equal(a, d)
    with pytest.raises(TypeError):
        eom.compute_mass_matrix(model, data, np.zeros((5, 1)))  # a matrix is not a vector


def test_impact_map_partials_are_the_finite_differences_and_the_command_line():
    path = example("three_link.yaml")
    model = eom.load_model(path)
    data, scratch = eom.Data(model), eom.Data(model)
    q = np.array([0.2955, 0.9553, 3.3416, 2.7416, 0.1])
    qd = np.array([0.7643, -0.2364, 0.7, -0.4, 0.1])
    dq, dv = (x.copy() for x in eom.compute_impact_derivatives(model, data, q, qd, ["foot2"], restitution=0.3))
    h = 1e-6
    fq, fv = np.zeros_like(dq), np.zeros_like(dv)
    for k in range(model.nv):
        e = np.zeros(model.nv)
        e[k] = h
        f = lambda x, xd: eom.compute_impact(model, scratch, x, xd, ["foot2"], restitution=0.3).copy()  # noqa: E731
        fq[:, k] = (f(eom.integrate(model, q, e), qd) - f(eom.integrate(model, q, -e), qd)) / (2 * h)
        fv[:, k] = (f(q, qd + e) - f(q, qd - e)) / (2 * h)
    np.testing.assert_allclose(dq, fq, atol=1e-6 * max(1, np.abs(fq).max()))
    np.testing.assert_allclose(dv, fv, atol=1e-7)
    ref = cli_json("impact", path, "--contact", "foot2", "--q", numbers(q), "--qd", numbers(qd), "--restitution", "0.3",
                   "--derivatives")
    np.testing.assert_allclose(ref["dqd_plus_dq"], dq, atol=1e-12)
    np.testing.assert_allclose(ref["dqd_plus_dqd_minus"], dv, atol=1e-12)


def test_constrained_dynamics_partials_are_the_finite_differences_and_the_command_line():
    path = example("three_link.yaml")
    model = eom.load_model(path)
    data, scratch = eom.Data(model), eom.Data(model)
    q = np.array([0.2955, 0.9553, 3.3416, 2.7416, 0.1])
    qd = np.array([0.7643, -0.2364, 0.7, -0.4, 0.1])
    u = np.array([3.0, -2.0])
    tau = model.input_matrix @ u
    out = [x.copy() for x in eom.compute_constrained_dynamics_derivatives(model, data, q, qd, tau, ["foot1"])]
    dq, dv, dtau, ldq, ldv, ldtau = out
    rows = slice(2 * model.contact_index("foot1"), 2 * model.contact_index("foot1") + 2)

    def f(x, xd, t=tau):
        qdd = eom.compute_constrained_dynamics_tau(model, scratch, x, xd, t, ["foot1"]).copy()
        return np.concatenate([qdd, scratch.contact_force[rows]])

    h = 1e-6
    fq, fv, ft = (np.zeros((model.nv + 2, model.nv)) for _ in range(3))
    for k in range(model.nv):
        e = np.zeros(model.nv)
        e[k] = h
        fq[:, k] = (f(eom.integrate(model, q, e), qd) - f(eom.integrate(model, q, -e), qd)) / (2 * h)
        fv[:, k] = (f(q, qd + e) - f(q, qd - e)) / (2 * h)
        ft[:, k] = (f(q, qd, tau + e) - f(q, qd, tau - e)) / (2 * h)
    for analytic, numeric in ((np.vstack([dq, ldq[rows]]), fq), (np.vstack([dv, ldv[rows]]), fv),
                              (np.vstack([dtau, ldtau[rows]]), ft)):
        np.testing.assert_allclose(analytic, numeric, atol=1e-6 * max(1, np.abs(numeric).max()))
    assert np.abs(fq).max() > 1
    ref = cli_json("eval", path, "--contact", "foot1", "--q", numbers(q), "--qd", numbers(qd), "--u", numbers(u),
                   "--derivatives")
    np.testing.assert_allclose(ref["constrained_dqdd_dq"], dq, atol=1e-12)
    np.testing.assert_allclose(ref["constrained_dqdd_dv"], dv, atol=1e-12)
    np.testing.assert_allclose(ref["constrained_dqdd_du"], dtau @ model.input_matrix, atol=1e-12)
    np.testing.assert_allclose(ref["dlambda_dq"], ldq[rows], atol=1e-10)
    np.testing.assert_allclose(ref["dlambda_dv"], ldv[rows], atol=1e-10)
    np.testing.assert_allclose(ref["dlambda_du"], ldtau[rows] @ model.input_matrix, atol=1e-12)


def test_contacts_constrained_dynamics_and_the_impact_equal_the_command_line():
    path = example("three_link.yaml")
    model = eom.load_model(path)
    data = eom.Data(model)
    q = np.array([0.2955, 0.9553, 3.3416, 2.7416, 0.1])
    qd = np.array([0.7643, -0.2364, 0.7, -0.4, 0.1])
    ref = cli_json("impact", path, "--contact", "foot2", "--release", "foot1", "--q", numbers(q), "--qd", numbers(qd), "--relabel")
    qd_plus = eom.compute_impact(model, data, q, qd, ["foot2"])
    np.testing.assert_allclose(qd_plus, ref["qd_plus"], rtol=1e-12, atol=1e-12)
    q_after, qd_after = eom.compute_reset(model, data, q, qd, ["foot2"])
    np.testing.assert_allclose(q_after, ref["relabelled"]["q"], atol=1e-12)
    np.testing.assert_allclose(qd_after, ref["relabelled"]["qd"], atol=1e-12)
    strike = [c for c in ref["contacts"] if c["name"] == "foot2"][0]
    rows = slice(2 * model.contact_index("foot2"), 2 * model.contact_index("foot2") + 2)
    np.testing.assert_allclose(data.contact_impulse[rows], strike["impulse"], atol=1e-12)
    assert eom.check_impact(model, data, ["foot2"], ["foot1"], -1.0) == []
    # the impact conserves angular momentum about the striking foot: equivalently D (qd+ - qd-) = J' Lambda
    eom.compute_contact_kinematics(model, data, q, qd)
    J = data.contact_J.copy()
    D = eom.compute_mass_matrix(model, data, q).copy()
    eom.compute_impact(model, data, q, qd, "foot2")
    np.testing.assert_allclose(D @ (data.qd_plus - qd), J.T @ data.contact_impulse, atol=1e-10)
    # constrained dynamics: the held foot does not accelerate
    u = np.array([3.0, -2.0])
    qdd = eom.compute_constrained_dynamics(model, data, q, qd, u, ["foot1"]).copy()
    eom.compute_contact_kinematics(model, data, q, qd)
    rows = slice(model.contact_index("foot1") * 2, model.contact_index("foot1") * 2 + 2)
    np.testing.assert_allclose(data.contact_J[rows] @ qdd + data.contact_Jdqd[rows], 0, atol=1e-10)
    ref_c = cli_json("eval", path, "--q", numbers(q), "--qd", numbers(qd), "--u", numbers(u), "--contact", "foot1")
    np.testing.assert_allclose(qdd, ref_c["constrained_qdd"], rtol=1e-10, atol=1e-10)
    dqdd_du = eom.compute_constrained_input_response(model, data, ["foot1"])
    np.testing.assert_allclose(eom.compute_constrained_dynamics(model, data, q, qd, 2 * u, [0]).copy() - qdd, dqdd_du @ u, atol=1e-9)


def test_regressor_times_the_parameters_is_the_inverse_dynamics(rng):
    model = eom.load_model(robot("panda.urdf"))
    data = eom.Data(model)
    q, qd, qdd = random_state(model, rng)
    Y = eom.compute_regressor(model, data, q, qd, qdd)
    np.testing.assert_allclose(Y @ eom.inertial_parameters(model), eom.compute_inverse_dynamics(model, data, q, qd, qdd), atol=1e-10)


def test_short_names_return_arrays_of_their_own(rng):
    model = eom.load_model(example("three_link.yaml"))
    data = eom.Data(model)
    q, qd, qdd = random_state(model, rng)
    h = 1e-6 * np.ones(model.nq)
    # the functional names copy: a difference of two calls is what it reads
    diff = eom.inverse_dynamics(model, data, q + h, qd, qdd) - eom.inverse_dynamics(model, data, q - h, qd, qdd)
    assert np.abs(diff).max() > 1e-7
    a = eom.mass_matrix(model, data, q)
    b = eom.mass_matrix(model, data, q + 0.1)
    assert not np.allclose(a, b) and a.flags.writeable and a.base is None
    # the compute_ names write into Data and return its views (no copy): the next call overwrites them
    v = eom.compute_mass_matrix(model, data, q)
    eom.compute_mass_matrix(model, data, q + 0.1)
    np.testing.assert_array_equal(v, b)
    # tuples come back copied too, and equal to the views
    dq, dv = eom.inverse_dynamics_derivatives(model, data, q, qd, qdd)
    vq, vv = eom.compute_inverse_dynamics_derivatives(model, data, q, qd, qdd)
    np.testing.assert_array_equal(dq, vq) and np.testing.assert_array_equal(dv, vv)
    assert dq is not vq and eom.mass_matrix.__name__ == "mass_matrix" and "copy" in eom.mass_matrix.__doc__


def test_lumping_keeps_the_weight():
    # links welded to the world leave the dynamics, not the robot's mass (eom info counts the same)
    lumped, whole = eom.load_model(robot("panda.urdf")), eom.load_model(robot("panda.urdf"), lump_fixed_links=False)
    assert lumped.nlink < whole.nlink
    assert lumped.total_mass() == pytest.approx(whole.total_mass(), rel=1e-14)
    info = cli_json("info", robot("panda.urdf"))
    assert info["total_mass"] == pytest.approx(lumped.total_mass(), rel=1e-12) and info["nlink_lumped"] == lumped.nlink


@pytest.mark.parametrize("name,floating", CASES)
def test_derivatives_are_the_finite_differences(name, floating, rng):
    _, model = load(name, floating)
    data, scratch = eom.Data(model), eom.Data(model)
    q, qd, qdd = random_state(model, rng)
    dq, dv = eom.compute_inverse_dynamics_derivatives(model, data, q, qd, qdd)
    assert dq is data.dtau_dq and dv is data.dtau_dv  # views, as every result
    dq, dv = dq.copy(), dv.copy()  # the forward dynamics' partials below overwrite them
    h = 1e-6
    fq, fv = np.zeros_like(dq), np.zeros_like(dv)
    for k in range(model.nv):
        e = np.zeros(model.nv)
        e[k] = h
        tau = lambda x, xd: eom.compute_inverse_dynamics(model, scratch, x, xd, qdd).copy()  # noqa: E731
        fq[:, k] = (tau(eom.integrate(model, q, e), qd) - tau(eom.integrate(model, q, -e), qd)) / (2 * h)
        fv[:, k] = (tau(q, qd + e) - tau(q, qd - e)) / (2 * h)
    np.testing.assert_allclose(dq, fq, atol=1e-6 * max(1, np.abs(fq).max()))
    np.testing.assert_allclose(dv, fv, atol=1e-6 * max(1, np.abs(fv).max()))
    tau = eom.compute_inverse_dynamics(model, scratch, q, qd, qdd).copy()
    a, b, Dinv = eom.compute_forward_dynamics_derivatives(model, data, q, qd, tau)
    D = eom.compute_mass_matrix(model, scratch, q)
    np.testing.assert_allclose(D @ a, -dq, atol=1e-8 * max(1, np.abs(dq).max()))  # at qdd = FD(tau): dqdd = -D^-1 dtau
    np.testing.assert_allclose(D @ Dinv, np.eye(model.nv), atol=1e-9)


@pytest.mark.parametrize("name,floating", CASES)
def test_link_poses_after_the_mass_matrix_are_forward_kinematics(name, floating, rng):
    # Pinocchio's users read link poses after CRBA: they are the world's (issue 27)
    _, model = load(name, floating)
    q, _, _ = random_state(model, rng)
    fk, crba = eom.Data(model), eom.Data(model)
    eom.compute_forward_kinematics(model, fk, q)
    eom.compute_mass_matrix(model, crba, q)
    np.testing.assert_allclose(crba.link_R_WL, fk.link_R_WL, rtol=0, atol=1e-14)
    np.testing.assert_allclose(crba.link_p_WL, fk.link_p_WL, rtol=0, atol=1e-14)
