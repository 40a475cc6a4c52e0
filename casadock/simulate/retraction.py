"""Simulation of the retraction: the driven model (casadock.model.driven) integrated over a
drive profile (casadock.drive), with the actuator's work and the damping's
dissipation as quadratures."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from .. import budget, interrupt
from ..model import RetractionModel
from ..params import label
from ..records import Record
from ..drive import Profile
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


def simulate_retraction(model: RetractionModel, p: np.ndarray, x0: np.ndarray, profile: Profile, substeps: int = 10,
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
    check_grid(model.nx + 2 * model.nq + 12, N, len(fr))
    controls = np.column_stack([profile.jerk, profile.torque])
    t, X, W, starts = integrate(model, p, x0, controls, h, fr, reltol, abstol, method)
    U = np.vstack([controls[:1], np.repeat(controls, len(fr), axis=0)]).T  # held just before each output point
    peaks = find_peaks(model, p, starts, controls, h, reltol, abstol, method, peak_step)
    return _result(model, p, t, X, U, W, peaks)


def integrate(model, p: np.ndarray, x0: np.ndarray, controls: np.ndarray, h: float, fractions: np.ndarray,
              reltol: float, abstol: float, method: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A driven model (planar or spatial: its ``ode``, ``nx``, ``nu``, ``n_parameters``)
    integrated over the control intervals of width ``h`` [s] under ``controls`` (N x nu), output
    at ``fractions`` of each interval: (t [s], X (K x nx), W (2 x K: the work and the dissipated
    energy [J]), the states at the intervals' starts (N x nx))."""
    N = len(controls)
    grid = (np.arange(N)[:, None] * h + fractions[None, :] * h).ravel()
    # One call per control interval: CVODES restarts at every switch of the jerk. (A single
    # call over the whole grid steps past a switch and interpolates back, an error in the
    # length far above the tolerances.)
    step = _integrator(model, tuple(fractions * h), reltol, abstol, method)
    xs, ws, x, w = [], [], np.asarray(x0, float), np.zeros(2)
    starts = []
    for k in range(N):
        starts.append(x)
        interrupt.check()
        try:
            out = step(x0=x, p=p, u=controls[k])
        except RuntimeError as exc:
            raise RuntimeError(f"the retraction integrator failed in interval {k} (t = {k * h:g} s): "
                               f"{str(exc).splitlines()[-1]}") from None
        xf, qf = np.asarray(out["xf"]), w[:, None] + np.asarray(out["qf"])
        xs.append(xf)
        ws.append(qf)
        x, w = xf[:, -1], qf[:, -1]
    X = np.hstack([np.asarray(x0, float)[:, None], *xs]).T
    W = np.hstack([np.zeros((2, 1)), *ws])  # (work, dissipated)
    if not np.all(np.isfinite(X)):
        raise RuntimeError("the retraction state became non-finite")
    return np.concatenate([[0.0], grid]), X, W, np.array(starts)


#: Bytes a retraction holds per output point and value: the state's pieces, their joined
#: array and its transpose, and the signals evaluated on every point (casadock.budget).
GRID_BYTES = 8 * 4


def check_grid(width: int, intervals: int, points: int) -> None:
    """ParameterError (exit 2) unless the histories on ``intervals`` x ``points`` output points
    of ``width`` values each fit in this machine's memory (the state and the signals of a
    retraction's result)."""
    n_i, n_s = label("intervals", "--intervals"), label("samples", "--samples")
    budget.check(intervals * points * width * GRID_BYTES,
                 f"{n_i} = {intervals} x {points} output points each ({n_s} and the collocation points) keep "
                 f"{intervals * points:.3g} points of {width} values",
                 lambda limit: f"at most {limit / (width * GRID_BYTES):.3g} points in all fit: fewer {n_s} or {n_i}")


def _integrator(model, grid: tuple, reltol: float, abstol: float, method: str) -> ca.Function:
    x, u, p = ca.MX.sym("x", model.nx), ca.MX.sym("u", model.nu), ca.MX.sym("p", model.n_parameters)
    xdot, power, dissipation = model.ode(x, u, p)
    dae = {"x": x, "u": u, "p": p, "ode": xdot, "quad": ca.vertcat(power, dissipation)}
    # Adams with functional iteration: faster than BDF here at the same tolerance (the high
    # link modes bound the step but do not make Newton iterations pay).
    return integrator("retraction", method, dae, grid, reltol, abstol, 10**7, functional=True)


def _result(model: RetractionModel, p, t, X, U, W, peaks: Peaks) -> RetractionResult:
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
                            summary=summary)

