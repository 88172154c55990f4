"""The Python side of eom_bench_python: for each robot, zero-argument
callables that make one call of D, RNEA or ABA through eom's bindings, DART's
(dartpy) and KDL's (PyKDL), with their inputs made once beforehand, as a user's
loop would. Each peer's D is checked against eom's before anything is timed.

DART loads the URDF itself (its own loader). PyKDL has no URDF reader, no
tree solvers and no forward dynamics: its chain is built from eom's model the
way kdl_parser would, only for serial chains (UR5; Panda's arm without its two
fingers, which branch), and it has D and RNEA only.
"""
import numpy as np

import eom

try:
    import dartpy
except ImportError:  # pragma: no cover
    dartpy = None
try:
    import PyKDL
except ImportError:  # pragma: no cover
    PyKDL = None

ALGORITHMS = ("D", "RNEA", "ABA")


def eom_calls(model, q, v, a):
    data = eom.Data(model)
    D, rnea, aba = eom.compute_mass_matrix, eom.compute_inverse_dynamics, eom.compute_forward_dynamics_tau
    return {"D": lambda: D(model, data, q), "RNEA": lambda: rnea(model, data, q, v, a), "ABA": lambda: aba(model, data, q, v, a)}


def dart_calls(path, floating, model, q, v, a):
    L = dartpy.utils.DartLoader
    loader = L()
    options = L.Options()
    options.mDefaultRootJointType = L.RootJointType.FLOATING if floating else L.RootJointType.FIXED
    loader.setOptions(options)
    sk = loader.parseSkeleton(path)
    if sk is None or sk.getNumDofs() != model.nv:
        return {}
    # DART's dofs by name; its free joint is (angular; linear), eom's (linear; angular)
    names = [sk.getDof(i).getName() for i in range(sk.getNumDofs())]
    order = []
    base = [3, 4, 5, 0, 1, 2] if floating else []
    for k, n in enumerate(names):
        # a one-dof joint's velocity sits one before its coordinate after a free joint (7 q, 6 v)
        order.append(base[k] if k < len(base) else model.coordinate_name.index(n) - (1 if floating else 0))
    order = np.array(order)
    qd = np.zeros(sk.getNumDofs())
    if not floating:
        qd = q[order]
    else:
        qd[6:] = q[7:][order[6:] - 6]  # the joint angles; the base at the origin, as eom's q here
    vd, ad = v[order], a[order]
    sk.setPositions(qd)
    D_eom = eom.compute_mass_matrix(model, eom.Data(model), q)[np.ix_(order, order)]
    if not np.allclose(sk.getMassMatrix(), D_eom, atol=1e-8):
        raise AssertionError(f"DART's mass matrix of {path} differs from eom's")

    def mass():
        sk.setPositions(qd)
        return sk.getMassMatrix()

    def rnea():
        sk.setPositions(qd)
        sk.setVelocities(vd)
        sk.setAccelerations(ad)
        sk.computeInverseDynamics()
        return sk.getForces()

    def aba():
        sk.setPositions(qd)
        sk.setVelocities(vd)
        sk.setForces(ad)
        sk.computeForwardDynamics()
        return sk.getAccelerations()

    return {"D": mass, "RNEA": rnea, "ABA": aba}


def kdl_chain(model):
    """The longest serial chain from the root, as kdl_parser builds it."""
    chain = PyKDL.Chain()
    used = []
    link = 0 if model.nlink and model.link_parent[0] == -1 else None
    com, inertia = model.link_com, model.link_inertia
    while link is not None:
        X = model.joint_placement(link)
        R, p = X[:3, :3], X[:3, 3]
        axis = R @ model.joint_axis[link]
        name = "j_" + model.link_name[link]
        kind = model.joint_type[link]
        if kind == "revolute":
            joint = PyKDL.Joint(name, PyKDL.Vector(*p), PyKDL.Vector(*axis), PyKDL.Joint.RotAxis)
            used.append(model.joint_v_index[link])
        elif kind == "prismatic":
            joint = PyKDL.Joint(name, PyKDL.Vector(*p), PyKDL.Vector(*axis), PyKDL.Joint.TransAxis)
            used.append(model.joint_v_index[link])
        else:
            joint = PyKDL.Joint(name, PyKDL.Joint.Fixed)
        I = inertia[link]
        rb = PyKDL.RigidBodyInertia(model.link_mass[link], PyKDL.Vector(*com[link]),
                                    PyKDL.RotationalInertia(I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]))
        frame = PyKDL.Frame(PyKDL.Rotation(*R.ravel()), PyKDL.Vector(*p))
        chain.addSegment(PyKDL.Segment(model.link_name[link], joint, frame, rb))
        children = [c for c in range(model.nlink) if model.link_parent[c] == link]
        link = children[0] if len(children) == 1 else None  # a branch ends the chain
    return chain, used


def kdl_calls(model, q, v, a):
    if model.free_joint_count():
        return {}, 0
    chain, used = kdl_chain(model)
    n = chain.getNrOfJoints()
    if n == 0:
        return {}, 0
    g = model.gravity
    dyn = PyKDL.ChainDynParam(chain, PyKDL.Vector(*g))
    rne = PyKDL.ChainIdSolver_RNE(chain, PyKDL.Vector(*g))
    qk, vk, ak, tau = (PyKDL.JntArray(n) for _ in range(4))
    for k, j in enumerate(used):
        qk[k], vk[k], ak[k] = q[j], v[j], a[j]
    M = PyKDL.JntSpaceInertiaMatrix(n)
    wrenches = [PyKDL.Wrench() for _ in range(chain.getNrOfSegments())]
    if n == model.nv:  # the whole robot: check against eom
        dyn.JntToMass(qk, M)
        D = np.array([[M[r, c] for c in range(n)] for r in range(n)])
        D_eom = eom.compute_mass_matrix(model, eom.Data(model), q)[np.ix_(used, used)]
        if not np.allclose(D, D_eom, atol=1e-8):
            raise AssertionError("KDL's mass matrix differs from eom's")
    # the solvers hold a reference to the chain: it must live as long as they do
    if dyn.JntToMass(qk, M) != 0 or rne.CartToJnt(qk, vk, ak, wrenches, tau) != 0:
        raise AssertionError("KDL's solvers failed")
    return {"D": lambda c=chain: dyn.JntToMass(qk, M), "RNEA": lambda c=chain: rne.CartToJnt(qk, vk, ak, wrenches, tau)}, n


def cases(path, floating, seed=42):
    """{peer: {algorithm: callable}}, nv, the dof of KDL's chain, and the state (q, v, a)."""
    model = eom.load_model(path, floating_base=floating)
    rng = np.random.default_rng(seed)
    q = model.neutral()
    joints = slice(7, None) if floating else slice(0, None)
    q[joints] = rng.uniform(-1, 1, q[joints].size)
    v, a = rng.uniform(-1, 1, model.nv), rng.uniform(-1, 1, model.nv)
    if floating:
        v[:6] = 0
        a[:6] = 0
    out = {"eom": eom_calls(model, q, v, a)}
    if dartpy is not None:
        out["DART"] = dart_calls(path, floating, model, q, v, a)
    kdl_dof = 0
    if PyKDL is not None:
        out["KDL"], kdl_dof = kdl_calls(model, q, v, a)
    return out, model.nv, kdl_dof, (q, v, a)
