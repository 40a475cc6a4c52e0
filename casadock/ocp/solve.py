"""Optimal control of the retraction: the drive profile that leaves the least vibration.

Problem (fixed duration T, N equal intervals h = T/N):

    min  E_vib(T) / E_ref + w_int / T int_0^T E_vib dt / E_ref + w_jerk / T int_0^T (j / J)^2 dt

over the jerk j (piecewise constant), optionally the tug's attitude torque tau, subject to
the retraction model (casadock.model.driven), |l'| <= v (and l' <= 0 unless extension is
allowed), |l''| <= a, |j| <= J, |tau| <= tau_max, l(T) = l_final, l'(T) = l''(T) = 0, from
the given initial state (l' = l'' = 0), and two bounds that keep the optimum no harsher than
the constant-rate profile: the mid-probe transverse acceleration at the collocation points
within that profile's peak, and every jump of the jerk between intervals within its largest.
The torque starts from zero and slews: |tau_k - tau_(k-1)| <= tau_rate h, and |tau_N| too;
for a model with three torque axes (casadock.model.tug_frame) each axis alike.
E_ref is the constant-rate profile's E_vib(T): the objective's first term is the ratio asked for.
The objective is the list of terms casadock.ocp.objective.OBJECTIVE, from which the
transcription builds both the interval's share of f and its Hessian block.

Transcription: direct collocation of the implicit equations of motion, Gauss-Legendre (default:
one point, the implicit midpoint rule: symplectic, so it neither damps nor excites the modes it
cannot resolve) or Radau IIA, on every interval, in Runge-Kutta form. The variables are the
states at the nodes, the controls and the accelerations q''_r at the first d - 1 collocation
points of each interval; the last point's is the one that takes q'_r to the next node. The
points' velocities and positions are linear in these (q'_j = q'_s + h sum_m A_jm q''_m,
q_j = q_s + h sum_m A_jm q'_m), so the constraints are the r-rows M q'' - F - tau e = 0 at
the points and the linear continuity of q, l' and l''. No linear system is solved
symbolically, and every nonlinear constraint involves one point. Interval k's functions take
the contiguous slice (u_(k-1), x_k, its accelerations, u_k, x_(k+1)) of the variables: IPOPT
gets the Jacobian and the Lagrangian's Hessian as the N blocks of one SX function per kind,
mapped (exact second derivatives) and summed where neighbours overlap. Start: the simulated
constant-rate profile at the collocation points (the simulation is the caller's: the study
hands in the run, and the function that simulates a profile for the continuation's starts). If
that solve fails, a continuation solves on a four times coarser grid first and starts from its
solution.

The grid (h = 0.3 s at the defaults) resolves the first two elastic modes, not the high link
modes (above ~10 rad/s); the optimum's vibration is therefore always re-measured by simulating
its profile with CVODES (what the results report).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Protocol

import casadi as ca
import numpy as np

from ..memo import Memo
from ..model import RetractionModel
from ..model import compiled as compiled_code
from ..drive import Manoeuvre, Profile
from ..parallel import cores
from ..params import ParameterError
from .collocation import collocation, output_fractions
from .objective import OBJECTIVE
from .objective import weights as objective_weights
from .settings import ControlProblem, SolverOptions
from .transcription import IntervalFunctions, interval_constants, interval_functions

#: the NLP functions whose evaluation time IPOPT's interface reports
EVALUATIONS = ("f", "g", "grad_f", "jac_g", "hess_l")
#: threads evaluating the interval Jacobians and Hessians: one per core
THREADS = cores()


class Run(Protocol):
    """What the warm start reads of a simulated profile (a casadock.simulate.RetractionResult):
    the output times [s], the states (rows) and the mid-probe acceleration [m/s^2] there."""

    t: np.ndarray
    x: np.ndarray
    mid_acceleration: np.ndarray


#: ``simulate(profile, fractions)``: ``profile`` simulated on the OCP's model from its start,
#: output at ``fractions`` of every interval (the warm starts of the continuation's stages)
Simulate = Callable[[Profile, np.ndarray], Run]


@dataclass(frozen=True)
class Limits:
    """The constant-rate profile's bounds that every stage and re-plan keeps: its peak mid-probe
    acceleration on the whole output grid [m/s^2], the bound of the optimum's at its
    collocation points, and its largest jump of the jerk between intervals [m/s^3] (the
    optimal profile is no rougher)."""

    peak_mid: float
    jerk_step: float


@dataclass(frozen=True)
class SimulatedStart:
    """A start from a simulated profile: its accelerations at the collocation points (nr, N d),
    its controls, the state it ends in, and the bounds the solve keeps."""

    Z: np.ndarray
    jerk: np.ndarray  # (N,) m/s^3
    torque: np.ndarray  # (N,) or (N, 3) N m
    x_end: np.ndarray
    limits: Limits


@dataclass(frozen=True)
class ShiftedStart:
    """A start from a previous solution shifted onto the window: the NLP's vector W, IPOPT's
    multipliers (lam_x, lam_g) if any, and the bounds the solve keeps."""

    w: np.ndarray
    limits: Limits
    multipliers: tuple[np.ndarray, np.ndarray] | None = None


@dataclass(frozen=True)
class Attempt:
    """One IPOPT solve (:func:`_solve`)."""

    status: str  # IPOPT's return status
    success: bool
    iterations: int
    infeasibility: float  # the last iterate's primal infeasibility (IPOPT's inf_pr)
    build_s: float
    solve_s: float
    evaluation_s: dict  # CasADi's evaluation time [s] by function (:data:`EVALUATIONS`)
    profile: Profile
    objective: float
    final_vibration_energy_J: float  # on the collocation grid
    peak_mid_acceleration_m_s2: float  # |a_mid| at the collocation points
    w: np.ndarray
    multipliers: tuple[np.ndarray, np.ndarray]
    row_scale: np.ndarray
    size: tuple[int, int]  # the NLP's variables and constraints


@dataclass(frozen=True)
class Solution:
    """IPOPT's answer. ``profile`` is None unless IPOPT reported success."""

    status: str  # IPOPT's return status
    success: bool
    iterations: int
    solve_s: float  # wall time of the IPOPT calls (all continuation stages)
    build_s: float
    profile: Profile | None
    objective: float
    predicted_final_vibration_energy_J: float  # on the collocation grid
    predicted_peak_mid_acceleration_m_s2: float  # |a_mid| at the collocation points
    reference_final_vibration_energy_J: float  # E_ref: the start's constant-rate E_vib(T), simulated
    stages: list = field(default_factory=list)  # (intervals, status, iterations) per solve
    # wall time [s] of CasADi's evaluations within solve_s, by function (f, g, grad_f, jac_g,
    # hess_l); the rest of solve_s is IPOPT's own work, MUMPS' factorisations above all
    evaluation_s: dict = field(default_factory=dict)
    size: tuple = (0, 0)  # the (last) NLP's variables and constraints
    # what a re-plan starts from: the NLP's solution vector, the constant-rate profile's
    # bounds (peak_mid, jerk_step) and the objective's scale (duration [s], E_ref [J])
    w: np.ndarray | None = None
    multipliers: tuple | None = None  # (lam_x, lam_g): IPOPT's multipliers at w
    limits: Limits | None = None
    scale: tuple = (0.0, 0.0)
    row_scale: np.ndarray | None = None  # the equations of motion's row scales


def optimise(model: RetractionModel, p: np.ndarray, x0: np.ndarray, manoeuvre: Manoeuvre, baseline: Profile,
             simulate: Simulate, problem: ControlProblem = ControlProblem(), solver: SolverOptions = SolverOptions(),
             log=None, baseline_run: Run | None = None) -> Solution:
    """Solve the OCP (module docstring) from the simulated ``baseline`` profile: ``baseline_run``
    if given (its simulation at :func:`output_fractions`), else ``simulate(baseline, fractions)``,
    which also starts the continuation's stages; ``problem`` is what is optimised, ``solver``
    how IPOPT solves it; ``log(msg)`` reports each stage."""
    fractions = output_fractions(problem.degree, problem.scheme)
    run = simulate(baseline, fractions) if baseline_run is None else baseline_run
    start = _warm_start(model, p, baseline, problem, run)
    E_ref = float(model.vibration_energy(start.x_end[:model.nq], start.x_end[model.nq:2 * model.nq], p))
    E_ref = max(E_ref, 1e-12)
    attempts, stages = [], []  # the solves in the order run; (intervals, status, iterations) coarse first

    def stage(man: Manoeuvre, warm: SimulatedStart, what: str, first: bool = False) -> Attempt:
        out = _solve(model, p, x0, man, problem, solver, warm, E_ref, log)
        attempts.append(out)
        stages.insert(0 if first else len(stages), (man.intervals, out.status, out.iterations))
        if log:
            log(f"{what}IPOPT on {man.intervals} intervals: {out.status} after {out.iterations} "
                f"iterations ({out.solve_s:.1f} s)")
        return out

    def started(profile: Profile) -> SimulatedStart:
        """``profile``'s start, keeping the first start's bounds (its mid-probe peak and jerk step)."""
        return replace(_warm_start(model, p, profile, problem, simulate(profile, fractions)), limits=start.limits)

    attempt = stage(manoeuvre, start, "")
    if not attempt.success and solver.continuation and manoeuvre.intervals >= 40 and manoeuvre.intervals % 4 == 0:
        coarse = replace(manoeuvre, intervals=manoeuvre.intervals // 4)
        c = stage(coarse, started(_coarsen(baseline, 4)), "continuation: ", first=True)
        if c.success:
            fine = Profile(manoeuvre.duration, np.repeat(c.profile.jerk, 4), np.repeat(c.profile.torque, 4, axis=0))
            attempt = stage(manoeuvre, started(fine), "from the coarse solution: ")
    evaluation = {}
    for a in attempts:
        for key in EVALUATIONS:
            evaluation[key] = evaluation.get(key, 0.0) + a.evaluation_s[key]
    return Solution(status=attempt.status, success=attempt.success, iterations=sum(a.iterations for a in attempts),
                    solve_s=sum(a.solve_s for a in attempts), build_s=sum(a.build_s for a in attempts),
                    profile=attempt.profile if attempt.success else None, objective=attempt.objective,
                    predicted_final_vibration_energy_J=attempt.final_vibration_energy_J,
                    predicted_peak_mid_acceleration_m_s2=attempt.peak_mid_acceleration_m_s2,
                    reference_final_vibration_energy_J=E_ref, stages=stages, evaluation_s=evaluation,
                    size=attempt.size, w=attempt.w if attempt.success else None, multipliers=attempt.multipliers,
                    limits=start.limits, scale=(manoeuvre.duration, E_ref), row_scale=attempt.row_scale)


#: IPOPT options that make a re-plan start from the previous plan's primal and dual point
WARM_START = {"warm_start_init_point": "yes", "warm_start_bound_push": 1e-9, "warm_start_slack_bound_push": 1e-9,
              "warm_start_mult_bound_push": 1e-9, "mu_init": 1e-6}


#: the largest primal infeasibility (IPOPT's inf_pr, in the scaled equations) of a re-plan
#: stopped by its iteration budget that :func:`replan` still returns as a plan
FEASIBLE = 1e-6


def replan(model: RetractionModel, p: np.ndarray, x0: np.ndarray, manoeuvre: Manoeuvre, previous: Solution,
           shift: int, problem: ControlProblem = ControlProblem(), solver: SolverOptions = SolverOptions(), log=None,
           reference: Solution | None = None,
           at: int = 0) -> Solution:
    """Re-solve from the state ``x0`` reached ``shift`` intervals into ``previous``'s plan over
    the window ``manoeuvre`` (the same interval h; its ``intervals`` the window's length),
    warm-started from ``previous`` shifted by ``shift`` intervals; the controls held before
    are the last ones applied, and the objective keeps ``previous``'s scale and bounds, so
    every re-plan of a receding-horizon controller solves a part of the same problem.

    Without ``reference`` the window is what remains of ``previous`` and ends at the
    manoeuvre's end: l = final_length, l' = l'' = 0. With it (the open-loop plan of the whole
    manoeuvre, the window starting ``at`` intervals into it) a window that ends before the
    reference does ends on the reference's drive state there (l, l', l''), so that the
    reference's rest stays a feasible continuation, and the terminal term weighs E_vib at the
    window's end; where ``previous`` ends before the window does, the reference's blocks fill
    the warm start. ``previous``'s multipliers, shifted too, start IPOPT's duals: with
    ``solver.ipopt`` of :data:`WARM_START` IPOPT then starts near the optimum instead of at
    the central path. ``profile`` is None unless IPOPT succeeded, or stopped at its iteration
    budget (``solver.max_iter``) on an iterate feasible to :data:`FEASIBLE`: a real-time
    re-plan whose work, and so whose answer, does not depend on the host's speed or load."""
    if previous.w is None:
        raise ValueError("the previous plan has no solution to start from")
    lay = _layout(model, problem)
    nu, nz, s = lay.nu, lay.nz, lay.s
    nx, N = model.nx, manoeuvre.intervals
    n_prev = previous.profile.intervals - shift
    ref_intervals = reference.profile.intervals if reference is not None else at + N
    if reference is not None and (reference.w is None or at + N > ref_intervals):
        raise ValueError("the reference plan must cover the window")
    if n_prev < 1 or (reference is None and n_prev < N):
        raise ValueError(f"the previous plan covers {n_prev} intervals after the shift, the window {N}")

    own = min(N, n_prev)  # the window's intervals that ``previous`` covers; the reference the rest

    def intervals(v, ref_v, size: int, offset: int):
        """The window's N blocks of ``size`` (from ``offset`` on): ``previous``'s from interval
        ``shift``, then the reference's from interval ``at + n_prev``."""
        blocks = v[offset + shift * size:offset + (shift + own) * size]
        if N > own:
            blocks = np.r_[blocks, ref_v[offset + (at + own) * size:offset + (at + N) * size]]
        return blocks

    def window(v, ref_v):
        """u_(shift-1), the window's blocks and the state at its end, in the layout of W."""
        v = np.asarray(v, float)
        u_before = v[nu + (shift - 1) * s + nx + nz:][:nu] if shift else v[:nu]
        end = ref_v[nu + (at + N) * s:][:nx] if N > own else v[nu + (shift + N) * s:][:nx]
        return np.r_[u_before, intervals(v, ref_v, s, nu), end]

    w = window(previous.w, reference.w if reference is not None else None)
    multipliers = None
    if previous.multipliers is not None and (N == own or reference.multipliers is not None):
        ref_lam = reference.multipliers if N > own else (None, None)
        lam_x, lam_g = previous.multipliers
        ng = len(lam_g) // previous.profile.intervals
        multipliers = (window(lam_x, ref_lam[0]), intervals(lam_g, ref_lam[1], ng, 0))
    start = ShiftedStart(w, previous.limits, multipliers)
    end_drive = None
    if reference is not None and at + N < ref_intervals:
        il = model.length_index
        xe = reference.w[nu + (at + N) * s:][:nx]
        end_drive = (float(xe[il]), float(xe[model.nq + il]), float(xe[2 * model.nq]))
    out = _solve(model, p, x0, manoeuvre, problem, solver, start, previous.scale[1], log, u_before=w[:nu],
                 scale=previous.scale, row_scale=previous.row_scale, end_drive=end_drive)
    # a re-plan cut short by its iteration budget is used if its iterate is feasible: a feasible
    # plan that is not yet optimal is better than the previous plan, made for another state
    usable = out.success or (out.status == "Maximum_Iterations_Exceeded" and out.infeasibility <= FEASIBLE)
    return Solution(status=out.status, success=out.success, iterations=out.iterations,
                    solve_s=out.solve_s, build_s=out.build_s, profile=out.profile if usable else None,
                    objective=out.objective, predicted_final_vibration_energy_J=out.final_vibration_energy_J,
                    predicted_peak_mid_acceleration_m_s2=out.peak_mid_acceleration_m_s2,
                    reference_final_vibration_energy_J=previous.reference_final_vibration_energy_J,
                    stages=[(manoeuvre.intervals, out.status, out.iterations)], size=out.size,
                    w=out.w if usable else None, multipliers=out.multipliers, limits=previous.limits,
                    scale=previous.scale, row_scale=previous.row_scale)


def predict(model: RetractionModel, p: np.ndarray, x0: np.ndarray, profile: Profile,
            problem: ControlProblem = ControlProblem(), solver: SolverOptions = SolverOptions(),
            row_scale: np.ndarray | None = None) -> np.ndarray:
    """The state that ``profile``'s controls lead to from ``x0`` on the OCP's own discretised
    model: the transcription's collocation on ``profile``'s intervals, interval by interval
    (Newton from x0's accelerations). What a controller whose model is the OCP predicts, at a
    few milliseconds an interval rather than a stiff integration of the link modes.
    ``row_scale``: the equations' row scales (the root is the same for any)."""
    fn = interval_functions(model, problem.degree, problem.scheme, problem.torque, solver.compiled)
    r, d, n = model.free, problem.degree, profile.intervals
    if row_scale is None:
        row_scale = np.ones(len(r))
    c = interval_constants(p, profile.duration / n, np.zeros(len(OBJECTIVE)), row_scale)
    U = _controls(profile)[:fn.nu]
    qdd = np.asarray(model.accelerations(x0, _controls(profile)[:, 0], p)[0]).ravel()
    guess = np.tile(np.tile(qdd[r], d)[:, None], (1, n))  # every point's, the start's
    X, _ = _discretised(fn, guess, U, np.asarray(x0, float), c)
    if not np.all(np.isfinite(X[:, -1])):
        raise RuntimeError("the prediction over the delay diverged")
    return X[:, -1]


def _within_steps(U: np.ndarray, before: np.ndarray, steps: np.ndarray, bounds: np.ndarray,
                  torque: bool) -> np.ndarray:
    """The controls U (nu, N) made to keep their steps within ``steps`` from the controls
    ``before`` on, within their ``bounds``, and (``torque``) the torque to end within one step
    of zero: each clipped, interval by interval, to the reach of its predecessor and of the end
    (|tau_k| <= (N - k) step). Where a shifted plan meets the reference's blocks, their
    controls jump; the start would otherwise violate the slew bounds."""
    U = np.array(U, float)
    N = U.shape[1]
    prev = np.asarray(before, float)
    for k in range(N):
        reach = bounds.copy()
        if torque:
            reach[1:] = np.minimum(reach[1:], (N - k) * steps[1:])
        lo, hi = np.maximum(prev - steps, -reach), np.minimum(prev + steps, reach)
        U[:, k] = prev = np.clip(U[:, k], lo, np.maximum(lo, hi))
    return U


def _discretised(fn: IntervalFunctions, Z: np.ndarray, U: np.ndarray, x0: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The discretised motion under the controls U (nu, N), interval by interval: Newton on
    each interval's equations of motion from the simulated accelerations Z (nr d, N). IPOPT
    then starts feasible but for the end conditions, instead of at the simulation's distance
    from the discrete equations (large for the high link modes the grid cannot resolve).
    Intervals whose Newton fails from every guess keep the simulated values. Returns the states
    at the N + 1 nodes and the accelerations."""
    N = Z.shape[1]
    X, Z = np.zeros((len(x0), N + 1)), np.array(Z, float)
    X[:, 0] = x0
    for k in range(N):
        # from the simulated accelerations; where Newton fails from them, from the next
        # interval's and from rest (the spatial latched start's first interval: its stiff
        # torsion under the spinning debris' gyroscopic load stalls Newton's line search)
        for guess in (Z[:, k], Z[:, min(k + 1, N - 1)], np.zeros(len(Z))):
            try:
                w = np.asarray(fn.step(guess, np.r_[X[:, k], U[:, k], c])).ravel()
            except RuntimeError:
                continue
            if np.all(np.isfinite(w)):
                Z[:, k] = w
                break
        X[:, k + 1] = np.asarray(fn.end_of(X[:, k], Z[:, k], U[:, k], c)).ravel()
    return X, Z


def _coarsen(profile: Profile, k: int) -> Profile:
    torque = np.asarray(profile.torque, float)
    return Profile(profile.duration, profile.jerk.reshape(-1, k).mean(axis=1),
                   torque.reshape(-1, k, *torque.shape[1:]).mean(axis=1))


def _controls(profile: Profile) -> np.ndarray:
    """The profile's controls as rows (1 + torque axes, N): the jerk, then the torque's axes."""
    return np.vstack([profile.jerk, np.asarray(profile.torque, float).reshape(profile.intervals, -1).T])


def _profile(duration: float, U: np.ndarray, axes: int) -> Profile:
    """The profile of the controls U (nu, N), its torque zero where U has none: (N,) about the
    planar model's axis (``axes`` 1) or (N, axes)."""
    N = U.shape[1]
    torque = U[1:].T if len(U) > 1 else np.zeros((N, axes))
    return Profile(duration, U[0].copy(), torque[:, 0].copy() if axes == 1 else torque.copy())


def _warm_start(model: RetractionModel, p, profile: Profile, problem: ControlProblem, run: Run) -> SimulatedStart:
    """Accelerations and controls at the collocation points of ``profile`` simulated as ``run``
    (output at least at :func:`output_fractions`), and the bounds it sets."""
    tau = collocation(problem.degree, problem.scheme)[0]
    # the run's output points within an interval, the collocation points among them
    per = (len(run.t) - 1) // profile.intervals
    fr = np.round(run.t[1:per + 1] / (profile.duration / profile.intervals), 9)
    at = np.searchsorted(fr, np.round(tau, 9))
    if not np.allclose(fr[np.minimum(at, per - 1)], tau, atol=1e-9):
        raise ValueError("the warm start's run is not sampled at the collocation points (control.output_fractions)")
    rows = 1 + (np.arange(profile.intervals)[:, None] * per + at[None, :]).ravel()
    X = run.x[rows].T  # (nx, N d)
    r = model.free
    U = np.repeat(_controls(profile), len(tau), axis=1)
    qdd, _ = model.accelerations.map(X.shape[1])(X, U, p)
    Z = np.asarray(qdd)[r]
    limits = Limits(peak_mid=float(np.abs(run.mid_acceleration).max()),
                    jerk_step=float(np.abs(np.diff(np.r_[0.0, profile.jerk, 0.0])).max()))
    return SimulatedStart(Z, profile.jerk, profile.torque, run.x[-1], limits)


@dataclass(frozen=True)
class Layout:
    """The NLP's variables W = (u_(-1), then per interval x_k, q''_r at its first d - 1
    points, u_k, then x_N): the sizes of one interval's blocks."""

    nu: int  # controls per interval
    nz: int  # accelerations at the first d - 1 points
    nx: int  # the state

    @property
    def s(self) -> int:
        """An interval's own variables in W (x_k, its accelerations, u_k)."""
        return self.nx + self.nz + self.nu


@dataclass(frozen=True)
class Transcription:
    """The NLP of N intervals (:func:`_transcription`) and where its parts sit in W."""

    solver: ca.Function
    fn: IntervalFunctions
    P: ca.DM  # W -> the intervals' slices v_k, stacked
    last: np.ndarray  # (1, N): 1 at the last interval (its end terms)
    n_w: int
    ix: np.ndarray  # where x_k starts in W, k = 0..N
    iu: np.ndarray  # where u_k starts, k = 0..N-1
    layout: Layout


def _transcription(model: RetractionModel, N: int, problem: ControlProblem, solver: SolverOptions,
                   log=None) -> Transcription:
    """The NLP of N intervals, built once per (model, N, the problem's structure, the solver
    options) and reused: the
    interval constants c (parameters, h, weights, row scales) are the NLP's parameters, so a
    receding-horizon controller re-solves the same solver from new states and constants.

    The variables are W = (u_(-1), then per interval x_k, q''_r at its first d - 1 points, u_k,
    then x_N); interval k's functions take the contiguous slice (u_(k-1), x_k, Z_k, u_k,
    x_(k+1)) of W, v_k = P_k W. The constraint Jacobian is diag(J_k) P and the Lagrangian's
    Hessian P' diag(H_k) P: the N blocks of one small SX function, mapped, rather than
    CasADi's AD of the whole problem, which is orders of magnitude slower per Hessian
    (docs/performance.md, "Figures moved from comments"; python benchmarks/bench_control.py)."""
    key = (model.identity, N, problem.degree, problem.scheme, problem.torque,
           compiled_code.compiler() if solver.compiled else None, solver.hessian, solver.print_level, solver.max_iter, solver.tol,
           tuple(sorted((k, repr(v)) for k, v in solver.ipopt.items())))
    return _TRANSCRIPTIONS.get(key, lambda: _transcribe(model, N, problem, solver, log))


def _transcribe(model: RetractionModel, N: int, problem: ControlProblem, solver: SolverOptions, log) -> Transcription:
    d = problem.degree
    nx = model.nx
    fn = interval_functions(model, d, problem.scheme, problem.torque, solver.compiled, log)
    nv, ng, nu = fn.nv, fn.ng, fn.nu
    lay = _layout(model, problem)
    nz, s = lay.nz, lay.s
    n_w = nu + N * s + nx
    ix = nu + s * np.arange(N + 1)  # where x_k starts in W
    last = np.zeros((1, N))
    last[0, -1] = 1.0
    W = ca.MX.sym("W", n_w)
    C = ca.MX.sym("c", fn.hess.size1_in(4))
    P = ca.DM.triplet(list(range(nv * N)), [k * s + i for k in range(N) for i in range(nv)], [1.0] * (nv * N),
                      nv * N, n_w)
    Vb = ca.reshape(ca.mtimes(P, W), nv, N)
    f_k, g_k = fn.fg.map(N)(Vb, last, C)
    f, g = ca.sum2(f_k), ca.vec(g_k)
    grad = ca.mtimes(P.T, ca.vec(fn.grad.map(N)(Vb, last, C)))
    jac = ca.mtimes(ca.diagcat(*ca.horzsplit(fn.jac.map(N, "thread", THREADS)(Vb, C), nv)), P)
    sigma = ca.MX.sym("sigma")
    lam = ca.MX.sym("lam", ng * N)
    Hb = fn.hess.map(N, "thread", THREADS)(Vb, last, sigma, ca.reshape(lam, ng, N), C)
    # P_k keeps the order of v_k, so the blocks' upper triangles sum to W's
    hess = ca.mtimes([P.T, ca.diagcat(*ca.horzsplit(Hb, nv)), P])
    custom = {
        "grad_f": ca.Function("grad_f", [W, C], [f, grad]),
        "jac_g": ca.Function("jac_g", [W, C], [g, jac]),
        "hess_lag": ca.Function("hess_lag", [W, C, sigma, lam], [hess]),
    }
    ipopt = {"print_level": solver.print_level, "max_iter": solver.max_iter, "tol": solver.tol,
             "sb": "yes", "mu_strategy": "adaptive", "linear_solver": "mumps",
             # MUMPS' own (permuting) scaling costs more than the factorisation here, and the
             # approximate-minimum-degree ordering factorises these banded KKT systems faster
             # than METIS (docs/retraction.md; python benchmarks/bench_control.py --orderings)
             "mumps_permuting_scaling": 0, "mumps_scaling": 0, "mumps_pivot_order": 0}
    if solver.hessian == "limited-memory":
        ipopt["hessian_approximation"] = "limited-memory"
        custom.pop("hess_lag")
    ipopt.update(solver.ipopt)
    try:
        nlp = ca.nlpsol("retraction_ocp", "ipopt", {"x": W, "f": f, "g": g, "p": C},
                           {"ipopt": ipopt, "print_time": False, **custom})
    except RuntimeError as exc:
        if not solver.ipopt:
            raise
        reason = str(exc).strip().splitlines()[-1].split(": ", 1)[-1]
        raise ParameterError(f"ipopt = {solver.ipopt!r} is not accepted by IPOPT: {reason}") from None
    return Transcription(nlp, fn, P, last, n_w, ix, ix[:N] + nx + nz, lay)


def _layout(model: RetractionModel, problem: ControlProblem) -> Layout:
    nu = 1 + model.torque_axes if problem.torque else 1
    return Layout(nu, (model.nq - 1) * (problem.degree - 1), model.nx)


#: the transcriptions built in this process, by their structure (:func:`_transcription`)
_TRANSCRIPTIONS: Memo[Transcription] = Memo(16)


def _solve(model: RetractionModel, p, x0, manoeuvre: Manoeuvre, problem: ControlProblem, solver: SolverOptions,
           start: SimulatedStart | ShiftedStart, E_ref: float, log=None, u_before=None,
           scale: tuple[float, float] | None = None, row_scale=None,
           end_drive: tuple[float, float, float] | None = None) -> Attempt:
    """One IPOPT solve of the OCP on ``manoeuvre``'s grid from ``x0``. ``start`` holds the
    constant-rate profile's bounds (:class:`Limits`) and either the full start ``w`` (a
    previous solution, shifted) or the simulated accelerations ``Z`` and controls to start
    from. ``u_before``: the controls held before t = 0 (default: at rest, zero).
    ``scale``: (duration [s], E_ref [J]) the objective's weights are normalised by (default:
    this manoeuvre's, ``E_ref``) and ``row_scale`` the equations' row scales (default: from
    x0's mass matrix), so that the re-plans of a controller share one scaled problem (and its
    multipliers stay meaningful from one re-plan to the next). ``end_drive``: the drive's
    (l [m], l' [m/s], l'' [m/s^2]) at the window's end (default: final_length, at rest)."""
    t0 = time.perf_counter()
    N, d, h = manoeuvre.intervals, problem.degree, manoeuvre.dt
    nx, nq, il, r = model.nx, model.nq, model.length_index, model.free
    b = manoeuvre.bounds
    # rows of M q'' = F in units of the diagonal of M at the start: O(1) accelerations
    if row_scale is None:
        row_scale = model.row_scale(x0, p)
    duration, E_scale = scale or (manoeuvre.duration, E_ref)
    weights = objective_weights(OBJECTIVE, problem, duration, E_scale, b)
    tr = _transcription(model, N, problem, solver, log)
    fn, solver, n_w, ix, iu = tr.fn, tr.solver, tr.n_w, tr.ix, tr.iu
    nu, nz, nv, ng = tr.layout.nu, tr.layout.nz, fn.nv, fn.ng
    cv = interval_constants(p, h, weights, row_scale)
    # bounds: the states at the nodes (l'' is linear in time, so its bound holds throughout;
    # the rate's is also imposed at the collocation points, in g), the controls
    lbw, ubw = np.full(n_w, -np.inf), np.full(n_w, np.inf)
    rate_bounds = (-b.rate, b.rate if problem.extension else 0.0)
    lbw[ix + nq + il], ubw[ix + nq + il] = rate_bounds
    lbw[ix + 2 * nq], ubw[ix + 2 * nq] = -b.acceleration, b.acceleration
    lbw[ix + il] = 1e-3
    ubw[ix + il] = model.parameter(p, "probe.length") if problem.extension \
        else max(manoeuvre.initial_length, manoeuvre.final_length, float(x0[il]))
    for k in model.quasi_coordinates:  # read by nothing, so held at the start's value
        lbw[ix + k] = ubw[ix + k] = x0[k]
    before = np.zeros(nu) if u_before is None else np.asarray(u_before, float)[:nu]
    lbw[:nx + nu] = ubw[:nx + nu] = np.r_[before, x0]
    end = ix[N] + np.array([il, nq + il, 2 * nq])
    lbw[end] = ubw[end] = end_drive if end_drive is not None else (manoeuvre.final_length, 0.0, 0.0)
    lbw[iu], ubw[iu] = -b.jerk, b.jerk
    for axis in range(1, nu):  # the torque's
        lbw[iu + axis], ubw[iu + axis] = -b.torque, b.torque
        # and ends within one step of switching off
        lbw[iu[-1] + axis], ubw[iu[-1] + axis] = -b.torque_rate * h, b.torque_rate * h
    if isinstance(start, ShiftedStart):
        # the shifted plan's controls, their discretised motion from x0 (the accelerations'
        # first guess from the plan's velocity steps): the start satisfies the motion's
        # equations, so that IPOPT's iterates stay near feasible and a re-plan stopped by its
        # iteration budget can be flown
        w0 = np.array(start.w, float)
        steps = [start.limits.jerk_step if problem.limit_jerk_steps else np.inf] + [b.torque_rate * h] * (nu - 1)
        U = _within_steps(np.stack([w0[iu + i] for i in range(nu)]), w0[:nu], np.array(steps),
                          np.array([b.jerk] + [b.torque] * (nu - 1)), problem.torque)
        for i in range(nu):
            w0[iu + i] = U[i]
        qd = np.stack([w0[ix[k] + nq:ix[k] + 2 * nq][r] for k in range(N + 1)], axis=1)
        X, Z = _discretised(fn, np.tile(np.diff(qd, axis=1) / h, (d, 1)), U, x0, cv)
        for k in range(N):
            w0[ix[k]:ix[k] + nx] = X[:, k]
            w0[ix[k] + nx:iu[k]] = Z[:nz, k]
        w0[ix[N]:] = X[:, N]
    else:
        # the start: the discretised motion under the simulated baseline's controls, from its
        # accelerations at the collocation points
        U = np.vstack([start.jerk, np.asarray(start.torque, float).reshape(N, -1).T])[:nu]
        Z0 = np.stack([start.Z[:, k * d:(k + 1) * d].ravel(order="F") for k in range(N)], axis=1)
        X, Z = _discretised(fn, Z0, U, x0, cv)
        w0 = np.zeros(n_w)
        for k in range(N):
            w0[ix[k]:ix[k] + nx] = X[:, k]
            w0[ix[k] + nx:iu[k]] = Z[:nz, k]
            w0[iu[k]:iu[k] + nu] = U[:, k]
        w0[ix[N]:] = X[:, N]
    w0 = np.clip(w0, lbw, ubw)
    build_s = time.perf_counter() - t0
    t1 = time.perf_counter()
    # per interval: the equations of motion and the continuity, |a_mid| <= the constant-rate
    # profile's peak and the rate's bounds at the points, the controls' steps
    lbg, ubg = np.zeros((ng, N)), np.zeros((ng, N))
    at = fn.rows
    mid, steps = at.mid, at.steps.start
    lbg[mid], ubg[mid] = -start.limits.peak_mid, start.limits.peak_mid
    lbg[at.rate], ubg[at.rate] = rate_bounds
    step = start.limits.jerk_step if problem.limit_jerk_steps else np.inf
    lbg[steps], ubg[steps] = -step, step
    for axis in range(1, nu):
        lbg[steps + axis], ubg[steps + axis] = -b.torque_rate * h, b.torque_rate * h
    duals = {}
    if isinstance(start, ShiftedStart) and start.multipliers is not None:
        duals = {"lam_x0": start.multipliers[0], "lam_g0": start.multipliers[1]}
    sol = solver(x0=w0, p=cv, lbx=lbw, ubx=ubw, lbg=lbg.ravel(order="F"), ubg=ubg.ravel(order="F"), **duals)
    solve_s = time.perf_counter() - t1
    stats = solver.stats()
    w = np.asarray(sol["x"]).ravel()
    G = np.asarray(fn.fg.map(N)(np.asarray(ca.mtimes(tr.P, w)).reshape(nv, N, order="F"), tr.last, cv)[1])
    profile = _profile(manoeuvre.duration, np.stack([w[iu + i] for i in range(nu)]), model.torque_axes)
    xe = w[ix[N]:]
    # the last iterate's primal infeasibility (IPOPT's inf_pr): how far from feasible a solve
    # stopped by its time limit is
    inf_pr = (stats.get("iterations") or {}).get("inf_pr") or [np.inf]
    return Attempt(status=stats["return_status"], success=bool(stats["success"]), iterations=int(stats["iter_count"]),
                   infeasibility=float(inf_pr[-1]), build_s=build_s, solve_s=solve_s,
                   evaluation_s={key: float(stats.get(f"t_wall_nlp_{key}", 0.0)) for key in EVALUATIONS},
                   profile=profile, objective=float(sol["f"]),
                   final_vibration_energy_J=float(model.vibration_energy(xe[:nq], xe[nq:2 * nq], p)),
                   peak_mid_acceleration_m_s2=float(np.abs(G[mid]).max()), w=w,
                   multipliers=(np.asarray(sol["lam_x"]).ravel(), np.asarray(sol["lam_g"]).ravel()),
                   row_scale=row_scale, size=(n_w, ng * N))
