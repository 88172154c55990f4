"""eom.simulate and eom.gait: hybrid simulation and periodic gaits, with
results as plain dataclasses of NumPy arrays (they pickle, so they come back
from worker processes as they are)."""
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
    stable: bool
    iterations: int
    residuals: list

    def __repr__(self):
        return (f"<eom.PeriodicGait: period {self.period:.6f} s, speed {self.speed:.6f} m/s, spectral radius "
                f"{self.spectral_radius:.6f} ({'stable' if self.stable else 'unstable'})>")


def _system(system):
    return _eom.load_hybrid(system) if isinstance(system, str) else system


def simulate(system, q0=None, qd0=None, t_final=None, steps=None, sample_dt=None, domain=None):
    """Runs a hybrid system (eom simulate): a HybridSystem, or the path of a
    hybrid system file. From (q0, qd0) in `domain` (default: the file's
    initial state) until t_final s or `steps` impacts. Returns a Trajectory.
    Raises eom.IntegrationError when CVODE fails."""
    system = _system(system)
    d = _eom._simulate(system, q0, qd0, domain, float(t_final or 0), -1 if steps is None else int(steps), float(sample_dt or 0))
    d["domain"] = np.asarray(d["domain"], dtype=int)
    d["events"] = [Event(**e) for e in d["events"]]
    return Trajectory(**d)


def gait(system, q0=None, qd0=None, domain=None, tolerance=1e-10, max_iterations=30):
    """The periodic gait of a hybrid system (eom gait): Newton's method on its
    Poincaré map from (q0, qd0) (default: the file's initial state), then the
    eigenvalues of the map's Jacobian. Returns a PeriodicGait. Raises
    eom.ArgumentError when Newton does not converge (a fall, no orbit)."""
    system = _system(system)
    return PeriodicGait(**_eom._gait(system, q0, qd0, domain, float(tolerance), int(max_iterations)))
