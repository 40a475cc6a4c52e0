"""Optimal control of the retraction: the drive profile that leaves the least vibration.

Problem (fixed duration T, N equal intervals h = T/N):

    min  E_vib(T) / E_ref + w_int / T int_0^T E_vib dt / E_ref + w_jerk / T int_0^T (j / J)^2 dt

over the jerk j (piecewise constant), optionally the tug's attitude torque tau, subject to
the retraction model (casadock.model.driven), |l'| <= v (and l' <= 0 unless extension is
allowed), |l''| <= a, |j| <= J, |tau| <= tau_max, l(T) = l_final, l'(T) = l''(T) = 0, from
the given initial state (l' = l'' = 0), and two bounds that keep the optimum no harsher than
the constant-rate profile: the mid-probe transverse acceleration at the collocation points
within that profile's peak, and every jump of the jerk between intervals within its largest.
The torque starts from zero and slews: |tau_k - tau_(k-1)| <= tau_rate h, and |tau_N| too.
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
constant-rate profile at the collocation points. If that solve fails, a continuation solves
on a four times coarser grid first and starts from its solution.

The grid (h = 0.3 s at the defaults) resolves the first two elastic modes, not the high link
modes (above ~10 rad/s); the optimum's vibration is therefore always re-measured by simulating
its profile with CVODES (what the results report).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import casadi as ca
import numpy as np

from ..model import RetractionModel
from ..model import compiled as compiled_code
from ..parallel import cores
from ..params import ParameterError, check, param
from ..simulate import Manoeuvre, Profile, RetractionResult, simulate_retraction
from .collocation import SCHEMES, collocation, output_fractions
from .objective import OBJECTIVE
from .objective import weights as objective_weights
from .transcription import IntervalFunctions, interval_constants, interval_functions

HESSIANS = ("exact", "limited-memory")
#: the NLP functions whose evaluation time IPOPT's interface reports
EVALUATIONS = ("f", "g", "grad_f", "jac_g", "hess_l")
#: threads evaluating the interval Jacobians and Hessians: one per core
THREADS = cores()


@dataclass(frozen=True)
class ControlOptions:
    """Settings of the retraction OCP."""

    scheme: str = param("legendre", choices=SCHEMES)  # collocation points: Gauss-Legendre or Radau IIA
    degree: int = param(1, "1", 1, 9, integer=True)  # points per interval (Gauss-Legendre 1: the implicit midpoint rule)
    integral_weight: float = param(0.1, "1", 0)  # w_int: weight of the time-averaged E_vib, relative to E_vib(T)
    # w_jerk: weight of the mean squared jerk / J^2. 1e-2 rather than 1e-3: the same E_vib(T),
    # fewer iterations and a simulated peak mid-probe acceleration nearer the constant rate's
    # (docs/retraction.md, the jerk weight's rows)
    jerk_weight: float = param(1e-2, "1", 0)
    extension: bool = param(False, flag=True)  # allow l' > 0 (extending the probe back out)
    torque: bool = param(False, flag=True)  # the tug's attitude torque as a second control
    hessian: str = param("exact", choices=HESSIANS)  # or "limited-memory"
    # the interval functions compiled to C (casadock.compiled: cached, and interpreted if no
    # compiler is found) rather than interpreted by CasADi's virtual machine
    compiled: bool = param(True, flag=True)
    # well above what the study's rows take (docs/retraction.md)
    max_iter: int = param(500, "1", 1, integer=True)
    tol: float = param(1e-8, "1", 0, low_open=True)
    print_level: int = param(0, "1", 0, 12, integer=True)  # IPOPT's
    continuation: bool = param(True, flag=True)  # retry from a coarser grid when the direct solve fails
    # elastic modes of the latched state the OCP starts from (retraction.slow_part): the grid
    # resolves the first two; the link modes above carry the docking impact's energy at
    # 10-1100 rad/s, which no profile on it can act on (docs/retraction.md)
    resolved_modes: int = param(2, "1", 0, integer=True)
    # Kelvin-Voigt damping D/EJ [s] added to the optimisation's model of the latched start, so
    # that the link modes the grid cannot follow decay there instead of ringing (first-mode
    # damping ratio omega1 D / (2 EJ) < 0.001); the profile is then simulated undamped
    model_damping: float = param(1e-3, "s", 0)
    # bound every jump of the jerk by the constant-rate profile's largest (False: free jumps)
    limit_jerk_steps: bool = param(True, flag=True)
    # further IPOPT options, over casadock's (e.g. {"linear_solver": "ma57"} where HSL is
    # installed, or another "mumps_pivot_order")
    ipopt: dict = field(default_factory=dict)

    def __post_init__(self):
        check(self)
        if not isinstance(self.ipopt, dict) or not all(isinstance(k, str) for k in self.ipopt):
            raise ParameterError(f"ipopt must be a dict of IPOPT option names and values, not {self.ipopt!r}")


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
    limits: dict = field(default_factory=dict)
    scale: tuple = (0.0, 0.0)
    row_scale: np.ndarray | None = None  # the equations of motion's row scales


def optimise(model: RetractionModel, p: np.ndarray, x0: np.ndarray, manoeuvre: Manoeuvre, baseline: Profile,
             options: ControlOptions = ControlOptions(), log=None, baseline_run: RetractionResult | None = None) -> Solution:
    """Solve the OCP (module docstring) from the simulated ``baseline`` profile (``baseline_run``
    if given: its simulation at :func:`output_fractions`); ``log(msg)`` reports each stage."""
    start = _warm_start(model, p, x0, baseline, options, baseline_run)
    E_ref = float(model.vibration_energy(start["x_end"][:model.nq], start["x_end"][model.nq:2 * model.nq], p))
    E_ref = max(E_ref, 1e-12)
    # every stage keeps the first start's bounds (its mid-probe peak and jerk step)
    limits = {"peak_mid": start["peak_mid"], "jerk_step": start["jerk_step"]}
    stages, totals, evaluation = [], {"build_s": 0.0, "solve_s": 0.0, "iterations": 0}, {}

    def stage(man: Manoeuvre, warm: dict, what: str, first: bool = False) -> dict:
        out = _solve(model, p, x0, man, options, warm, E_ref, log)
        for key in totals:
            totals[key] += out[key]
        for key in EVALUATIONS:
            evaluation[key] = evaluation.get(key, 0.0) + float(out["stats"].get(f"t_wall_nlp_{key}", 0.0))
        stages.insert(0 if first else len(stages), (man.intervals, out["status"], out["iterations"]))
        if log:
            log(f"{what}IPOPT on {man.intervals} intervals: {out['status']} after {out['iterations']} "
                f"iterations ({out['solve_s']:.1f} s)")
        return out

    attempt = stage(manoeuvre, start, "")
    if not attempt["success"] and options.continuation and manoeuvre.intervals >= 40 and manoeuvre.intervals % 4 == 0:
        coarse = replace(manoeuvre, intervals=manoeuvre.intervals // 4)
        c = stage(coarse, {**_warm_start(model, p, x0, _coarsen(baseline, 4), options), **limits},
                  "continuation: ", first=True)
        if c["success"]:
            fine = Profile(manoeuvre.duration, np.repeat(c["profile"].jerk, 4), np.repeat(c["profile"].torque, 4))
            attempt = stage(manoeuvre, {**_warm_start(model, p, x0, fine, options), **limits},
                            "from the coarse solution: ")
    return Solution(status=attempt["status"], success=attempt["success"], iterations=totals["iterations"],
                    solve_s=totals["solve_s"], build_s=totals["build_s"],
                    profile=attempt["profile"] if attempt["success"] else None, objective=attempt["objective"],
                    predicted_final_vibration_energy_J=attempt["E_final"],
                    predicted_peak_mid_acceleration_m_s2=attempt["peak_mid"], reference_final_vibration_energy_J=E_ref,
                    stages=stages, evaluation_s=evaluation, size=attempt["size"],
                    w=attempt["w"] if attempt["success"] else None, multipliers=attempt["multipliers"], limits=limits,
                    scale=(manoeuvre.duration, E_ref), row_scale=attempt["row_scale"])


#: IPOPT options that make a re-plan start from the previous plan's primal and dual point
WARM_START = {"warm_start_init_point": "yes", "warm_start_bound_push": 1e-9, "warm_start_slack_bound_push": 1e-9,
              "warm_start_mult_bound_push": 1e-9, "mu_init": 1e-6}


#: the largest primal infeasibility (IPOPT's inf_pr, in the scaled equations) of a re-plan
#: stopped by its time limit that :func:`replan` still returns as a plan
FEASIBLE = 1e-6


def replan(model: RetractionModel, p: np.ndarray, x0: np.ndarray, manoeuvre: Manoeuvre, previous: Solution,
           shift: int, options: ControlOptions = ControlOptions(), log=None, reference: Solution | None = None,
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
    ``options.ipopt`` of :data:`WARM_START` IPOPT then starts near the optimum instead of at
    the central path. ``profile`` is None unless IPOPT succeeded, or stopped at its wall-time
    limit (``max_wall_time``) on an iterate feasible to :data:`FEASIBLE`: a real-time re-plan."""
    if previous.w is None:
        raise ValueError("the previous plan has no solution to start from")
    lay = _layout(model, options)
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
    start = {**previous.limits, "w": w}
    if previous.multipliers is not None and (N == own or reference.multipliers is not None):
        ref_lam = reference.multipliers if N > own else (None, None)
        lam_x, lam_g = previous.multipliers
        ng = len(lam_g) // previous.profile.intervals
        start["multipliers"] = (window(lam_x, ref_lam[0]), intervals(lam_g, ref_lam[1], ng, 0))
    end_drive = None
    if reference is not None and at + N < ref_intervals:
        il = model.length_index
        xe = reference.w[nu + (at + N) * s:][:nx]
        end_drive = (float(xe[il]), float(xe[model.nq + il]), float(xe[2 * model.nq]))
    out = _solve(model, p, x0, manoeuvre, options, start, previous.scale[1], log, u_before=w[:nu],
                 scale=previous.scale, row_scale=previous.row_scale, end_drive=end_drive)
    # a re-plan cut short by its time limit is used if its iterate is feasible: a feasible plan
    # that is not yet optimal is better than the previous plan, which was made for another state
    usable = out["success"] or (out["status"] == "Maximum_WallTime_Exceeded" and out["infeasibility"] <= FEASIBLE)
    return Solution(status=out["status"], success=out["success"], iterations=out["iterations"],
                    solve_s=out["solve_s"], build_s=out["build_s"], profile=out["profile"] if usable else None,
                    objective=out["objective"], predicted_final_vibration_energy_J=out["E_final"],
                    predicted_peak_mid_acceleration_m_s2=out["peak_mid"],
                    reference_final_vibration_energy_J=previous.reference_final_vibration_energy_J,
                    stages=[(manoeuvre.intervals, out["status"], out["iterations"])], size=out["size"],
                    w=out["w"] if usable else None, multipliers=out["multipliers"], limits=previous.limits,
                    scale=previous.scale, row_scale=previous.row_scale)


def _discretised(fn: IntervalFunctions, Z: np.ndarray, U: np.ndarray, x0: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The discretised motion under the controls U (nu, N), interval by interval: Newton on
    each interval's equations of motion from the simulated accelerations Z (nr d, N). IPOPT
    then starts feasible but for the end conditions, instead of at the simulation's distance
    from the discrete equations (large for the high link modes the grid cannot resolve).
    Intervals whose Newton fails keep the simulated values. Returns the states at the N + 1
    nodes and the accelerations."""
    N = Z.shape[1]
    X, Z = np.zeros((len(x0), N + 1)), np.array(Z, float)
    X[:, 0] = x0
    for k in range(N):
        try:
            w = np.asarray(fn.step(Z[:, k], np.r_[X[:, k], U[:, k], c])).ravel()
        except RuntimeError:
            w = None
        if w is not None and np.all(np.isfinite(w)):
            Z[:, k] = w
        X[:, k + 1] = np.asarray(fn.end_of(X[:, k], Z[:, k], U[:, k], c)).ravel()
    return X, Z


def _coarsen(profile: Profile, k: int) -> Profile:
    return Profile(profile.duration, profile.jerk.reshape(-1, k).mean(axis=1), profile.torque.reshape(-1, k).mean(axis=1))


def _warm_start(model: RetractionModel, p, x0, profile: Profile, options: ControlOptions,
                run: RetractionResult | None = None) -> dict:
    """Accelerations and controls of ``profile`` simulated (or ``run``, simulated at
    :func:`output_fractions`) at the collocation points."""
    tau = collocation(options.degree, options.scheme)[0]
    if run is None:
        run = simulate_retraction(model, p, x0, profile, fractions=output_fractions(options.degree, options.scheme))
    # the run's output points within an interval, the collocation points among them
    per = (len(run.t) - 1) // profile.intervals
    fr = np.round(run.t[1:per + 1] / (profile.duration / profile.intervals), 9)
    at = np.searchsorted(fr, np.round(tau, 9))
    if not np.allclose(fr[np.minimum(at, per - 1)], tau, atol=1e-9):
        raise ValueError("the warm start's run is not sampled at the collocation points (control.output_fractions)")
    rows = 1 + (np.arange(profile.intervals)[:, None] * per + at[None, :]).ravel()
    X = run.x[rows].T  # (nx, N d)
    nq, il = model.nq, model.length_index
    r = [k for k in range(nq) if k != il]
    U = np.vstack([np.repeat(profile.jerk, len(tau)), np.repeat(profile.torque, len(tau))])
    qdd, _ = model.accelerations.map(X.shape[1])(X, U, p)
    Z = np.asarray(qdd)[r]
    return {"Z": Z, "jerk": profile.jerk, "torque": profile.torque, "x_end": run.x[-1],
            # the constant-rate profile's peak on the whole output grid: the bound of the
            # optimal one's at its collocation points
            "peak_mid": float(np.abs(run.mid_acceleration).max()),
            # its largest jump of the jerk between intervals: the optimal profile is no rougher
            "jerk_step": float(np.abs(np.diff(np.r_[0.0, profile.jerk, 0.0])).max())}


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


def _transcription(model: RetractionModel, N: int, options: ControlOptions, log=None) -> Transcription:
    """The NLP of N intervals, built once per (model, N, options' structure) and reused: the
    interval constants c (parameters, h, weights, row scales) are the NLP's parameters, so a
    receding-horizon controller re-solves the same solver from new states and constants.

    The variables are W = (u_(-1), then per interval x_k, q''_r at its first d - 1 points, u_k,
    then x_N); interval k's functions take the contiguous slice (u_(k-1), x_k, Z_k, u_k,
    x_(k+1)) of W, v_k = P_k W. The constraint Jacobian is diag(J_k) P and the Lagrangian's
    Hessian P' diag(H_k) P: the N blocks of one small SX function, mapped, rather than
    CasADi's AD of the whole problem (that took 0.35 s per Hessian at N = 20 against a few ms:
    python benchmarks/bench_control.py)."""
    key = (model.chain.configuration, model.chain.links, N, options.degree, options.scheme, options.torque,
           compiled_code.compiler() if options.compiled else None, options.hessian, options.print_level, options.max_iter, options.tol,
           tuple(sorted((k, repr(v)) for k, v in options.ipopt.items())))
    if key in _TRANSCRIPTIONS:
        return _TRANSCRIPTIONS[key]
    d = options.degree
    nx = model.nx
    fn = interval_functions(model, d, options.scheme, options.torque, options.compiled, log)
    nv, ng, nu = fn.nv, fn.ng, fn.nu
    lay = _layout(model, options)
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
    ipopt = {"print_level": options.print_level, "max_iter": options.max_iter, "tol": options.tol,
             "sb": "yes", "mu_strategy": "adaptive", "linear_solver": "mumps",
             # MUMPS' own (permuting) scaling costs more than the factorisation here, and the
             # approximate-minimum-degree ordering factorises these banded KKT systems faster
             # than METIS (docs/retraction.md; python benchmarks/bench_control.py --orderings)
             "mumps_permuting_scaling": 0, "mumps_scaling": 0, "mumps_pivot_order": 0}
    if options.hessian == "limited-memory":
        ipopt["hessian_approximation"] = "limited-memory"
        custom.pop("hess_lag")
    ipopt.update(options.ipopt)
    try:
        solver = ca.nlpsol("retraction_ocp", "ipopt", {"x": W, "f": f, "g": g, "p": C},
                           {"ipopt": ipopt, "print_time": False, **custom})
    except RuntimeError as exc:
        if not options.ipopt:
            raise
        reason = str(exc).strip().splitlines()[-1].split(": ", 1)[-1]
        raise ParameterError(f"ipopt = {options.ipopt!r} is not accepted by IPOPT: {reason}") from None
    out = Transcription(solver, fn, P, last, n_w, ix, ix[:N] + nx + nz, lay)
    _TRANSCRIPTIONS[key] = out
    return out


def _layout(model: RetractionModel, options: ControlOptions) -> Layout:
    nu = 2 if options.torque else 1
    return Layout(nu, (model.nq - 1) * (options.degree - 1), model.nx)


#: the transcriptions built in this process, by their structure (:func:`_transcription`)
_TRANSCRIPTIONS: dict = {}


def _solve(model: RetractionModel, p, x0, manoeuvre: Manoeuvre, options: ControlOptions, start: dict, E_ref: float,
           log=None, u_before=None, scale: tuple[float, float] | None = None, row_scale=None,
           end_drive: tuple[float, float, float] | None = None) -> dict:
    """One IPOPT solve of the OCP on ``manoeuvre``'s grid from ``x0``. ``start`` holds the
    constant-rate profile's bounds (``peak_mid``, ``jerk_step``) and either the full start
    ``w`` (a previous solution, shifted) or the simulated accelerations ``Z`` and controls to
    start from. ``u_before``: the controls held before t = 0 (default: at rest, zero).
    ``scale``: (duration [s], E_ref [J]) the objective's weights are normalised by (default:
    this manoeuvre's, ``E_ref``) and ``row_scale`` the equations' row scales (default: from
    x0's mass matrix), so that the re-plans of a controller share one scaled problem (and its
    multipliers stay meaningful from one re-plan to the next). ``end_drive``: the drive's
    (l [m], l' [m/s], l'' [m/s^2]) at the window's end (default: final_length, at rest)."""
    t0 = time.perf_counter()
    N, d, h = manoeuvre.intervals, options.degree, manoeuvre.dt
    nx, nq, il = model.nx, model.nq, model.length_index
    r = [k for k in range(nq) if k != il]
    b = manoeuvre.bounds
    # rows of M q'' = F in units of the diagonal of M at the start: O(1) accelerations
    if row_scale is None:
        row_scale = 1.0 / np.abs(np.diag(np.asarray(model.chain["mass_matrix"](x0[:nq], model.generated(p)))))[r]
    duration, E_scale = scale or (manoeuvre.duration, E_ref)
    weights = objective_weights(OBJECTIVE, options, duration, E_scale, b)
    tr = _transcription(model, N, options, log)
    fn, solver, n_w, ix, iu = tr.fn, tr.solver, tr.n_w, tr.ix, tr.iu
    nu, nz, nv, ng = tr.layout.nu, tr.layout.nz, fn.nv, fn.ng
    cv = interval_constants(p, h, weights, row_scale)
    # bounds: the states at the nodes (l'' is linear in time, so its bound holds throughout;
    # the rate's is also imposed at the collocation points, in g), the controls
    lbw, ubw = np.full(n_w, -np.inf), np.full(n_w, np.inf)
    rate_bounds = (-b.rate, b.rate if options.extension else 0.0)
    lbw[ix + nq + il], ubw[ix + nq + il] = rate_bounds
    lbw[ix + 2 * nq], ubw[ix + 2 * nq] = -b.acceleration, b.acceleration
    lbw[ix + il] = 1e-3
    ubw[ix + il] = float(p[model.chain.parameter_names.index("probe.length")]) if options.extension \
        else max(manoeuvre.initial_length, manoeuvre.final_length, float(x0[il]))
    before = np.zeros(nu) if u_before is None else np.asarray(u_before, float)[:nu]
    lbw[:nx + nu] = ubw[:nx + nu] = np.r_[before, x0]
    end = ix[N] + np.array([il, nq + il, 2 * nq])
    lbw[end] = ubw[end] = end_drive if end_drive is not None else (manoeuvre.final_length, 0.0, 0.0)
    lbw[iu], ubw[iu] = -b.jerk, b.jerk
    if options.torque:
        lbw[iu + 1], ubw[iu + 1] = -b.torque, b.torque
        # and ends within one step of switching off
        lbw[iu[-1] + 1], ubw[iu[-1] + 1] = -b.torque_rate * h, b.torque_rate * h
    if "w" in start:
        w0 = np.array(start["w"], float)
    else:
        # the start: the discretised motion under the simulated baseline's controls, from its
        # accelerations at the collocation points
        U = np.vstack([start["jerk"], start["torque"]])[:nu]
        Z0 = np.stack([start["Z"][:, k * d:(k + 1) * d].ravel(order="F") for k in range(N)], axis=1)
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
    lbg[mid], ubg[mid] = -start["peak_mid"], start["peak_mid"]
    lbg[at.rate], ubg[at.rate] = rate_bounds
    step = start["jerk_step"] if options.limit_jerk_steps else np.inf
    lbg[steps], ubg[steps] = -step, step
    if options.torque:
        lbg[steps + 1], ubg[steps + 1] = -b.torque_rate * h, b.torque_rate * h
    duals = {}
    if "multipliers" in start:
        duals = {"lam_x0": start["multipliers"][0], "lam_g0": start["multipliers"][1]}
    sol = solver(x0=w0, p=cv, lbx=lbw, ubx=ubw, lbg=lbg.ravel(order="F"), ubg=ubg.ravel(order="F"), **duals)
    solve_s = time.perf_counter() - t1
    stats = solver.stats()
    w = np.asarray(sol["x"]).ravel()
    G = np.asarray(fn.fg.map(N)(np.asarray(ca.mtimes(tr.P, w)).reshape(nv, N, order="F"), tr.last, cv)[1])
    profile = Profile(manoeuvre.duration, w[iu].copy(), w[iu + 1].copy() if options.torque else np.zeros(N))
    xe = w[ix[N]:]
    # the last iterate's primal infeasibility (IPOPT's inf_pr): how far from feasible a solve
    # stopped by its time limit is
    inf_pr = (stats.get("iterations") or {}).get("inf_pr") or [np.inf]
    return {"status": stats["return_status"], "success": bool(stats["success"]), "iterations": int(stats["iter_count"]),
            "infeasibility": float(inf_pr[-1]),
            "build_s": build_s, "solve_s": solve_s, "profile": profile, "objective": float(sol["f"]),
            "E_final": float(model.vibration_energy(xe[:nq], xe[nq:2 * nq], p)), "stats": stats,
            "peak_mid": float(np.abs(G[mid]).max()), "w": w,
            "multipliers": (np.asarray(sol["lam_x"]).ravel(), np.asarray(sol["lam_g"]).ravel()), "row_scale": row_scale,
            "size": (n_w, ng * N)}
