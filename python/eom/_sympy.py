"""eom.derive: closed forms as SymPy matrices, read from the JSON that
`eom derive --format json` writes (one printer, so they are the CLI's)."""
import json

import sympy

from . import _eom


class Equations(dict):
    """The derived terms by name ("D", "C", "G", ...) as SymPy matrices (or
    expressions, for T and U), plus the symbols: q (coordinates), qd
    (velocities), parameters (kept symbols with their values), and
    intermediates (form='recursive': (symbol, expression) pairs in order).
    `json` is the CLI's JSON document, `notes` the notes and warnings."""

    def __repr__(self):
        return f"<eom.Equations of {self.model}: {', '.join(self.keys())}>"

    def substitute_intermediates(self, expr):
        """The expression with the recursive form's intermediates put back."""
        for name, value in reversed(self.intermediates):
            expr = expr.subs(name, value)
        return expr


def _parse(text, names):
    return sympy.sympify(text, locals=names, convert_xor=True)


def _convert(value, names):
    if isinstance(value, str):
        return _parse(value, names)
    if isinstance(value, list) and value and isinstance(value[0], list):
        return sympy.Matrix([[_parse(e, names) for e in row] for row in value])
    if isinstance(value, list):
        return sympy.Matrix([_parse(e, names) for e in value])
    return value


_META = {"model", "source", "coordinates", "velocities", "parameters", "bodies", "inputs", "intermediates",
         "operations", "descriptions", "accelerations"}


def derive(path, only=None, form="lagrange", keep_symbolic=None, set=None, regressor=False, base_parameters=False,
           floating_base=False, no_snap=False, budget=1e6):
    """Closed forms of a model file (eom derive): returns Equations, a dict
    of SymPy matrices.

    only: terms to derive, e.g. ["D", "G"] or ["tau"] (default: all but tau).
    form: "lagrange" (expanded), "craig", or "recursive" (intermediates).
    keep_symbolic: parameters left as symbols, ["m_leg"] or ["all"].
    set: parameter values to change; regressor, base_parameters as the CLI's
    --regressor and --base-parameters; no_snap keeps URDF angles as written;
    budget caps the work of expanding (eom.InputError past it).
    """
    text, notes = _eom._derive_json(path, list(only or []), form, regressor, base_parameters,
                                    list(keep_symbolic or []), dict(set or {}), floating_base, no_snap, float(budget))
    doc = json.loads(text)
    names = {n: sympy.Symbol(n) for n in doc.get("coordinates", []) + doc.get("velocities", [])}
    for n in list(doc.get("parameters", {})) + doc.get("accelerations", []):
        names[n] = sympy.Symbol(n)
    eq = Equations()
    eq.json = text
    eq.notes = notes
    eq.model = doc.get("model")
    eq.q = [names[n] for n in doc.get("coordinates", [])]
    eq.qd = [names[n] for n in doc.get("velocities", [])]
    eq.qdd = [names[n] for n in doc.get("accelerations", [])]
    eq.parameters = {names[n]: v for n, v in doc.get("parameters", {}).items()}
    eq.intermediates = []
    for name, value in doc.get("intermediates", []):
        names[name] = sympy.Symbol(name)
        eq.intermediates.append((names[name], _parse(value, names)))
    for key, value in doc.items():
        if key in _META:
            continue
        if key == "pi":  # the regressor's parameter names
            eq[key] = sympy.Matrix([sympy.Symbol(n) for n in value])
            continue
        if isinstance(value, (str, list)):
            try:
                eq[key] = _convert(value, names)
            except (sympy.SympifyError, TypeError):
                eq[key] = value  # not an expression (names, descriptions)
        else:
            eq[key] = value
    return eq
