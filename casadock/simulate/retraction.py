"""Simulation of the retraction: the driven model (casadock.model.driven) integrated over a
drive profile (casadock.drive), with the actuator's work and the damping's
dissipation as quadratures."""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from .. import budget, interrupt
from ..model import RetractionModel
from ..params import field_label, label
from ..records import Record
from ..drive import Manoeuvre, Profile
from .integrators import integrator
from .peaks import PEAK_STEP, Peaks, find_peaks


@dataclass(frozen=True)
class RetractionSummary(Record):
    """The figures of one simulated retraction (SI)."""

    initial_vibration_energy_J: float
    final_vibration_energy_J: float
    peak_vibration_energy_J: float  # the peaks from the integrator's dense output (casadock.simulate.peaks)
    peak_mid_acceleration_m_s2: float
    peak_mid_acceleration_time_s: float
    peak_actuator_force_N: float
    peak_torque_N_m: float
    final_length_m: float
    actuator_work_J: float
    dissipated_energy_J: float
    # |T + V - (T + V)(0) - work + dissipated| at the end: the simulation's error alone
    energy_balance_error_J: float


@dataclass(frozen=True)
class RetractionResult:
    """Histories on the output grid (SI) and the summary of one simulated retraction."""

    t: np.ndarray  # (K,) s
    x: np.ndarray  # (K, nx) state (q, qd, l'')
    length: np.ndarray  # m
    rate: np.ndarray  # m/s
    acceleration: np.ndarray  # m/s^2, l''
    torque: np.ndarray  # N m, tug attitude torque (held over the interval that ends at t)
    vibration_energy: np.ndarray  # J
    energy: np.ndarray  # J, T + V_el
    work: np.ndarray  # J, actuator and torque work done since t = 0
    dissipated: np.ndarray  # J, energy the structural damping has dissipated since t = 0
    momentum: np.ndarray  # (K, 3): px, py [kg m/s], H about the origin [kg m^2/s]
    mid_acceleration: np.ndarray  # m/s^2, transverse, at the probe's middle
    actuator_force: np.ndarray  # N, positive pushes the probe out
    summary: RetractionSummary
    steps: int  # the integrator's steps over the run (the peaks' re-integration apart)


#: Output points per control interval of a retraction by default.
SUBSTEPS = 10


def simulate_retraction(model: RetractionModel, p: np.ndarray, x0: np.ndarray, profile: Profile,
                        substeps: int = SUBSTEPS,
                        reltol: float = 1e-8, abstol: float = 1e-8, fractions=None,
                        method: str = "cvodes", peak_step: float = PEAK_STEP) -> RetractionResult:
    """Integrate the driven model over ``profile`` with ``method`` (casadock.simulate.integrators:
    CVODES Adams by default, or erk, rosenbrock), the actuator's work
    and the damping's dissipation as quadratures; ``p`` is the model's parameter vector
    (casadock.model.retraction_parameters). Output at ``substeps`` equal points per control
    interval, or at the given ``fractions`` of each interval (increasing, ending at 1). The
    summary's peaks are not read on that grid but on the integrator's dense output, every
    interval swept at ``peak_step`` [s] and zoomed in on (casadock.simulate.peaks). The
    energy balance T + V_el - (T + V_el)(0) = work - dissipated closes to the integrator's
    error (the summary's energy_balance_error_J)."""
    N, h = profile.intervals, profile.duration / profile.intervals
    fr = np.asarray(fractions if fractions is not None else np.arange(1, substeps + 1) / substeps, float)
    check_grid(model, N, len(fr))
    planned = check_steps(model, p, shortest_length(x0[model.length_index], x0[model.rate_index],
                                                    x0[model.acceleration_index], profile), profile.duration)
    controls = np.column_stack([profile.jerk, profile.torque])
    t, X, W, starts, steps = integrate(model, p, x0, controls, h, fr, reltol, abstol, method, planned)
    U = np.vstack([controls[:1], np.repeat(controls, len(fr), axis=0)]).T  # held just before each output point
    peaks = find_peaks(model, p, starts, controls, h, reltol, abstol, method, peak_step)
    return _result(model, p, t, X, U, W, peaks, steps)


def integrate(model, p: np.ndarray, x0: np.ndarray, controls: np.ndarray, h: float, fractions: np.ndarray,
              reltol: float, abstol: float, method: str, planned: float):
    """A driven model (planar or spatial: its ``ode``, ``nx``, ``nu``, ``n_parameters``)
    integrated over the control intervals of width ``h`` [s] under ``controls`` (N x nu), output
    at ``fractions`` of each interval: (t [s], X (K x nx), W (2 x K: the work and the dissipated
    energy [J]), the states at the intervals' starts (N x nx), the integrator's steps). The
    integrator is held to a margin over the ``planned`` steps (:func:`check_steps`), so that no
    run spins whatever the cause (a state the linear estimate misjudges): per output interval,
    its share of STEPS_MARGIN times the plan, and never fewer than OUTPUT_STEPS."""
    N = len(controls)
    longest = float(np.max(np.diff(np.r_[0.0, fractions])))
    max_steps = max(OUTPUT_STEPS, math.ceil(STEPS_MARGIN * planned * longest / N))
    grid = (np.arange(N)[:, None] * h + fractions[None, :] * h).ravel()
    # One call per control interval: CVODES restarts at every switch of the jerk. (A single
    # call over the whole grid steps past a switch and interpolates back, an error in the
    # length far above the tolerances.)
    step = _integrator(model, tuple(fractions * h), reltol, abstol, method, max_steps)
    xs, ws, x, w = [], [], np.asarray(x0, float), np.zeros(2)
    starts, steps = [], 0
    for k in range(N):
        starts.append(x)
        interrupt.check()
        try:
            with interrupt.deferred():  # a signal is polled after the call (interrupt.check)
                out = step(x0=x, p=p, u=controls[k])
        except RuntimeError as exc:
            if "TOO_MUCH_WORK" in str(exc):
                raise RuntimeError(f"the retraction integrator needed more than its {max_steps} steps per output "
                                   f"interval in interval {k} (t = {k * h:g} s), {STEPS_MARGIN} times the "
                                   f"{planned:.3g} steps its run was estimated to take") from None
            raise RuntimeError(f"the retraction integrator failed in interval {k} (t = {k * h:g} s): "
                               f"{str(exc).splitlines()[-1]}") from None
        interrupt.check()
        steps += int(step.stats().get("nsteps", 0))
        xf, qf = np.asarray(out["xf"]), w[:, None] + np.asarray(out["qf"])
        xs.append(xf)
        ws.append(qf)
        x, w = xf[:, -1], qf[:, -1]
    X = np.hstack([np.asarray(x0, float)[:, None], *xs]).T
    W = np.hstack([np.zeros((2, 1)), *ws])  # (work, dissipated)
    if not np.all(np.isfinite(X)):
        raise RuntimeError("the retraction state became non-finite")
    return np.concatenate([[0.0], grid]), X, W, np.array(starts), steps


#: Bytes a retraction holds per output point and value: the state's pieces, their joined
#: array and its transpose, and the signals evaluated on every point (casadock.budget).
GRID_BYTES = 8 * 4


def check_retraction(model: RetractionModel, p: np.ndarray, manoeuvre: Manoeuvre, points: int, runs: int = 1) -> None:
    """ParameterError (exit 2) unless ``runs`` retractions over ``manoeuvre`` at once, each
    output at ``points`` points per interval, fit in this machine's memory and each within
    the integrator steps a run may take: a study's check before its first run (the
    simulation checks its own run again)."""
    check_grid(model, manoeuvre.intervals, points, runs)
    check_steps(model, p, min(manoeuvre.initial_length, manoeuvre.final_length), manoeuvre.duration)


def check_grid(model, intervals: int, points: int, runs: int = 1) -> None:
    """ParameterError (exit 2) unless ``runs`` histories at once on ``intervals`` x ``points``
    output points fit in this machine's memory: the state and the signals of
    :class:`RetractionResult` (or of the spatial retraction's: the model's ``history_width``)."""
    width = model.history_width
    n_i, n_s, n_w = label("intervals", "--intervals"), label("samples", "--samples"), label("workers", "--workers")
    each = f" for each of {runs} runs at once" if runs > 1 else ""
    budget.check(runs * intervals * points * width * GRID_BYTES,
                 f"{n_i} = {intervals} x {points} output points each ({n_s} and the collocation points) keep "
                 f"{intervals * points:.3g} points of {width} values{each}",
                 lambda limit: f"at most {limit / (runs * width * GRID_BYTES):.3g} points in all fit"
                 + (f" for each of {runs} runs" if runs > 1 else "") + f": fewer {n_s} or {n_i}"
                 + (f", or fewer {n_w}" if runs > 1 else ""))


#: Integrator steps per radian of the chain's top elastic mode: CVODES' Adams with functional
#: iteration is held by its stability there, not by its tolerance, so a run takes about
#: omega_max T steps, within a factor of two (0.7-1.8 per radian over 2-10 links, tolerances
#: 1e-4 to 1e-14 and deployed lengths 5-10 m: python benchmarks/bench_retraction_steps.py;
#: tests/test_budget.py counts two), beside about a dozen per interval (its restarts) where the
#: modes are slow.
STEPS_PER_RADIAN = 1.0
#: A run's integrator may take this many times its planned steps (:func:`planned_steps`)...
STEPS_MARGIN = 100
#: ...and never fewer than this many per output interval (the restarts at every switch of the
#: jerk, and the tolerance's own steps where the modes are slow: at 3 links the latched start
#: takes about 100 per interval of 10 outputs, seven times its plan).
OUTPUT_STEPS = 10_000


def shortest_length(length: float, rate: float, acceleration: float, profile: Profile) -> float:
    """The shortest deployed length [m] at the profile's nodes from the drive's state (l [m],
    l' [m/s], l'' [m/s^2]): the drive integrated exactly over each interval of constant jerk
    (not below the 1 mm the optimisation keeps)."""
    h = profile.duration / profile.intervals
    l, v, a = float(length), float(rate), float(acceleration)
    shortest = l
    for j in profile.jerk:
        l, v, a = l + h * (v + h * (a / 2 + h * j / 6)), v + h * (a + h * j / 2), a + h * j
        shortest = min(shortest, l)
    return max(shortest, 1e-3)


def planned_steps(model, p: np.ndarray, shortest: float, duration: float) -> tuple[float, float]:
    """(steps, omega_max): about the integrator steps a retraction of ``duration`` [s] takes
    (:data:`STEPS_PER_RADIAN` per radian of the top elastic mode omega_max [rad/s] of the
    frozen chain at its ``shortest`` deployed length [m], where it is highest: the model's
    ``top_frequency``)."""
    omega = model.top_frequency(p, shortest)
    return STEPS_PER_RADIAN * omega * duration, omega


def check_steps(model, p: np.ndarray, shortest: float, duration: float) -> float:
    """The retraction's planned steps (:func:`planned_steps`); ParameterError (exit 2) unless
    they are within casadock.budget's, naming the probe's stiffness and the duration that fit (omega
    grows as sqrt(EJ): every spring of the chain is EJ/h; a shorter duration is offered where
    it is at least a tenth of this one)."""
    steps, omega = planned_steps(model, p, shortest, duration)
    name = field_label(Manoeuvre, "duration")
    try:
        EJ = model.parameter(p, "probe.bending_stiffness")
    except ValueError:  # a profiled chain: its links' springs come from [probe.profile]
        EJ = None
    probe = f"probe.bending_stiffness = {EJ:g} N m^2" if EJ is not None else "the [probe.profile]'s stiffness"

    def fits(limit: float) -> str:
        scale = (limit / steps) ** 2
        softer = (f"probe.bending_stiffness must be <= {budget.below(EJ * scale)} N m^2 here" if EJ is not None else
                  f"the profile's bending_stiffness must be scaled by <= {budget.below(scale)} here")
        return (softer + (f", or {name} <= {budget.below(duration * limit / steps)} s" if limit / steps >= 0.1 else "")
                + ", or fewer links")

    budget.check_steps(steps, f"the retraction's top elastic mode, {omega:.3g} rad/s at {shortest:.3g} m deployed "
                       f"({model.links} links, {probe}), over {duration:g} s", fits)
    return steps


def _integrator(model, grid: tuple, reltol: float, abstol: float, method: str, max_steps: int) -> ca.Function:
    x, u, p = ca.MX.sym("x", model.nx), ca.MX.sym("u", model.nu), ca.MX.sym("p", model.n_parameters)
    xdot, power, dissipation = model.ode(x, u, p)
    dae = {"x": x, "u": u, "p": p, "ode": xdot, "quad": ca.vertcat(power, dissipation)}
    # Adams with functional iteration: faster than BDF here at the same tolerance (the high
    # link modes bound the step but do not make Newton iterations pay).
    return integrator("retraction", method, dae, grid, reltol, abstol, max_steps, functional=True)


def _result(model: RetractionModel, p, t, X, U, W, peaks: Peaks, steps: int) -> RetractionResult:
    nq, il = model.nq, model.length_index
    q, qd = X[:, :nq].T, X[:, nq:2 * nq].T
    K = len(t)
    qdd, force = (np.asarray(v) for v in model.accelerations.map(K)(X.T, U, p))
    pg = model.generated(p)
    T, V, _ = (np.asarray(v).ravel() for v in model.chain["energy"].map(K)(q, qd, pg))
    lin, H = (np.asarray(v) for v in model.chain["momentum"].map(K)(q, qd, pg))
    E_vib = np.asarray(model.vibration_energy.map(K)(q, qd, p)).ravel()
    a_mid = np.asarray(model.mid_acceleration.map(K)(q, qd, qdd, p)).ravel()
    summary = RetractionSummary(
        initial_vibration_energy_J=float(E_vib[0]),
        final_vibration_energy_J=float(E_vib[-1]),
        peak_vibration_energy_J=peaks.vibration_energy,
        peak_mid_acceleration_m_s2=peaks.mid_acceleration,
        peak_mid_acceleration_time_s=peaks.mid_acceleration_time,
        peak_actuator_force_N=peaks.actuator_force,
        peak_torque_N_m=float(np.abs(U[1]).max()),
        final_length_m=float(X[-1, il]),
        actuator_work_J=float(W[0, -1]),
        dissipated_energy_J=float(W[1, -1]),
        energy_balance_error_J=float(abs(T[-1] + V[-1] - T[0] - V[0] - W[0, -1] + W[1, -1])),
    )
    return RetractionResult(t=t, x=X, length=X[:, il], rate=X[:, nq + il], acceleration=X[:, -1], torque=U[1],
                            vibration_energy=E_vib, energy=T + V, work=W[0], dissipated=W[1],
                            momentum=np.vstack([lin, H]).T, mid_acceleration=a_mid, actuator_force=force.ravel(),
                            summary=summary, steps=steps)

