"""The retraction drive: the manoeuvre, the bounds of the reel, and drive profiles; the
vocabulary the simulation and the optimal control share (casadock.simulate, casadock.ocp).

The tug drives the deployed length l kinematically: its acceleration l'' is a state driven by
the jerk j (piecewise constant on a uniform grid), so l'' is continuous and the bounds
|l'| <= v, |l''| <= a, |j| <= J are simple bounds. Optionally the tug's attitude torque tau
[N m] is a second control, also piecewise constant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .params import ParameterError, Scenario, check, field_label, param


@dataclass(frozen=True)
class Bounds:
    """Bounds of the retraction drive and the attitude torque."""

    rate: float = param(0.2, "m/s", 0, low_open=True, cli="--max-rate")  # |l'|
    acceleration: float = param(0.05, "m/s^2", 0, low_open=True, cli="--max-acceleration")  # |l''|
    # |l'''|: a continuous l'' spares the probe's high link modes
    jerk: float = param(0.1, "m/s^3", 0, low_open=True, cli="--max-jerk")
    # |tau| when the tug's attitude torque is a control
    torque: float = param(50.0, "N m", 0, low_open=True, cli="--torque")
    # the torque's slew rate, |tau_k - tau_(k-1)| <= torque_rate h between intervals.
    # Steps ring the link modes the control grid cannot see: unlimited, the optimum from the
    # first-mode start ends with 0.32 J in simulation against 3e-8 J on the grid (n = 10); at
    # 1 N m/s with 0.013 J, against 0.005 J on the grid (docs/retraction.md)
    torque_rate: float = param(5.0, "N m/s", 0, low_open=True, cli="--torque-rate")

    def __post_init__(self):
        check(self, "bounds.")


@dataclass(frozen=True)
class Manoeuvre:
    """Reel the probe in from ``initial_length`` to ``final_length`` in ``duration``, the drive
    piecewise constant in jerk on ``intervals`` equal intervals."""

    initial_length: float = param(10.0, "m", 0, low_open=True, cli="--from")
    final_length: float = param(5.0, "m", 0, low_open=True, cli="--to")
    # at most an hour: the integrator's work and the peaks' 1 ms sweep (casadock.simulate.peaks)
    # grow with it (1e9 s ran for minutes before failing, when its sweep did not run out of
    # memory); `casadock retract --strategy constant --start mode --duration D --json` took 27 s
    # at D = 60 and 183 s at D = 600 (load 3), so about 18 min at the bound
    duration: float = param(60.0, "s", 0, 3600, low_open=True, cli="--duration")
    intervals: int = param(200, "1", 10, 20000, integer=True, cli="--intervals")
    ramp: float = param(5.0, "s", 0, low_open=True)  # preferred ramp of the constant-rate profile
    bounds: Bounds = field(default_factory=Bounds)

    def __post_init__(self):
        check(self)
        if self.initial_length == self.final_length:
            raise ParameterError(f"{_name('final_length')} = {self.final_length:g} m equals {_name('initial_length')} = "
                                 f"{self.initial_length:g} m: there is nothing to retract (the lengths must differ)")

    @property
    def dt(self) -> float:
        return self.duration / self.intervals

    @property
    def stroke(self) -> float:
        """Length reeled in [m] (negative when extending)."""
        return self.initial_length - self.final_length


def _name(field: str) -> str:
    """How a message names the manoeuvre's ``field`` (casadock.params.field_label)."""
    return field_label(Manoeuvre, field)


def check_manoeuvre(scenario: Scenario, manoeuvre: Manoeuvre, allow_extension: bool = False) -> None:
    """ParameterError unless the manoeuvre fits the probe and the bounds."""
    L = scenario.probe.length
    for name in ("initial_length", "final_length"):
        v = getattr(manoeuvre, name)
        if not v <= L + 1e-12:
            raise ParameterError(f"{_name(name)} = {v:g} m is out of range: must be <= probe.length = {L:g} m "
                                 "(the whole probe, deployed plus stowed)")
    if manoeuvre.final_length > manoeuvre.initial_length and not allow_extension:
        raise ParameterError(f"{_name('final_length')} = {manoeuvre.final_length:g} m must be <= "
                             f"{_name('initial_length')} = {manoeuvre.initial_length:g} m: this is a retraction")
    shortest = minimum_duration(abs(manoeuvre.stroke), manoeuvre.bounds)
    if manoeuvre.duration < shortest:
        b = manoeuvre.bounds
        raise ParameterError(f"{_name('duration')} = {manoeuvre.duration:g} s is too short: moving {abs(manoeuvre.stroke):g} m "
                             f"within |rate| <= {b.rate:g} m/s, |acceleration| <= {b.acceleration:g} m/s^2 and "
                             f"|jerk| <= {b.jerk:g} m/s^3 takes at least {shortest:.3f} s")


def minimum_duration(stroke: float, bounds: Bounds) -> float:
    """Shortest rest-to-rest move of ``stroke`` [m] within the bounds [s] (jerk-limited S-curve)."""
    v, a, j = bounds.rate, bounds.acceleration, bounds.jerk
    # the rate the S-curve reaches, and the distance of the two ramps
    a_peak = min(a, math.sqrt(v * j))
    ramp = v / a_peak + a_peak / j  # time to reach v
    if v * ramp >= stroke:  # never cruises: peak rate below v
        # distance of a symmetric S-curve to peak rate w: w (w/a_p + a_p/j); solve for w
        w_lo, w_hi = 0.0, v
        for _ in range(200):
            w = (w_lo + w_hi) / 2
            ap = min(a, math.sqrt(w * j))
            if w * (w / ap + ap / j) > stroke:
                w_hi = w
            else:
                w_lo = w
        ap = min(a, math.sqrt(w_lo * j))
        return 2 * (w_lo / ap + ap / j)
    return ramp + stroke / v


# --------------------------------------------------------------------------- drive profiles
@dataclass(frozen=True)
class Profile:
    """The drive on a uniform grid: jerk [m/s^3] and attitude torque [N m] per interval, the
    torque about the planar model's axis (N,) or, for the spatial model, about the tug's three
    axes (N, 3) (:meth:`in_space`)."""

    duration: float  # s
    jerk: np.ndarray  # (N,)
    torque: np.ndarray  # (N,) or (N, 3)

    @property
    def intervals(self) -> int:
        return len(self.jerk)

    def in_space(self) -> Profile:
        """The same drive for the spatial model: a planar torque turned into one about the tug's
        z axis (the planar model's plane is x-y), (N, 3)."""
        torque = np.asarray(self.torque, float)
        if torque.ndim == 2:
            return self
        return Profile(self.duration, self.jerk, np.column_stack([np.zeros_like(torque), np.zeros_like(torque), torque]))

    def kinematics(self, l0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """l [m], l' [m/s], l'' [m/s^2] at the grid points, from rest at l0 (exact: l'' is
        piecewise linear, l' piecewise quadratic, l piecewise cubic)."""
        h = self.duration / self.intervals
        acc, vel, pos = [0.0], [0.0], [l0]
        for j in self.jerk:
            a, v, x = acc[-1], vel[-1], pos[-1]
            pos.append(x + v * h + a * h**2 / 2 + j * h**3 / 6)
            vel.append(v + a * h + j * h**2 / 2)
            acc.append(a + j * h)
        return np.array(pos), np.array(vel), np.array(acc)


def constant_rate_profile(manoeuvre: Manoeuvre) -> Profile:
    """Constant rate between two smooth ramps: the rate ramps in t_r (an acceleration
    trapezoid: jerk +J for t_j, hold, -J for t_j), cruises at the rate that covers the stroke,
    and ramps down symmetrically. Switching times are grid points, so the profile is exact on
    the grid. t_r is the grid time nearest ``manoeuvre.ramp`` that fits the bounds (searched
    outwards from it); t_j the longest that keeps the jerk within its bound and the hold >= 0.
    """
    N, h = manoeuvre.intervals, manoeuvre.dt
    b = manoeuvre.bounds
    stroke = manoeuvre.stroke
    sign = -1.0 if stroke > 0 else 1.0
    D = abs(stroke)
    preferred = max(1, round(manoeuvre.ramp / h))
    candidates = sorted(range(2, N // 2 + 1), key=lambda k: (abs(k - preferred), k))
    for k_r in candidates:
        t_r = k_r * h
        v_c = D / (manoeuvre.duration - t_r)
        if v_c > b.rate * (1 + 1e-9):
            continue
        # longest t_j (smoothest) with a_c = v_c/(t_r - t_j) within the bounds, j = a_c/t_j
        for k_j in range(k_r // 2, 0, -1):
            t_j = k_j * h
            a_c = v_c / (t_r - t_j)
            if a_c <= b.acceleration * (1 + 1e-9) and a_c / t_j <= b.jerk * (1 + 1e-9):
                jerk = np.zeros(N)
                J = sign * a_c / t_j
                k_h = k_r - 2 * k_j  # hold
                up = np.r_[np.full(k_j, J), np.zeros(k_h), np.full(k_j, -J)]
                jerk[:k_r] = up
                jerk[N - k_r:] = -up
                return Profile(manoeuvre.duration, jerk, np.zeros(N))
    raise ParameterError(f"{_name('duration')} = {manoeuvre.duration:g} s: no constant-rate profile on {N} intervals fits "
                         f"|rate| <= {b.rate:g} m/s, |acceleration| <= {b.acceleration:g} m/s^2, "
                         f"|jerk| <= {b.jerk:g} m/s^3; lengthen the duration or refine the grid")

