"""The peaks of a retraction's signals, read from the integrator's dense output, not the output grid.

The mid-probe acceleration of a latched probe oscillates with its link modes, whose periods
(milliseconds at n = 10) are far below the output grid's step (h / samples, 30 ms with the
defaults): the largest value on that grid is not the signal's peak, and it grows with the
number of samples. The peaks here are found in two passes over every control interval
[t_k, t_k + h], each re-integrated from the simulation's own state x(t_k):

1. a sweep: the state at m = ceil(h / peak_step) equal steps (the integrator's dense output,
   its own steps unchanged by the samples), the signals there;
2. a zoom on each of the largest local maxima of the sweep (the ``CANDIDATES`` largest per
   signal over the whole run), from the simulation's state at the interval's start: the two
   sweep steps around it at ZOOM_POINTS points, then the two of those around the largest, and
   so on ZOOM_LEVELS times, down to a spacing of 0.24 us from the default 1 ms sweep.

The integrators run in scaled time tau = (t - t_start) / span, tau in [0, 1], the span a
parameter, so that one serves every window of the same number of points. The sweep runs at
the tolerance SWEEP_TOLERANCE where the run's is tighter: it only places the zooms.

The signals are the mid-probe transverse acceleration |a_mid| [m/s^2], the actuator force
|F| [N] and the vibration energy E_vib [J] (casadock.model.driven). Re-integrating from
x(t_k) keeps the simulation's results themselves untouched: the outputs' grid changes the
integrator's steps, and the latched motion is sensitive to them (docs/retraction.md).
``tests/test_retraction.py`` checks the peaks against a brute-force sampling at 25 us and
their convergence in peak_step.
"""

from __future__ import annotations

import heapq
import math
import warnings
from dataclasses import dataclass

import casadi as ca
import numpy as np

from .. import interrupt
from ..memo import Memo
from ..model import RetractionModel
from ..model.compiled import compile_functions, compiler
from .integrators import integrator

#: The sweep's step [s]: a few samples per period of the stiffest link mode at n = 10 and 5 m,
#: enough to put the largest hump among the zoomed candidates (the convergence test halves it).
PEAK_STEP = 1e-3
#: The sweep's tolerance (relative and absolute) where the run's is tighter: it only places
#: the zooms, which run at the run's tolerances.
SWEEP_TOLERANCE = 1e-6
#: Local maxima of the sweep zoomed in on, per signal.
CANDIDATES = 8
#: Each zoom's points, and how many times it narrows (by ZOOM_POINTS / 2 each time): from
#: 2 ms, spacings of 62 us, 3.9 us and 0.24 us, the last a relative error below 1e-6 at the
#: peak of a mode of 5000 rad/s.
ZOOM_POINTS = 32
ZOOM_LEVELS = 3


@dataclass(frozen=True)
class Peaks:
    """The largest |a_mid| [m/s^2], |F| [N] and E_vib [J] of a run and when each occurs [s]."""

    mid_acceleration: float
    mid_acceleration_time: float
    actuator_force: float
    actuator_force_time: float
    vibration_energy: float
    vibration_energy_time: float


#: Functions per model, keyed by the model's identity (its functions are not hashable), the
#: model kept beside them so that the identity cannot be reused while the entry lives.
_KEPT: Memo[tuple] = Memo(16)


def _per_model(model: RetractionModel, key: tuple, build) -> ca.Function:
    kept, f = _KEPT.get((id(model), *key), lambda: (model, build()))
    assert kept is model
    return f


def signal_function(model: RetractionModel) -> ca.Function:
    """(x, u, p) -> (|a_mid|, |F|, E_vib), compiled to C where a compiler is there (it is
    evaluated on every point of the sweep), else interpreted with a warning."""
    return _per_model(model, ("signals",), lambda: _signal_function(model))


def _signal_function(model: RetractionModel) -> ca.Function:
    f = model.signals
    if compiler() is None:
        warnings.warn("no C compiler: the retraction's peak signals are interpreted (slower)", RuntimeWarning,
                      stacklevel=3)
        return f
    try:
        return compile_functions([f], "-O1")[0]
    except RuntimeError as exc:
        warnings.warn(f"{exc}; the retraction's peak signals are interpreted (slower)", RuntimeWarning, stacklevel=3)
        return f


def _scaled_integrator(model: RetractionModel, points: int, reltol: float, abstol: float,
                       method: str) -> ca.Function:
    """The retraction's ODE in scaled time over tau = k / points, k = 1..points, its
    parameters (p, u, span)."""
    return _per_model(model, ("integrator", points, reltol, abstol, method),
                      lambda: _build_scaled_integrator(model, points, reltol, abstol, method))


def _build_scaled_integrator(model: RetractionModel, points: int, reltol: float, abstol: float,
                             method: str) -> ca.Function:
    x = ca.MX.sym("x", model.nx)
    pus = ca.MX.sym("pus", model.n_parameters + model.nu + 1)
    p, u, span = pus[:model.n_parameters], pus[model.n_parameters:-1], pus[-1]
    xdot, _, _ = model.ode(x, u, p)
    dae = {"x": x, "p": pus, "ode": span * xdot}
    grid = np.arange(1, points + 1) / points
    return integrator("retraction_peaks", method, dae, grid, reltol, abstol, 10**7, functional=True)


def sweep_points(span: float, peak_step: float) -> int:
    """m = ceil(span / peak_step): the sweep's points per control interval."""
    return max(1, math.ceil(span / peak_step - 1e-9))


def find_peaks(model: RetractionModel, p: np.ndarray, starts: np.ndarray, controls: np.ndarray, span: float,
               reltol: float, abstol: float, method: str = "cvodes", peak_step: float = PEAK_STEP) -> Peaks:
    """The peaks of the signals over the control intervals [k span, (k + 1) span], k = 0..N-1,
    each re-integrated from ``starts[k]`` (N x nx, the simulation's states at the intervals'
    starts) under the held controls ``controls[k]`` (N x nu: the jerk, then the torques).
    ``model``: the planar retraction model or the spatial one (casadock.model.spatial_retraction):
    its ``ode``, ``signals``, ``nx``, ``nu`` and ``n_parameters``."""
    m = sweep_points(span, peak_step)
    sweep = _scaled_integrator(model, m, max(reltol, SWEEP_TOLERANCE), max(abstol, SWEEP_TOLERANCE), method)
    zoom = _scaled_integrator(model, ZOOM_POINTS, reltol, abstol, method)
    reach = _scaled_integrator(model, 1, reltol, abstol, method)
    signals = signal_function(model)
    sig_m, sig_z = signals.map(m), signals.map(ZOOM_POINTS)
    delta = span / m
    p = np.asarray(p, float)

    def run(F, x, u, width):
        with interrupt.deferred():  # a signal is polled after the call (interrupt.check)
            out = F(x0=x, p=np.concatenate([p, u, [width]]))["xf"]
        interrupt.check()
        return np.asarray(out)

    controls = np.asarray(controls, float)
    S_prev = np.asarray(signals(starts[0], controls[0], p)).ravel()
    best = [(float(S_prev[i]), 0.0) for i in range(3)]
    heaps: list[list] = [[], [], []]  # per signal: (sampled value, counter, interval, point before the maximum)
    counter = 0
    for k in range(len(starts)):
        interrupt.check()
        u = controls[k]
        try:
            S = np.asarray(sig_m(run(sweep, starts[k], u, span), u, p))
        except RuntimeError as exc:
            raise RuntimeError(f"the retraction's peak sweep failed in interval {k} (t = {k * span:g} s): "
                               f"{str(exc).splitlines()[-1]}") from None
        for i in range(3):
            row = np.concatenate([[S_prev[i]], S[i]])  # point j at k span + j delta
            # local maxima at points 1..m (point 0 is the previous interval's)
            inner = np.flatnonzero((row[1:] >= row[:-1]) & np.append(row[1:-1] >= row[2:], True)) + 1
            for j in inner[np.argsort(row[inner])[::-1][:CANDIDATES]]:
                entry = (float(row[j]), counter, k, int(j) - 1)
                counter += 1
                if len(heaps[i]) < CANDIDATES:
                    heapq.heappush(heaps[i], entry)
                elif entry[0] > heaps[i][0][0]:
                    heapq.heapreplace(heaps[i], entry)
        S_prev = S[:, -1]
    # Each zoom starts from the simulation's own state at its interval's start, at the run's
    # tolerances (the sweep only places it), and narrows ZOOM_LEVELS times on the window of
    # two spacings around its largest point, never past the interval's end (its control is
    # held only up to there). The zooms of one interval are reached one after the other, and
    # the signals zoomed at the same point share its first window.
    wanted: dict[tuple[int, int], list[int]] = {}
    for i in range(3):
        for _, _, k, first in heaps[i]:
            wanted.setdefault((k, first), []).append(i)
    x, at = None, None  # the last state reached and its (interval, point)
    for (k, first), which in sorted(wanted.items()):
        u = controls[k]
        if at is None or at[0] != k:
            x, at = np.asarray(starts[k], float), (k, 0)
        if first > at[1]:
            x, at = run(reach, x, u, (first - at[1]) * delta)[:, -1], (k, first)
        w0 = min(2 * delta, span - first * delta)
        X0 = run(zoom, x, u, w0)
        S0 = np.asarray(sig_z(X0, u, p))
        for i in which:
            X, S, a, w, x_a = X0, S0[i], first * delta, w0, x  # the window [a, a + w] from x_a
            for level in range(ZOOM_LEVELS):
                j = int(S.argmax())
                if S[j] > best[i][0]:
                    best[i] = (float(S[j]), k * span + a + (j + 1) * w / ZOOM_POINTS)
                if level == ZOOM_LEVELS - 1:
                    break
                if j > 0:  # the next window starts at the point before the largest
                    x_a, a = X[:, j - 1], a + j * w / ZOOM_POINTS
                w = min(2 * w / ZOOM_POINTS, span - a)
                X = run(zoom, x_a, u, w)
                S = np.asarray(sig_z(X, u, p))[i]
    return Peaks(best[0][0], best[0][1], best[1][0], best[1][1], best[2][0], best[2][1])
