"""The docking stage: the probe tip enters the tumbling debris' nozzle (paper Section 4.2).

The ODE of :mod:`casadock.model` is integrated by a CasADi integrator in chunks of
``options.chunk`` seconds, each returning the state on a fine output grid
(``options.output_step``) that resolves the sub-millisecond contacts; after each chunk the
tip's position in the nozzle decides whether the run goes on:

* ``docked``: the tip crossed the throat plane (s < d_throat) inside the nozzle;
* ``exited``: the tip left the nozzle back through the exit plane (s > d_exit);
* ``missed``: the tip crossed either plane outside the wall (by more than
  ``WALL_TOLERANCE``): it went through the wall, not along it;
* ``timeout``: none of these within ``options.time_limit``.

Accelerations (the tug's angular acceleration of Fig. 7 among them) are evaluated from the
model, ``M(q)^-1 F(q, qd)``, at every grid point, never by differencing the output.

Three peaks of the tug's angular acceleration are reported (docs/docking.md shows why):
``peak_tug_angular_acceleration_deg_s2``, the raw peak over the whole docking (the
quantity of the paper's Fig. 7; it grows with the number of links and, over the late,
chaotic sequence of bounces, is sensitive to round-off); ``..._filtered_deg_s2``, the same
after a zero-phase low-pass filter at ``options.filter_hz`` (computed from the tug's angular
velocity, so it does not alias on a coarse output grid); and
``peak_first_phase_filtered_deg_s2``, the filtered peak within ``options.first_phase``
seconds of the first contact, which converges as the link count grows.

The contact law max(0, -c_N g - k_N g') is continuous in the state for k_N = 0 (the paper's
case), so an adaptive integrator steps onto and off a contact under its own error control
and needs no event handling; with k_N > 0 the force jumps at g = 0 and the error control
shortens the step there. What error control cannot see is a contact that begins and ends
between two steps, so the step is bounded (``options.max_step``).

The rooms this stage stands on, which a docking of another model can share:
:mod:`~casadock.simulate.options` (the numerical settings and the chunk grid),
:mod:`~casadock.simulate.functions` (the run's functions, built, compiled and kept),
:mod:`~casadock.simulate.contact_log` (contacts counted, timed and their peak force found from
the integrator, not from the output grid) and :mod:`~casadock.simulate.conservation` (energy
and momenta, the integration's own check).

Work is bounded: at most ``options.max_steps_per_chunk`` integrator steps per chunk (spread
over its output intervals); a model too stiff for that ends in NumericalError, not a hang.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .. import interrupt
from ..errors import NumericalError
from ..model import PlanarModel, chain_model, check_start, wall_radius
from ..model.chain import ALPHA, FORCE, GAP, GAP_RATE, PROFILED, ROOT, TIP
from ..model.links import LinkProperties
from ..model.damping import damping_ratio, symmetric
from ..params import Scenario, validate
from ..records import Record
from .conservation import Conservation, conservation
from .contact_log import ContactLog
from .evaluation import Evaluation
from .functions import DockingFunctions, DockingModel, docking_functions, model_name
from .options import INTEGRATORS, SimulationOptions, check_history, chunk_grid, intervals, steps_per_interval
from .signals import low_pass_derivative

__all__ = ["INTEGRATORS", "OUTCOMES", "WALL_TOLERANCE", "SimulationOptions", "initial_state", "DockingSummary",
           "DockingResult", "simulate_docking"]

OUTCOMES = ("docked", "exited", "missed", "timeout")

#: A tip more than this far [m] beyond the nozzle wall where it crosses the throat or the exit
#: plane went through the wall rather than along it (the penalty wall's penetration is ~1e-4 m
#: at the forces seen here: c_N = 1e8 N/m, forces ~1e4 N).
WALL_TOLERANCE = 0.01

def initial_state(model: PlanarModel, scenario: Scenario) -> np.ndarray:
    """x0 of Fig. 6, generalised: the debris centre at the origin, its nozzle pointing at -x
    turned by ``initial.debris_attitude_deg``; the probe tip on the exit plane at lateral
    offset ``initial.offset`` from the nozzle axis; tug and straight probe along
    ``initial.tug_attitude_deg``, translating at (``speed``, ``lateral_speed``); the debris
    at rest in translation and spinning at omega0; no bending."""
    ini = scenario.initial
    nq = model.nq
    theta2 = math.pi + math.radians(ini.debris_attitude_deg)
    theta1 = math.radians(ini.tug_attitude_deg)
    axis = np.array([math.cos(theta2), math.sin(theta2)])
    lateral = np.array([-axis[1], axis[0]])
    # zeta = -offset: at zero attitude, the lateral axis of a nozzle facing -x is -y.
    tip = scenario.nozzle.exit_distance * axis - ini.offset * lateral
    reach = scenario.tug.probe_offset + scenario.probe.length
    tug = tip - reach * np.array([math.cos(theta1), math.sin(theta1)])
    x = np.zeros(2 * nq)
    x[model.index("x_tug")], x[model.index("y_tug")] = tug
    x[model.index("theta_tug")] = theta1
    for i in range(1, model.links + 1):
        x[model.index(f"phi_{i}")] = theta1
    x[model.index("theta_debris")] = theta2
    x[nq + model.index("x_tug")] = ini.speed
    x[nq + model.index("y_tug")] = ini.lateral_speed
    x[nq + model.index("theta_debris")] = math.radians(scenario.debris.angular_velocity_deg_s)
    return x


@dataclass(frozen=True)
class DockingSummary(Record):
    """The figures of one docking simulation (degrees where the name says so, else SI). The
    contact figures are None when there was no contact; ``t_dock_s`` unless docked."""

    case_length_m: float
    links: int
    docked: bool
    outcome: str  # one of OUTCOMES
    t_first_contact_s: float | None
    first_contact_duration_s: float | None
    shortest_contact_s: float | None
    t_dock_s: float | None
    peak_tug_angular_acceleration_deg_s2: float
    peak_tug_angular_acceleration_filtered_deg_s2: float
    peak_first_phase_filtered_deg_s2: float
    filter_hz: float
    first_phase_s: float
    peak_contact_force_N: float
    # the probe's root: what sizes its section (stress = moment / section modulus)
    peak_root_bending_moment_N_m: float
    contacts: int
    # the diagnostics (None where SimulationOptions.diagnostics is off)
    momentum_drift_rel: float | None
    angular_momentum_drift_rel: float | None
    # |T + V + V_c + dissipated - the start's|, relative: the integration error alone
    energy_drift_rel: float | None
    dissipated_energy_J: float | None
    wall_s: float


@dataclass(frozen=True)
class DockingResult:
    """Time histories on the output grid and the summary of one docking simulation.

    Arrays are indexed by grid point; angles in rad, accelerations in rad/s^2 (SI inside);
    the summary has degrees where its field's name says so.
    """

    scenario: Scenario
    options: SimulationOptions
    outcome: str
    t: np.ndarray  # (N,) s
    x: np.ndarray  # (N, 2 nq) state (q, qd)
    coordinates: tuple[str, ...]
    tug_angular_acceleration: np.ndarray  # (N,) rad/s^2
    tug_angular_acceleration_filtered: np.ndarray  # (N,) rad/s^2, low-pass at options.filter_hz
    contact_force: np.ndarray  # (N, 2) N, upper and lower wall, on the output grid
    tip: np.ndarray  # (N, 2) m, (s, zeta) in the debris frame
    diagnostic_t: np.ndarray  # (K,) s, the output points where energy and momenta were evaluated (K = 0 without)
    energy: np.ndarray  # (K,) J, kinetic + elastic + contact
    momentum: np.ndarray  # (K, 3) px, py [kg m/s], H about the initial centre of mass [kg m^2/s]
    t_event: float  # s, time of docking/exit, or the time limit
    wall_s: float
    summary: DockingSummary
    #: (start, end, peak force) of every contact [s, s, N], from the integrator (module docstring)
    contact_episodes: tuple[tuple[float, float, float], ...] = ()
    #: (N,) N m, the bending moment at the probe's root (the joint between tug and link 1) that
    #: the probe exerts on its first link: spring, joint damper and structural damping
    root_bending_moment: np.ndarray | None = None

    @property
    def docked(self) -> bool:
        return self.outcome == "docked"



def simulate_docking(
    scenario: Scenario,
    options: SimulationOptions = SimulationOptions(),
    progress: Callable[[float, float], None] | None = None,
) -> DockingResult:
    """Simulate the docking stage of ``scenario`` with ``scenario.probe.links`` links.

    ``progress(t, time_limit)`` is called after each chunk.
    """
    check_start(validate(scenario))
    return planar_docking(scenario, options, progress, profiled=model_name(scenario) == "profiled")


def planar_docking(scenario: Scenario, options: SimulationOptions, progress: Callable[[float, float], None] | None,
                   profiled: bool, links: LinkProperties | None = None) -> DockingResult:
    """:func:`simulate_docking` of a checked ``scenario`` in the uniform chain or, if
    ``profiled``, in the profiled one (derivation/profiled.py), its links and joints ``links``
    (default: the scenario's probe cut into ``probe.links`` links, casadock.model.links)."""
    wall0 = time.perf_counter()
    model = chain_model(PROFILED if profiled else "docking", scenario.probe.links)
    functions = docking_functions(scenario.probe.links, options, "profiled" if profiled else "planar")
    p = model.parameter_vector(scenario, links)
    nq = model.nq
    x = initial_state(model, scenario)
    c = model.damping_input(p, x[:nq], damping_ratio(scenario, "docking"))
    flight = fly(model, functions, x, p, c, scenario, options, PLANAR_ROWS, progress)
    return _result(scenario, options, model, functions, p, c, flight, wall0)


@dataclass(frozen=True)
class Rows:
    """Where a model's output rows (its ``outputs``) hold what the stage reads: the tip's axial
    position s and its lateral coordinates in the debris frame, and each wall's gap, gap rate
    and normal force."""

    axial: int
    lateral: slice
    gap: slice
    gap_rate: slice
    force: slice


PLANAR_ROWS = Rows(TIP.start, slice(TIP.start + 1, TIP.stop), GAP, GAP_RATE, FORCE)


@dataclass(frozen=True)
class Flight:
    """A docking run's chunks joined: the output grid, the states and the output rows on it,
    the outcome, the time of the event that ended it, and its contact log."""

    t: np.ndarray
    X: np.ndarray
    Y: np.ndarray
    outcome: str
    t_event: float
    dt: float
    log: ContactLog


def fly(model: DockingModel, functions: DockingFunctions, x: np.ndarray, p: np.ndarray, c: np.ndarray, scenario: Scenario,
        options: SimulationOptions, rows: Rows, progress: Callable[[float, float], None] | None) -> Flight:
    """Integrate chunk by chunk from ``x`` until the tip crosses the throat or the exit plane
    (module docstring) or the time limit, logging the contacts; the stage of any docking model
    (casadock.simulate.functions.DockingModel) whose outputs ``rows`` describes."""
    y = model.outputs(x, p, c).full().T  # (1, output rows) at t = 0
    check_history(options, model.nx + y.shape[1], scenario.probe.links)  # before the history grows
    pc = np.r_[p, c]
    dt = options.chunk / intervals(options)
    grid = chunk_grid(options)
    step = Evaluation(functions.chunk)
    log = ContactLog(functions, pc, options.output_step, scenario.contact.stiffness)
    d_t, d_e = scenario.nozzle.throat_distance, scenario.nozzle.exit_distance
    nx = model.nx

    s_last = d_e
    ts, xs, ys = [np.zeros(1)], [x[None, :]], [y]
    t0, outcome, t_event = 0.0, "timeout", options.time_limit
    while t0 < options.time_limit - 1e-12:
        interrupt.check()
        try:
            out = step(x, pc)  # (steps, nx + output rows)
        except RuntimeError as exc:
            raise _failure(options, scenario, t0, dt, exc) from None
        T = t0 + grid
        keep = T <= options.time_limit + 1e-12  # the last chunk stops at the time limit
        out, T = out[keep], T[keep]
        X, Y = out[:, :nx], out[:, nx:]
        if not np.all(np.isfinite(X)):
            raise NumericalError(f"the {options.integrator} integrator's state became non-finite between t = "
                                 f"{t0:.6f} s and {t0 + options.chunk:.6f} s: likely an extreme parameter "
                                 "(speed, stiffness, mass); try values nearer the presets (casadock params)")
        s = Y[:, rows.axial]
        s_prev = np.concatenate(([s_last], s[:-1]))
        # The first grid point past the throat plane (docked) or the exit plane (exited).
        past = np.flatnonzero((s < d_t) | (s > d_e))
        if past.size:
            first = past[0]
            bound = d_t if s[first] < d_t else d_e
            outcome = "docked" if bound == d_t else "exited"
            if math.hypot(*Y[first, rows.lateral]) > wall_radius(scenario, bound) + WALL_TOLERANCE:
                outcome = "missed"
            frac = (s_prev[first] - bound) / (s_prev[first] - s[first])
            t_event = T[first] - dt + frac * dt
            T, X, Y = T[: first + 1], X[: first + 1], Y[: first + 1]
        ts.append(T)
        xs.append(X)
        both = np.vstack([y[-1:], Y])  # the chunk's start and its points
        log.chunk(t0, x, T, X, dt, both[:, rows.gap], both[:, rows.gap_rate], both[:, rows.force])
        ys.append(Y)
        if past.size:
            break
        x, t0, s_last, y = X[-1], T[-1], s[-1], Y
        if progress:
            progress(t0, options.time_limit)
    t, X, Y = np.concatenate(ts), np.concatenate(xs), np.concatenate(ys)
    return Flight(t, X, Y, outcome, min(t_event, t[-1]), dt, log)


def _failure(options: SimulationOptions, scenario: Scenario, t0: float, dt: float, exc: Exception) -> Exception:
    """The integrator's failure in one sentence: which, where, the likely cause, what to try."""
    text = str(exc)
    if "KeyboardInterrupt" in text:  # Ctrl-C or SIGTERM while CasADi was integrating
        return KeyboardInterrupt()
    detail = next((ln.strip() for ln in reversed(text.splitlines()) if ln.strip() and not any(
        junk in ln for junk in ("Evaluation failed", "Error in Function::call", ".../casadi"))), "")
    pr = scenario.probe
    return NumericalError(
        f"the {options.integrator} integrator could not advance between t = {t0:.6f} s and "
        f"{t0 + options.chunk:.6f} s (its budget of {steps_per_interval(options)} steps per {dt:g} s output "
        f"interval ran out, or the equations gave a non-finite value{': ' + detail if detail else ''}); "
        "likely cause: a model too stiff or extreme for it ("
        + ("probe.profile" if pr.profile is not None else f"probe.bending_stiffness = {pr.bending_stiffness:g} N m^2")
        + f", contact.stiffness = {scenario.contact.stiffness:g} N/m, {pr.links} links); try values nearer the "
        "presets (casadock params) or --integrator cvodes")


def summary_figures(scenario: Scenario, options: SimulationOptions, flight: Flight, episodes: list,
                    alpha: np.ndarray, filtered: np.ndarray, root: np.ndarray) -> dict:
    """The summary's figures of a run but its drifts and wall time, from its contacts and the
    magnitudes, on its output grid, of the tug's angular acceleration, its filtered value and
    the root's bending moment (rad/s^2, N m)."""
    t, dt = flight.t, flight.dt
    first = episodes[0] if episodes else None
    if first is None:
        first_phase_peak = 0.0
    else:
        window = (t >= first[0]) & (t <= first[0] + options.first_phase)
        if not window.any():
            window = t >= first[0] - dt
        first_phase_peak = float(np.degrees(filtered[window].max()))
    return {
        "case_length_m": scenario.probe.length,
        "links": scenario.probe.links,
        "docked": flight.outcome == "docked",
        "outcome": flight.outcome,
        "t_first_contact_s": None if first is None else first[0],
        "first_contact_duration_s": None if first is None else first[1] - first[0],
        "shortest_contact_s": min((b - a for a, b, _ in episodes), default=None),
        "t_dock_s": float(flight.t_event) if flight.outcome == "docked" else None,
        "peak_tug_angular_acceleration_deg_s2": float(np.degrees(alpha.max())),
        "peak_tug_angular_acceleration_filtered_deg_s2": float(np.degrees(filtered.max())),
        "peak_first_phase_filtered_deg_s2": first_phase_peak,
        "filter_hz": options.filter_hz,
        "first_phase_s": options.first_phase,
        "peak_contact_force_N": max((peak for _, _, peak in episodes), default=0.0),
        # the probe's root: what sizes its section (stress = moment / section modulus)
        "peak_root_bending_moment_N_m": float(root.max()),
        "contacts": len(episodes),
    }


def check_finite(summary: dict, options: SimulationOptions, t: np.ndarray) -> None:
    """NumericalError naming the first non-finite figure of a run's summary."""
    bad = [k for k, v in summary.items() if isinstance(v, float) and not math.isfinite(v)]
    if bad:
        raise NumericalError(f"the {options.integrator} integration gave a non-finite {bad[0]} "
                             f"({summary[bad[0]]}) by t = {t[-1]:.6f} s: likely an extreme parameter (speed, "
                             "stiffness, mass); try values nearer the presets (casadock params)")


def _result(scenario, options, model: PlanarModel, functions: DockingFunctions, p, c, flight: Flight,
            wall0) -> DockingResult:
    t, X, Y, outcome, t_event, dt, log = (flight.t, flight.X, flight.Y, flight.outcome, flight.t_event, flight.dt,
                                          flight.log)
    nq = model.nq
    alpha, normal, tip = (np.ascontiguousarray(Y[:, k]) for k in (ALPHA, FORCE, TIP))
    checked = (conservation(model, functions.conservation, p, c, t, X, normal) if options.diagnostics
               else Conservation.skipped(t))
    root = np.ascontiguousarray(Y[:, ROOT])
    if np.any(c):  # the structural damping's share: -(C_j B q')_1
        n = model.links
        C = symmetric(c, n, np.zeros((n, n)))
        root = root - C[0] @ (model.joints @ X[:, nq:].T)

    episodes = log.episodes(t, X, normal)
    # The filtered angular acceleration from the tug's angular velocity, a state: exact at
    # any output step, where filtering the sampled acceleration would alias its kHz content.
    filtered = low_pass_derivative(X[:, nq + model.index("theta_tug")], dt, options.filter_hz)
    wall = time.perf_counter() - wall0
    summary = summary_figures(scenario, options, flight, episodes, np.abs(alpha), np.abs(filtered), np.abs(root))
    summary = {**summary, **checked.drifts(), "wall_s": wall}
    check_finite(summary, options, t)
    return DockingResult(scenario, options, outcome, t, X, model.coordinates, alpha, filtered, normal, tip,
                         checked.t, checked.energy, checked.momentum, float(t_event), wall, DockingSummary(**summary), tuple(episodes),
                         root)
