"""Optimal control of the retraction: the drive profile that leaves the least vibration.

Problem (fixed duration T, N equal intervals h = T/N):

    min  E_vib(T) / E_ref + w_int / T int_0^T E_vib dt / E_ref + w_jerk / T int_0^T (j / J)^2 dt

over the jerk j (piecewise constant), optionally the tug's attitude torque tau, subject to
the retraction model (casadock.retraction), |l'| <= v (and l' <= 0 unless extension is
allowed), |l''| <= a, |j| <= J, |tau| <= tau_max, l(T) = l_final, l'(T) = l''(T) = 0, from
the given initial state (l' = l'' = 0), and two bounds that keep the optimum no harsher than
the constant-rate profile: the mid-probe transverse acceleration at the collocation points
within that profile's peak, and every jump of the jerk between intervals within its largest.
The torque starts from zero and slews: |tau_k - tau_(k-1)| <= tau_rate h, and |tau_N| too.
E_ref is the constant-rate profile's E_vib(T): the objective's first term is the ratio asked for.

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

from .params import ParameterError
from .retraction import Manoeuvre, Profile, RetractionModel, RetractionResult, simulate
from .sensitivity import Ensemble, check_ensemble, simulate_ensemble

HESSIANS = ("exact", "limited-memory")
#: the NLP functions whose evaluation time IPOPT's interface reports
EVALUATIONS = ("f", "g", "grad_f", "jac_g", "hess_l")
SCHEMES = ("legendre", "radau")
#: threads evaluating the interval Jacobians and Hessians (the machine's two cores)
THREADS = 2


@dataclass(frozen=True)
class ControlOptions:
    """Settings of the retraction OCP."""

    scheme: str = "legendre"  # collocation points: Gauss-Legendre or Radau IIA
    degree: int = 1  # points per interval (Gauss-Legendre 1: the implicit midpoint rule)
    integral_weight: float = 0.1  # w_int: weight of the time-averaged E_vib, relative to E_vib(T)
    # w_jerk: weight of the mean squared jerk / J^2. 1e-2 against 1e-3: the same E_vib(T) to
    # 0.1 %, fewer iterations (T = 120 s: 281 against 434) and a simulated peak mid-probe
    # acceleration nearer the constant rate's (docs/retraction.md)
    jerk_weight: float = 1e-2
    extension: bool = False  # allow l' > 0 (extending the probe back out)
    torque: bool = False  # the tug's attitude torque as a second control
    hessian: str = "exact"  # or "limited-memory"
    # the interval functions compiled to C (casadock.compiled: cached, and interpreted if no
    # compiler is found) rather than interpreted by CasADi's virtual machine
    compiled: bool = True
    max_iter: int = 500  # the study's rows (docs/retraction.md) converge in 15-281 (434 at w_jerk 1e-3)
    tol: float = 1e-8
    print_level: int = 0  # IPOPT's
    continuation: bool = True  # retry from a coarser grid when the direct solve fails
    # elastic modes of the latched state the OCP starts from (retraction.slow_part): the grid
    # resolves the first two; the link modes above carry the docking impact's energy at
    # 10-1100 rad/s, which no profile on it can act on (docs/retraction.md)
    resolved_modes: int = 2
    # Kelvin-Voigt damping D/EJ [s] added to the optimisation's model of the latched start, so
    # that the link modes the grid cannot follow decay there instead of ringing (first-mode
    # damping ratio omega1 D / (2 EJ) < 0.001); the profile is then simulated undamped
    model_damping: float = 1e-3
    # bound every jump of the jerk by the constant-rate profile's largest (False: free jumps)
    limit_jerk_steps: bool = True
    # further IPOPT options, over casadock's (e.g. {"linear_solver": "ma57"} where HSL is
    # installed, or another "mumps_pivot_order")
    ipopt: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.hessian not in HESSIANS:
            raise ParameterError(f"hessian must be one of {', '.join(HESSIANS)}, not {self.hessian!r}")
        if self.scheme not in SCHEMES:
            raise ParameterError(f"scheme must be one of {', '.join(SCHEMES)}, not {self.scheme!r}")
        if not (isinstance(self.degree, int) and 1 <= self.degree <= 9):
            raise ParameterError(f"degree = {self.degree!r} is out of range: must be an integer in [1, 9]")
        if not isinstance(self.ipopt, dict) or not all(isinstance(k, str) for k in self.ipopt):
            raise ParameterError(f"ipopt must be a dict of IPOPT option names and values, not {self.ipopt!r}")
        for name in ("integral_weight", "jerk_weight", "model_damping"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and v >= 0):
                raise ParameterError(f"{name} = {v!r} is out of range: must be >= 0")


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


def collocation(degree: int, scheme: str = "legendre") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Collocation points tau_1..tau_d of ``scheme`` (legendre or radau) in (0, 1] and the
    method's Runge-Kutta (Butcher) form: A[j, m] = int_0^tau_j L_m and B[m] = int_0^1 L_m, L_m
    the Lagrange basis polynomials on the points. A state whose derivative is the polynomial of
    degree d - 1 through f_1..f_d at the points has x(tau_j) = x(0) + sum_m A[j, m] f_m and
    x(1) = x(0) + sum_m B[m] f_m (B: the quadrature weights)."""
    tau = np.asarray(ca.collocation_points(degree, scheme), float)
    integrals = [np.polyint(_lagrange(tau, m)) for m in range(degree)]
    A = np.array([[L(t) for L in integrals] for t in tau])
    B = np.array([L(1.0) for L in integrals])
    return tau, A, B


def _lagrange(nodes: np.ndarray, r: int) -> np.poly1d:
    poly = np.poly1d([1.0])
    for s, node in enumerate(nodes):
        if s != r:
            poly *= np.poly1d([1.0, -node]) / (nodes[r] - node)
    return poly


#: the interval functions by (id of the model, degree, scheme, torque, compiled): the models
#: live for the process (retraction.retraction_model caches them), so their ids are stable
_FUNCTIONS: dict = {}


def interval_constants(p: np.ndarray, h: float, weights: tuple[float, float, float], row_scale: np.ndarray) -> np.ndarray:
    """The numbers the interval functions take as their input ``c``: the model's parameters,
    the interval h [s], the objective's ``weights`` = (integral weight / T / E_ref, jerk
    weight / T / J^2, terminal weight / E_ref) and the scale of each equation-of-motion row."""
    return np.concatenate([np.asarray(p, float), [h], weights, row_scale])


def _interval_functions(model: RetractionModel, degree: int, scheme: str, with_torque: bool,
                        compiled: bool = True, log=None) -> dict:
    """SX functions of one interval's variables v = (the previous interval's controls, x_start,
    q''_r at the first d - 1 collocation points, the controls, x_end) and the constants c
    (:func:`interval_constants`): its objective share f_k and constraints g_k, with their
    gradient, Jacobian and the upper triangle of the Hessian of sigma f_k + lambda' g_k; the
    terminal term is switched on by the input ``last``. The numbers being inputs, the four are
    built (and with ``compiled``, compiled to C: casadock.compiled) once per model and kind."""
    key = (id(model), degree, scheme, with_torque, compiled)
    if key not in _FUNCTIONS:
        _FUNCTIONS[key] = _build_interval_functions(model, degree, scheme, with_torque, compiled, log)
    return _FUNCTIONS[key]


def _build_interval_functions(model: RetractionModel, degree: int, scheme: str, with_torque: bool, compiled: bool,
                              log) -> dict:
    nx, nq, il = model.nx, model.nq, model.length_index
    r = [k for k in range(nq) if k != il]
    nr, d = len(r), degree
    nu = 2 if with_torque else 1
    tau, A, B = collocation(degree, scheme)
    c = ca.SX.sym("c", len(model.chain.parameter_names) + 4 + nr)
    p, h, row_scale = c[:-(4 + nr)], c[-(4 + nr)], c[-nr:]
    w_int, w_jerk, w_end = c[-(3 + nr)], c[-(2 + nr)], c[-(1 + nr)]
    u_before = ca.SX.sym("u_before", nu)  # the previous interval's controls
    xs = ca.SX.sym("xs", nx)
    Zf = ca.SX.sym("Z", nr, d - 1)  # q''_r at the first d - 1 points
    u = ca.SX.sym("u", nu)
    xe = ca.SX.sym("xe", nx)  # the next interval's start
    last = ca.SX.sym("last")
    v = ca.vertcat(u_before, xs, ca.vec(Zf), u, xe)
    jerk = u[0]
    torque = u[1] if with_torque else 0
    q_s, qd_s, acc_s = xs[:nq], xs[nq:2 * nq], xs[2 * nq]

    def points(Z):
        """The collocation states in Runge-Kutta form, linear in the start and the points'
        accelerations: q''_l = l'' = l''_s + h tau_j j, q'_j = q'_s + h sum_m A_jm q''_m,
        q_j = q_s + h sum_m A_jm q'_m; and the end state, x_s + h sum_m B_m x'_m."""
        QDD = ca.SX.zeros(nq, d)
        QDD[r, :] = Z
        for j in range(d):
            QDD[il, j] = acc_s + h * tau[j] * jerk
        QD = ca.repmat(qd_s, 1, d) + h * ca.mtimes(QDD, ca.DM(A.T))
        Q = ca.repmat(q_s, 1, d) + h * ca.mtimes(QD, ca.DM(A.T))
        end = ca.vertcat(q_s + h * ca.mtimes(QD, ca.DM(B)), qd_s + h * ca.mtimes(QDD, ca.DM(B)), acc_s + h * jerk)
        motion = ca.vertcat(*[model.residual(Q[:, j], QD[:, j], QDD[:, j], p, torque) * row_scale for j in range(d)])
        return Q, QD, QDD, end, motion

    # one interval of the discretised motion for given start and controls (all d points'
    # accelerations unknown): the warm start
    Z_all = ca.SX.sym("Z_all", nr, d)
    _, _, _, end_all, motion_all = points(Z_all)
    given = ca.vertcat(xs, u, c)
    # (abstol 1e-11 was below the round-off of the stiff, damped link modes' rows: Newton
    # failed in 140 of the latched start's 200 intervals and the start diverged)
    step = ca.rootfinder("collocation_step", "newton", ca.Function("motion", [ca.vec(Z_all), given], [motion_all]),
                         {"abstol": 1e-10, "max_iter": 50})
    # In the NLP the last point's q''_r is the one that makes the interval end at the next
    # start's velocities (q'_e = q'_s + h sum_m B_m q''_m): the r-rows of the velocity's
    # continuity hold by construction; those of q, l' and l'' remain as rows
    Zd = ((xe[nq:2 * nq][r] - qd_s[r]) / h - ca.mtimes(Zf, ca.DM(B[:d - 1]))) / B[d - 1]
    Q, QD, QDD, end, motion = points(ca.horzcat(Zf, Zd))
    continuity = [k for k in range(nx) if not (nq <= k < 2 * nq and k - nq != il)]
    a_mid = [model.mid_acceleration(Q[:, j], QD[:, j], QDD[:, j], p) for j in range(d)]
    E_int = sum(h * B[j] * model.vibration_energy(Q[:, j], QD[:, j], p) for j in range(d))
    f = w_int * E_int + w_jerk * h * jerk**2 + last * w_end * model.vibration_energy(xe[:nq], xe[nq:2 * nq], p)
    # the equations of motion and the continuity (equalities), then the mid-probe
    # accelerations and the drive's rate at the points and the controls' steps (bounded)
    g = ca.vertcat(motion, (xe - end)[continuity], *a_mid, QD[il, :].T, u - u_before)
    sigma = ca.SX.sym("sigma")
    lam = ca.SX.sym("lam", g.numel())
    # The Hessian of sigma f + lam' g in v. Its curvature lies in the states and accelerations
    # at the points, w_j = (q_j, q'_j, q''_j), all linear in v, and in the end state's energy:
    # it is sum_j T_j' H_j T_j + the end's + the jerk's, T_j the Jacobians of those maps, H_j
    # the Hessians of a point's terms in w_j (the torque enters the residual linearly). Built
    # so, its graph has 58 % of the operations of CasADi's Hessian of the composed expression
    # at n = 10 (benchmarks/bench_control.py; tests/test_compiled.py checks that the two agree)
    q, qd, qdd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq), ca.SX.sym("qdd", nq)
    l_motion, l_mid, weight = ca.SX.sym("l_motion", nr), ca.SX.sym("l_mid"), ca.SX.sym("weight")
    w = ca.vertcat(q, qd, qdd)
    point = (weight * model.vibration_energy(q, qd, p) + ca.dot(l_motion, model.residual(q, qd, qdd, p, 0) * row_scale)
             + l_mid * model.mid_acceleration(q, qd, qdd, p))
    H_point = ca.Function("H_point", [w, l_motion, l_mid, weight, c], [ca.hessian(point, w)[0]])
    H = ca.SX(v.numel(), v.numel())
    n_eq = nr * d + len(continuity)
    for j in range(d):
        w_j = ca.vertcat(Q[:, j], QD[:, j], QDD[:, j])
        T = ca.jacobian(w_j, v)
        H_j = H_point(w_j, lam[j * nr:(j + 1) * nr], lam[n_eq + j], sigma * w_int * h * B[j], c)
        H += ca.mtimes([T.T, H_j, T])
    ie = v.numel() - nx  # the end state
    H[ie:ie + 2 * nq, ie:ie + 2 * nq] += ca.hessian(sigma * last * w_end * model.vibration_energy(
        xe[:nq], xe[nq:2 * nq], p), ca.vertcat(xe[:nq], xe[nq:2 * nq]))[0]
    iu = nu + nx + nr * (d - 1)  # the jerk
    H[iu, iu] += 2 * sigma * w_jerk * h
    H = ca.triu(H)
    blocks = [ca.Function("interval_fg", [v, last, c], [f, g]),
              ca.Function("interval_gradient", [v, last, c], [ca.gradient(f, v)]),
              ca.Function("interval_jacobian", [v, c], [ca.jacobian(g, v)]),
              ca.Function("interval_hessian", [v, last, sigma, lam, c], [H])]
    if compiled:
        from .compiled import compile_functions

        # f and g's first derivatives go along: CasADi differentiates the NLP's expressions of
        # f and g when it sets IPOPT up (the Lagrangian's gradient for the final multipliers).
        # -O1: higher levels take far longer to compile on such long functions
        try:
            blocks = compile_functions(blocks, "-O1", log, (blocks[0].forward(1), blocks[0].reverse(1)))
        except RuntimeError as exc:
            if log:
                log(f"{exc}: the OCP's interval functions are interpreted, about four times as slow")
    rows = {"mid": slice(n_eq, n_eq + d), "rate": slice(n_eq + d, n_eq + 2 * d),
            "steps": slice(n_eq + 2 * d, n_eq + 2 * d + nu)}
    return {
        **dict(zip(("fg", "grad", "jac", "hess"), blocks)),
        "step": step,
        "end_of": ca.Function("end_of", [xs, ca.vec(Z_all), u, c], [end_all]),
        "rows": rows,
        "sizes": (v.numel(), g.numel(), nu, degree),
    }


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
                    stages=stages, evaluation_s=evaluation, size=attempt["size"])


def _discretised(fn: dict, Z: np.ndarray, U: np.ndarray, x0: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
            w = np.asarray(fn["step"](Z[:, k], np.r_[X[:, k], U[:, k], c])).ravel()
        except RuntimeError:
            w = None
        if w is not None and np.all(np.isfinite(w)):
            Z[:, k] = w
        X[:, k + 1] = np.asarray(fn["end_of"](X[:, k], Z[:, k], U[:, k], c)).ravel()
    return X, Z


def _coarsen(profile: Profile, k: int) -> Profile:
    return Profile(profile.duration, profile.jerk.reshape(-1, k).mean(axis=1), profile.torque.reshape(-1, k).mean(axis=1))


def output_fractions(degree: int, scheme: str = "legendre", substeps: int = 10) -> np.ndarray:
    """Output points within each control interval: ``substeps`` equal steps and the
    collocation points, so that one simulation both shows the run and starts the OCP."""
    tau = collocation(degree, scheme)[0]
    return np.unique(np.round(np.concatenate([np.arange(1, substeps + 1) / substeps, tau]), 12))


def _warm_start(model: RetractionModel, p, x0, profile: Profile, options: ControlOptions,
                run: RetractionResult | None = None) -> dict:
    """Accelerations and controls of ``profile`` simulated (or ``run``, simulated at
    :func:`output_fractions`) at the collocation points."""
    tau = collocation(options.degree, options.scheme)[0]
    if run is None:
        run = simulate(model, p, x0, profile, fractions=output_fractions(options.degree, options.scheme))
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


def _solve(model: RetractionModel, p, x0, manoeuvre: Manoeuvre, options: ControlOptions, start: dict, E_ref: float,
           log=None) -> dict:
    """One IPOPT solve. The variables are W = (u_(-1), then per interval x_k, q''_r at its first
    d - 1 points, u_k, then x_N); interval k's functions take the contiguous slice
    (u_(k-1), x_k, Z_k, u_k, x_(k+1)) of W, v_k = P_k W. The constraint Jacobian is
    diag(J_k) P and the Lagrangian's Hessian P' diag(H_k) P: the N blocks of one small SX
    function, mapped, rather than CasADi's AD of the whole problem (measured: that took 0.35 s
    per Hessian at N = 20 against a few ms)."""
    t0 = time.perf_counter()
    N, d, h = manoeuvre.intervals, options.degree, manoeuvre.dt
    nx, nq, il = model.nx, model.nq, model.length_index
    r = [k for k in range(nq) if k != il]
    nr = len(r)
    b = manoeuvre.bounds
    # rows of M q'' = F in units of the diagonal of M at the start: O(1) accelerations
    row_scale = 1.0 / np.abs(np.diag(np.asarray(model.chain["mass_matrix"](x0[:nq], p))))[r]
    weights = (options.integral_weight / manoeuvre.duration / E_ref,
               options.jerk_weight / manoeuvre.duration / b.jerk**2, 1.0 / E_ref)
    fn = _interval_functions(model, d, options.scheme, options.torque, options.compiled, log)
    cv = ca.DM(interval_constants(p, h, weights, row_scale))
    nv, ng, nu, _ = fn["sizes"]
    nz = nr * (d - 1)
    s = nx + nz + nu  # an interval's own variables
    n_w = nu + N * s + nx
    ix = nu + s * np.arange(N + 1)  # where x_k starts in W
    iu = ix[:N] + nx + nz  # and u_k
    last = np.zeros((1, N))
    last[0, -1] = 1.0
    W = ca.MX.sym("W", n_w)
    P = ca.DM.triplet(list(range(nv * N)), [k * s + i for k in range(N) for i in range(nv)], [1.0] * (nv * N),
                      nv * N, n_w)
    Vb = ca.reshape(ca.mtimes(P, W), nv, N)
    f_k, g_k = fn["fg"].map(N)(Vb, last, cv)
    f, g = ca.sum2(f_k), ca.vec(g_k)
    P0 = ca.MX.sym("P", 0)
    grad = ca.mtimes(P.T, ca.vec(fn["grad"].map(N)(Vb, last, cv)))
    jac = ca.mtimes(ca.diagcat(*ca.horzsplit(fn["jac"].map(N, "thread", THREADS)(Vb, cv), nv)), P)
    sigma = ca.MX.sym("sigma")
    lam = ca.MX.sym("lam", ng * N)
    Hb = fn["hess"].map(N, "thread", THREADS)(Vb, last, sigma, ca.reshape(lam, ng, N), cv)
    # P_k keeps the order of v_k, so the blocks' upper triangles sum to W's
    hess = ca.mtimes([P.T, ca.diagcat(*ca.horzsplit(Hb, nv)), P])
    custom = {
        "grad_f": ca.Function("grad_f", [W, P0], [f, grad]),
        "jac_g": ca.Function("jac_g", [W, P0], [g, jac]),
        "hess_lag": ca.Function("hess_lag", [W, P0, sigma, lam], [hess]),
    }
    # bounds: the states at the nodes (l'' is linear in time, so its bound holds throughout;
    # the rate's is also imposed at the collocation points, in g), the controls
    lbw, ubw = np.full(n_w, -np.inf), np.full(n_w, np.inf)
    rate_bounds = (-b.rate, b.rate if options.extension else 0.0)
    lbw[ix + nq + il], ubw[ix + nq + il] = rate_bounds
    lbw[ix + 2 * nq], ubw[ix + 2 * nq] = -b.acceleration, b.acceleration
    lbw[ix + il] = 1e-3
    ubw[ix + il] = float(p[model.chain.parameter_names.index("probe.length")]) if options.extension \
        else max(manoeuvre.initial_length, manoeuvre.final_length)
    lbw[:nx + nu] = ubw[:nx + nu] = np.r_[np.zeros(nu), x0]  # from rest: no jerk, no torque before t = 0
    end = ix[N] + np.array([il, nq + il, 2 * nq])
    lbw[end] = ubw[end] = (manoeuvre.final_length, 0.0, 0.0)
    lbw[iu], ubw[iu] = -b.jerk, b.jerk
    if options.torque:
        lbw[iu + 1], ubw[iu + 1] = -b.torque, b.torque
        # and ends within one step of switching off
        lbw[iu[-1] + 1], ubw[iu[-1] + 1] = -b.torque_rate * h, b.torque_rate * h
    # the start: the discretised motion under the simulated baseline's controls, from its
    # accelerations at the collocation points
    U = np.vstack([start["jerk"], start["torque"]])[:nu]
    Z0 = np.stack([start["Z"][:, k * d:(k + 1) * d].ravel(order="F") for k in range(N)], axis=1)
    X, Z = _discretised(fn, Z0, U, x0, np.asarray(cv).ravel())
    w0 = np.zeros(n_w)
    for k in range(N):
        w0[ix[k]:ix[k] + nx] = X[:, k]
        w0[ix[k] + nx:iu[k]] = Z[:nz, k]
        w0[iu[k]:iu[k] + nu] = U[:, k]
    w0[ix[N]:] = X[:, N]
    w0 = np.clip(w0, lbw, ubw)
    ipopt = {"print_level": options.print_level, "max_iter": options.max_iter, "tol": options.tol,
             "sb": "yes", "mu_strategy": "adaptive", "linear_solver": "mumps",
             # MUMPS' own (permuting) scaling cost 3x the factorisation here (measured at
             # N = 100: 9.4 s -> 2.2 s for three iterations). The approximate-minimum-degree
             # ordering: METIS' takes about twice as long per iteration on these banded KKT
             # systems (python benchmarks/bench_control.py --orderings)
             "mumps_permuting_scaling": 0, "mumps_scaling": 0, "mumps_pivot_order": 0}
    if options.hessian == "limited-memory":
        ipopt["hessian_approximation"] = "limited-memory"
        custom.pop("hess_lag")
    ipopt.update(options.ipopt)
    try:
        solver = ca.nlpsol("retraction_ocp", "ipopt", {"x": W, "f": f, "g": g},
                           {"ipopt": ipopt, "print_time": False, **custom})
    except RuntimeError as exc:
        if not options.ipopt:
            raise
        reason = str(exc).strip().splitlines()[-1].split(": ", 1)[-1]
        raise ParameterError(f"ipopt = {options.ipopt!r} is not accepted by IPOPT: {reason}") from None
    build_s = time.perf_counter() - t0
    t1 = time.perf_counter()
    # per interval: the equations of motion and the continuity, |a_mid| <= the constant-rate
    # profile's peak and the rate's bounds at the points, the controls' steps
    lbg, ubg = np.zeros((ng, N)), np.zeros((ng, N))
    at = fn["rows"]
    mid, steps = at["mid"], at["steps"].start
    lbg[mid], ubg[mid] = -start["peak_mid"], start["peak_mid"]
    lbg[at["rate"]], ubg[at["rate"]] = rate_bounds
    step = start["jerk_step"] if options.limit_jerk_steps else np.inf
    lbg[steps], ubg[steps] = -step, step
    if options.torque:
        lbg[steps + 1], ubg[steps + 1] = -b.torque_rate * h, b.torque_rate * h
    sol = solver(x0=w0, lbx=lbw, ubx=ubw, lbg=lbg.ravel(order="F"), ubg=ubg.ravel(order="F"))
    solve_s = time.perf_counter() - t1
    stats = solver.stats()
    w = np.asarray(sol["x"]).ravel()
    G = np.asarray(fn["fg"].map(N)(np.asarray(ca.mtimes(P, w)).reshape(nv, N, order="F"), last, cv)[1])
    profile = Profile(manoeuvre.duration, w[iu].copy(), w[iu + 1].copy() if options.torque else np.zeros(N))
    xe = w[ix[N]:]
    return {"status": stats["return_status"], "success": bool(stats["success"]), "iterations": int(stats["iter_count"]),
            "build_s": build_s, "solve_s": solve_s, "profile": profile, "objective": float(sol["f"]),
            "E_final": float(model.vibration_energy(xe[:nq], xe[nq:2 * nq], p)), "stats": stats,
            "peak_mid": float(np.abs(G[mid]).max()),
            "size": (n_w, ng * N)}


# --------------------------------------------------------------------------- the study
STRATEGIES = ("constant", "optimal")
#: CVODES' tolerance for the study's simulations. From the first-mode start the peak mid-probe
#: acceleration is set by the top link modes, whose amplitude at 1e-8 is integration noise
#: (docs/retraction.md: the constant rate's peak is 0.156 m/s^2 at 1e-8, 0.120 at 1e-12)
TOLERANCE = 1e-12


@dataclass(frozen=True)
class RetractionStudy:
    """A retraction by one strategy, with the constant-rate baseline over the same duration.

    ``optimal`` is None for the constant strategy and when IPOPT failed (``solution`` then
    says how); every energy and acceleration is measured by simulating the profile (CVODES),
    not taken from the collocation grid."""

    strategy: str
    start: str
    manoeuvre: Manoeuvre
    baseline: RetractionResult
    baseline_profile: Profile
    solution: Solution | None
    optimal: RetractionResult | None
    frequencies: tuple[np.ndarray, np.ndarray]  # lengths [m], first elastic omegas [rad/s] (modes API)
    # E_vib(T) of the constant-rate (row 0) and the optimal (row 1) profile from nearby starts
    ensemble: Ensemble | None = None

    @property
    def result(self) -> RetractionResult | None:
        return self.baseline if self.strategy == "constant" else self.optimal

    def summary(self) -> dict:
        res = self.result
        out = {
            "strategy": self.strategy,
            "start": self.start,
            "status": "simulated" if self.strategy == "constant" else self.solution.status,
            "duration_s": self.manoeuvre.duration,
            "from_m": self.manoeuvre.initial_length,
            "to_m": self.manoeuvre.final_length,
            "initial_vibration_energy_J": self.baseline.summary["initial_vibration_energy_J"],
            "final_vibration_energy_J": res.summary["final_vibration_energy_J"] if res else None,
            "peak_mid_acceleration_m_s2": res.summary["peak_mid_acceleration_m_s2"] if res else None,
            "peak_actuator_force_N": res.summary["peak_actuator_force_N"] if res else None,
            "peak_torque_N_m": res.summary["peak_torque_N_m"] if res else None,
            "solve_s": self.solution.solve_s if self.solution else 0.0,
            "ipopt_iterations": self.solution.iterations if self.solution else 0,
            "constant_rate_final_vibration_energy_J": self.baseline.summary["final_vibration_energy_J"],
            "constant_rate_peak_mid_acceleration_m_s2": self.baseline.summary["peak_mid_acceleration_m_s2"],
            # |T + V - (T + V)(0) - actuator work| at the end: the simulation's energy balance
            "energy_balance_error_J": res.summary["energy_balance_error_J"] if res else None,
            "constant_rate_energy_balance_error_J": self.baseline.summary["energy_balance_error_J"],
            # where the peaks were sampled (retract's samples, with the collocation points)
            "output_points_per_interval": (len(self.baseline.t) - 1) // self.manoeuvre.intervals,
        }
        if self.strategy == "optimal":
            out["ratio_to_constant_rate"] = (res.summary["final_vibration_energy_J"]
                                             / self.baseline.summary["final_vibration_energy_J"]) if res else None
            out["predicted_final_vibration_energy_J"] = self.solution.predicted_final_vibration_energy_J
            out["predicted_peak_mid_acceleration_m_s2"] = self.solution.predicted_peak_mid_acceleration_m_s2
            # the optimisation's own model and start (for the latched start: its first modes,
            # damped), at constant rate: the reference of the prediction
            out["model_constant_rate_final_vibration_energy_J"] = self.solution.reference_final_vibration_energy_J
            out["ipopt_stages"] = [list(s) for s in self.solution.stages]
        if self.ensemble is not None:
            rows = self.ensemble.final_vibration_energy.shape[0]
            out["ensemble"] = self.ensemble.summary(("constant_rate", "optimal")[:rows])
        return out


def retract(scenario, manoeuvre: Manoeuvre = Manoeuvre(), strategy: str = "optimal", start: str = "latched",
            options: ControlOptions = ControlOptions(), mode_energy: float = 1.0, log=None,
            samples: int = 10, tolerance: float = TOLERANCE, ensemble: int = 0, spread: float = 1e-9,
            workers: int = 1) -> RetractionStudy:
    """Retract by ``strategy`` (constant or optimal) from the ``start`` state (latched or mode),
    for ``scenario.probe.links`` links; ``log(message)`` reports progress. A failed IPOPT solve
    gives a study whose ``optimal`` is None and whose status is IPOPT's. The simulations output
    ``samples`` equal points per control interval (and the collocation points): the peak
    mid-probe accelerations are the largest at those points, and as the link modes above the
    grid's reach set them, they grow with ``samples`` (docs/retraction.md). ``tolerance`` is
    CVODES' relative and absolute one: the mid-probe acceleration of the top link modes is
    at the noise level of 1e-8 from the first-mode start (docs/retraction.md).

    ``ensemble`` >= 2 also simulates the profiles from that many starts near x0 (speeds
    perturbed by the relative ``spread``, :func:`casadock.sensitivity.nearby_states`) in
    ``workers`` processes: from the latched start, whose motion is chaotic, E_vib(T) is a
    distribution, and the ensemble's means and their ratio are the figures that converge."""
    from .params import validate
    from .retraction import (check_manoeuvre, check_start, constant_rate_profile, frequencies_along, initial_state,
                             retraction_model, slow_part)

    if strategy not in STRATEGIES:
        raise ParameterError(f"strategy must be one of {', '.join(STRATEGIES)}, not {strategy!r}")
    if not (isinstance(samples, int) and 1 <= samples <= 1000):
        raise ParameterError(f"samples = {samples!r} is out of range: must be an integer in [1, 1000]")
    if not (isinstance(tolerance, float) and 1e-14 <= tolerance <= 1e-4):
        raise ParameterError(f"tolerance = {tolerance!r} is out of range: must be in [1e-14, 1e-4]")
    if ensemble:
        check_ensemble(ensemble, spread, workers)
    tol = {"reltol": tolerance, "abstol": tolerance}
    validate(scenario)
    check_manoeuvre(scenario, manoeuvre, allow_extension=options.extension)
    check_start(scenario, manoeuvre, start, mode_energy)
    say = log or (lambda msg: None)
    model = retraction_model(scenario.probe.links)
    p = model.chain.parameter_vector(scenario)
    base = constant_rate_profile(manoeuvre)
    say(f"initial state: {start}")
    x0 = initial_state(scenario, model, manoeuvre, start, mode_energy)
    say("simulating the constant-rate retraction")
    fractions = output_fractions(options.degree, options.scheme, samples)
    baseline = simulate(model, p, x0, base, fractions=fractions, **tol)
    solution = optimal = None
    if strategy == "optimal":
        x0_ocp, p_ocp, run = x0, p, baseline
        if start == "latched":
            x0_ocp = slow_part(model, p, x0, options.resolved_modes)
            p_ocp = p.copy()
            iD = model.chain.parameter_names.index("probe.joint_damping")
            p_ocp[iD] = max(p[iD], options.model_damping * scenario.probe.bending_stiffness)
            say(f"simulating the constant-rate retraction of the latched state's first {options.resolved_modes} "
                f"modes with D/EJ = {options.model_damping:g} s (the optimisation's model and start)")
            run = simulate(model, p_ocp, x0_ocp, base, fractions=fractions, **tol)
        say(f"solving the optimal control problem ({manoeuvre.intervals} intervals, {options.hessian} Hessian)")
        solution = optimise(model, p_ocp, x0_ocp, manoeuvre, base, options, log=say, baseline_run=run)
        if solution.success:
            say("simulating the optimal retraction")
            optimal = simulate(model, p, x0, solution.profile, fractions=fractions, **tol)
    nearby = None
    if ensemble:
        from .progress import Progress

        profiles = [base] + ([solution.profile] if optimal is not None else [])
        say(f"simulating {len(profiles)} profile(s) from {ensemble} nearby starts (spread {spread:g}, "
            f"{workers} worker(s))")
        bar = Progress("ensemble")
        nearby = simulate_ensemble(scenario, x0, profiles, ensemble, spread, fractions=fractions,
                                   tolerance=tolerance, workers=workers, progress=bar)
        bar.close()
    freqs = frequencies_along(scenario, manoeuvre)
    return RetractionStudy(strategy, start, manoeuvre, baseline, base, solution, optimal, freqs, nearby)
