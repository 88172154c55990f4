#!/usr/bin/python3
"""A URDF robot from Python: the Franka Panda's mass matrix, gravity torques,
inverse and forward dynamics, and a Jacobian, at a random state.

    /usr/bin/python3 examples/python/urdf_robot.py [robot.urdf]
"""
import _eom_path  # noqa: F401  (Debian's python3 and build/python, when needed)
import os
import sys

import numpy as np

import eom

here = os.path.dirname(os.path.abspath(__file__))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "..", "shared", "robots", "panda.urdf")
if not os.path.exists(path):
    sys.exit(f"{path}: no such file (give a URDF: urdf_robot.py robot.urdf)")

model = eom.load_model(path)
data = eom.Data(model)
print(model, f"total mass {model.total_mass():.3f} kg")

rng = np.random.default_rng(1)
lower = np.where(np.isfinite(model.position_lower), model.position_lower, -np.pi)
upper = np.where(np.isfinite(model.position_upper), model.position_upper, np.pi)
q = rng.uniform(lower, upper)
qd = rng.uniform(-1, 1, model.nv)
qdd = rng.uniform(-1, 1, model.nv)

np.set_printoptions(precision=4, suppress=True, linewidth=150)
print("\nq =", q)
print("\nD(q) =")
print(eom.compute_mass_matrix(model, data, q))
print("\nG(q) =", eom.compute_gravity(model, data, q))
tau = eom.compute_inverse_dynamics(model, data, q, qd, qdd).copy()  # .copy(): data.tau is overwritten by the next call
print("tau = D qdd + C qd + G =", tau)
qdd_back = eom.compute_forward_dynamics_tau(model, data, q, qd, tau)
print(f"forward dynamics of that tau gives qdd back to {np.abs(qdd_back - qdd).max():.1e}")
tip = model.link_name[-1]
J = eom.compute_link_jacobian(model, data, q, tip)
print(f"\nJacobian of {tip} (rows: linear, angular velocity in the world) =")
print(J)
