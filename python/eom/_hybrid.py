"""eom.simulate and eom.gait: hybrid simulation and periodic gaits, with
results as plain dataclasses of NumPy arrays (they pickle, so they come back
from worker processes as they are)."""
import warnings
from dataclasses import dataclass, field

import numpy as np

from . import _eom


@dataclass
class Event:
    """An impact: when, which transition, the state before and after."""
    t: float
    transition: int
    from_domain: int
    to_domain: int
    q: np.ndarray          # configuration at the impact, before the relabelling
    qd_minus: np.ndarray   # velocity just before
    qd_plus: np.ndarray    # velocity just after the impact, before the relabelling
    q_after: np.ndarray    # the state the next domain starts from
    qd_after: np.ndarray
    impulse: np.ndarray    # stacked contact rows, N s
    step_length: float     # m, striking contact ahead of the one released


@dataclass
class Trajectory:
    """Samples of a hybrid simulation: t (N), q (N x nq), qd (N x nv),
    u (N x nu), y (N x outputs, NaN where a domain has no HZD outputs),
    domain (N), events (the impacts), as eom simulate prints them."""
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    u: np.ndarray
    y: np.ndarray
    domain: np.ndarray
    events: list
    t_final: float
    rhs_evaluations: int
    contact_force: np.ndarray = None   # N x ncontact_row: held contacts' forces on the robot (0 where not held)
    contact_height: np.ndarray = None  # N x ncontact: every contact's height above the ground
    contact_name: list = field(default_factory=list)
    warnings: list = field(default_factory=list)  # checks failed under policy 'warn' (dicts: check, subject, t, worst, t_worst, message)
    end: str = "tf"                    # what ended the run: tf, steps, integrator step budget, event budget
    end_message: str = ""
    integrator_steps: int = 0
    coordinate_name: list = field(default_factory=list)
    velocity_name: list = field(default_factory=list)
    input_name: list = field(default_factory=list)

    def __repr__(self):
        return (f"<eom.Trajectory: {len(self.t)} samples over {self.t_final:.4g} s, {len(self.events)} impacts, "
                f"{self.rhs_evaluations} right-hand sides>")


@dataclass
class PeriodicGait:
    """A periodic orbit: the fixed point z of the Poincaré map on the section
    just after the impact (coordinates `section`), the full state there,
    period (s), step length (m), speed (m/s), the map's Jacobian and its
    eigenvalues, as eom gait prints them."""
    section: list
    z: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    period: float
    step_length: float
    speed: float
    jacobian: np.ndarray
    eigenvalues: np.ndarray
    spectral_radius: float
    min_normal_force: float     # N, over the orbit's held contacts (NaN: none held)
    max_friction_ratio: float   # |tangential| / normal force, held contacts
    min_clearance: float        # m, the lowest point not held between the impacts (< 0: under the ground)
    violations: list            # checks the orbit breaks under policy 'warn' (then stable is False)
    stable: bool
    iterations: int
    residuals: list
    # the optimiser's gait the file records (eom optimize --write-hybrid), compared as eom gait
    # does: dict of period, intervals, period_error, fixed_point_error, agrees, explanation; else None
    optimum: object = None

    def __repr__(self):
        return (f"<eom.PeriodicGait: period {self.period:.6f} s, speed {self.speed:.6f} m/s, spectral radius "
                f"{self.spectral_radius:.6f} ({'stable' if self.stable else 'unstable'})>")


def _system(system):
    return _eom.load_hybrid(system) if isinstance(system, str) else system


_UNSET = object()


def _renamed(value, old_value, old, new):
    """The value of keyword `new`, or of its old name (kept one release, with a warning)."""
    if old_value is _UNSET:
        return value
    warnings.warn(f"eom: the keyword '{old}' is now '{new}' (as the command line's --{new}); '{old}' goes in the next release",
                  DeprecationWarning, stacklevel=3)
    if value is not None:
        raise TypeError(f"give '{new}' or '{old}', not both")
    return old_value


def simulate(system, q0=None, qd0=None, tf=None, steps=None, dt=None, domain=None, checks=None,
             t_final=_UNSET, sample_dt=_UNSET):
    """Runs a hybrid system (eom simulate): a HybridSystem, or the path of a
    hybrid system file. From (q0, qd0) in `domain` (default: the file's
    initial state) until tf s or `steps` impacts (never past tf), sampled
    every dt s (the names of eom simulate's options). `checks` sets the
    physical checks' policy: 'error', 'warn', 'off', or a dict
    {'penetration': 'warn', ...} (default: the file's, else 'error').
    Returns a Trajectory; checks failed under 'warn' are in its warnings and
    are also issued as Python warnings. Raises eom.PhysicsError when a
    check under 'error' fails, eom.IntegrationError when CVODE fails.
    (t_final and sample_dt: the old names of tf and dt.)"""
    tf = _renamed(tf, t_final, "t_final", "tf")
    dt = _renamed(dt, sample_dt, "sample_dt", "dt")
    system = _system(system)
    d = _eom._simulate(system, q0, qd0, domain, tf, steps, dt, checks)
    d["domain"] = np.asarray(d["domain"], dtype=int)
    d["events"] = [Event(**e) for e in d["events"]]
    for w in d["warnings"]:
        warnings.warn(f"eom.simulate: {w['check']}: {w['message']}", RuntimeWarning, stacklevel=2)
    if d["end"] not in ("tf", "steps"):
        warnings.warn(f"eom.simulate: {d['end_message']}", RuntimeWarning, stacklevel=2)
    return Trajectory(**d)


def gait(system, q0=None, qd0=None, domain=None, tolerance=1e-10, max_iterations=30, checks=None):
    """The periodic gait of a hybrid system (eom gait): Newton's method on its
    Poincaré map from (q0, qd0) (default: the file's initial state), then the
    eigenvalues of the map's Jacobian, and one step of the orbit run with the
    physical checks (`checks` as in simulate). Returns a PeriodicGait (its
    `stable` is False when the orbit breaks a check under 'warn'). Raises
    eom.GaitError when Newton does not converge (a fall, no orbit) or the
    orbit breaks a check under 'error'."""
    system = _system(system)
    return PeriodicGait(**_eom._gait(system, q0, qd0, domain, tolerance, max_iterations, checks))


@dataclass
class GaitOptimum:
    """An optimised gait (eom optimize): IPOPT's status and whether it
    converged, the cost, the largest constraint violation and the constraint
    it belongs to (`worst`), iterations, seconds (and those in eom's
    evaluations); what the gait amounts to (duration, step_length, speed,
    peak_torque, min_normal_force and peak_normal_force, max_friction_ratio,
    cost_of_transport: the actuators' |work| over m g distance), as eom
    optimize prints them; per phase a dict: domain, duration, t (nodes), q,
    qd, u, contact_force (one row per node), and with virtual constraints
    their Bezier coefficients alpha and theta_plus, theta_minus; and the
    hybrid file written with its HZD controller (write_hybrid), or ""."""
    converged: bool
    status: str
    advice: str
    cost: float
    max_violation: float
    worst: str
    iterations: int
    seconds: float
    evaluation_seconds: float
    phases: list
    duration: float = 0.0
    step_length: float = 0.0
    speed: float = 0.0
    peak_torque: float = 0.0
    min_normal_force: float = float("nan")
    peak_normal_force: float = 0.0
    max_friction_ratio: float = 0.0
    cost_of_transport: float = float("nan")
    physical: bool = True   # False: a held contact's ground pulls or its foot slips (contact rows off); unphysical says which
    unphysical: str = ""
    hybrid_file: str = ""

    def __repr__(self):
        return (f"<eom.GaitOptimum: {self.status}, cost {self.cost:.8g}, {self.iterations} iterations, "
                f"{self.seconds:.3f} s>")


def optimize(system, warm_start=None, intervals=None, max_iterations=None, write_hybrid=None):
    """Designs the periodic gait of a hybrid system file's `optimize:` section
    (eom optimize; docs/optimization.md): a HybridSystem or a path. From the
    file's guess, or from warm_start (a previous GaitOptimum, or its phases);
    `intervals` replaces every phase's number of collocation intervals,
    `max_iterations` IPOPT's limit. With write_hybrid (a .yaml path), a
    converged optimum's HZD controller is written there as a hybrid file
    (eom optimize --write-hybrid; eom.gait(path) walks it). Returns a
    GaitOptimum (converged False when IPOPT did not: its status, advice and
    worst constraint say why)."""
    system = _system(system)
    if isinstance(warm_start, GaitOptimum):
        warm_start = warm_start.phases
    d = _eom._optimize(system, warm_start, intervals, max_iterations, write_hybrid)
    return GaitOptimum(**d)
