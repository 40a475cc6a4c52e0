"""The driven retraction model: the tip latched in the debris' throat, the length a coordinate.

Model (derivation/chain.py, configurations ``retraction`` and ``retraction_pinned``): the
deployed length l is the last coordinate; every link is l/n long and the stowed probe rides
with the tug at the root (docs/retraction.md). The length follows the drive kinematically
(casadock.drive): l'' is a state, its rate the jerk j.

State x = (q, q', l'') with q = (x_tug, y_tug, theta_tug, phi_1 .. phi_n[, theta_debris],
length); controls u = (j, tau). The unconstrained coordinates r (all but the length) obey the
r-rows of M q'' = F + Q_d + tau e_theta_tug with q''_length = l'' (Q_d the structural damping,
casadock.model.damping); the actuator force that makes the length follow is the residual of
the length row,

    F_act = M_l. q'' - F_l   [N]  (positive pushes the probe out),

and its power F_act l' with the torque's tau theta_tug' is the rate of the total energy
T + V_el plus the power dissipated by the damping (tested). The vibration energy
(docs/design.md)

    E_vib = V_el + T - |p|^2 / (2 M) - H_c^2 / (2 I_c)   [J]

subtracts the rigid motion with the same momentum p and angular momentum H_c about the
centre of mass (I_c the instantaneous polar inertia about it).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..memo import memo
from ..params import ParameterError
from .chain import DYNAMICS, PROFILED_DAMPING, PROFILED_RETRACTION, PlanarModel, chain_model, profiled_retraction_chain
from .damping import eigenproblem, series_size, series_upper

#: the configurations of the driven model: the tip welded in the throat, or pinned there (the
#: debris free to turn about it); the derivation derives these and the docking one; and the
#: welded one of a profiled probe (derivation/profiled_retraction.py)
RETRACTION_CONFIGURATIONS = ("retraction", "retraction_pinned", PROFILED_RETRACTION)


@dataclass(frozen=True)
class RetractionModel:
    """CasADi functions of the driven retraction model.

    Every function takes the model's parameter vector ``p`` = (the generated functions'
    parameters, then the damping series d of casadock.model.damping):
    :func:`casadock.model.retraction_parameters` builds it from a scenario. For simulation
    (MX, the linear system solved by LDL): ``ode(x, u, p) -> (xdot, power, dissipation)``,
    power the actuator's and the torque's [W] (integrated as the work), dissipation the
    damping's [W]; ``accelerations(x, u, p) -> (qdd, force)``, force the actuator's [N]. For
    the OCP's implicit transcription (SX): ``residual(q, qd, qdd, p, tau)``, the r-rows of
    M q'' - F - Q_d - tau e_theta (zero on the motion), ``vibration_energy(q, qd, p)`` [J] and
    ``mid_acceleration(q, qd, qdd, p)`` (transverse, m/s^2). For the peaks' sweep
    (casadock.simulate.peaks, SX with the LDL unrolled, so that it compiles to plain C):
    ``signals(x, u, p) -> (|a_mid|, |force|, E_vib)``.
    """

    chain: PlanarModel
    ode: ca.Function
    accelerations: ca.Function
    residual: ca.Function
    vibration_energy: ca.Function
    mid_acceleration: ca.Function
    signals: ca.Function

    nu = 2  # jerk, tau
    torque_axes = 1  # the attitude torque's: about z
    quasi_coordinates = ()  # coordinates no equation reads (casadock.model.tug_frame): none

    @property
    def identity(self) -> tuple:
        """What the OCP's functions are built once for (casadock.ocp.transcription)."""
        return (self.chain.configuration, self.chain.links, self.chain.pieces)

    def row_scale(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """1 / |M_rr| at x: the OCP's rows of the equations of motion in units of the mass
        matrix's diagonal (O(1) accelerations)."""
        M = np.asarray(self.chain["mass_matrix"](np.asarray(x)[:self.nq], self.generated(p)))
        return 1.0 / np.abs(np.diag(M))[self.free]

    @property
    def nq(self) -> int:
        return self.chain.nq

    @property
    def nx(self) -> int:
        return 2 * self.nq + 1

    @property
    def length_index(self) -> int:
        return self.chain.index("length")

    @property
    def rate_index(self) -> int:
        return self.nq + self.length_index

    @property
    def acceleration_index(self) -> int:
        return 2 * self.nq

    @property
    def links(self) -> int:
        return self.chain.links

    @property
    def history_width(self) -> int:
        """Values a simulated retraction keeps per output point (casadock.simulate.retraction)."""
        return self.nx + 2 * self.nq + 12

    def top_frequency(self, p: np.ndarray, length: float) -> float:
        """The frozen chain's top elastic angular frequency [rad/s] at ``length`` [m], linearised
        at the straight probe at rest (the top of casadock.model.linear.chain_modes)."""
        q = np.zeros(self.nq)
        q[self.length_index] = length
        M, K = self.chain.linearised(self.generated(p), q, self.free)
        return float(np.sqrt(max(eigenproblem(M, K)[0].max(), 0.0)))

    @property
    def free(self) -> list[int]:
        """The unconstrained coordinates r: every one but the length (in order)."""
        return free_coordinates(self.chain)

    def parameter(self, p: np.ndarray, name: str) -> float:
        """The generated parameter ``name`` (e.g. "probe.length") of ``p``, SI."""
        return float(p[self.chain.parameter_names.index(name)])

    def with_joint_damping(self, p: np.ndarray, kelvin_voigt: float) -> np.ndarray:
        """``p`` with the Kelvin-Voigt joint damping ``probe.joint_damping`` raised to at least
        D = ``kelvin_voigt`` EJ (``kelvin_voigt`` = D/EJ [s]): the OCP's model of a start whose
        link modes its grid cannot follow (casadock.studies.latched.optimisation_start)."""
        out = np.array(p, float)
        names = self.chain.parameter_names
        if self.chain.configuration == PROFILED_RETRACTION:  # d_j >= kelvin_voigt k_j at every length
            out[names.index(PROFILED_DAMPING[1])] = max(p[names.index(PROFILED_DAMPING[1])], kelvin_voigt)
            return out
        iD = names.index("probe.joint_damping")
        out[iD] = max(p[iD], kelvin_voigt * p[names.index("probe.bending_stiffness")])
        return out


    @property
    def n_parameters(self) -> int:
        """Length of ``p``: the generated parameters and the damping series."""
        return len(self.chain.parameter_names) + series_size(self.chain.links)

    def generated(self, p: np.ndarray) -> np.ndarray:
        """The generated functions' part of ``p`` (``p`` itself if it is only that)."""
        return np.asarray(p, float)[: len(self.chain.parameter_names)]


def free_coordinates(chain: PlanarModel) -> list[int]:
    """Indices of a retraction chain's coordinates other than the length."""
    il = chain.index("length")
    return [k for k in range(chain.nq) if k != il]


def scenario_retraction_model(scenario) -> RetractionModel:
    """The welded retraction model of the scenario's probe: the uniform chain, or with a
    ``[probe.profile]`` the profiled one (its table's pieces, casadock.model.profile_links)."""
    from .profile_links import table_pieces

    profile = scenario.probe.profile
    if profile is None:
        return retraction_model(scenario.probe.links)
    return retraction_model(scenario.probe.links, PROFILED_RETRACTION, table_pieces(profile))


@memo(32)
def retraction_model(links: int, configuration: str = "retraction", pieces: int = 0) -> RetractionModel:
    """The driven model of ``configuration`` with ``links`` links; the profiled one
    (:data:`PROFILED_RETRACTION`) for a profile table of ``pieces`` pieces."""
    if configuration not in RETRACTION_CONFIGURATIONS:
        raise ParameterError(f"configuration must be one of {', '.join(RETRACTION_CONFIGURATIONS)}, not {configuration!r}")
    if configuration == PROFILED_RETRACTION:
        chain = profiled_retraction_chain(links, pieces)
    else:
        chain = chain_model(configuration, links)
    nq = chain.nq
    il, ith = chain.index("length"), chain.index("theta_tug")
    r = free_coordinates(chain)
    n_gen = len(chain.parameter_names)
    n_par = n_gen + series_size(links)

    def dynamics(q, qd, p):
        """M, F + Q_d and the dissipated power, C_j at the deployed length q_length (the profiled
        chain's M and F from one function, which evaluates its links once)."""
        Q_d, P_d = chain.damping(qd, series_upper(p[n_gen:], q[il], links))
        if DYNAMICS in chain.functions:
            M, F = chain[DYNAMICS](q, qd, p[:n_gen])
        else:
            M, F = chain["mass_matrix"](q, p[:n_gen]), chain["forces"](q, qd, p[:n_gen])
        return M, F + Q_d, P_d

    # The explicit ODE in MX: q''_r from the r-rows with q''_l = acc, the linear system solved
    # numerically (LDL), never symbolically.
    x, u = ca.MX.sym("x", 2 * nq + 1), ca.MX.sym("u", 2)
    pm = ca.MX.sym("p", n_par)
    qm, qdm, acc_m = x[:nq], x[nq:2 * nq], x[2 * nq]
    Mm, Fm, P_d = dynamics(qm, qdm, pm)
    Fm[ith] += u[1]
    qdd_r = ca.solve(Mm[r, r], Fm[r] - Mm[r, il] * acc_m, "ldl")
    qdd_m = ca.MX.zeros(nq)
    qdd_m[r] = qdd_r
    qdd_m[il] = acc_m
    force = ca.mtimes(Mm[il, :], qdd_m) - Fm[il]
    power = force * qdm[il] + u[1] * qdm[ith]
    ode = ca.Function("retraction_ode", [x, u, pm], [ca.vertcat(qdm, qdd_m, u[0]), power, P_d],
                      ["x", "u", "p"], ["xdot", "power", "dissipation"])
    accelerations = ca.Function("accelerations", [x, u, pm], [qdd_m, force], ["x", "u", "p"], ["qdd", "force"])
    # SX functions for the implicit transcription of the OCP
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq)
    p = ca.SX.sym("p", n_par)
    tau = ca.SX.sym("tau")
    M, F, _ = dynamics(q, qd, p)
    F_tau = ca.SX.zeros(nq)
    F_tau[ith] = tau
    qdd_s = ca.SX.sym("qdd", nq)
    res = (ca.mtimes(M, qdd_s) - F - F_tau)[r]
    residual = ca.Function("residual", [q, qd, qdd_s, p, tau], [res], ["q", "qd", "qdd", "p", "tau"], ["residual"])
    vib = ca.Function("vibration_energy", [q, qd, p], [_vibration_energy(chain, q, qd, p[:n_gen])],
                      ["q", "qd", "p"], ["E_vib"])
    mid = ca.Function("mid_acceleration", [q, qd, qdd_s, p], [_mid_transverse(chain, q, qd, qdd_s, p[:n_gen], links)],
                      ["q", "qd", "qdd", "p"], ["a_mid"])
    # The same accelerations in SX, the LDL unrolled: the peaks' sweep evaluates them at every
    # point, compiled, where the MX linear solver's generic code would cost 60 us a point.
    xs, us = ca.SX.sym("x", 2 * nq + 1), ca.SX.sym("u", 2)
    qs, qds, acc_s = xs[:nq], xs[nq:2 * nq], xs[2 * nq]
    Ms, Fs, _ = dynamics(qs, qds, p)
    Fs[ith] += us[1]
    D, LT, perm = ca.ldl(Ms[r, r])
    qdd_sig = ca.SX.zeros(nq)
    qdd_sig[r] = ca.ldl_solve(Fs[r] - Ms[r, il] * acc_s, D, LT, perm)
    qdd_sig[il] = acc_s
    force_s = ca.mtimes(Ms[il, :], qdd_sig) - Fs[il]
    rows = ca.vertcat(ca.fabs(mid(qs, qds, qdd_sig, p)), ca.fabs(force_s), vib(qs, qds, p))
    signals = ca.Function("retraction_signals", [xs, us, p], [ca.cse(rows)], ["x", "u", "p"], ["signals"])
    return RetractionModel(chain, ode, accelerations, residual, vib, mid, signals)


def _vibration_energy(chain: PlanarModel, q, qd, p):
    """E_vib = V_el + T - |p|^2/(2M) - H_c^2/(2 I_c) [J] (module docstring)."""
    T, V, _ = chain["energy"](q, qd, p)
    lin, H = chain["momentum"](q, qd, p)
    mass, G, polar = chain["mass_properties"](q, p)
    H_c = H - (G[0] * lin[1] - G[1] * lin[0])  # about the centre of mass
    I_c = polar - mass * ca.sumsqr(G)
    return V + T - ca.sumsqr(lin) / (2 * mass) - H_c**2 / (2 * I_c)


def _mid_transverse(chain: PlanarModel, q, qd, qdd, p, links: int):
    """Acceleration of the probe's middle [m/s^2] across the probe's mean direction
    e(mean phi + pi/2): the quantity of the paper's Fig. 12, in the inertial frame."""
    _, v = chain["mid_point"](q, qd, p)
    a = ca.mtimes(ca.jacobian(v, q), qd) + ca.mtimes(ca.jacobian(v, qd), qdd)
    phi = q[chain.index("phi_1"): chain.index("phi_1") + links]
    mean = ca.sum1(phi) / links
    return -a[0] * ca.sin(mean) + a[1] * ca.cos(mean)

