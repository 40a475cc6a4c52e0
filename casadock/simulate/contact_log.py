"""The contact log: every contact of a run, its start, end and peak normal force, found from the
integrator rather than from the output grid.

Every output interval that ends in a different contact state than it began, or whose gap could
reach the wall within it (gap < 2 |gap rate| x interval, and the gap's cubic Hermite
interpolant within NEAR_MARGIN of the wall), is sampled again from its start on a finer grid,
recursively, down to ``CONTACT_RESOLUTION`` seconds; the largest contact forces are then
bracketed and zoomed in on. The contact count, their durations and the peak force so no longer
depend on the output step (a contact of 0.3 us at c_N = 1e14 N/m between two 10 us output
points is counted). The run's history itself is the integrator's, unchanged by these samples.

The log is written against :class:`ContactFunctions`, two functions of the state that give the
state and, at each wall, the gap, its rate and the normal force on a fine grid over an interval:
any model with a penalty contact (one wall or several: the columns say how many) can keep one.
"""

from __future__ import annotations

import math
from typing import Protocol

import casadi as ca
import numpy as np

from .evaluation import Evaluation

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
#: over a free interval was at most 8e-10 m at h = 0.2 ms, ~1e-5 of h (|g'_0| + |g'_1|).
NEAR_MARGIN = 0.25


class ContactFunctions(Protocol):
    """What the log samples an interval [0, h] with. Both give, one row per point of
    REFINE_POINTS equal steps after 0, the state, then the gap [m], gap rate [m/s] and normal
    force [N] at each wall (walls columns each); ``params`` is the model's parameter input with
    h [s] appended."""

    refine: ca.Function  # (x0, params) -> those rows, integrated from x0
    interpolate: ca.Function  # (x0, x1, params) -> the same, from the cubic Hermite interpolant between x0 and x1


def hermite_basis(tau: np.ndarray) -> tuple[np.ndarray, ...]:
    """The cubic Hermite basis at tau in [0, 1]: p(tau) = y0 H00 + h y0' H10 + y1 H01 + h y1' H11."""
    return (2 * tau**3 - 3 * tau**2 + 1, tau**3 - 2 * tau**2 + tau, -2 * tau**3 + 3 * tau**2, tau**3 - tau**2)


_HERMITE = hermite_basis(np.linspace(0.0, 1.0, 33))  # the near-wall screening's samples of an interval


def longest_refined(output_step: float) -> float:
    """The longest interval [s] the log re-integrates: a zoom spans two intervals of the output
    grid or of the peaks' sampling (REFINE_POINTS x PEAK_SPACING)."""
    return 2.0 * max(output_step, REFINE_POINTS * PEAK_SPACING)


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


class ContactLog:
    """Contact samples from re-integrating the intervals where the contact state changes or
    could change (module docstring): with the output grid's samples they give contacts,
    durations and peaks independent of the output step."""

    def __init__(self, functions: ContactFunctions, params: np.ndarray, output_step: float, stiffness: float):
        """``params``: the model's parameter input of both functions (without h);
        ``output_step`` [s] of the run's grid; ``stiffness`` [N/m] of the penalty contact."""
        self.functions, self.output_step = functions, output_step
        self.interpolate_below = INTERPOLATE_BELOW * math.sqrt(INTERPOLATE_STIFFNESS / stiffness)
        self.longest = longest_refined(output_step) * (1 + 1e-9)
        self.t: list[np.ndarray] = []
        self.x: list[np.ndarray] = []
        self.f: list[np.ndarray] = []
        n = functions.refine.nnz_in(0)
        walls = (functions.refine.size1_out(0) - n) // 3
        self._columns = (n, n + walls, n + 2 * walls, n + 3 * walls)  # where state, gap, rate, force end
        self._integrator: Evaluation | None = None
        self._interpolant: Evaluation | None = None
        self._params = np.concatenate([params, [0.0]])  # (params, h): h set per call
        # h -> the sample times in [0, h] after 0: one run's, in one thread (no memo needed)
        self._offsets: dict[float, np.ndarray] = {}
        self._timeline: tuple | None = None  # _merged's last: (t, T, F, block, row, blocks merged)

    def offsets(self, h: float) -> np.ndarray:
        """np.linspace(0, h, REFINE_POINTS + 1)[1:], kept per h (a few values recur)."""
        out = self._offsets.get(h)
        if out is None:
            out = self._offsets[h] = np.linspace(0.0, h, REFINE_POINTS + 1)[1:]
        return out

    def _integrate(self, x0: np.ndarray, h: float, x1: np.ndarray | None = None):
        """The state at REFINE_POINTS equal steps over [0, h] from x0 and the contact's gap, gap
        rate and force there, (X, g, gd, f), or None: one integrator for every h, in scaled time
        tau = t / h (steps within max_step, casadock.simulate.functions), and the contact
        function on its points, in one call. Where h <= INTERPOLATE_BELOW and the state x1 at h
        is known, the points come from the Hermite interpolant instead (_interpolate; the bound
        scaled with the contact stiffness)."""
        if x1 is not None and h <= self.interpolate_below:
            return self._interpolate(x0, x1, h)
        assert h <= self.longest, (h, self.longest)  # the refine function's step bound assumes it
        if self._integrator is None:
            self._integrator = Evaluation(self.functions.refine)
        self._params[-1] = h
        try:
            out = self._integrator(x0, self._params)
        except RuntimeError:
            return None  # the output grid's samples stand for this interval
        if not np.all(np.isfinite(out)):
            return None
        return self._split(out)

    def _split(self, out: np.ndarray):
        n, g, gd, f = self._columns
        return out[:, :n], out[:, n:g], out[:, g:gd], out[:, gd:f]

    def _interpolate(self, x0: np.ndarray, x1: np.ndarray, h: float):
        """As _integrate, from the cubic Hermite interpolant between (x0, x0') and (x1, x1') over
        [0, h] (x' from the ODE): one call of two ODE evaluations and the contact function."""
        if self._interpolant is None:
            self._interpolant = Evaluation(self.functions.interpolate)
        self._params[-1] = h
        out = self._interpolant(x0, x1, self._params)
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
        for i in np.flatnonzero(suspects(G, GD, F, sub)):
            xi, ti = (x0, t0) if i == 0 else (X[i - 1], T[i - 1])
            self.refine(ti, xi, sub, (G[i:i + 1], GD[i:i + 1], F[i:i + 1]), X[i])

    def chunk(self, t0: float, x0: np.ndarray, T: np.ndarray, X: np.ndarray, h: float, g, gd, f) -> None:
        """Look into the suspect output intervals of one chunk (x0 at t0, then X at T; g, gd, f
        the gap, gap rate and force at x0 and X, a row each)."""
        for i in np.flatnonzero(suspects(g, gd, f, h)):
            xi, ti = (x0, t0) if i == 0 else (X[i - 1], T[i - 1])
            self.refine(ti, xi, T[i] - ti, (g[i:i + 1], gd[i:i + 1], f[i:i + 1]), X[i])

    def episodes(self, t: np.ndarray, X: np.ndarray, force: np.ndarray) -> list[tuple[float, float, float]]:
        """(start, end, peak) of each contact on the merged timeline (output grid + refined
        samples), the largest peaks zoomed in on first."""
        if self.output_step > PEAK_SPACING * (1 + 1e-9):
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
