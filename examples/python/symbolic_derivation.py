#!/usr/bin/python3
"""Closed-form equations of motion into SymPy: the two-link arm's D, C, G
with its masses and lengths kept as symbols, checked against the numbers.

    /usr/bin/python3 examples/python/symbolic_derivation.py
"""
import _eom_path  # noqa: F401  (Debian's python3 and build/python, when needed)
import os

import numpy as np
import sympy

import eom

here = os.path.dirname(os.path.abspath(__file__))
path = os.path.join(here, "..", "two_link_arm.yaml")

eq = eom.derive(path, only=["D", "C", "G"], keep_symbolic=["all"])
print(f"{eq.model}: coordinates {eq.q}, kept symbols {list(eq.parameters)}")
for name in ("D", "C", "G"):
    print(f"\n{name} =")
    sympy.pprint(sympy.simplify(eq[name]), wrap_line=False)

# the same matrix as numbers: substitute the parameter values and a state
q = np.array([0.3, -0.7])
values = dict(eq.parameters)
values.update(zip(eq.q, q))
D = np.array(eq["D"].subs(values), dtype=float)
model = eom.load_model(path)
D_numeric = eom.compute_mass_matrix(model, eom.Data(model), q)
print(f"\nD at q = {q}: closed form and compute_mass_matrix agree to {np.abs(D - D_numeric).max():.1e}")

# and the Lagrangian identity dD/dt - 2C is skew-symmetric, symbolically
qd = sympy.Matrix(eq.qd)
Ddot = sympy.Matrix(2, 2, lambda i, j: sum(sympy.diff(eq["D"][i, j], qk) * qdk for qk, qdk in zip(eq.q, qd)))
N = sympy.simplify(Ddot - 2 * eq["C"])
print("dD/dt - 2 C =")
sympy.pprint(N, wrap_line=False)
print("skew-symmetric:", sympy.simplify(N + N.T) == sympy.zeros(2, 2))
