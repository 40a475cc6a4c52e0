"""Transcription of the retraction OCP: one interval's objective share, constraints and their
exact derivatives, as SX functions of the interval's variables (casadock.ocp.solve maps them
over the grid)."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..memo import Memo
from ..model import RetractionModel
from ..model import compiled as compiled_code
from .collocation import collocation
from .objective import KINDS, OBJECTIVE, check_terms, share


@dataclass(frozen=True)
class IntervalRows:
    """Where an interval's bounded constraints sit in g_k (the equalities come first)."""

    mid: slice  # the mid-probe acceleration at the collocation points
    rate: slice  # the drive's rate l' at the points
    steps: slice  # the controls' steps u_k - u_(k-1)


@dataclass(frozen=True)
class IntervalFunctions:
    """One interval's functions of v = (u_(k-1), x_k, q''_r at the first d - 1 points, u_k,
    x_(k+1)) and the constants c (:func:`interval_functions`)."""

    fg: ca.Function  # (v, last, c) -> (f_k, g_k)
    grad: ca.Function  # (v, last, c) -> df_k/dv
    jac: ca.Function  # (v, c) -> dg_k/dv
    hess: ca.Function  # (v, last, sigma, lam, c) -> upper triangle of the Lagrangian's Hessian
    step: ca.Function  # Newton on the interval's motion for given start and controls (the warm start)
    end_of: ca.Function  # (x_k, q''_r at all d points, u_k, c) -> x_(k+1)
    rows: IntervalRows
    nv: int  # variables of v
    ng: int  # rows of g_k
    nu: int  # controls per interval
    degree: int


#: the interval functions by (the model's identity, degree, scheme, torque, objective terms,
#: the compiler used or None): a compiled set stands only while the compiler it came from does
_FUNCTIONS: Memo[IntervalFunctions] = Memo(32)


def interval_constants(p: np.ndarray, h: float, weights: tuple[float, ...], row_scale: np.ndarray) -> np.ndarray:
    """The numbers the interval functions take as their input ``c``: the model's parameters,
    the interval h [s], the objective terms' ``weights`` (casadock.ocp.objective.weights, in
    the terms' order) and the scale of each equation-of-motion row."""
    return np.concatenate([np.asarray(p, float), [h], weights, row_scale])


def interval_functions(model: RetractionModel, degree: int, scheme: str, with_torque: bool,
                        compiled: bool = True, log=None, terms: tuple = OBJECTIVE) -> IntervalFunctions:
    """SX functions of one interval's variables v = (the previous interval's controls, x_start,
    q''_r at the first d - 1 collocation points, the controls, x_end) and the constants c
    (:func:`interval_constants`): its objective share f_k and constraints g_k, with their
    gradient, Jacobian and the upper triangle of the Hessian of sigma f_k + lambda' g_k; the
    terms of kind ``end`` are switched on by the input ``last``; f_k and the Hessian both come
    from ``terms`` (casadock.ocp.objective). The numbers being inputs, the four are built (and
    with ``compiled``, compiled to C: casadock.model.compiled) once per model and kind."""
    terms = tuple(terms)
    check_terms(terms)
    key = (model.identity, degree, scheme, with_torque, terms,
           compiled_code.compiler() if compiled else None)
    return _FUNCTIONS.get(key, lambda: _build_interval_functions(model, degree, scheme, with_torque, compiled, log,
                                                                 terms))


def _build_interval_functions(model: RetractionModel, degree: int, scheme: str, with_torque: bool, compiled: bool,
                              log, terms: tuple) -> IntervalFunctions:
    nx, nq, il, r = model.nx, model.nq, model.length_index, model.free
    nr, d = len(r), degree
    nu = 1 + model.torque_axes if with_torque else 1
    tau, A, B = collocation(degree, scheme)
    n_p, n_t = model.n_parameters, len(terms)
    c = ca.SX.sym("c", n_p + 1 + n_t + nr)
    p, h, weights, row_scale = c[:n_p], c[n_p], c[n_p + 1:n_p + 1 + n_t], c[-nr:]
    u_before = ca.SX.sym("u_before", nu)  # the previous interval's controls
    xs = ca.SX.sym("xs", nx)
    Zf = ca.SX.sym("Z", nr, d - 1)  # q''_r at the first d - 1 points
    u = ca.SX.sym("u", nu)
    xe = ca.SX.sym("xe", nx)  # the next interval's start
    last = ca.SX.sym("last")
    v = ca.vertcat(u_before, xs, ca.vec(Zf), u, xe)
    jerk = u[0]
    torque = u[1:] if with_torque else 0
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
    # (a model's quasi-coordinates, which no equation reads, have no rows: the solve fixes them)
    continuity = [k for k in range(nx) if not (nq <= k < 2 * nq and k - nq != il) and k not in model.quasi_coordinates]
    a_mid = [model.mid_acceleration(Q[:, j], QD[:, j], QDD[:, j], p) for j in range(d)]
    f = share(terms, model, p, weights, h, B, [(Q[:, j], QD[:, j], QDD[:, j]) for j in range(d)], u,
              (xe[:nq], xe[nq:2 * nq]), last)
    # the equations of motion and the continuity (equalities), then the mid-probe
    # accelerations and the drive's rate at the points and the controls' steps (bounded)
    g = ca.vertcat(motion, (xe - end)[continuity], *a_mid, QD[il, :].T, u - u_before)
    sigma = ca.SX.sym("sigma")
    lam = ca.SX.sym("lam", g.numel())
    # The Hessian of sigma f + lam' g in v. Its curvature lies in the states and accelerations
    # at the points, w_j = (q_j, q'_j, q''_j), all linear in v, in the end state and in the
    # controls: it is sum_j T_j' H_j T_j + the end's + the controls', T_j the Jacobians of
    # those maps, H_j the Hessians of a point's terms in w_j (the point terms of the objective,
    # the equations of motion, the mid-probe acceleration; the torque enters the residual
    # linearly). Built so, its graph is smaller than CasADi's Hessian of the composed
    # expression (benchmarks/bench_control.py; tests/test_compiled.py checks that the two agree)
    at = {kind: [i for i, t in enumerate(terms) if t.kind == kind] for kind in KINDS}
    q, qd, qdd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq), ca.SX.sym("qdd", nq)
    l_motion, l_mid = ca.SX.sym("l_motion", nr), ca.SX.sym("l_mid")
    point_weights = ca.SX.sym("point_weights", len(at["point"]))
    w = ca.vertcat(q, qd, qdd)
    point = (sum(point_weights[k] * terms[i].expression(model, p, q, qd, qdd) for k, i in enumerate(at["point"]))
             + ca.dot(l_motion, model.residual(q, qd, qdd, p, 0) * row_scale)
             + l_mid * model.mid_acceleration(q, qd, qdd, p))
    H_point = ca.Function("H_point", [w, l_motion, l_mid, point_weights, c], [ca.hessian(point, w)[0]])
    H = ca.SX(v.numel(), v.numel())
    n_eq = nr * d + len(continuity)
    w_point = ca.vertcat(*[weights[i] for i in at["point"]]) if at["point"] else ca.SX(0, 1)
    for j in range(d):
        w_j = ca.vertcat(Q[:, j], QD[:, j], QDD[:, j])
        T = ca.jacobian(w_j, v)
        H_j = H_point(w_j, lam[j * nr:(j + 1) * nr], lam[n_eq + j], sigma * h * B[j] * w_point, c)
        H += ca.mtimes([T.T, H_j, T])
    ie = v.numel() - nx  # the end state
    end_state = ca.vertcat(xe[:nq], xe[nq:2 * nq])
    ends = sum(weights[i] * terms[i].expression(model, p, xe[:nq], xe[nq:2 * nq]) for i in at["end"])
    H[ie:ie + 2 * nq, ie:ie + 2 * nq] += ca.hessian(sigma * last * ends, end_state)[0]
    iu = nu + nx + nr * (d - 1)  # the controls
    controls = sum(weights[i] * terms[i].expression(model, p, u) for i in at["control"])
    H[iu:iu + nu, iu:iu + nu] += ca.hessian(sigma * h * controls, u)[0]
    H = ca.triu(H)
    blocks = [ca.Function("interval_fg", [v, last, c], [f, g]),
              ca.Function("interval_gradient", [v, last, c], [ca.gradient(f, v)]),
              ca.Function("interval_jacobian", [v, c], [ca.jacobian(g, v)]),
              ca.Function("interval_hessian", [v, last, sigma, lam, c], [H])]
    if compiled:
        # f and g's first derivatives go along: CasADi differentiates the NLP's expressions of
        # f and g when it sets IPOPT up (the Lagrangian's gradient for the final multipliers).
        # -O1: higher levels take far longer to compile on such long functions
        try:
            blocks = compiled_code.compile_functions(blocks, "-O1", log, (blocks[0].forward(1), blocks[0].reverse(1)))
        except RuntimeError as exc:
            if log:
                log(f"{exc}: the OCP's interval functions are interpreted, about four times as slow")
    rows = IntervalRows(slice(n_eq, n_eq + d), slice(n_eq + d, n_eq + 2 * d), slice(n_eq + 2 * d, n_eq + 2 * d + nu))
    return IntervalFunctions(*blocks, step, ca.Function("end_of", [xs, ca.vec(Z_all), u, c], [end_all]), rows,
                             v.numel(), g.numel(), nu, degree)

