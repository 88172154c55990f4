#!/usr/bin/env python3
"""The peer for bench/derive_bench.cpp: the same derivation in SymPy, done the
way the seed's MATLAB code does it (positions -> velocities -> T, U ->
D = Hessian of T, C by Christoffel symbols, G = dU/dq, each entry simplified).

usage: sympy_peer.py biped | chain N   (prints the seconds taken)
"""
import sys
import time

import sympy as sp


def lagrangian_dynamics(T, U, q, dq):
    n = len(q)
    D = sp.hessian(T, dq).applyfunc(sp.simplify)
    C = sp.zeros(n, n)
    for k in range(n):
        for j in range(n):
            C[k, j] = sp.simplify(sum(sp.Rational(1, 2) * (sp.diff(D[k, j], q[i]) + sp.diff(D[k, i], q[j])
                                                           - sp.diff(D[i, j], q[k])) * dq[i] for i in range(n)))
    G = sp.Matrix([sp.simplify(sp.diff(U, qi)) for qi in q])
    return D, C, G


def biped():
    x, y, q1, q2, q3 = q = sp.symbols("x y q1 q2 q3", real=True)
    dq = sp.symbols("xdot ydot q1dot q2dot q3dot", real=True)
    m_t, m_l, I_t, I_l, l_t, l_l, g = 10, 5, 1, sp.Rational(1, 2), sp.Rational(1, 2), 1, sp.Rational(981, 100)
    p = [sp.Matrix([x, y]) + l_l / 2 * sp.Matrix([sp.sin(q1 + q3), sp.cos(q1 + q3)]),
         sp.Matrix([x, y]) + l_l / 2 * sp.Matrix([sp.sin(q2 + q3), sp.cos(q2 + q3)]),
         sp.Matrix([x, y]) + l_t / 2 * sp.Matrix([sp.sin(q3), sp.cos(q3)])]
    w = [dq[2] + dq[4], dq[3] + dq[4], dq[4]]
    m = [m_l, m_l, m_t]
    I = [I_l, I_l, I_t]
    T = 0
    U = 0
    for pi, wi, mi, Ii in zip(p, w, m, I):
        v = pi.jacobian(q) * sp.Matrix(dq)
        T += sp.Rational(1, 2) * mi * (v.T * v)[0] + sp.Rational(1, 2) * Ii * wi ** 2
        U += mi * g * pi[1]
    return lagrangian_dynamics(sp.expand(T), U, list(q), list(dq))


def chain(n):
    q = [sp.Symbol(f"q{i}", real=True) for i in range(1, n + 1)]
    dq = [sp.Symbol(f"q{i}dot", real=True) for i in range(1, n + 1)]
    m, l, I, g = sp.symbols("m l I g", positive=True)
    T = 0
    U = 0
    joint = sp.Matrix([0, 0])
    angle = 0
    rate = 0
    for i in range(n):
        angle += q[i]
        rate += dq[i]
        com = joint + l / 2 * sp.Matrix([sp.cos(angle), sp.sin(angle)])
        v = com.jacobian(q) * sp.Matrix(dq)
        T += m / 2 * (v.T * v)[0] + I / 2 * rate ** 2
        U += m * g * com[1]
        joint = joint + l * sp.Matrix([sp.cos(angle), sp.sin(angle)])
    return lagrangian_dynamics(sp.expand(T), U, list(q), list(dq))


if __name__ == "__main__":
    start = time.perf_counter()
    if sys.argv[1] == "biped":
        biped()
    else:
        chain(int(sys.argv[2]))
    print(f"{time.perf_counter() - start:.4f}")
