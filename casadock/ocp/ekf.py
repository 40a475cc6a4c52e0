"""An extended Kalman filter on the OCP's own discretised model: what the closed loop's
controller knows of the probe's state from its sensors (casadock.params.sensors).

The filter's state is z = (x, b): the retraction state x (casadock.model.driven) and the
sensors' constant biases b. Between two samples (one control interval h) x moves by the
transcription's collocation step under the controls flown (casadock.ocp.transcription: the
interval's equations of motion solved by Newton, the same discrete model the controller plans
and predicts with), x_(k+1) = f(x_k, u_k), and b stays:

    z^- = (f(x, u), b),          P^- = F P F' + Q,       F = d(f, b)/d(x, b)

(F from the implicit function theorem on the Newton step: CasADi's rootfinder sensitivities).
Q is white acceleration noise on the unconstrained coordinates, sigma_a^2 (h^4/4, h^3/2; h^3/2,
h^2) per coordinate in (q, q'): the plant is not the model (its EJ, its debris inertia, the
link modes the model damps and the grid aliases). Each sample y = h(x) + b + v, v ~ N(0, R),
updates it (Joseph form, which keeps P symmetric and positive):

    K = P H' (H P H' + R)^-1,    z = z^- + K (y - h(x^-) - b^-),
    P = (I - K H) P^- (I - K H)' + K R K'.

h(x) (:func:`measurement_function`): the tug's attitude and rate, the deployed length and its
rate, and the root joint's elastic moment, the joint's spring moment at rest of its rate
(the generated ``joint_moments`` at q' = 0), with the nominal parameters.

The divergence guard (docs/retraction.md "State estimation"), three layers, each counted in
the :class:`Estimate` (and so in the closed loop's JSON), none silent:

1. **The Newton step's branch.** The interval's equations of motion are implicit in the
   points' accelerations and have more than one root. Newton starts from the previous
   interval's accelerations; where that fails it restarts from the start's (the ODE's), and
   from a state carrying energy in modes the grid does not resolve (omega h > 1) that start
   can land on another root: on plant 3 of seed 4 at t = 11.7 s, E_vib 38 J became 9.2e5 J
   in one interval, where the interval cut in 2, 4, 8, 16 steps gives 39, 37, 36, 36 J. A
   root from that restart is kept only if the interval cut in twice as many steps agrees
   with it: their E_vib within :data:`BRANCH_TOLERANCE` of the larger of the start's and the
   finer one's (the implicit midpoint rule keeps a linear chain's energy whatever the step:
   the two differ by the work's discretisation, not by orders of magnitude); else the finer
   one is taken (``newton_roots_rejected``).
2. **An innovation gate.** A sample whose normalised innovation squared
   r' S^-1 r exceeds :data:`GATE` is taken with its innovation covariance scaled up to bring
   it to the gate, S -> (NIS / GATE) S (R -> alpha R + (alpha - 1) H P H'): the correction of
   an outlier is bounded by that of an innovation at the gate, and the filter never stops
   listening (a rejected sample, repeated, would leave it open loop). ``gated_samples``.
3. **A reset.** Where the prediction fails still (every cut of the interval), the estimate
   is replaced by its slow part (its modes above the resolved ones removed: what the
   controller plans from, casadock.model.slow_part), propagated, and its covariance
   re-inflated by the filter's initial one in the current directions (:func:`directions`):
   it trusts the reset estimate no more than its start (``estimator_resets``). A failure
   from the slow part too stops the run (RuntimeError).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable

import casadi as ca
import numpy as np

from ..memo import Memo
from ..model import RetractionModel
from ..model.linear import chain_modes
from ..params.sensors import CHANNELS
from .settings import ControlProblem
from .transcription import interval_functions

#: The filter's uncertainty lives where the grid resolves the motion (module docstring): its
#: directions are the rigid translation and rotation, the first ``resolved_modes`` elastic
#: modes of the frozen chain at the current length (positions and rates), and the drive's
#: length, rate and acceleration. Their initial standard deviations:
#: m, m/s: the tug's translation and its rate (unobservable from the sensors, harmless: the
#: motion is invariant under them)
TRANSLATION_SD = (0.1, 0.05)
#: rad, rad/s: the rigid rotation, the spread of the latched attitude over the plants
ROTATION_SD = (0.03, 0.05)
#: J: each resolved mode's initial energy spread (its amplitude sqrt(2 E) / omega, its rate
#: sqrt(2 E)): the plants' latched first two modes hold 40-50 J, the spread a quarter of that
#: (docs/retraction.md "State estimation")
MODE_ENERGY_SD = 10.0
#: m, m/s, m/s^2: the drive's start (the encoder's, the reel at rest)
DRIVE_SD = (1e-3, 1e-4, 1e-4)
#: the process noise, white accelerations in the same directions: m/s^2 on the translation,
#: rad/s^2 on the rotation, and on each mode a tenth of its acceleration at MODE_ENERGY_SD,
#: omega sqrt(2 E) / 10 (the plants' EJ +-10 % moves the modes' frequencies by +-5 %)
TRANSLATION_NOISE, ROTATION_NOISE, MODE_NOISE = 1e-3, 1e-3, 0.1
#: the part of the readings the filter's directions leave out, 1 sigma at the latched start,
#: added to the sensors' noise in R: the link modes above the resolved ones (10-1100 rad/s,
#: aliased at the samples), with the rigid spin that restores their momentum. Measured on a
#: plant as the RMS of h(x) - h(slow part of x) over the first 6 s (rad, rad/s, m, m/s, N m:
#: 8e-3, 0.05, 0, 0, 96; docs/retraction.md "State estimation")
UNRESOLVED = {"star_tracker": 8e-3, "gyro": 0.05, "strain_gauge": 100.0}
#: s: that part's decay time, the link modes' damping (measured alike: 96, 43, 29, 18, 12 N m
#: over successive 6 s)
UNRESOLVED_DECAY = 12.0
#: the innovation gate (module docstring): 100 times the chi-square 99.9 % quantile for the five
#: channels (20.5), an innovation of 10 of the filter's standard deviations at that level. On
#: the plants the filter's innovations run well above their S: the normalised innovation
#: squared, whose mean is 5 for a consistent filter, averages 26-42 over plants 0-3 of seeds
#: 3 and 4 and peaks at 422 (its per-plant nis_mean, nis_max in the closed loop's JSON:
#: docs/retraction.md "State estimation"; the plant's EJ and J2 are not the model's, and the
#: link modes alias into the samples). A gate on S itself would turn most samples down; this
#: one lets the filter's usual innovations through and takes a glitch at the gate's weight
GATE = 100 * 20.5
#: the Newton branch check's tolerance on E_vib (module docstring), relative to the larger of
#: the start's and the finer step's, with a floor of BRANCH_FLOOR [J]
BRANCH_TOLERANCE, BRANCH_FLOOR = 0.5, 1e-3
#: the interval's most pieces (its cut into 2, 4, ... steps where Newton fails)
MOST_PIECES = 16
#: the measurement noise the filter assumes of a sensor with no noise, relative to its
#: default's: a Kalman gain needs H P H' + R > 0 once P has converged
PERFECT = 1e-3


@dataclass(frozen=True)
class FilterFunctions:
    """The filter's CasADi functions (:func:`filter_functions`)."""

    propagate: ca.Function  # (Z guess, x, u, c) -> (x_next, F = dx_next/dx, Z)
    guess: ca.Function  # (x, u, c) -> Z: every point's accelerations those of the start (the ODE's)
    measure: ca.Function  # (x, p) -> (y, H = dy/dx)
    energy: ca.Function  # (x, p) -> E_vib [J]
    h_index: int  # where the interval h [s] sits in c


@dataclass(frozen=True)
class Estimate:
    """The filter's state: the estimate of x and of the biases b, their covariance P (x's
    rows first), the Newton step's last accelerations (the next step's guess), the last
    sample's normalised innovation squared r' S^-1 r (before the gate: its mean is the number
    of channels for a consistent filter), and the divergence guard's counts so far (module
    docstring)."""

    x: np.ndarray
    b: np.ndarray
    P: np.ndarray
    Z: np.ndarray
    nis: float = 0.0
    newton_roots_rejected: int = 0
    gated_samples: int = 0
    estimator_resets: int = 0


@dataclass(frozen=True)
class Reset:
    """The guard's last layer (module docstring): ``slow(x)``, the state without its modes
    above the resolved ones, and ``P0`` (nx, nx), the filter's initial covariance in the
    current directions."""

    slow: Callable[[np.ndarray], np.ndarray]
    P0: np.ndarray


_FUNCTIONS: Memo[FilterFunctions] = Memo(8)


def measurement_function(model: RetractionModel) -> ca.Function:
    """(x, p) -> y = (theta_tug [rad], theta_tug' [rad/s], l [m], l' [m/s], the root joint's
    elastic moment [N m]): what the sensors read of the state x, free of their errors."""
    x = ca.SX.sym("x", model.nx)
    p = ca.SX.sym("p", model.n_parameters)
    nq, ith, il = model.nq, model.chain.index("theta_tug"), model.length_index
    q = x[:nq]
    root = model.chain["joint_moments"](q, ca.SX.zeros(nq), p[:len(model.chain.parameter_names)])[0]
    y = ca.vertcat(q[ith], x[nq + ith], q[il], x[nq + il], root)
    return ca.Function("measurement", [x, p], [y], ["x", "p"], ["y"])


def filter_functions(model: RetractionModel, problem: ControlProblem, compiled: bool = True) -> FilterFunctions:
    """The propagation on the transcription's interval (its Newton step and end state, with the
    Jacobian in the start state) and the measurement with its Jacobian, built once per model."""
    key = (model.chain.configuration, model.chain.links, problem.degree, problem.scheme, problem.torque, compiled)

    def build() -> FilterFunctions:
        fn = interval_functions(model, problem.degree, problem.scheme, problem.torque, compiled)
        nr = len(model.free) * problem.degree
        Zg, x = ca.MX.sym("Z", nr), ca.MX.sym("x", model.nx)
        u, c = ca.MX.sym("u", fn.nu), ca.MX.sym("c", fn.hess.size1_in(4))
        Z = fn.step(Zg, ca.vertcat(x, u, c))
        xn = fn.end_of(x, Z, u, c)
        propagate = ca.Function("ekf_propagate", [Zg, x, u, c], [xn, ca.jacobian(xn, x), Z])
        qdd = model.accelerations(x, ca.vertcat(u, ca.MX.zeros(2 - fn.nu)), c[:model.n_parameters])[0]
        guess = ca.Function("ekf_guess", [x, u, c], [ca.repmat(qdd[model.free], problem.degree, 1)])
        h = measurement_function(model)
        xs, ps = ca.SX.sym("x", model.nx), ca.SX.sym("p", model.n_parameters)
        measure = ca.Function("ekf_measure", [xs, ps], [h(xs, ps), ca.jacobian(h(xs, ps), xs)])
        nq = model.nq
        energy = ca.Function("ekf_energy", [xs, ps], [model.vibration_energy(xs[:nq], xs[nq:2 * nq], ps)])
        return FilterFunctions(propagate, guess, measure, energy, model.n_parameters)

    return _FUNCTIONS.get(key, build)


def unresolved() -> np.ndarray:
    """:data:`UNRESOLVED` in the order of the channels (casadock.params.sensors.CHANNELS)."""
    return np.array([UNRESOLVED.get(c, 0.0) for c in CHANNELS])


def directions(model: RetractionModel, p: np.ndarray, x: np.ndarray, keep: int) -> tuple[np.ndarray, np.ndarray]:
    """The filter's directions at the state ``x`` (the constants above): columns of x's space,
    unit positions and unit rates of the rigid translation (x, y), the rigid rotation and the
    first ``keep`` mass-normalised elastic modes (their translation turned into the inertial
    frame by the tug's attitude), then the drive's l, l', l''; and each column's initial
    standard deviation and white-acceleration intensity (0 for the drive's)."""
    nq, nx, free, il = model.nq, model.nx, model.free, model.length_index
    omega, S = chain_modes(model, p, float(x[il]))
    th = float(x[model.chain.index("theta_tug")])
    c, s = np.cos(th), np.sin(th)
    angles = [k for k in range(nq) if model.chain.coordinates[k].startswith(("theta", "phi"))]
    shapes, sd, noise = [], [], []
    for k, (s0, v0) in zip((0, 1), [TRANSLATION_SD] * 2):
        e = np.zeros(nq)
        e[k] = 1.0
        shapes.append(e)
        sd.append((s0, v0))
        noise.append(TRANSLATION_NOISE)
    e = np.zeros(nq)
    e[angles] = 1.0
    shapes.append(e)
    sd.append(ROTATION_SD)
    noise.append(ROTATION_NOISE)
    for j in range(keep):
        e = np.zeros(nq)
        e[free] = S[:, j]
        e[0:2] = np.array([[c, -s], [s, c]]) @ e[0:2]
        a = np.sqrt(2 * MODE_ENERGY_SD)
        shapes.append(e)
        sd.append((a / omega[j], a))
        noise.append(MODE_NOISE * omega[j] * a)
    G = np.zeros((nx, 2 * len(shapes) + 3))
    for j, e in enumerate(shapes):
        G[:nq, 2 * j] = e
        G[nq:2 * nq, 2 * j + 1] = e
    for j, k in enumerate((il, nq + il, 2 * nq)):
        G[k, 2 * len(shapes) + j] = 1.0
    sds = np.r_[[v for pair in sd for v in pair], DRIVE_SD]
    intensity = np.r_[[v for v in noise for _ in range(2)], np.zeros(3)]
    return G, np.c_[sds, intensity]


def process_noise(G: np.ndarray, spec: np.ndarray, h: float) -> np.ndarray:
    """Q (nx, nx) of one interval h [s]: white acceleration of intensity sigma_a in each of the
    directions ``G`` (:func:`directions`), sigma_a^2 (h^4/4, h^3/2; h^3/2, h^2) on its
    (position, rate) pair."""
    Q = np.zeros((G.shape[0],) * 2)
    for j in range(0, G.shape[1] - 3, 2):
        s2 = spec[j, 1] ** 2
        pos, rate = G[:, j], G[:, j + 1]
        Q += s2 * (h**4 / 4 * np.outer(pos, pos) + h**3 / 2 * (np.outer(pos, rate) + np.outer(rate, pos))
                   + h**2 * np.outer(rate, rate))
    return Q


def initial_estimate(fns: FilterFunctions, x: np.ndarray, u: np.ndarray, c: np.ndarray, P_x: np.ndarray,
                     bias_sd: np.ndarray) -> Estimate:
    """The filter's start: the state ``x`` with covariance ``P_x``, the biases zero with
    standard deviations ``bias_sd``; ``u`` and ``c`` the first interval's controls and
    constants (its Newton guess)."""
    P = np.zeros((len(x) + len(bias_sd),) * 2)
    nx = len(x)
    P[:nx, :nx] = P_x
    P[nx:, nx:] = np.diag(np.square(bias_sd))
    return Estimate(np.array(x, float), np.zeros(len(bias_sd)), P, np.asarray(fns.guess(x, u, c)).ravel())


def predict_step(fns: FilterFunctions, est: Estimate, u: np.ndarray, c: np.ndarray, Q: np.ndarray,
                 reset: Reset | None = None) -> Estimate:
    """The estimate one interval on under the controls ``u`` (the interval constants ``c``:
    casadock.ocp.transcription.interval_constants). Newton starts from the previous step's
    accelerations, and if it fails there from the start's (a root kept only on the motion's
    branch: module docstring); if it fails again the interval is cut into 2, 4, ...
    :data:`MOST_PIECES` steps of the same scheme (F their product). Beyond, with ``reset``,
    the estimate's slow part is propagated and P re-inflated (module docstring); without,
    or if that fails too, RuntimeError."""
    resets = 0
    try:
        xn, F, Z, rejected = _propagate(fns, est.Z, est.x, u, c, 1)
    except RuntimeError:
        if reset is None:
            raise
        x = np.asarray(reset.slow(est.x), float)
        xn, F, Z, rejected = _propagate(fns, np.asarray(fns.guess(x, u, c)).ravel(), x, u, c, 1)
        resets = 1
    nx = len(xn)
    P = est.P.copy()
    P[:nx, :nx] = F @ P[:nx, :nx] @ F.T + Q + (reset.P0 if resets else 0.0)
    P[:nx, nx:] = F @ P[:nx, nx:]
    P[nx:, :nx] = P[:nx, nx:].T
    return replace(est, x=xn, P=P, Z=np.asarray(Z).ravel(), newton_roots_rejected=est.newton_roots_rejected + rejected,
                   estimator_resets=est.estimator_resets + resets)


def _propagate(fns: FilterFunctions, Z: np.ndarray, x: np.ndarray, u: np.ndarray, c: np.ndarray, pieces: int):
    """x after one interval cut into ``pieces`` equal steps, F (the steps' product), the last
    step's accelerations and the count of roots rejected as off the motion's branch; on a
    failed Newton step, again from x with twice the pieces. A root found from the start's
    accelerations (not the previous step's) is checked against the interval cut in twice the
    pieces (module docstring, 1)."""
    cs = np.array(c, float)
    cs[fns.h_index] = c[fns.h_index] / pieces
    xk, F, Zk, restarted = np.asarray(x, float), np.eye(len(x)), Z, False
    try:
        for _ in range(pieces):
            try:
                out = fns.propagate(Zk, xk, u, cs)
            except RuntimeError:
                out = fns.propagate(fns.guess(xk, u, cs), xk, u, cs)
                restarted = True
            xk, Zk = np.asarray(out[0]).ravel(), np.asarray(out[2]).ravel()
            F = np.asarray(out[1]) @ F
    except RuntimeError:
        if pieces >= MOST_PIECES:
            raise RuntimeError("the estimator's prediction failed: Newton found no step of the discretised "
                               "motion from the estimate") from None
        return _propagate(fns, Z, x, u, c, 2 * pieces)
    if not np.all(np.isfinite(xk)):
        raise RuntimeError("the estimator's prediction diverged")
    if restarted and pieces < MOST_PIECES:
        try:
            finer = _propagate(fns, Z, x, u, c, 2 * pieces)
        except RuntimeError:  # nothing to check the root against: it stands
            return xk, F, Zk, 0
        p = c[:fns.h_index]  # the model parameters lead the constants
        e, e_fine, e_start = (float(fns.energy(v, p)) for v in (xk, finer[0], x))
        if abs(e - e_fine) > BRANCH_TOLERANCE * max(e_fine, e_start) + BRANCH_FLOOR:
            return (*finer[:3], finer[3] + 1)
        return xk, F, Zk, finer[3]
    return xk, F, Zk, 0


def update_step(fns: FilterFunctions, est: Estimate, y: np.ndarray, p: np.ndarray, R: np.ndarray,
                gate: float | None = GATE) -> Estimate:
    """The estimate corrected by the sample ``y`` of noise covariance ``R`` (module docstring);
    an innovation whose normalised square exceeds ``gate`` (None: no gate) is taken with its
    covariance scaled up to bring it there (module docstring, 2)."""
    y_x, H_x = fns.measure(est.x, p)
    nx, nb = len(est.x), len(est.b)
    H = np.hstack([np.asarray(H_x), np.eye(nb)])
    S = H @ est.P @ H.T + R
    r = np.asarray(y, float) - np.asarray(y_x).ravel() - est.b
    nis = float(r @ np.linalg.solve(S, r))
    gated = gate is not None and nis > gate
    if gated:
        alpha = nis / gate
        R = alpha * R + (alpha - 1) * (H @ est.P @ H.T)
        S = alpha * S
    K = np.linalg.solve(S, H @ est.P).T
    z = np.r_[est.x, est.b] + K @ r
    A = np.eye(nx + nb) - K @ H
    P = A @ est.P @ A.T + K @ R @ K.T
    return replace(est, x=z[:nx], b=z[nx:], P=(P + P.T) / 2, nis=nis, gated_samples=est.gated_samples + gated)
