#!/usr/bin/python3
"""The three-link biped of seed 000 at its configuration (i): D, C, G (and
C qd, T, U) from Python, as `eom eval` prints them.

    /usr/bin/python3 examples/python/seed_biped.py
"""
import _eom_path  # noqa: F401  (Debian's python3 and build/python, when needed)
import os

import numpy as np

import eom

here = os.path.dirname(os.path.abspath(__file__))
model = eom.load_model(os.path.join(here, "..", "three_link.yaml"))
data = eom.Data(model)

# configuration (i): hip at (0.5, sqrt(3)/2), legs at 150 and 120 degrees, torso at 30
q = np.array([0.5, np.sqrt(3) / 2, np.radians(150), np.radians(120), np.radians(30)])
qd = np.array([-0.8049, -0.4430, 0.0938, 0.9150, 0.9298])

np.set_printoptions(precision=4, suppress=True, linewidth=120)
print(f"{model.name}: q = {', '.join(model.coordinate_name)}")
print("\nD(q) =")
print(eom.compute_mass_matrix(model, data, q))
print("\nC(q, qd) =")
print(eom.compute_coriolis_matrix(model, data, q, qd))
print("\nG(q) =")
print(eom.compute_gravity(model, data, q))
print("\nC(q, qd) qd =")
print(eom.compute_coriolis_vector(model, data, q, qd))
print(f"\nT = {eom.compute_kinetic_energy(model, data, q, qd):.4f} J, U = {eom.compute_potential_energy(model, data, q):.4f} J")
