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

Contacts are counted, timed and their peak force found from the integrator, not from the
output grid (:class:`_ContactLog`): every output interval that ends in a different contact
state than it began, or whose gap could reach the wall within it (gap < 2 |gap rate| x
interval), is integrated again from its start on a finer grid, recursively, down to
``CONTACT_RESOLUTION`` seconds; the largest contact forces are then bracketed and zoomed in
on. The contact count, their durations and the peak force so no longer depend on the output
step (a contact of 0.3 us at c_N = 1e14 N/m between two 10 us output points is counted). The
state's history itself is the integrator's, unchanged by these re-integrations.

Work is bounded: at most ``options.max_steps_per_chunk`` integrator steps per chunk (spread
over its output intervals); a model too stiff for that ends in NumericalError, not a hang.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import casadi as ca
import numpy as np

from ..errors import NumericalError
from ..model import ChainModel, chain_model, check_start, wall_radius
from ..model.damping import damping_ratio
from ..params import ParameterError, Scenario, validate
from .integrators import METHODS, integrator
from .signals import low_pass_derivative

INTEGRATORS = METHODS
OUTCOMES = ("docked", "exited", "missed", "timeout")

#: A tip more than this far [m] beyond the nozzle wall where it crosses the throat or the exit
#: plane went through the wall rather than along it (the penalty wall's penetration is ~1e-4 m
#: at the forces seen here: c_N = 1e8 N/m, forces ~1e4 N).
WALL_TOLERANCE = 0.01


@dataclass(frozen=True)
class SimulationOptions:
    """Numerical settings of a docking simulation."""

    integrator: str = "erk"  # one of INTEGRATORS; erk (RK45, adaptive) measured fastest
    time_limit: float = 4.0  # s
    output_step: float = 1e-5  # s, the grid on which outputs and accelerations are given
    chunk: float = 0.02  # s, integrated per call before the outcome is checked
    reltol: float = 1e-10
    abstol: float = 1e-10
    # s, bound on the integrator's step (0: none). Unbounded, erk stepped over whole grazing
    # contacts at the throat's lip (4 of 966 Monte Carlo samples); 0.1 ms, about the shortest
    # contact at n = 10, costs nothing measurable (docs/docking.md).
    max_step: float = 1e-4
    compiled: bool = False  # the model's ODE and output functions compiled to C (erk only; ~2x)
    filter_hz: float = 20.0  # Hz, cut-off of the low-pass filtered peak (see docs/docking.md)
    first_phase: float = 0.2  # s after the first contact: the window of the first-phase peak
    # bound on the integrator's work per chunk (its max_num_steps, spread over the chunk's output
    # intervals, at least 1000 each): beyond it the run fails (NumericalError) instead of hanging
    max_steps_per_chunk: int = 2_000_000

    def __post_init__(self):
        if self.integrator not in INTEGRATORS:
            raise ParameterError(f"integrator must be one of {', '.join(INTEGRATORS)}, not {self.integrator!r}")
        for name, lo, hi, unit in (("time_limit", 0, 1e4, "s"), ("output_step", 0, 1e-2, "s"),
                                   ("chunk", 0, 10, "s"), ("reltol", 0, 1e-2, "1"), ("abstol", 0, 1, "1"),
                                   ("filter_hz", 0, 1e5, "Hz"), ("first_phase", 0, 1e4, "s")):
            v = getattr(self, name)
            if not (lo < v <= hi):
                u = "" if unit == "1" else f" {unit}"
                raise ParameterError(f"{name} = {v!r}{u} is out of range: must be > {lo:g} and <= {hi:g}{u}")
        if not 0 <= self.max_step <= self.chunk:
            raise ParameterError(f"max_step = {self.max_step!r} s is out of range: must be >= 0 and <= chunk "
                                 f"({self.chunk:g}) s")
        if self.compiled and self.integrator != "erk":
            raise ParameterError(f"compiled = True needs integrator = 'erk', not {self.integrator!r}: compiled "
                                 "functions carry no derivatives, which cvodes and rosenbrock need")
        if not (isinstance(self.max_steps_per_chunk, int) and self.max_steps_per_chunk >= 1000):
            raise ParameterError(f"max_steps_per_chunk = {self.max_steps_per_chunk!r} is out of range: must be an "
                                 "integer >= 1000")
        if self.chunk < self.output_step:
            raise ParameterError(f"chunk = {self.chunk:g} s must be >= output_step = {self.output_step:g} s")


def initial_state(model: ChainModel, scenario: Scenario) -> np.ndarray:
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
class DockingResult:
    """Time histories on the output grid and the summary of one docking simulation.

    Arrays are indexed by grid point; angles in rad, accelerations in rad/s^2 (SI inside);
    the summary has degrees where its key says so.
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
    diagnostic_t: np.ndarray  # (K,) s, the output points where energy and momenta were evaluated
    energy: np.ndarray  # (K,) J, kinetic + elastic + contact
    momentum: np.ndarray  # (K, 3) px, py [kg m/s], H about the initial centre of mass [kg m^2/s]
    t_event: float  # s, time of docking/exit, or the time limit
    wall_s: float
    summary: dict = field(default_factory=dict)
    #: (start, end, peak force) of every contact [s, s, N], from the integrator (module docstring)
    contact_episodes: tuple[tuple[float, float, float], ...] = ()
    #: (N,) N m, the bending moment at the probe's root (the joint between tug and link 1) that
    #: the probe exerts on its first link: spring, joint damper and structural damping
    root_bending_moment: np.ndarray | None = None

    @property
    def docked(self) -> bool:
        return self.outcome == "docked"


#: Contact intervals are re-integrated down to sub-intervals of this length [s]: a contact's
#: start and end are known to within it, and one shorter than it (none is: 0.2 us at c_N = 1e14 N/m)
#: could be missed.
CONTACT_RESOLUTION = 1e-8
#: Points of each re-integration of an interval; zoom steps on each of the largest forces.
REFINE_POINTS = 16
PEAK_ZOOMS = 8
PEAK_EPISODES = 3
#: Every contact is sampled at least this densely [s] (re-integrated where the output grid is
#: coarser) before its peak force is zoomed in on: the force oscillates within a contact, with
#: the chain's modes, and a zoom can only find the peak of the hump it starts on.
PEAK_SPACING = 1e-5


class _ContactLog:
    """Contact samples from re-integrating the intervals where the contact state changes or
    could change (module docstring): with the output grid's samples they give contacts,
    durations and peaks independent of the output step."""

    def __init__(self, model: ChainModel, options: SimulationOptions, p, c):
        self.model, self.options, self.p, self.c = model, options, p, c
        self.t: list[np.ndarray] = []
        self.x: list[np.ndarray] = []
        self.f: list[np.ndarray] = []
        self.grid_f: list[np.ndarray] = []  # the contact forces on the output grid, chunk by chunk
        self._integrator: ca.Function | None = None

    def contact(self, X: np.ndarray):
        nq = self.model.nq
        g, gd, f = (v.full().T for v in self.model["contact"](X[:, :nq].T, X[:, nq:].T, self.p))
        return g, gd, f

    @staticmethod
    def suspects(g, gd, f, h: float) -> np.ndarray:
        """Intervals (between consecutive rows) to look into: the contact state changes, or it
        is free at both ends but the gap could close within the interval."""
        touching = f.max(axis=1) > 0
        near = (g - 2.0 * np.abs(gd) * h).min(axis=1) < 0
        free = ~touching[:-1] & ~touching[1:]
        return (touching[:-1] != touching[1:]) | (free & (near[:-1] | near[1:]))

    def _integrate(self, x0: np.ndarray, h: float) -> np.ndarray | None:
        """The state at REFINE_POINTS equal steps over [0, h] from x0: one integrator for every
        h, in scaled time tau = t / h (steps at most h / REFINE_POINTS, within max_step)."""
        if self._integrator is None:
            model, options = self.model, self.options
            x = ca.MX.sym("x", 2 * model.nq)
            p = ca.MX.sym("p", len(model.parameter_names))
            c = ca.MX.sym("c", len(self.c))
            h_sym = ca.MX.sym("h")
            dae = {"x": x, "p": ca.vertcat(p, c, h_sym), "ode": h_sym * model.ode(x, p, c)}
            grid = np.linspace(0.0, 1.0, REFINE_POINTS + 1)[1:]
            self._integrator = integrator("docking_refine", options.integrator, dae, grid, options.reltol,
                                          options.abstol, steps_per_interval(options), 1.0 / REFINE_POINTS)
        try:
            X = self._integrator(x0=x0, p=np.r_[self.p, self.c, h])["xf"].full().T
        except RuntimeError:
            return None  # the output grid's samples stand for this interval
        return X if np.all(np.isfinite(X)) else None

    def refine(self, t0: float, x0: np.ndarray, h: float, start=None) -> None:
        """Re-integrate [t0, t0 + h] from x0 and recurse into its suspect sub-intervals."""
        X = self._integrate(x0, h)
        if X is None:
            return
        T = t0 + np.linspace(0.0, h, REFINE_POINTS + 1)[1:]
        g, gd, f = self.contact(X)
        self.t.append(T)
        self.x.append(X)
        self.f.append(f)
        sub = h / REFINE_POINTS
        if sub <= CONTACT_RESOLUTION:
            return
        g0, gd0, f0 = start if start is not None else self.contact(x0[None, :])
        G, GD, F = np.vstack([g0, g]), np.vstack([gd0, gd]), np.vstack([f0, f])
        Xs, Ts = np.vstack([x0[None, :], X]), np.concatenate(([t0], T))
        for i in np.flatnonzero(self.suspects(G, GD, F, sub)):
            self.refine(Ts[i], Xs[i], sub, (G[i:i + 1], GD[i:i + 1], F[i:i + 1]))

    def chunk(self, t0: float, x0: np.ndarray, T: np.ndarray, X: np.ndarray, h: float) -> None:
        """Look into the suspect output intervals of one chunk (x0 at t0, then X at T)."""
        Xs, Ts = np.vstack([x0[None, :], X]), np.concatenate(([t0], T))
        g, gd, f = self.contact(Xs)
        if not self.grid_f:
            self.grid_f.append(f[:1])
        self.grid_f.append(f[1:])
        for i in np.flatnonzero(self.suspects(g, gd, f, h)):
            self.refine(Ts[i], Xs[i], Ts[i + 1] - Ts[i], (g[i:i + 1], gd[i:i + 1], f[i:i + 1]))

    def episodes(self, t: np.ndarray, X: np.ndarray, force: np.ndarray) -> list[tuple[float, float, float]]:
        """(start, end, peak) of each contact on the merged timeline (output grid + refined
        samples), the largest peaks zoomed in on first."""
        if self.options.output_step > PEAK_SPACING * (1 + 1e-9):
            T, XX, F = self._merged(t, X, force)
            for *_, a, b in _episodes(T, F):
                t0, x0, end = T[max(a - 1, 0)], XX[max(a - 1, 0)], T[min(b, T.size - 1)]
                while t0 < end - 1e-15:
                    h = min(REFINE_POINTS * PEAK_SPACING, end - t0)
                    x0 = self.refine_only(t0, x0, h)
                    if x0 is None:
                        break
                    t0 += h
        for _ in range(PEAK_ZOOMS):
            T, XX, F = self._merged(t, X, force)
            eps = _episodes(T, F)
            if not eps:
                return []
            grew = False
            for _, _, _, i, _, _ in sorted(eps, key=lambda e: -e[2])[:PEAK_EPISODES]:
                lo, hi = max(i - 1, 0), min(i + 1, T.size - 1)
                if T[hi] - T[lo] > CONTACT_RESOLUTION and hi > lo:
                    before = len(self.t)
                    self.refine_only(T[lo], XX[lo], T[hi] - T[lo])
                    grew |= len(self.t) > before
            if not grew:
                break
        T, _, F = self._merged(t, X, force)
        return [(a, b, peak) for a, b, peak, *_ in _episodes(T, F)]

    def refine_only(self, t0: float, x0: np.ndarray, h: float) -> np.ndarray | None:
        """Samples of [t0, t0 + h] from x0, without recursion; the state at t0 + h (or None)."""
        X = self._integrate(x0, h)
        if X is None:
            return None
        self.t.append(t0 + np.linspace(0.0, h, REFINE_POINTS + 1)[1:])
        self.x.append(X)
        self.f.append(self.contact(X)[2])
        return X[-1]

    def _merged(self, t, X, force):
        T = np.concatenate([t, *self.t])
        XX = np.concatenate([X, *self.x]) if self.x else X
        F = np.concatenate([force, *self.f]) if self.f else force
        order = np.argsort(T, kind="stable")
        return T[order], XX[order], F[order]


def _episodes(T: np.ndarray, F: np.ndarray) -> list[tuple[float, float, float, int, int, int]]:
    """(start, end, peak, index of the peak, index of the first sample, index after the last)
    of each run of samples in contact: start at its first sample, end at the first sample
    after it (or the last sample)."""
    touching = F.max(axis=1) > 0
    if not touching.any():
        return []
    edges = np.diff(np.concatenate(([0], touching.astype(np.int8), [0])))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    out = []
    for a, b in zip(starts, ends):
        seg = F[a:b].max(axis=1)
        k = int(a + np.argmax(seg))
        out.append((float(T[a]), float(T[min(b, T.size - 1)]), float(seg.max()), k, int(a), int(b)))
    return out


def simulate_docking(
    scenario: Scenario,
    options: SimulationOptions = SimulationOptions(),
    progress: Callable[[float, float], None] | None = None,
) -> DockingResult:
    """Simulate the docking stage of ``scenario`` with ``scenario.probe.links`` links.

    ``progress(t, time_limit)`` is called after each chunk.
    """
    check_start(validate(scenario))
    wall0 = time.perf_counter()
    model = chain_model("docking", scenario.probe.links, options.compiled)
    p = model.parameter_vector(scenario)
    nq = model.nq
    x = initial_state(model, scenario)
    c = model.damping_input(p, x[:nq], damping_ratio(scenario, "docking"))
    steps = max(1, round(options.chunk / options.output_step))
    dt = options.chunk / steps
    grid = np.linspace(0.0, options.chunk, steps + 1)[1:]
    integrator = _integrator(model, options, grid)
    log = _ContactLog(model, options, p, c)
    d_t, d_e = scenario.nozzle.throat_distance, scenario.nozzle.exit_distance

    s_last = d_e
    ts, xs = [np.zeros(1)], [x[None, :]]
    tips = [model["tip"](x[:nq], x[nq:], p)[0].full().T]
    t0, outcome, t_event = 0.0, "timeout", options.time_limit
    while t0 < options.time_limit - 1e-12:
        try:
            out = integrator(x0=x, p=np.r_[p, c])
        except RuntimeError as exc:
            raise _failure(options, scenario, t0, dt, exc) from None
        X = out["xf"].full().T  # (steps, 2 nq)
        T = t0 + grid
        keep = T <= options.time_limit + 1e-12  # the last chunk stops at the time limit
        X, T = X[keep], T[keep]
        if not np.all(np.isfinite(X)):
            raise NumericalError(f"the {options.integrator} integrator's state became non-finite between t = "
                                 f"{t0:.6f} s and {t0 + options.chunk:.6f} s: likely an extreme parameter "
                                 "(speed, stiffness, mass); try values nearer the presets (casadock params)")
        tip = model["tip"](X[:, :nq].T, X[:, nq:].T, p)[0].full().T  # (steps, 2): s, zeta
        s = tip[:, 0]
        s_prev = np.concatenate(([s_last], s[:-1]))
        # The first grid point past the throat plane (docked) or the exit plane (exited).
        past = np.flatnonzero((s < d_t) | (s > d_e))
        if past.size:
            first = past[0]
            bound = d_t if s[first] < d_t else d_e
            outcome = "docked" if bound == d_t else "exited"
            if abs(tip[first, 1]) > wall_radius(scenario, bound) + WALL_TOLERANCE:
                outcome = "missed"
            frac = (s_prev[first] - bound) / (s_prev[first] - s[first])
            t_event = T[first] - dt + frac * dt
            ts.append(T[: first + 1])
            xs.append(X[: first + 1])
            tips.append(tip[: first + 1])
            log.chunk(t0, x, T[: first + 1], X[: first + 1], dt)
            break
        ts.append(T)
        xs.append(X)
        tips.append(tip)
        log.chunk(t0, x, T, X, dt)
        x, t0, s_last = X[-1], T[-1], s[-1]
        if progress:
            progress(t0, options.time_limit)
    t, X, tip = np.concatenate(ts), np.concatenate(xs), np.concatenate(tips)
    return _result(scenario, options, model, p, c, outcome, t, dt, X, tip, min(t_event, t[-1]), wall0, log)


def steps_per_interval(options: SimulationOptions) -> int:
    """The integrator's max_num_steps (per output interval) that bounds a chunk's work."""
    intervals = max(1, round(options.chunk / options.output_step))
    return max(1000, options.max_steps_per_chunk // intervals)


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
        f"likely cause: a model too stiff or extreme for it (probe.bending_stiffness = {pr.bending_stiffness:g} "
        f"N m^2, contact.stiffness = {scenario.contact.stiffness:g} N/m, {pr.links} links); try values nearer the "
        "presets (casadock params) or --integrator cvodes")


def _integrator(model: ChainModel, options: SimulationOptions, grid: np.ndarray, name: str = "docking") -> ca.Function:
    x = ca.MX.sym("x", 2 * model.nq)
    # the parameters and the damping input c, as one vector
    n_p = len(model.parameter_names)
    pc = ca.MX.sym("p", n_p + model.damping.size1_in(1))
    dae = {"x": x, "p": pc, "ode": model.ode(x, pc[:n_p], pc[n_p:])}
    # the steps per output interval bound the work: see the module docstring
    return integrator(name, options.integrator, dae, grid, options.reltol, options.abstol,
                      steps_per_interval(options), options.max_step)


#: Energy and momenta (diagnostics) are evaluated at every DIAGNOSTIC_STRIDE-th output point
#: and at every point in contact, where the integrator's error is made.
DIAGNOSTIC_STRIDE = 10


def _result(scenario, options, model: ChainModel, p, c, outcome, t, dt, X, tip, t_event, wall0,
            log: _ContactLog) -> DockingResult:
    nq = model.nq
    Q, QD = X[:, :nq].T, X[:, nq:].T
    alpha = model.accelerations(X.T, p, c).full()[model.index("theta_tug")]
    normal = np.concatenate(log.grid_f) if log.grid_f else model["contact"](Q, QD, p)[2].full().T

    pick = np.zeros(t.size, dtype=bool)
    pick[::DIAGNOSTIC_STRIDE] = True
    pick[-1] = True
    pick |= normal.max(axis=1) > 0
    Qd, QDd = Q[:, pick], QD[:, pick]
    kin, el, con = (v.full()[0] for v in model["energy"](Qd, QDd, p))
    lin, ang = model["momentum"](Qd, QDd, p)
    lin = lin.full().T
    _, centre, _ = model["mass_properties"](Q[:, :1], p)
    cx, cy = centre.full().ravel()
    # Angular momentum about the (fixed) initial centre of mass: H_O - r_G0 x p.
    H = ang.full()[0] - (cx * lin[:, 1] - cy * lin[:, 0])
    # the structural damping's dissipated energy, the trapezoid rule over the output grid
    dissipated = np.zeros(t.size)
    if np.any(c):
        P_d = np.asarray(model.damping.map(t.size)(QD, c)[1]).ravel()
        dissipated[1:] = np.cumsum((P_d[1:] + P_d[:-1]) / 2 * np.diff(t))
    energy = kin + el + con
    momentum = np.column_stack([lin, H])
    root = np.asarray(model["joint_moments"](Q, QD, p)).reshape(model.links, -1)[0]
    if np.any(c):  # the structural damping's share: -(C_j B q')_1
        n = model.links
        C = np.zeros((n, n))
        C[np.triu_indices(n)] = c
        C = C + np.triu(C, 1).T
        root = root - C[0] @ (model.joints @ QD)

    episodes = log.episodes(t, X, normal)
    p0 = np.linalg.norm(lin[0])
    # The filtered angular acceleration from the tug's angular velocity, a state: exact at
    # any output step, where filtering the sampled acceleration would alias its kHz content.
    filtered = low_pass_derivative(X[:, nq + model.index("theta_tug")], dt, options.filter_hz)
    first = episodes[0] if episodes else None
    if first is None:
        first_phase_peak = 0.0
    else:
        window = (t >= first[0]) & (t <= first[0] + options.first_phase)
        if not window.any():
            window = t >= first[0] - dt
        first_phase_peak = float(np.degrees(np.abs(filtered[window]).max()))
    wall = time.perf_counter() - wall0
    summary = {
        "case_length_m": scenario.probe.length,
        "links": scenario.probe.links,
        "docked": outcome == "docked",
        "outcome": outcome,
        "t_first_contact_s": None if first is None else first[0],
        "first_contact_duration_s": None if first is None else first[1] - first[0],
        "shortest_contact_s": min((b - a for a, b, _ in episodes), default=None),
        "t_dock_s": float(t_event) if outcome == "docked" else None,
        "peak_tug_angular_acceleration_deg_s2": float(np.degrees(np.abs(alpha).max())),
        "peak_tug_angular_acceleration_filtered_deg_s2": float(np.degrees(np.abs(filtered).max())),
        "peak_first_phase_filtered_deg_s2": first_phase_peak,
        "filter_hz": options.filter_hz,
        "first_phase_s": options.first_phase,
        "peak_contact_force_N": max((peak for _, _, peak in episodes), default=0.0),
        # the probe's root: what sizes its section (stress = moment / section modulus)
        "peak_root_bending_moment_N_m": float(np.abs(root).max()),
        "contacts": len(episodes),
        "momentum_drift_rel": float(np.linalg.norm(lin - lin[0], axis=1).max() / p0),
        "angular_momentum_drift_rel": float(np.abs(H - H[0]).max() / abs(H[0])),
        # |T + V + V_c + dissipated - the start's|, relative: the integration error alone
        "energy_drift_rel": float(np.abs(energy + dissipated[pick] - energy[0]).max() / energy[0]),
        "dissipated_energy_J": float(dissipated[-1]),
        "wall_s": wall,
    }
    bad = [k for k, v in summary.items() if isinstance(v, float) and not math.isfinite(v)]
    if bad:
        raise NumericalError(f"the {options.integrator} integration gave a non-finite {bad[0]} "
                             f"({summary[bad[0]]}) by t = {t[-1]:.6f} s: the state overflowed; likely an extreme "
                             "parameter (speed, stiffness, mass); try values nearer the presets (casadock params)")
    return DockingResult(scenario, options, outcome, t, X, model.coordinates, alpha, filtered, normal, tip,
                         t[pick], energy, momentum, float(t_event), wall, summary, tuple(episodes), root)
