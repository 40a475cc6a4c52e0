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
interval, and the gap's cubic Hermite interpolant within NEAR_MARGIN of the wall), is
integrated again from its start on a finer grid, recursively, down to ``CONTACT_RESOLUTION``
seconds; the largest contact forces are then bracketed and zoomed in on. The contact count,
their durations and the peak force so no longer depend on the output step (a contact of
0.3 us at c_N = 1e14 N/m between two 10 us output points is counted). The state's history
itself is the integrator's, unchanged by these re-integrations.

Work is bounded: at most ``options.max_steps_per_chunk`` integrator steps per chunk (spread
over its output intervals); a model too stiff for that ends in NumericalError, not a hang.

The functions a run evaluates (the chunk: integrator and outputs; the contact re-integration;
the Hermite sampler; energy and momenta) are built once per link count and numerical settings
(:func:`docking_functions`) and, where a C compiler exists, compiled whole to C, the
integrator's adaptive stepping included (docs/performance.md).
"""

from __future__ import annotations

import math
import threading
import time
import warnings
from dataclasses import dataclass
from typing import Callable

import casadi as ca
import numpy as np

from .. import interrupt
from ..errors import NumericalError
from ..model import ChainModel, chain_model, check_start, wall_radius
from ..model.chain import ALPHA, FORCE, GAP, GAP_RATE, ROOT, TIP
from ..model.compiled import compile_functions, compiler
from ..model.damping import damping_ratio
from ..params import ParameterError, Scenario, check, param, validate
from ..records import Record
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

    integrator: str = param("erk", choices=INTEGRATORS)  # erk (RK45, adaptive) measured fastest
    time_limit: float = param(4.0, "s", 0, 1e4, low_open=True)
    # the grid on which outputs and accelerations are given
    output_step: float = param(1e-5, "s", 0, 1e-2, low_open=True)
    chunk: float = param(0.02, "s", 0, 10, low_open=True)  # integrated per call before the outcome is checked
    reltol: float = param(1e-10, "1", 0, 1e-2, low_open=True)
    abstol: float = param(1e-10, "1", 0, 1, low_open=True)
    # bound on the integrator's step (0: none; at most chunk). Unbounded, erk stepped over whole
    # grazing contacts at the throat's lip (4 of 966 Monte Carlo samples); 0.1 ms, about the
    # shortest contact at n = 10, costs nothing measurable (docs/docking.md).
    max_step: float = param(1e-4, "s", 0)
    # the run's functions, integrator included, compiled to C (docking_functions; erk only): None
    # (the default) where a C compiler exists and the integrator is erk, True insists (a warning
    # and the interpreted functions if compilation fails), False never. The compiled functions give
    # the same numbers to the bit (the same operations in the same order), several times as fast.
    compiled: bool | None = param(None, flag=True)
    filter_hz: float = param(20.0, "Hz", 0, 1e5, low_open=True)  # cut-off of the low-pass filtered peak (docs/docking.md)
    first_phase: float = param(0.2, "s", 0, 1e4, low_open=True)  # after the first contact: the first-phase peak's window
    # bound on the integrator's work per chunk (its max_num_steps, spread over the chunk's output
    # intervals, at least 1000 each): beyond it the run fails (NumericalError) instead of hanging
    max_steps_per_chunk: int = param(2_000_000, "1", 1000, integer=True)
    # energy and momenta along the run (the summary's drift figures and dissipated energy, the
    # integration's own check); False skips them, those fields None: for batches that report
    # none of them (the Monte Carlo study's MC_OPTIONS)
    diagnostics: bool = param(True, flag=True)

    def __post_init__(self):
        check(self)
        if self.max_step > self.chunk:
            raise ParameterError(f"max_step = {self.max_step!r} s is out of range: must be >= 0 and <= chunk "
                                 f"({self.chunk:g}) s")
        if self.compiled is True and self.integrator != "erk":
            raise ParameterError(f"compiled = True needs integrator = 'erk', not {self.integrator!r}: compiled "
                                 "functions carry no derivatives, which cvodes and rosenbrock need")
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
#: Intervals this short [s] or shorter, at the contact stiffness INTERPOLATE_STIFFNESS [N/m],
#: are sampled from the cubic Hermite interpolant of the states and their derivatives (the ODE)
#: at both ends instead of being re-integrated. Its error, h^4 / 384 max |x^(4)|, goes with
#: (h omega)^4, omega the penalty spring's frequency ~ sqrt(c_N): at c_N = 1e8 N/m and h = 1 us
#: it is ~1e-15 m, far below the integrator's own, so the bound is scaled by
#: sqrt(INTERPOLATE_STIFFNESS / c_N) to keep h omega (at c_N = 1e14 N/m no interval is
#: interpolated). Two ODE evaluations replace about a hundred.
INTERPOLATE_BELOW = 1e-6
INTERPOLATE_STIFFNESS = 1e8
#: An interval free at both ends is looked into where the gap's cubic Hermite interpolant comes
#: within NEAR_MARGIN h (|g'_0| + |g'_1|) of the wall. Measured on 150 Monte Carlo samples
#: (docs/performance.md): a contact inside such an interval shows as a bounce, the interpolant's
#: minimum below -0.089 h (|g'_0| + |g'_1|) in every one of 32 cases; the interpolant's own error
#: over a free interval was at most 8e-10 m at h = 0.2 ms, ~1e-5 of h (|g'_0| + |g'_1|). Of the
#: intervals the reach test alone sends, 88 % are free of contact and dropped by this margin.
NEAR_MARGIN = 0.25


def _hermite_basis(tau: np.ndarray) -> tuple[np.ndarray, ...]:
    """The cubic Hermite basis at tau in [0, 1]: p(tau) = y0 H00 + h y0' H10 + y1 H01 + h y1' H11."""
    return (2 * tau**3 - 3 * tau**2 + 1, tau**3 - 2 * tau**2 + tau, -2 * tau**3 + 3 * tau**2, tau**3 - tau**2)


_HERMITE = _hermite_basis(np.linspace(0.0, 1.0, 33))  # the near-wall screening's samples of an interval


class _Evaluation:
    """A CasADi function of numpy vectors with one dense output, evaluated in place
    (Function.buffer: no DM in between); the output comes back as a (columns, rows) array, i.e.
    one row per output point. A failed evaluation is repeated as an ordinary call, which raises
    CasADi's RuntimeError with its message."""

    def __init__(self, f: ca.Function):
        self.f = f
        self._buffer, self._trigger = f.buffer()
        self._args = [np.zeros(f.nnz_in(i)) for i in range(f.n_in())]
        for i, a in enumerate(self._args):
            self._buffer.set_arg(i, memoryview(a))
        self._shape = (f.size2_out(0), f.size1_out(0))

    def __call__(self, *args) -> np.ndarray:
        for a, v in zip(self._args, args):
            a[:] = v
        out = np.empty(self._shape)  # CasADi's column-major (rows, columns) is this C-ordered array
        self._buffer.set_res(0, memoryview(out))
        self._trigger()
        if self._buffer.ret():
            self.f(*args)
            raise RuntimeError(f"evaluation of {self.f.name()} failed")
        return out


class _ContactLog:
    """Contact samples from re-integrating the intervals where the contact state changes or
    could change (module docstring): with the output grid's samples they give contacts,
    durations and peaks independent of the output step."""

    def __init__(self, model: ChainModel, functions: DockingFunctions, options: SimulationOptions, p, c,
                 stiffness: float):
        self.model, self.functions, self.options = model, functions, options
        self.interpolate_below = INTERPOLATE_BELOW * math.sqrt(INTERPOLATE_STIFFNESS / stiffness)
        self.longest = _longest_refined(options) * (1 + 1e-9)
        self.t: list[np.ndarray] = []
        self.x: list[np.ndarray] = []
        self.f: list[np.ndarray] = []
        self._integrator: _Evaluation | None = None
        self._interpolant: _Evaluation | None = None
        self._pch = np.concatenate([p, c, [0.0]])  # (p, c, h): h set per call
        self._offsets: dict[float, np.ndarray] = {}  # h -> the sample times in [0, h] after 0
        self._timeline: tuple | None = None  # _merged's last: (t, T, F, block, row, blocks merged)

    def offsets(self, h: float) -> np.ndarray:
        """np.linspace(0, h, REFINE_POINTS + 1)[1:], kept per h (a few values recur)."""
        out = self._offsets.get(h)
        if out is None:
            out = self._offsets[h] = np.linspace(0.0, h, REFINE_POINTS + 1)[1:]
        return out

    @staticmethod
    def suspects(g, gd, f, h: float) -> np.ndarray:
        """Intervals (between consecutive rows) to look into: the contact state changes, or it
        is free at both ends but the gap could close within the interval: at either end the
        gap is within reach at twice its rate (g < 2 |g'| h), and at either wall the gap's cubic
        Hermite interpolant (from g and g' at both ends) comes within NEAR_MARGIN h (|g'_0| +
        |g'_1|) of it."""
        touching = f.max(axis=1) > 0  # either wall
        near = (g - (2.0 * h) * np.abs(gd)).min(axis=1) < 0
        out = touching[:-1] != touching[1:]
        candidates = (near[:-1] | near[1:]) & ~(touching[:-1] | touching[1:])
        if not candidates.any():
            return out
        i = np.flatnonzero(candidates)
        g0, g1, r0, r1 = g[i], g[i + 1], (h * gd[i]), (h * gd[i + 1])
        curve = (g0[..., None] * _HERMITE[0] + r0[..., None] * _HERMITE[1] + g1[..., None] * _HERMITE[2]
                 + r1[..., None] * _HERMITE[3]).min(axis=2)
        out[i[(curve < NEAR_MARGIN * (np.abs(r0) + np.abs(r1))).any(axis=1)]] = True
        return out

    def _integrate(self, x0: np.ndarray, h: float, x1: np.ndarray | None = None):
        """The state at REFINE_POINTS equal steps over [0, h] from x0 and the contact's gap, gap
        rate and force there, (X, g, gd, f), or None: one integrator for every h, in scaled time
        tau = t / h (steps within max_step, _refine_function), and the contact function on its
        points, in one call. Where h <= INTERPOLATE_BELOW and the state x1 at h is known,
        the points come from the Hermite interpolant instead (_interpolate; the bound scaled
        with the contact stiffness)."""
        if x1 is not None and h <= self.interpolate_below:
            return self._interpolate(x0, x1, h)
        assert h <= self.longest, (h, self.longest)  # the refine function's step bound assumes it
        if self._integrator is None:
            self._integrator = _Evaluation(self.functions.refine)
        self._pch[-1] = h
        try:
            out = self._integrator(x0, self._pch)
        except RuntimeError:
            return None  # the output grid's samples stand for this interval
        if not np.all(np.isfinite(out)):
            return None
        return self._split(out)

    def _split(self, out: np.ndarray):
        n = 2 * self.model.nq
        return out[:, :n], out[:, n:n + 2], out[:, n + 2:n + 4], out[:, n + 4:n + 6]

    def _interpolate(self, x0: np.ndarray, x1: np.ndarray, h: float):
        """As _integrate, from the cubic Hermite interpolant between (x0, x0') and (x1, x1') over
        [0, h] (x' from the ODE): one call of two ODE evaluations and the contact function."""
        if self._interpolant is None:
            self._interpolant = _Evaluation(self.functions.interpolate)
        self._pch[-1] = h
        out = self._interpolant(x0, x1, self._pch)
        return self._split(out) if np.all(np.isfinite(out)) else None

    def refine(self, t0: float, x0: np.ndarray, h: float, start, x1: np.ndarray) -> None:
        """Re-integrate [t0, t0 + h] from x0 (whose contact (g, gd, f) rows are ``start``; x1 the
        state at t0 + h) and recurse into its suspect sub-intervals."""
        sampled = self._integrate(x0, h, x1)
        if sampled is None:
            return
        X, g, gd, f = sampled
        T = t0 + self.offsets(h)
        self.t.append(T)
        self.x.append(X)
        self.f.append(f)
        sub = h / REFINE_POINTS
        if sub <= CONTACT_RESOLUTION:
            return
        g0, gd0, f0 = start
        G, GD, F = np.concatenate((g0, g)), np.concatenate((gd0, gd)), np.concatenate((f0, f))
        for i in np.flatnonzero(self.suspects(G, GD, F, sub)):
            xi, ti = (x0, t0) if i == 0 else (X[i - 1], T[i - 1])
            self.refine(ti, xi, sub, (G[i:i + 1], GD[i:i + 1], F[i:i + 1]), X[i])

    def chunk(self, t0: float, x0: np.ndarray, T: np.ndarray, X: np.ndarray, h: float, Y: np.ndarray) -> None:
        """Look into the suspect output intervals of one chunk (x0 at t0, then X at T; Y the
        point outputs, OUTPUT_ROWS, at x0 and X)."""
        g, gd, f = Y[:, GAP], Y[:, GAP_RATE], Y[:, FORCE]
        for i in np.flatnonzero(self.suspects(g, gd, f, h)):
            xi, ti = (x0, t0) if i == 0 else (X[i - 1], T[i - 1])
            self.refine(ti, xi, T[i] - ti, (g[i:i + 1], gd[i:i + 1], f[i:i + 1]), X[i])

    def episodes(self, t: np.ndarray, X: np.ndarray, force: np.ndarray) -> list[tuple[float, float, float]]:
        """(start, end, peak) of each contact on the merged timeline (output grid + refined
        samples), the largest peaks zoomed in on first."""
        if self.options.output_step > PEAK_SPACING * (1 + 1e-9):
            T, state, F = self._merged(t, X, force)
            for *_, a, b in _episodes(T, F):
                t0, x0, end = T[max(a - 1, 0)], state(max(a - 1, 0)), T[min(b, T.size - 1)]
                while t0 < end - 1e-15:
                    h = min(REFINE_POINTS * PEAK_SPACING, end - t0)
                    x0 = self.refine_only(t0, x0, h)
                    if x0 is None:
                        break
                    t0 += h
        for _ in range(PEAK_ZOOMS):
            T, state, F = self._merged(t, X, force)
            eps = _episodes(T, F)
            if not eps:
                return []
            grew = False
            for _, _, _, i, _, _ in sorted(eps, key=lambda e: -e[2])[:PEAK_EPISODES]:
                lo, hi = max(i - 1, 0), min(i + 1, T.size - 1)
                if T[hi] - T[lo] > CONTACT_RESOLUTION and hi > lo:
                    before = len(self.t)
                    self.refine_only(T[lo], state(lo), T[hi] - T[lo], state(hi))
                    grew |= len(self.t) > before
            if not grew:
                break
        T, _, F = self._merged(t, X, force)
        return [(a, b, peak) for a, b, peak, *_ in _episodes(T, F)]

    def refine_only(self, t0: float, x0: np.ndarray, h: float, x1: np.ndarray | None = None) -> np.ndarray | None:
        """Samples of [t0, t0 + h] from x0 (x1 at t0 + h, if known), without recursion; the state
        at t0 + h (or None)."""
        sampled = self._integrate(x0, h, x1)
        if sampled is None:
            return None
        X, _, _, f = sampled
        self.t.append(t0 + self.offsets(h))
        self.x.append(X)
        self.f.append(f)
        return X[-1]

    def _merged(self, t, X, force):
        """The merged timeline, sorted: times, a function giving the state at a position of it,
        and forces (the states are looked up, not concatenated: they are wanted at a few points).
        Kept between calls: the sample blocks added since the last are appended to the sorted
        timeline and the two merged by a stable sort (two sorted runs: linear), the order of a
        stable sort of all of them, not every block concatenated and sorted again at every zoom."""
        fresh = self._timeline is None or self._timeline[0] is not t
        if fresh:
            T, F, block, row, first = t, force, np.zeros(t.size, dtype=np.intp), np.arange(t.size), 0
        else:
            _, T, F, block, row, first = self._timeline
        new = range(first, len(self.t))
        if len(new):
            T = np.concatenate([T, *(self.t[k] for k in new)])
            F = np.concatenate([F, *(self.f[k] for k in new)])
            block = np.concatenate([block, *(np.full(len(self.t[k]), k + 1, dtype=np.intp) for k in new)])
            row = np.concatenate([row, *(np.arange(len(self.t[k])) for k in new)])
        if fresh or len(new):
            order = np.argsort(T, kind="stable")
            T, F, block, row = T[order], F[order], block[order], row[order]
        self._timeline = (t, T, F, block, row, len(self.t))
        sources = [X, *self.x]

        def state(i: int) -> np.ndarray:
            return sources[block[i]][row[i]]
        return T, state, F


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
    model = chain_model("docking", scenario.probe.links)
    functions = docking_functions(scenario.probe.links, options)
    p = model.parameter_vector(scenario)
    nq = model.nq
    x = initial_state(model, scenario)
    c = model.damping_input(p, x[:nq], damping_ratio(scenario, "docking"))
    pc = np.r_[p, c]
    dt = options.chunk / _intervals(options)
    grid = _grid(options)
    step = _Evaluation(functions.chunk)
    log = _ContactLog(model, functions, options, p, c, scenario.contact.stiffness)
    d_t, d_e = scenario.nozzle.throat_distance, scenario.nozzle.exit_distance

    s_last = d_e
    y = model.outputs(x, p, c).full().T  # (1, OUTPUT_ROWS) at t = 0
    ts, xs, ys = [np.zeros(1)], [x[None, :]], [y]
    t0, outcome, t_event = 0.0, "timeout", options.time_limit
    while t0 < options.time_limit - 1e-12:
        interrupt.check()
        try:
            out = step(x, pc)  # (steps, 2 nq + OUTPUT_ROWS)
        except RuntimeError as exc:
            raise _failure(options, scenario, t0, dt, exc) from None
        T = t0 + grid
        keep = T <= options.time_limit + 1e-12  # the last chunk stops at the time limit
        out, T = out[keep], T[keep]
        X, Y = out[:, :2 * nq], out[:, 2 * nq:]
        if not np.all(np.isfinite(X)):
            raise NumericalError(f"the {options.integrator} integrator's state became non-finite between t = "
                                 f"{t0:.6f} s and {t0 + options.chunk:.6f} s: likely an extreme parameter "
                                 "(speed, stiffness, mass); try values nearer the presets (casadock params)")
        tip = Y[:, TIP]  # (steps, 2): s, zeta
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
            T, X, Y = T[: first + 1], X[: first + 1], Y[: first + 1]
        ts.append(T)
        xs.append(X)
        log.chunk(t0, x, T, X, dt, np.vstack([y[-1:], Y]))
        ys.append(Y)
        if past.size:
            break
        x, t0, s_last, y = X[-1], T[-1], s[-1], Y
        if progress:
            progress(t0, options.time_limit)
    t, X, Y = np.concatenate(ts), np.concatenate(xs), np.concatenate(ys)
    return _result(scenario, options, model, functions, p, c, outcome, t, dt, X, Y, min(t_event, t[-1]), wall0,
                   log)


def steps_per_interval(options: SimulationOptions) -> int:
    """The integrator's max_num_steps (per output interval) that bounds a chunk's work."""
    return max(1000, options.max_steps_per_chunk // _intervals(options))


def _intervals(options: SimulationOptions) -> int:
    """The output intervals of one chunk."""
    return max(1, round(options.chunk / options.output_step))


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


@dataclass(frozen=True)
class DockingFunctions:
    """The CasADi functions a docking run evaluates, for one link count and numerical settings
    (docking_functions). Compiled, they are one shared library of C generated by CasADi from the
    whole functions, the erk integrator's adaptive stepping included: the same operations in
    the same order as the interpreted ones (the same numbers to the bit) without the
    interpreter's cost per step and per call."""

    chunk: ca.Function  # (x0, (p, c)) -> one chunk: states and outputs on its grid (_stepper)
    refine: ca.Function  # (x0, (p, c, h)) -> states and contact at REFINE_POINTS over [0, h]
    interpolate: ca.Function  # (x0, x1, (p, c, h)) -> the same from the cubic Hermite interpolant
    energy: ca.Function  # the model's (q, qd, p) -> (kinetic, elastic, contact)
    momentum: ca.Function  # the model's (q, qd, p) -> (linear, angular about the origin)
    compiled: bool


#: The functions of a run, built (and compiled) once per link count and numerical settings
#: and reused by the runs that share them (a Monte Carlo's samples, a benchmark's repeats);
#: each run evaluates them through its own buffers (_Evaluation). Bounded: the least recently
#: used set goes first.
_FUNCTIONS: dict[tuple, DockingFunctions] = {}
_FUNCTIONS_KEPT = 32
_FUNCTIONS_LOCK = threading.Lock()  # runs in threads (a dask worker's) share the cache


def docking_functions(links: int, options: SimulationOptions) -> DockingFunctions:
    """The functions that ``options`` simulate a docking of ``links`` links with: compiled to C
    (casadock.model.compiled: once per machine and set of numerical settings, about 1 s of the C
    compiler at n = 10 and 40 s at n = 40, then loaded from the cache) if ``options.compiled``,
    or, where that is None, if the integrator is erk and a C compiler exists; interpreted, with
    a warning, where compilation fails."""
    compiled = options.compiled
    if compiled is None:
        compiled = options.integrator == "erk" and compiler() is not None
    key = (links, *_integration_key(options), options.chunk, options.output_step, compiled)  # the grid's too
    with _FUNCTIONS_LOCK:
        hit = _FUNCTIONS.pop(key, None)
        if hit is None:
            hit = _build(chain_model("docking", links), options, compiled)
        _FUNCTIONS[key] = hit  # most recent last
        while len(_FUNCTIONS) > _FUNCTIONS_KEPT:
            del _FUNCTIONS[next(iter(_FUNCTIONS))]
        return hit


def _build(model: ChainModel, options: SimulationOptions, compiled: bool) -> DockingFunctions:
    n_p, n_c = len(model.parameter_names), model.damping.size1_in(1)
    functions = [_stepper(model, options, _grid(options)), _refine_function(model, options, n_c),
                 _interpolant_function(model, n_p, n_c), model["energy"], model["momentum"]]
    if compiled:
        try:
            # -O1: -O2 runs the chunk ~2 % faster at n = 10 but compiles 1.5x longer there and
            # 3x at n = 40 (100 s against 37 s: gcc on the unrolled LDL; docs/performance.md)
            functions = compile_functions(functions, "-O1")
        except RuntimeError as exc:
            warnings.warn(f"{exc}; using the interpreted functions", RuntimeWarning, stacklevel=3)
            compiled = False
    return DockingFunctions(*functions, compiled=compiled)


def _grid(options: SimulationOptions) -> np.ndarray:
    """The output times of one chunk after its start [s]: _intervals(options) equal intervals."""
    return np.linspace(0.0, options.chunk, _intervals(options) + 1)[1:]


def _integration_key(options: SimulationOptions) -> tuple:
    return (options.integrator, options.reltol, options.abstol, steps_per_interval(options), options.max_step)


def _refine_function(model: ChainModel, options: SimulationOptions, n_c: int) -> ca.Function:
    """(x0, (p, c, h)) -> the state at REFINE_POINTS equal steps over [0, h] and the contact
    function's gap, gap rate and force there, rows by points: one integrator for every h, in
    scaled time tau = t / h, its steps chosen by its error control (the samples in between from
    its dense output) within max_step."""
    n, n_p = 2 * model.nq, len(model.parameter_names)
    x = ca.MX.sym("x", n)
    p = ca.MX.sym("p", n_p)
    c = ca.MX.sym("c", n_c)
    h_sym = ca.MX.sym("h")
    dae = {"x": x, "p": ca.vertcat(p, c, h_sym), "ode": h_sym * model.ode(x, p, c)}
    grid = np.linspace(0.0, 1.0, REFINE_POINTS + 1)[1:]
    # The steps are the integrator's own error control's, within max_step: in tau that is
    # max_step / h for the longest interval re-integrated, _longest_refined(options).
    tau_step = min(1.0, options.max_step / _longest_refined(options)) if options.max_step else 1.0
    F = integrator("docking_refine", options.integrator, dae, grid, options.reltol,
                   options.abstol, steps_per_interval(options), tau_step)
    x0_sym, pch = ca.MX.sym("x0", n), ca.MX.sym("pch", n_p + n_c + 1)
    X = F(x0=x0_sym, p=pch)["xf"]
    contact = model["contact"].map(REFINE_POINTS)(X[:model.nq, :], X[model.nq:, :], pch[:n_p])
    return ca.Function("docking_refine_contact", [x0_sym, pch], [ca.vertcat(X, *contact)])


def _longest_refined(options: SimulationOptions) -> float:
    """The longest interval [s] the contact log re-integrates: a zoom spans two intervals of the
    output grid or of the peaks' sampling (REFINE_POINTS x PEAK_SPACING)."""
    return 2.0 * max(options.output_step, REFINE_POINTS * PEAK_SPACING)


def _interpolant_function(model: ChainModel, n_p: int, n_c: int) -> ca.Function:
    """(x0, x1, (p, c, h)) -> as _refine_function, from the cubic Hermite interpolant between
    (x0, x0') and (x1, x1') over [0, h] (x' from the ODE)."""
    n = 2 * model.nq
    a, b = ca.MX.sym("x0", n), ca.MX.sym("x1", n)
    pch = ca.MX.sym("pch", n_p + n_c + 1)
    p, c, h_sym = pch[:n_p], pch[n_p:-1], pch[-1]
    tau = np.linspace(0.0, 1.0, REFINE_POINTS + 1)[1:]
    basis = [ca.DM(v[None, :]) for v in _hermite_basis(tau)]
    X = (ca.mtimes(a, basis[0]) + ca.mtimes(h_sym * model.ode(a, p, c), basis[1])
         + ca.mtimes(b, basis[2]) + ca.mtimes(h_sym * model.ode(b, p, c), basis[3]))
    contact = model["contact"].map(REFINE_POINTS)(X[:model.nq, :], X[model.nq:, :], p)
    return ca.Function("docking_interpolate_contact", [a, b, pch], [ca.vertcat(X, *contact)])


def _stepper(model: ChainModel, options: SimulationOptions, grid: np.ndarray) -> ca.Function:
    """(x0, (p, c)) -> one chunk in one call: the state at each point of ``grid`` and, there,
    the model's outputs (ChainModel.outputs), rows (2 nq + OUTPUT_ROWS) by points."""
    n_p = len(model.parameter_names)
    x0 = ca.MX.sym("x0", 2 * model.nq)
    pc = ca.MX.sym("pc", n_p + model.damping.size1_in(1))
    X = _integrator(model, options, grid)(x0=x0, p=pc)["xf"]
    Y = model.outputs.map(len(grid))(X, pc[:n_p], pc[n_p:])
    return ca.Function("docking_chunk", [x0, pc], [ca.vertcat(X, Y)])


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
#: The summary's fields that come from them (None without diagnostics).
DIAGNOSTIC_FIELDS = ("momentum_drift_rel", "angular_momentum_drift_rel", "energy_drift_rel", "dissipated_energy_J")


def _diagnostics(model: ChainModel, functions: DockingFunctions, p, c, t, Q, QD, normal):
    """Energy and momenta at every DIAGNOSTIC_STRIDE-th output point and every point in contact:
    (their times, energy (K,) [J], momentum (K, 3), the summary's drift figures)."""
    pick = np.zeros(t.size, dtype=bool)
    pick[::DIAGNOSTIC_STRIDE] = True
    pick[-1] = True
    pick |= normal.max(axis=1) > 0
    Qd, QDd = Q[:, pick], QD[:, pick]
    kin, el, con = (v.full()[0] for v in functions.energy(Qd, QDd, p))
    lin, ang = functions.momentum(Qd, QDd, p)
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
    drifts = {
        "momentum_drift_rel": float(np.linalg.norm(lin - lin[0], axis=1).max() / np.linalg.norm(lin[0])),
        "angular_momentum_drift_rel": float(np.abs(H - H[0]).max() / abs(H[0])),
        # |T + V + V_c + dissipated - the start's|, relative: the integration error alone
        "energy_drift_rel": float(np.abs(energy + dissipated[pick] - energy[0]).max() / energy[0]),
        "dissipated_energy_J": float(dissipated[-1]),
    }
    return t[pick], energy, np.column_stack([lin, H]), drifts


def _result(scenario, options, model: ChainModel, functions: DockingFunctions, p, c, outcome, t, dt, X, Y, t_event,
            wall0, log: _ContactLog) -> DockingResult:
    nq = model.nq
    Q, QD = X[:, :nq].T, X[:, nq:].T
    alpha, normal, tip = (np.ascontiguousarray(Y[:, k]) for k in (ALPHA, FORCE, TIP))

    if options.diagnostics:
        t_d, energy, momentum, drifts = _diagnostics(model, functions, p, c, t, Q, QD, normal)
    else:
        t_d, energy, momentum = t[:0], np.zeros(0), np.zeros((0, 3))
        drifts = dict.fromkeys(DIAGNOSTIC_FIELDS)
    root = np.ascontiguousarray(Y[:, ROOT])
    if np.any(c):  # the structural damping's share: -(C_j B q')_1
        n = model.links
        C = np.zeros((n, n))
        C[np.triu_indices(n)] = c
        C = C + np.triu(C, 1).T
        root = root - C[0] @ (model.joints @ QD)

    episodes = log.episodes(t, X, normal)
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
        **drifts,
        "wall_s": wall,
    }
    bad = [k for k, v in summary.items() if isinstance(v, float) and not math.isfinite(v)]
    if bad:
        raise NumericalError(f"the {options.integrator} integration gave a non-finite {bad[0]} "
                             f"({summary[bad[0]]}) by t = {t[-1]:.6f} s: the state overflowed; likely an extreme "
                             "parameter (speed, stiffness, mass); try values nearer the presets (casadock params)")
    return DockingResult(scenario, options, outcome, t, X, model.coordinates, alpha, filtered, normal, tip,
                         t_d, energy, momentum, float(t_event), wall, DockingSummary(**summary), tuple(episodes),
                         root)
