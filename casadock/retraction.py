"""The retraction stage: the tip latched in the debris' throat, the tug reels the probe in.

Model (derivation/chain.py, configurations ``retraction`` and ``retraction_pinned``): the
deployed length l is the last coordinate; every link is l/n long and the stowed probe rides
with the tug at the root (docs/retraction.md). The tug drives l kinematically: the length's
acceleration l'' is a state driven by the jerk j (the control, piecewise constant on a
uniform grid), so l'' is continuous and the bounds |l'| <= v, |l''| <= a, |j| <= J are simple
bounds. Optionally the tug's attitude torque tau [N m] is a second control.

State x = (q, q', l'') with q = (x_tug, y_tug, theta_tug, phi_1 .. phi_n[, theta_debris],
length); controls u = (j, tau). The unconstrained coordinates r (all but the length) obey the
r-rows of M q'' = F + tau e_theta_tug with q''_length = l''; the actuator force that makes
the length follow is the residual of the length row,

    F_act = M_l. q'' - F_l   [N]  (positive pushes the probe out),

and its power F_act l' with the torque's tau theta_tug' is the rate of the total energy
T + V_el (tested). The vibration energy (DESIGN.md)

    E_vib = V_el + T - |p|^2 / (2 M) - H_c^2 / (2 I_c)   [J]

subtracts the rigid motion with the same momentum p and angular momentum H_c about the
centre of mass (I_c the instantaneous polar inertia about it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import lru_cache

import casadi as ca
import numpy as np

from .model import ChainModel, chain_model
from .params import ParameterError, Scenario, validate

CONFIGURATIONS = ("retraction", "retraction_pinned")
STARTS = ("latched", "mode")


# --------------------------------------------------------------------------- the manoeuvre
def _require_positive(obj, fields, prefix: str = "") -> None:
    """ParameterError naming the first of ``fields`` ((name, unit) pairs) not finite and > 0."""
    for name, unit in fields:
        v = getattr(obj, name)
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ParameterError(f"{prefix}{name} = {v!r} {unit} is out of range: must be > 0 {unit}")


@dataclass(frozen=True)
class Bounds:
    """Bounds of the retraction drive and the attitude torque."""

    rate: float = 0.2  # m/s, |l'|
    acceleration: float = 0.05  # m/s^2, |l''|
    jerk: float = 0.1  # m/s^3, |l'''|: a continuous l'' spares the probe's high link modes
    torque: float = 50.0  # N m, |tau| when the tug's attitude torque is a control
    # N m/s: the torque's slew rate, |tau_k - tau_(k-1)| <= torque_rate h between intervals.
    # Steps ring the link modes the control grid cannot see: unlimited, the optimum from the
    # first-mode start ends with 0.32 J in simulation against 3e-8 J on the grid (n = 10); at
    # 1 N m/s with 0.013 J, against 0.005 J on the grid (docs/retraction.md)
    torque_rate: float = 1.0

    def __post_init__(self):
        _require_positive(self, (("rate", "m/s"), ("acceleration", "m/s^2"), ("jerk", "m/s^3"), ("torque", "N m"),
                                 ("torque_rate", "N m/s")), "bounds.")


@dataclass(frozen=True)
class Manoeuvre:
    """Reel the probe in from ``initial_length`` to ``final_length`` in ``duration``, the drive
    piecewise constant in jerk on ``intervals`` equal intervals."""

    initial_length: float = 10.0  # m
    final_length: float = 5.0  # m
    duration: float = 60.0  # s
    intervals: int = 200
    ramp: float = 5.0  # s, preferred ramp of the constant-rate profile
    bounds: Bounds = field(default_factory=Bounds)

    def __post_init__(self):
        _require_positive(self, (("initial_length", "m"), ("final_length", "m"), ("duration", "s"), ("ramp", "s")))
        if not (isinstance(self.intervals, int) and 10 <= self.intervals <= 20000):
            raise ParameterError(f"intervals = {self.intervals!r} is out of range: must be an integer in [10, 20000]")

    @property
    def dt(self) -> float:
        return self.duration / self.intervals

    @property
    def stroke(self) -> float:
        """Length reeled in [m] (negative when extending)."""
        return self.initial_length - self.final_length


def check_manoeuvre(scenario: Scenario, manoeuvre: Manoeuvre, allow_extension: bool = False) -> None:
    """ParameterError unless the manoeuvre fits the probe and the bounds."""
    L = scenario.probe.length
    for name in ("initial_length", "final_length"):
        v = getattr(manoeuvre, name)
        if not v <= L + 1e-12:
            raise ParameterError(f"{name} = {v:g} m is out of range: must be <= probe.length = {L:g} m "
                                 "(the whole probe, deployed plus stowed)")
    if manoeuvre.final_length > manoeuvre.initial_length and not allow_extension:
        raise ParameterError(f"final_length = {manoeuvre.final_length:g} m must be <= initial_length = "
                             f"{manoeuvre.initial_length:g} m: this is a retraction")
    shortest = minimum_duration(abs(manoeuvre.stroke), manoeuvre.bounds)
    if manoeuvre.duration < shortest:
        b = manoeuvre.bounds
        raise ParameterError(f"duration = {manoeuvre.duration:g} s is too short: moving {abs(manoeuvre.stroke):g} m "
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
    """The drive on a uniform grid: jerk [m/s^3] and attitude torque [N m] per interval."""

    duration: float  # s
    jerk: np.ndarray  # (N,)
    torque: np.ndarray  # (N,)

    @property
    def intervals(self) -> int:
        return len(self.jerk)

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
    raise ParameterError(f"duration = {manoeuvre.duration:g} s: no constant-rate profile on {N} intervals fits "
                         f"|rate| <= {b.rate:g} m/s, |acceleration| <= {b.acceleration:g} m/s^2, "
                         f"|jerk| <= {b.jerk:g} m/s^3; lengthen the duration or refine the grid")


# --------------------------------------------------------------------------- the model
@dataclass(frozen=True)
class RetractionModel:
    """CasADi functions of the driven retraction model.

    For simulation (MX, the linear system solved by LDL): ``ode(x, u, p) -> (xdot, power)``,
    power the actuator's and the torque's [W] (integrated as the work), and
    ``accelerations(x, u, p) -> (qdd, force)``, force the actuator's [N]. For the OCP's
    implicit transcription (SX): ``residual(q, qd, qdd, p, tau)``, the r-rows of
    M q'' - F - tau e_theta (zero on the motion), ``vibration_energy(q, qd, p)`` [J] and
    ``mid_acceleration(q, qd, qdd, p)`` (transverse, m/s^2).
    """

    chain: ChainModel
    ode: ca.Function
    accelerations: ca.Function
    residual: ca.Function
    vibration_energy: ca.Function
    mid_acceleration: ca.Function

    @property
    def nq(self) -> int:
        return self.chain.nq

    @property
    def nx(self) -> int:
        return 2 * self.nq + 1

    @property
    def length_index(self) -> int:
        return self.chain.index("length")


@lru_cache(maxsize=None)
def retraction_model(links: int, configuration: str = "retraction") -> RetractionModel:
    if configuration not in CONFIGURATIONS:
        raise ParameterError(f"configuration must be one of {', '.join(CONFIGURATIONS)}, not {configuration!r}")
    chain = chain_model(configuration, links)
    nq = chain.nq
    il, ith = chain.index("length"), chain.index("theta_tug")
    r = [k for k in range(nq) if k != il]
    # The explicit ODE in MX: q''_r from the r-rows with q''_l = acc, the linear system solved
    # numerically (LDL), never symbolically.
    x, u = ca.MX.sym("x", 2 * nq + 1), ca.MX.sym("u", 2)
    pm = ca.MX.sym("p", len(chain.parameter_names))
    qm, qdm, acc_m = x[:nq], x[nq:2 * nq], x[2 * nq]
    Mm, Fm = chain["mass_matrix"](qm, pm), chain["forces"](qm, qdm, pm)
    Fm[ith] += u[1]
    qdd_r = ca.solve(Mm[r, r], Fm[r] - Mm[r, il] * acc_m, "ldl")
    qdd_m = ca.MX.zeros(nq)
    qdd_m[r] = qdd_r
    qdd_m[il] = acc_m
    force = ca.mtimes(Mm[il, :], qdd_m) - Fm[il]
    power = force * qdm[il] + u[1] * qdm[ith]
    ode = ca.Function("retraction_ode", [x, u, pm], [ca.vertcat(qdm, qdd_m, u[0]), power],
                      ["x", "u", "p"], ["xdot", "power"])
    accelerations = ca.Function("accelerations", [x, u, pm], [qdd_m, force], ["x", "u", "p"], ["qdd", "force"])
    # SX functions for the implicit transcription of the OCP
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq)
    p = ca.SX.sym("p", len(chain.parameter_names))
    tau = ca.SX.sym("tau")
    M = chain["mass_matrix"](q, p)
    F = chain["forces"](q, qd, p)
    F_tau = ca.SX.zeros(nq)
    F_tau[ith] = tau
    qdd_s = ca.SX.sym("qdd", nq)
    res = (ca.mtimes(M, qdd_s) - F - F_tau)[r]
    residual = ca.Function("residual", [q, qd, qdd_s, p, tau], [res], ["q", "qd", "qdd", "p", "tau"], ["residual"])
    vib = ca.Function("vibration_energy", [q, qd, p], [_vibration_energy(chain, q, qd, p)],
                      ["q", "qd", "p"], ["E_vib"])
    mid = ca.Function("mid_acceleration", [q, qd, qdd_s, p], [_mid_transverse(chain, q, qd, qdd_s, p, links)],
                      ["q", "qd", "qdd", "p"], ["a_mid"])
    return RetractionModel(chain, ode, accelerations, residual, vib, mid)


def _vibration_energy(chain: ChainModel, q, qd, p):
    """E_vib = V_el + T - |p|^2/(2M) - H_c^2/(2 I_c) [J] (module docstring)."""
    T, V, _ = chain["energy"](q, qd, p)
    lin, H = chain["momentum"](q, qd, p)
    mass, G, polar = chain["mass_properties"](q, p)
    H_c = H - (G[0] * lin[1] - G[1] * lin[0])  # about the centre of mass
    I_c = polar - mass * ca.sumsqr(G)
    return V + T - ca.sumsqr(lin) / (2 * mass) - H_c**2 / (2 * I_c)


def _mid_transverse(chain: ChainModel, q, qd, qdd, p, links: int):
    """Acceleration of the probe's middle [m/s^2] across the probe's mean direction
    e(mean phi + pi/2): the quantity of the paper's Fig. 12, in the inertial frame."""
    _, v = chain["mid_point"](q, qd, p)
    a = ca.mtimes(ca.jacobian(v, q), qd) + ca.mtimes(ca.jacobian(v, qd), qdd)
    phi = q[chain.index("phi_1"): chain.index("phi_1") + links]
    mean = ca.sum1(phi) / links
    return -a[0] * ca.sin(mean) + a[1] * ca.cos(mean)


# --------------------------------------------------------------------------- frozen length
def frozen_scenario(scenario: Scenario, length: float) -> Scenario:
    """The fixed-length problem at deployed length ``length`` as the modes API sees it: a
    probe of that length on a tug that carries the stowed part mu (L - l) at the root. The
    tug and stowed mass are one rigid body: mass m1 + m_s, its centre m_s a / (m1 + m_s) towards
    the root, inertia J1 + m1 m_s a^2 / (m1 + m_s), the root a m1 / (m1 + m_s) ahead of it."""
    m1, J1, a = scenario.tug.mass, scenario.tug.inertia, scenario.tug.probe_offset
    m_s = scenario.probe.mass_per_length * (scenario.probe.length - length)
    total = m1 + m_s
    return scenario.with_values({"probe.length": float(length), "tug.mass": total,
                                 "tug.inertia": J1 + m1 * m_s * a**2 / total, "tug.probe_offset": a * m1 / total})


def straight_state(model: RetractionModel, length: float, spin: float = 0.0) -> np.ndarray:
    """x with the tug at the origin, the probe straight along +x, l'' = 0, at rest or spinning
    rigidly at ``spin`` [rad/s] about the tug's centre (every angle rate ``spin``, the tug's
    centre still)."""
    chain = model.chain
    nq = model.nq
    x = np.zeros(model.nx)
    x[model.length_index] = length
    if spin:
        for name in chain.coordinates:
            if name.startswith(("theta", "phi")):
                x[nq + chain.index(name)] = spin
    return x


def linearised(model: RetractionModel, p: np.ndarray, length: float) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """Mass and stiffness matrices [SI] of the frozen-length chain linearised at the straight
    state at rest, over the coordinates other than the length (their indices returned)."""
    chain = model.chain
    q, qd = ca.SX.sym("q", model.nq), ca.SX.sym("qd", model.nq)
    K_f = ca.Function("K", [q, qd], [-ca.jacobian(chain["forces"](q, qd, p), q)])
    x = straight_state(model, length)
    q0 = x[: model.nq]
    free = [k for k in range(model.nq) if k != model.length_index]
    K = np.asarray(K_f(q0, np.zeros(model.nq)))[np.ix_(free, free)]
    M = np.asarray(chain["mass_matrix"](q0, p))[np.ix_(free, free)]
    return M, (K + K.T) / 2, free


def chain_modes(model: RetractionModel, p: np.ndarray, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Elastic angular frequencies [rad/s] and mass-normalised mode shapes (columns, over the
    free coordinates) of the frozen-length chain; the rigid modes (3 welded, 4 pinned) dropped."""
    M, K, _ = linearised(model, p, length)
    L = np.linalg.cholesky(M)
    A = np.linalg.solve(L, np.linalg.solve(L, K).T)
    w2, V = np.linalg.eigh((A + A.T) / 2)
    shapes = np.linalg.solve(L.T, V)
    rigid = 3 if model.chain.configuration == "retraction" else 4
    return np.sqrt(np.maximum(w2[rigid:], 0.0)), shapes[:, rigid:]


# --------------------------------------------------------------------------- initial states
def mode_state(model: RetractionModel, p: np.ndarray, length: float, energy: float, mode: int = 1) -> np.ndarray:
    """Pure elastic ``mode`` of the frozen-length chain at rest with vibration energy
    ``energy`` [J] (linear: E = A^2 omega^2 / 2 for the mass-normalised shape)."""
    omega, shapes = chain_modes(model, p, length)
    x = straight_state(model, length)
    free = [k for k in range(model.nq) if k != model.length_index]
    x[free] += math.sqrt(2 * energy) / omega[mode - 1] * shapes[:, mode - 1]
    return x


def latched_state(model: RetractionModel, p: np.ndarray, docking_x: np.ndarray) -> np.ndarray:
    """Map a docking-stage state (the tip at the throat) onto the welded retraction model.

    Positions: tug and links as they are; the debris placed by the weld (its axis along link n,
    centre ``d_throat`` beyond the tip), which moves it by the docking's small misalignment.
    Velocities: a perfectly plastic latch, the generalised momentum projected onto the welded
    motions, qd_r = (J' M_d J)^-1 J' M_d qd_d with J = d q_docking / d q_retraction, which
    conserves linear and angular momentum (rigid motions lie in J's range). The length is held
    (l' = 0). Retraction ``probe.length`` must equal the docking one (all deployed)."""
    if model.chain.configuration != "retraction":
        raise ParameterError("the latched start needs the welded configuration 'retraction'")
    links = model.chain.links
    dock = chain_model("docking", links)
    nd, nr = dock.nq, model.nq
    il = model.length_index
    names = model.chain.parameter_names
    qr = ca.SX.sym("qr", nr)
    pp = ca.SX.sym("p", len(names))
    a, d_t = pp[names.index("tug.probe_offset")], pp[names.index("nozzle.throat_distance")]
    h = qr[il] / links
    e = lambda ang: ca.vertcat(ca.cos(ang), ca.sin(ang))  # noqa: E731
    th1 = qr[model.chain.index("theta_tug")]
    phis = [qr[model.chain.index(f"phi_{i}")] for i in range(1, links + 1)]
    tip = qr[0:2] + a * e(th1)
    for ph in phis:
        tip = tip + h * e(ph)
    centre = tip + d_t * e(phis[-1])
    qd_map = ca.vertcat(qr[0:3], *phis, centre, phis[-1] + math.pi)
    to_docking = ca.Function("to_docking", [qr, pp], [qd_map, ca.jacobian(qd_map, qr)])
    q_r = np.zeros(nr)
    q_r[: 3 + links] = docking_x[: 3 + links]
    q_r[il] = float(p[names.index("probe.length")])
    q_d, J = (np.asarray(v) for v in to_docking(q_r, p))
    J = np.delete(J, il, axis=1)  # the length is held
    Md = np.asarray(dock["mass_matrix"](q_d.ravel(), p))
    qd_r = np.linalg.solve(J.T @ Md @ J, J.T @ Md @ docking_x[nd:])
    x = np.zeros(model.nx)
    x[:nr] = q_r
    x[nr:2 * nr][[k for k in range(nr) if k != il]] = qd_r
    return x


# --------------------------------------------------------------------------- simulation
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
    momentum: np.ndarray  # (K, 3): px, py [kg m/s], H about the origin [kg m^2/s]
    mid_acceleration: np.ndarray  # m/s^2, transverse, at the probe's middle
    actuator_force: np.ndarray  # N, positive pushes the probe out
    summary: dict = field(default_factory=dict)


def simulate(model: RetractionModel, p: np.ndarray, x0: np.ndarray, profile: Profile, substeps: int = 10,
             reltol: float = 1e-8, abstol: float = 1e-8, fractions=None) -> RetractionResult:
    """Integrate the driven model over ``profile`` with CVODES (Adams), the actuator work as
    a quadrature. Output at
    ``substeps`` equal points per control interval, or at the given ``fractions`` of each
    interval (increasing, ending at 1). The default tolerances keep the energy balance to
    ~1e-6 of the work done at the mode start, ~3e-4 at the latched one (high link modes)."""
    N, h = profile.intervals, profile.duration / profile.intervals
    fr = np.asarray(fractions if fractions is not None else np.arange(1, substeps + 1) / substeps, float)
    grid = (np.arange(N)[:, None] * h + fr[None, :] * h).ravel()
    u = np.vstack([np.repeat(profile.jerk, len(fr)), np.repeat(profile.torque, len(fr))])
    # One call per control interval: CVODES restarts at every switch of the jerk. (A single
    # call over the whole grid steps past a switch and interpolates back: measured 1e-4 m
    # of error in the length at 1e-10 tolerances.)
    integrator = _integrator(model, tuple(fr * h), reltol, abstol)
    xs, ws, x, w = [], [], np.asarray(x0, float), 0.0
    for k in range(N):
        try:
            out = integrator(x0=x, p=p, u=np.array([profile.jerk[k], profile.torque[k]]))
        except RuntimeError as exc:
            raise RuntimeError(f"the retraction integrator failed in interval {k} (t = {k * h:g} s): "
                               f"{str(exc).splitlines()[-1]}") from None
        xf, qf = np.asarray(out["xf"]), w + np.asarray(out["qf"]).ravel()
        xs.append(xf)
        ws.append(qf)
        x, w = xf[:, -1], qf[-1]
    X = np.hstack([np.asarray(x0, float)[:, None], *xs]).T
    W = np.concatenate([[0.0], *ws])
    t = np.concatenate([[0.0], grid])
    U = np.hstack([u[:, :1], u])  # the control held just before each output point
    if not np.all(np.isfinite(X)):
        raise RuntimeError("the retraction state became non-finite")
    return _result(model, p, t, X, U, W)


def _integrator(model: RetractionModel, grid: tuple, reltol: float, abstol: float) -> ca.Function:
    x, u, p = ca.MX.sym("x", model.nx), ca.MX.sym("u", 2), ca.MX.sym("p", len(model.chain.parameter_names))
    xdot, power = model.ode(x, u, p)
    dae = {"x": x, "u": u, "p": p, "ode": xdot, "quad": power}
    # Adams with functional iteration: measured 3x faster than BDF here at the same tolerance
    # (the high link modes bound the step but do not make Newton iterations pay).
    return ca.integrator("retraction", "cvodes", dae, 0.0, list(grid),
                         {"reltol": reltol, "abstol": abstol, "max_num_steps": 10**7,
                          "linear_multistep_method": "adams", "nonlinear_solver_iteration": "functional"})


def _result(model: RetractionModel, p, t, X, U, W) -> RetractionResult:
    nq, il = model.nq, model.length_index
    q, qd = X[:, :nq].T, X[:, nq:2 * nq].T
    K = len(t)
    qdd, force = (np.asarray(v) for v in model.accelerations.map(K)(X.T, U, p))
    T, V, _ = (np.asarray(v).ravel() for v in model.chain["energy"].map(K)(q, qd, p))
    lin, H = (np.asarray(v) for v in model.chain["momentum"].map(K)(q, qd, p))
    E_vib = np.asarray(model.vibration_energy.map(K)(q, qd, p)).ravel()
    a_mid = np.asarray(model.mid_acceleration.map(K)(q, qd, qdd, p)).ravel()
    res = RetractionResult(t=t, x=X, length=X[:, il], rate=X[:, nq + il], acceleration=X[:, -1], torque=U[1],
                           vibration_energy=E_vib, energy=T + V, work=W, momentum=np.vstack([lin, H]).T,
                           mid_acceleration=a_mid, actuator_force=force.ravel())
    summary = {
        "initial_vibration_energy_J": float(E_vib[0]),
        "final_vibration_energy_J": float(E_vib[-1]),
        "peak_vibration_energy_J": float(E_vib.max()),
        "peak_mid_acceleration_m_s2": float(np.abs(a_mid).max()),
        "peak_actuator_force_N": float(np.abs(force).max()),
        "peak_torque_N_m": float(np.abs(U[1]).max()),
        "final_length_m": float(X[-1, il]),
        "actuator_work_J": float(W[-1]),
        "energy_balance_error_J": float(abs(T[-1] + V[-1] - T[0] - V[0] - W[-1])),
    }
    return replace(res, summary=summary)


def initial_state(scenario: Scenario, model: RetractionModel, manoeuvre: Manoeuvre, start: str = "latched",
                  mode_energy: float = 1.0) -> np.ndarray:
    """x0 of the retraction. ``latched``: the long-probe docking simulation of ``scenario`` run
    to the docking instant and mapped by :func:`latched_state` (the probe all deployed, so
    ``initial_length`` must be ``probe.length``). ``mode``: the frozen first elastic mode at
    ``initial_length`` with vibration energy ``mode_energy`` [J], at rest otherwise."""
    check_start(scenario, manoeuvre, start, mode_energy)
    p = model.chain.parameter_vector(scenario)
    if start == "mode":
        return mode_state(model, p, manoeuvre.initial_length, mode_energy)
    from .docking import SimulationOptions, simulate_docking

    docking = simulate_docking(scenario, SimulationOptions(compiled=True))
    if not docking.docked:
        raise ParameterError(f"the docking simulation of this scenario ended {docking.outcome!r}, not docked: "
                             "there is no latched state to retract from (use start = mode)")
    return latched_state(model, p, docking.x[-1])


def check_start(scenario: Scenario, manoeuvre: Manoeuvre, start: str, mode_energy: float = 1.0) -> None:
    """ParameterError unless ``start`` can begin ``manoeuvre``."""
    if start not in STARTS:
        raise ParameterError(f"start must be one of {', '.join(STARTS)}, not {start!r}")
    if start == "mode" and not (math.isfinite(mode_energy) and mode_energy > 0):
        raise ParameterError(f"mode_energy = {mode_energy!r} J is out of range: must be > 0 J")
    if start == "latched" and abs(manoeuvre.initial_length - scenario.probe.length) > 1e-9:
        raise ParameterError(f"initial_length = {manoeuvre.initial_length:g} m: the latched start begins with the "
                             f"whole probe deployed, probe.length = {scenario.probe.length:g} m (or use start = mode)")


def frequencies_along(scenario: Scenario, manoeuvre: Manoeuvre, count: int = 2, samples: int = 11):
    """First ``count`` elastic frequencies [rad/s] of the frozen problem (modes API, stowed mass
    on the tug) at ``samples`` lengths spanning the manoeuvre: (lengths [m], omegas (samples, count))."""
    from . import modes

    lo, hi = sorted((manoeuvre.final_length, manoeuvre.initial_length))
    lengths = np.linspace(lo, hi, samples)
    return lengths, np.array([modes.natural_frequencies(frozen_scenario(scenario, L), L, count) for L in lengths])


def write_history(result: RetractionResult, path, frequencies=None) -> None:
    """CSV of a retraction: t, l, l', l'', torque, E_vib, T + V, work, mid-probe transverse
    acceleration, actuator force, and (given ``frequencies_along``'s output) the first elastic
    frequencies of the frozen problem at the current length, interpolated."""
    cols = ["t_s", "length_m", "rate_m_s", "acceleration_m_s2", "torque_N_m", "vibration_energy_J", "energy_J",
            "work_J", "mid_acceleration_m_s2", "actuator_force_N"]
    data = [result.t, result.length, result.rate, result.acceleration, result.torque, result.vibration_energy,
            result.energy, result.work, result.mid_acceleration, result.actuator_force]
    if frequencies is not None:
        lengths, omegas = frequencies
        for k in range(omegas.shape[1]):
            cols.append(f"omega{k + 1}_rad_s")
            data.append(np.interp(result.length, lengths, omegas[:, k]))
    np.savetxt(path, np.column_stack(data), delimiter=",", header=",".join(cols), comments="", fmt="%.10g")


def slow_part(model: RetractionModel, p: np.ndarray, x: np.ndarray, keep: int = 2) -> np.ndarray:
    """``x`` without its elastic modes above the first ``keep``: the deformation from the
    straight probe along the tug's axis, in the tug's axes, is expanded in the frozen-length
    modes (linear, mass-orthonormal: eta = S' M delta) and the higher modes' part removed from
    the coordinates and the speeds; the rigid motion (translation, spin) is left as it is.
    What the retraction OCP starts from when the state carries link modes its grid cannot
    resolve (the latched state: docs/retraction.md)."""
    nq, il = model.nq, model.length_index
    free = [k for k in range(nq) if k != il]
    length = float(x[il])
    M, _, _ = linearised(model, p, length)
    _, S = chain_modes(model, p, length)
    high = S[:, keep:]
    q, qd = x[:nq].copy(), x[nq:2 * nq].copy()
    th = q[model.chain.index("theta_tug")]
    c, s = math.cos(th), math.sin(th)
    to_tug = np.array([[c, s], [-s, c]])
    angles = [model.chain.index(n) for n in model.chain.coordinates if n.startswith(("theta", "phi"))]
    # coordinates: the straight probe along the tug's axis is the reference; translation free
    delta = np.zeros(nq)
    delta[angles] = q[angles] - th
    rate = qd.copy()
    rate[0:2] = to_tug @ qd[0:2]
    d_f, r_f = delta[free], rate[free]
    d_f = d_f - high @ (high.T @ M @ d_f)
    r_f = r_f - high @ (high.T @ M @ r_f)
    out = np.array(x, float)
    q_new = q.copy()
    q_new[free] = np.where(np.isin(free, angles), d_f + th, q[free])
    rate[free] = r_f
    qd_new = qd.copy()
    qd_new[free] = rate[free]
    qd_new[0:2] = to_tug.T @ rate[0:2]
    # The docking leaves the links turning at up to 14 rad/s on a probe bent by 0.15 rad, where
    # the straight-probe modes are no longer momentum-free: restore the linear and angular
    # momentum exactly with a rigid translation and spin (momentum is linear in the speeds).
    rigid = np.zeros((nq, 3))
    rigid[0, 0] = rigid[1, 1] = 1.0
    rigid[angles, 2] = 1.0
    qs = ca.SX.sym("qd", nq)
    lin, H = model.chain["momentum"](q_new, qs, p)
    mom = ca.Function("momentum", [qs], [ca.vertcat(lin, H)])
    target = np.concatenate([np.asarray(v).ravel() for v in model.chain["momentum"](q, qd, p)])
    A = np.column_stack([np.asarray(mom(rigid[:, k])).ravel() for k in range(3)])
    qd_new = qd_new + rigid @ np.linalg.solve(A, target - np.asarray(mom(qd_new)).ravel())
    out[:nq], out[nq:2 * nq] = q_new, qd_new
    return out
