"""The spatial retraction model: the tip welded in the throat, the length driven, in three dimensions.

The generated module ``spatial_retraction`` (derivation/spatial_retraction.py) holds the pieces
the retraction adds to the spatial docking model's (joints, attitudes, springs): the sliding
joint, the growing body, and the uniform link, the stowed probe and the welded debris as
functions of the deployed length. This module assembles them for n links into the
articulated-body algorithm (casadock.model.spatial.articulated), O(n) per evaluation:

* the tug (with the stowed part of the probe at the root) is the floating base; links 1..n are
  h = l/n long, joint 1 at the root (a, 0, 0), joint i + 1 at h along link i (sliding at l'/n);
  each link's mass, centre, inertia, polar inertia and springs, and the stowed mass, are the
  probe's profile integrated over it as functions of l (casadock.model.profile_links: the
  deployed part is the profile's tip part; the uniform probe is a profile of one piece);
* the debris is welded on link n, its axis along the link and its centre ``nozzle.throat_distance``
  beyond the tip (axisymmetric, so its roll about its axis at the weld does not enter);
* l, l', l'' are states and the jerk drives l'' (casadock.drive), as in the planar model; the
  tug's attitude torque acts about its three axes.

State x = (r_tug [m], q_tug [1], alpha_1 .. alpha_n [rad], l [m], omega_tug [rad/s], v_tug [m/s],
alpha_dot_1 .. alpha_dot_n [rad/s], l' [m/s], l'' [m/s^2]) (:class:`RetractionLayout`), the
velocities in the tug's frame; controls u = (jerk [m/s^3], tau_x, tau_y, tau_z [N m], the tug's
frame); parameters p = (the generated module's, the profile's table, the bending damping
series, the torsion damping series) (:meth:`SpatialRetractionModel.parameter_vector`).

Structural damping, per family, as the planar model's (casadock.model.damping): the chain
linearised at the straight probe splits into bending about z (the planar model's plane),
bending about y and torsion; C_j(l) of each family gives its elastic modes the family's ratio
(``probe.damping_ratio``, ``probe.torsional_damping_ratio``), a dissipation in the joint rates
that conserves both momenta.

The actuator's force is the l-row of Lagrange's equations, F = d/dt(dT/dl') - dT/dl + dV/dl
[N], differentiated from the same kinetic energy T(v_tug, alpha, alpha', l, l') the
articulated-body algorithm integrates (T depends on the tug's pose through nothing), so
d(T + V)/dt = F l' + tau . omega_tug - P_d holds identically (tested).

E_vib = V + T - |p|^2/(2M) - 1/2 H_c^T I_c^-1 H_c [J] (docs/design.md), and its split by
family through the frozen chain's elastic modes (:func:`family_energies`).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

import dataclasses
import warnings

from ..memo import memo
from ..params import Scenario
from ..params.tube import spatial_value
from .cache import spatial_module, spatial_retraction_module
from .compiled import compile_functions, compiler
from .damping import damping_ratio, eigenproblem, joint_damping, series, series_size, series_upper, symmetric
from .profile_links import PIECE, PIECE_BLOCK, link_property_function, profile_table, table_pieces
from .spatial import _Chain, _cross_motion, _transform, articulated

#: The families of the straight probe's modes, named by the axis their joints turn about
#: (bending_z is the planar model's plane x-y).
FAMILIES = ("bending_y", "bending_z", "torsion")


@dataclass(frozen=True)
class RetractionLayout:
    """Where each part of the spatial retraction's state sits in x (slices), for n links."""

    links: int

    @property
    def positions(self) -> int:
        return 8 + 3 * self.links

    @property
    def size(self) -> int:
        return 2 * self.positions

    def _at(self, start: int, width: int = 1) -> slice:
        return slice(start, start + width)

    @property
    def r_tug(self) -> slice:
        return self._at(0, 3)

    @property
    def q_tug(self) -> slice:
        return self._at(3, 4)

    @property
    def alpha(self) -> slice:
        return self._at(7, 3 * self.links)

    @property
    def length(self) -> int:
        return 7 + 3 * self.links

    @property
    def omega_tug(self) -> slice:
        return self._at(self.positions, 3)

    @property
    def v_tug(self) -> slice:
        return self._at(self.positions + 3, 3)

    @property
    def alpha_dot(self) -> slice:
        return self._at(self.positions + 6, 3 * self.links)

    @property
    def rate(self) -> int:
        return self.positions + 6 + 3 * self.links

    @property
    def acceleration(self) -> int:
        return self.size - 1

    @property
    def velocities(self) -> list[int]:
        """The velocities of the linearised chain: omega_tug, v_tug, alpha_dot (not l')."""
        return list(range(self.positions, self.rate))

    def family(self, name: str) -> list[int]:
        """Indices into :attr:`velocities` of one family's coordinates: the tug's rotation about
        the family's axis, its translation across (bending), and the joints' turns about it."""
        axis = {"torsion": 0, "bending_y": 1, "bending_z": 2}[name]
        base = {"torsion": [0], "bending_y": [1, 5], "bending_z": [2, 4]}[name]
        return base + [6 + 3 * i + axis for i in range(self.links)]


@dataclass(frozen=True)
class SpatialRetractionModel:
    """CasADi functions (SX) of the spatial retraction model for n links (module docstring).

    ``ode(x, u, p) -> (xdot, power, dissipation)``: power the actuator's and the torque's [W],
    dissipation the damping's [W]; ``signals(x, u, p) -> (|a_mid|, |F|, E_vib)``: the mid-probe
    acceleration across the probe's mean direction [m/s^2], the actuator's force [N], the
    vibration energy [J]; ``outputs(x, u, p) -> (F [N], a_mid [m/s^2] inertial, the tug's angular
    acceleration [rad/s^2] its frame, the root joint's moments [N m])``; ``energy(x, p) -> (T, V)``
    [J]; ``momentum(x, p) -> (linear [kg m/s], angular about the origin [kg m^2/s])``;
    ``vibration_energy(x, p)`` [J]; ``blocks(x, p) -> (M, K)``, the chain's mass and stiffness
    matrices over :attr:`RetractionLayout.velocities` at the state's configuration (at the
    straight probe, the linearised chain); ``latch(x, p, twist) -> (M, g)`` for the latched
    start (:func:`casadock.studies.spatial.spatial_latched_state`); ``geometry(x, p) -> (the
    probe's points, root to tip, 3 x (n + 1) [m], the debris' centre [m] and rotation)``. Every
    ``p`` is the model's whole vector, its generated part first."""

    links: int
    pieces: int  # the profile table's (casadock.model.profile_links)
    layout: RetractionLayout
    parameter_names: tuple[str, ...]
    ode: ca.Function
    signals: ca.Function
    outputs: ca.Function
    energy: ca.Function
    momentum: ca.Function
    vibration_energy: ca.Function
    blocks: ca.Function
    latch: ca.Function
    geometry: ca.Function

    nu = 4  # jerk, tau_x, tau_y, tau_z

    @property
    def nx(self) -> int:
        return self.layout.size

    @property
    def n_generated(self) -> int:
        """Entries of p before the damping series: the generated module's parameters and the
        profile's table."""
        return len(self.parameter_names) + self.pieces * len(PIECE)

    @property
    def n_parameters(self) -> int:
        return self.n_generated + 2 * series_size(self.links)

    @property
    def length_index(self) -> int:
        return self.layout.length

    @property
    def rate_index(self) -> int:
        return self.layout.rate

    @property
    def acceleration_index(self) -> int:
        return self.layout.acceleration

    @property
    def history_width(self) -> int:
        """Values a simulated retraction keeps per output point: the state, the 12 signals'
        columns and the momenta (casadock.simulate.spatial_retraction)."""
        return self.nx + 18

    def parameter(self, p: np.ndarray, name: str) -> float:
        return float(p[self.parameter_names.index(name)])

    def top_frequency(self, p: np.ndarray, length: float) -> float:
        """The frozen chain's top elastic angular frequency [rad/s] at ``length`` [m], over the
        three families."""
        return float(max(np.sqrt(max(eigenproblem(M, K)[0].max(), 0.0)) for M, K in self.family_blocks(p, length).values()))

    def straight_state(self, length: float) -> np.ndarray:
        """The tug at the origin, the probe straight along +x at ``length`` [m], at rest."""
        x = np.zeros(self.nx)
        x[self.layout.q_tug] = [1.0, 0.0, 0.0, 0.0]
        x[self.layout.length] = length
        return x

    def family_blocks(self, p: np.ndarray, length: float) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """(M, K) of each family of the chain linearised at the straight probe of ``length``."""
        M, K = (np.asarray(v) for v in self.blocks(self.straight_state(length), np.asarray(p)[:self.n_generated]))
        return {name: (M[np.ix_(idx, idx)], K[np.ix_(idx, idx)])
                for name in FAMILIES for idx in [self.layout.family(name)]}

    def with_joint_damping(self, p: np.ndarray, kelvin_voigt: float) -> np.ndarray:
        """``p`` with the Kelvin-Voigt damping ``probe.joint_damping`` raised to at least
        D = ``kelvin_voigt`` EJ [N m^2 s] (the stiffest piece's EJ), on both bends of every joint:
        the OCP's model of a start whose link modes its grid cannot follow, as the planar
        model's (casadock.model.RetractionModel.with_joint_damping)."""
        out = np.array(p, float)
        table = out[len(self.parameter_names):self.n_generated].reshape(self.pieces, len(PIECE))
        iD = self.parameter_names.index("probe.joint_damping")
        out[iD] = max(out[iD], kelvin_voigt * float(table[:, PIECE.index("EJ")].max()))
        return out

    def parameter_vector(self, scenario: Scenario, shortest: float | None = None) -> np.ndarray:
        """``p`` from a scenario (SI; the torsion where unset the thin tube's,
        casadock.params.tube), its probe's profile as the table of casadock.model.profile_links
        (the uniform probe: one piece; ValueError if it has more pieces than this model's
        table: :func:`scenario_model`), with the damping series over deployed lengths [``shortest``,
        ``probe.length``] (default a quarter of the probe): bending at ``probe.damping_ratio``
        (unset: the retraction stage's 0.01), torsion at ``probe.torsional_damping_ratio``
        (unset: the bending ratio)."""
        gen = np.r_[[float(spatial_value(scenario, name)) for name in self.parameter_names],
                    profile_table(scenario, self.pieces)]
        bending = damping_ratio(scenario, "retraction")
        twist = scenario.probe.torsional_damping_ratio
        ratios = {"bending_z": bending, "torsion": bending if twist is None else float(twist)}
        longest = scenario.probe.length
        shortest = longest / 4 if shortest is None else min(shortest, longest)
        n = self.links
        B = lambda blocks: np.hstack([np.zeros((n, blocks.shape[0] - n)), np.eye(n)])  # noqa: E731
        out = [gen]
        for name in ("bending_z", "torsion"):
            if ratios[name] == 0:
                out.append(np.r_[shortest, longest, np.zeros(series_size(n) - 2)])
                continue

            def at(L, name=name):
                M, K = self.family_blocks(gen, L)[name]
                return joint_damping(M, K, B(M), ratios[name])
            out.append(series(at, n, shortest, longest))
        return np.concatenate(out)


def family_energies(model: SpatialRetractionModel, p: np.ndarray, X: np.ndarray) -> np.ndarray:
    """E_vib split by family [J], (K, 3) in :data:`FAMILIES` order, for the states X (K x nx):
    the modal energies 1/2 (eta'^2 + omega^2 eta^2) of each family's elastic modes of the chain
    frozen at the state's length and linearised at the straight probe, eta = S^T M (0, alpha)
    and eta' = S^T M (omega_tug, v_tug, alpha'), S the mass-normalised shapes. The elastic modes
    are M-orthogonal to the rigid ones, so a rigid motion contributes nothing; in the large
    motion the split is linear (their sum is close to E_vib, not equal; the total is exact)."""
    L = model.layout
    out = np.zeros((len(X), len(FAMILIES)))
    velocities = L.velocities
    for k, x in enumerate(np.asarray(X, float)):
        blocks = model.family_blocks(p, float(x[L.length]))
        q = np.zeros(len(velocities))
        q[6:] = x[L.alpha]
        qd = x[velocities]
        for f, name in enumerate(FAMILIES):
            M, K = blocks[name]
            idx = L.family(name)
            w2, V, Lc = eigenproblem(M, K)
            rigid = M.shape[0] - model.links
            S = np.linalg.solve(Lc.T, V)[:, rigid:]
            eta, eta_dot = S.T @ M @ q[idx], S.T @ M @ qd[idx]
            out[k, f] = 0.5 * float(eta_dot @ eta_dot + np.maximum(w2[rigid:], 0) @ eta**2)
    return out


def spatial_slow_part(model: SpatialRetractionModel, p: np.ndarray, x: np.ndarray, keep: int = 2) -> np.ndarray:
    """``x`` without its elastic modes above the first ``keep`` of each bending family and the
    torsion modes above the highest kept bending frequency (one at the defaults: the torsion of
    the debris against the tug at 1.6 rad/s; the next is the links' own at ~1000 rad/s), as the
    planar model's slow part (casadock.model.slow_part): the joints' angles and the velocities
    (omega_tug, v_tug, alpha') expanded in each family's frozen-length modes (mass-orthonormal,
    eta = S' M delta) and the higher modes' part removed; then the linear and angular momentum
    restored exactly by a rigid twist of the whole (momentum is linear in the velocities). What
    the spatial OCP starts from: the latched state carries link modes its grid cannot resolve."""
    L = model.layout
    x = np.array(x, float)
    velocities = L.velocities
    q = np.zeros(len(velocities))
    q[6:] = x[L.alpha]
    qd = x[velocities].copy()
    blocks = model.family_blocks(p, float(x[L.length]))
    band = 0.0
    for name in FAMILIES:  # torsion last: its band is the kept bending modes'
        M, K = blocks[name]
        w2, V, Lc = eigenproblem(M, K)
        rigid = M.shape[0] - model.links
        omega = np.sqrt(np.maximum(w2[rigid:], 0))
        kept = keep if name != "torsion" else int(np.sum(omega <= band * (1 + 1e-9)))
        if name != "torsion":
            band = max(band, float(omega[keep - 1])) if keep else band
        S = np.linalg.solve(Lc.T, V)[:, rigid + kept:]
        idx = L.family(name)
        q[idx] -= S @ (S.T @ M @ q[idx])
        qd[idx] -= S @ (S.T @ M @ qd[idx])
    out = x.copy()
    out[L.alpha] = q[6:]
    out[velocities] = qd

    def momentum(y):
        return np.concatenate([np.asarray(v).ravel() for v in model.momentum(y, p)])
    target, base = momentum(x), momentum(out)
    A = np.zeros((6, 6))
    for k in range(6):
        y = out.copy()
        y[L.positions + k] += 1.0
        A[:, k] = momentum(y) - base
    out[L.positions:L.positions + 6] += np.linalg.solve(A, target - base)
    return out


def planar_state_in_space(model: SpatialRetractionModel, planar, xp: np.ndarray) -> np.ndarray:
    """A state ``xp`` of the planar retraction model ``planar`` (casadock.model.driven) as the
    spatial model's: the plane x-y, the tug turned about z by theta_tug, each joint's bend about
    z the planar chain's relative angle (phi_1 - theta_tug, phi_j - phi_(j-1)), the tug's
    velocities in its frame; the planar special case every spatial result is tested against."""
    ch, nq, n, L = planar.chain, planar.nq, model.links, model.layout
    q, qd = xp[:nq], xp[nq:2 * nq]
    g = lambda name, v: v[ch.index(name)]  # noqa: E731
    th, thd = g("theta_tug", q), g("theta_tug", qd)
    phi = np.array([g(f"phi_{i}", q) for i in range(1, n + 1)])
    phid = np.array([g(f"phi_{i}", qd) for i in range(1, n + 1)])
    x = np.zeros(model.nx)
    x[L.r_tug] = [g("x_tug", q), g("y_tug", q), 0]
    x[L.q_tug] = [np.cos(th / 2), 0, 0, np.sin(th / 2)]
    alpha, alpha_dot = np.zeros(3 * n), np.zeros(3 * n)
    alpha[2::3], alpha_dot[2::3] = np.diff(np.r_[th, phi]), np.diff(np.r_[thd, phid])
    x[L.alpha], x[L.alpha_dot] = alpha, alpha_dot
    x[L.length], x[L.rate], x[L.acceleration] = g("length", q), g("length", qd), xp[-1]
    x[L.omega_tug] = [0, 0, thd]
    c, s = np.cos(th), np.sin(th)
    vx, vy = g("x_tug", qd), g("y_tug", qd)
    x[L.v_tug] = [c * vx + s * vy, -s * vx + c * vy, 0]
    return x


@memo(16)
def compiled_model(links: int, pieces: int = PIECE_BLOCK) -> SpatialRetractionModel:
    """:func:`spatial_retraction_model` with its ODE compiled to C (casadock.model.compiled: once
    per machine, then loaded from the cache), for the integrators: interpreted, the integration
    takes about ten times as long (51 s against 4.8 s at n = 10:
    benchmarks/bench_spatial_retraction.py).
    Interpreted, with a warning, where there is no compiler or it fails. CVODES' Adams steps
    need no Jacobian, but the integrator asks that one could exist: finite differences stand
    in (never evaluated)."""
    model = spatial_retraction_model(links, pieces)
    if compiler() is None:
        warnings.warn("no C compiler: the spatial retraction's right-hand side is interpreted (about 10x slower)",
                      RuntimeWarning, stacklevel=2)
        return model
    try:
        ode = compile_functions([model.ode], "-O1", options={"enable_fd": True})[0]
    except RuntimeError as exc:
        warnings.warn(f"{exc}; the spatial retraction's right-hand side is interpreted", RuntimeWarning, stacklevel=2)
        return model
    return dataclasses.replace(model, ode=ode)


@dataclass(frozen=True)
class _Bodies:
    """Each frame's bodies summed (index 0 the tug with the stowed probe, n link n with the
    debris): spatial inertia, momentum, Euler-Poincare bias, kinetic energy, in the frame."""

    inertias: list
    momenta: list
    biases: list
    kinetic: list
    # per body: (frame, mass, centre on x, inertia diag (J_p, J, J)) for the centre of mass
    masses: list


def scenario_model(scenario: Scenario) -> SpatialRetractionModel:
    """The spatial retraction model of the scenario's probe: its links, and a profile table as
    long as its profile needs (the uniform probe's, one piece, in the smallest)."""
    return spatial_retraction_model(scenario.probe.links, table_pieces(scenario.probe.profile))


@dataclass(frozen=True)
class ProbeTree:
    """The probe's tree at a state (:func:`probe_tree`): its kinematics and bodies, the joints'
    loads (springs, dampers, structural damping) and the kinetic and elastic energy."""

    chain: _Chain
    bodies: _Bodies
    debris: tuple  # the welded debris' (values, rates, c'')
    taus: list  # each joint's moments: springs, Kelvin-Voigt dampers, structural damping
    kinetic: ca.SX
    elastic: ca.SX
    dissipation: ca.SX  # the structural damping's power [W]


def probe_tree(fns: dict, names: tuple, n: int, pieces: int, p, R_tug, r_tug, twist, alpha, alpha_dot, l, ld, ldd) -> ProbeTree:
    """The tree with the tug's attitude ``R_tug`` (body -> inertial), its centre at ``r_tug``
    and its ``twist`` (omega; v) in its frame, the joints at ``alpha``, ``alpha_dot``, the
    deployed length ``l`` and its rates; ``p`` the model's whole parameter vector."""
    n_gen, n_ser = len(names) + pieces * len(PIECE), series_size(n)
    pg = p[:n_gen]
    ps = pg[:len(names)]  # the generated module's parameters
    h, hd, hdd = l / n, ld / n, ldd / n

    # The bodies' values and rates: (values, rates, c'') each; the links' from the profile.
    properties = link_property_function(n, pieces)
    prop = dict(zip(properties.name_out(), properties(l, ps[names.index("probe.length")], pg[len(names):])))
    links_of = []
    for i in range(n):
        values = ca.vertcat(*(prop[k][i] for k in ("mass", "centre", "inertia", "polar_inertia")))
        slopes = ca.vertcat(*(prop[f"{k}_dl"][i] for k in ("mass", "centre", "inertia", "polar_inertia")))
        links_of.append((values, slopes * ld, prop["centre_dl2"][i] * ld**2 + prop["centre_dl"][i] * ldd))
    tug_mass, tug_inertia, _, _ = fns["bodies"](ps)
    tug = (ca.vertcat(tug_mass, 0, tug_inertia[1, 1], tug_inertia[0, 0]), ca.SX.zeros(4), 0)
    a_root = ps[names.index("tug.probe_offset")]
    stowed = (ca.vertcat(prop["stowed_mass"], a_root, 0, 0), ca.vertcat(prop["stowed_mass_dl"] * ld, 0, 0, 0), 0)
    debris_values, debris_slopes = fns["welded_debris"](h, ps)
    debris = (debris_values, debris_slopes * hd, debris_slopes[1] * hdd)
    frame_bodies = [[tug, stowed]] + [[link] for link in links_of]
    frame_bodies[n].append(debris)

    # The tree's kinematics: joint i's origin slides along frame i-1's x (link 1's root is fixed).
    chain = _Chain([R_tug], [r_tug], [], [], [twist], [], [])
    for i in range(n):
        a_i, ad_i = alpha[3 * i:3 * i + 3], alpha_dot[3 * i:3 * i + 3]
        R_j, S_j, bias_j = fns["joint"](a_i, ad_i)
        offset = ca.vertcat(a_root if i == 0 else h, 0, 0)
        S = ca.vertcat(S_j, ca.SX.zeros(3, 3))
        v_joint, c_joint = ca.mtimes(S, ad_i), ca.vertcat(bias_j, 0, 0, 0)
        if i > 0:
            u_slide, c_slide = fns["sliding_joint"](a_i, ad_i, ca.vertcat(hd, hdd))
            v_joint, c_joint = v_joint + u_slide, c_joint + c_slide
        X = _transform(R_j.T, offset)
        v = ca.mtimes(X, chain.velocities[-1]) + v_joint
        chain.origins.append(chain.origins[-1] + ca.mtimes(chain.rotations[-1], offset))
        chain.rotations.append(ca.mtimes(chain.rotations[-1], R_j))
        chain.transforms.append(X)
        chain.subspaces.append(S)
        chain.velocities.append(v)
        chain.biases.append(_cross_motion(v, v_joint) + c_joint)

    bodies = _Bodies([], [], [], [], [])
    for f, members in enumerate(frame_bodies):
        I_f, h_f, b_f, T_f = 0, 0, 0, 0
        for values, rates, c_ddot in members:
            I_b, h_b, b_b, T_b = fns["growing_body"](chain.velocities[f], values, rates, c_ddot)
            I_f, h_f, b_f, T_f = I_f + I_b, h_f + h_b, b_f + b_b, T_f + T_b
            bodies.masses.append((f, values[0], values[1], ca.diag(ca.vertcat(values[3], values[2], values[2]))))
        bodies.inertias.append(I_f)
        bodies.momenta.append(h_f)
        bodies.biases.append(b_f)
        bodies.kinetic.append(T_f)
    chain.inertias.extend(bodies.inertias)

    # The joints' springs, Kelvin-Voigt dampers and the structural damping per family.
    D = ps[names.index("probe.joint_damping")]
    taus, elastic = [], 0
    for i in range(n):
        joint = ca.vertcat(prop["joint_stiffness"][i], prop["torsional_stiffness"][i], D / h)
        moments, potential = fns["joint_load"](alpha[3 * i:3 * i + 3], alpha_dot[3 * i:3 * i + 3], joint)
        taus.append(moments)
        elastic = elastic + potential
    C_bend = symmetric(series_upper(p[n_gen:n_gen + n_ser], l, n), n, ca.SX(n, n))
    C_twist = symmetric(series_upper(p[n_gen + n_ser:], l, n), n, ca.SX(n, n))
    dissipation = 0
    structural = []
    for axis, C in ((0, C_twist), (1, C_bend), (2, C_bend)):
        rates = alpha_dot[axis::3]
        moment = ca.mtimes(C, rates)
        structural.append(-moment)
        dissipation = dissipation + ca.dot(rates, moment)
    taus = [taus[i] + ca.vertcat(structural[0][i], structural[1][i], structural[2][i]) for i in range(n)]
    return ProbeTree(chain, bodies, debris, taus, sum(bodies.kinetic), elastic, dissipation)


def tree_vibration_energy(tree: ProbeTree) -> ca.SX:
    """E_vib = V + T - |p|^2/(2M) - 1/2 H_c^T I_c^-1 H_c [J] (module docstring), with the
    momenta and the rigid motion's share."""
    chain, bodies = tree.chain, tree.bodies
    linear, angular = _momenta(tree)
    mass, moment = 0, ca.SX.zeros(3)
    centres = []
    for f, m_b, c_b, J_b in bodies.masses:
        centre = chain.origins[f] + ca.mtimes(chain.rotations[f], ca.vertcat(c_b, 0, 0))
        centres.append((m_b, centre, ca.mtimes([chain.rotations[f], J_b, chain.rotations[f].T])))
        mass, moment = mass + m_b, moment + m_b * centre
    G = moment / mass
    I_c = ca.SX.zeros(3, 3)
    for m_b, centre, J_world in centres:
        d = centre - G
        I_c = I_c + J_world + m_b * (ca.dot(d, d) * ca.SX.eye(3) - ca.mtimes(d, d.T))
    H_c = angular - ca.cross(G, linear)
    return tree.elastic + tree.kinetic - ca.dot(linear, linear) / (2 * mass) - ca.dot(H_c, ca.solve(I_c, H_c)) / 2


def _momenta(tree: ProbeTree) -> tuple:
    """Linear [kg m/s] and angular momentum about the origin [kg m^2/s], inertial."""
    linear, angular = ca.SX.zeros(3), ca.SX.zeros(3)
    for R, o, h_f in zip(tree.chain.rotations, tree.chain.origins, tree.bodies.momenta):
        l_world = ca.mtimes(R, h_f[3:])
        linear = linear + l_world
        angular = angular + ca.mtimes(R, h_f[:3]) + ca.cross(o, l_world)
    return linear, angular


def actuator_force(tree: ProbeTree, x, xdot, l, ld) -> ca.SX:
    """The actuator's force [N], the l-row of Lagrange's equations from the tree's T and V,
    F = d/dt(dT/dl') - dT/dl + dV/dl, along xdot (the state's rate, x holding l and l')."""
    return ca.jtimes(ca.jacobian(tree.kinetic, ld), x, xdot) - ca.jacobian(tree.kinetic, l) + ca.jacobian(tree.elastic, l)


def mid_point(tree: ProbeTree, n: int, l) -> tuple:
    """The probe's middle (arc length l/2) [m] and the probe's mean direction (unit)."""
    chain = tree.chain
    j = (n + 1) // 2
    h = l / n
    mid = chain.origins[j] + ca.mtimes(chain.rotations[j], ca.vertcat(l / 2 - (j - 1) * h, 0, 0))
    mean = sum(ca.mtimes(R, ca.DM([1, 0, 0])) for R in chain.rotations[1:])
    return mid, mean / ca.norm_2(mean)


def generated_functions() -> tuple[dict, tuple]:
    g, r = spatial_module(), spatial_retraction_module()
    fns = {name: getattr(g, name)() for name in g.FUNCTIONS}
    fns.update({name: getattr(r, name)() for name in r.FUNCTIONS})
    return fns, tuple(name for name, _ in g.PARAMETERS)


@memo(16)
def spatial_retraction_model(links: int, pieces: int = PIECE_BLOCK) -> SpatialRetractionModel:
    """The spatial retraction model with ``links`` links, its probe given as a profile table of
    ``pieces`` pieces (SX functions, interpreted)."""
    fns, names = generated_functions()
    n = links
    layout = RetractionLayout(n)
    n_gen, n_ser = len(names) + pieces * len(PIECE), series_size(n)
    x = ca.SX.sym("x", layout.size)
    u = ca.SX.sym("u", 4)
    p = ca.SX.sym("p", n_gen + 2 * n_ser)
    pg = p[:n_gen]
    l, ld, ldd = x[layout.length], x[layout.rate], x[layout.acceleration]
    h = l / n
    R_tug, q_tug_rate = fns["attitude"](x[layout.q_tug], x[layout.omega_tug])
    tree = probe_tree(fns, names, n, pieces, p, R_tug, x[layout.r_tug], ca.vertcat(x[layout.omega_tug], x[layout.v_tug]),
                      x[layout.alpha], x[layout.alpha_dot], l, ld, ldd)
    chain, bodies, debris = tree.chain, tree.bodies, tree.debris
    kinetic, elastic, dissipation, taus = tree.kinetic, tree.elastic, tree.dissipation, tree.taus
    alpha = x[layout.alpha]

    forces = list(bodies.biases)
    torque = u[1:4]
    forces[0] = forces[0] - ca.vertcat(torque, 0, 0, 0)
    a_tug, alpha_ddot = articulated(chain, forces, taus)
    xdot = ca.vertcat(ca.mtimes(R_tug, x[layout.v_tug]), q_tug_rate, x[layout.alpha_dot], ld, a_tug, alpha_ddot, ldd,
                      u[0])

    force = actuator_force(tree, x, xdot, l, ld)
    power = force * ld + ca.dot(torque, x[layout.omega_tug])

    linear, angular = _momenta(tree)
    vibration = tree_vibration_energy(tree)

    # The probe's middle and its acceleration across the probe's mean direction.
    mid, e = mid_point(tree, n, l)
    a_mid = ca.jtimes(ca.jtimes(mid, x, xdot), x, xdot)
    transverse = ca.norm_2(a_mid - ca.dot(a_mid, e) * e)

    # The frozen chain's matrices over the velocities (omega_tug, v_tug, alpha_dot).
    w = x[layout.velocities[0]:layout.rate]
    M_chain = ca.hessian(kinetic, w)[0]
    K_chain = ca.SX.zeros(w.size1(), w.size1())
    K_chain[6:, 6:] = ca.hessian(elastic, alpha)[0]

    # The latch: the docking state's momenta (chain velocities in x, the debris' twist about
    # link n's origin in its frame) projected on the welded motions (l' = 0).
    twist = ca.SX.sym("twist", 6)
    J_frames = [ca.jacobian(v, w) for v in chain.velocities]
    chain_inertia = list(bodies.inertias)
    I_debris = fns["growing_body"](chain.velocities[n], *debris)[0]
    chain_inertia[n] = chain_inertia[n] - I_debris
    M_latch = sum(ca.mtimes([J.T, I_f, J]) for J, I_f in zip(J_frames, bodies.inertias))
    g_latch = sum(ca.mtimes([J.T, I_f, v]) for J, I_f, v in zip(J_frames, chain_inertia, chain.velocities))
    g_latch = g_latch + ca.mtimes([J_frames[n].T, I_debris, twist])

    tip = chain.origins[n] + ca.mtimes(chain.rotations[n], ca.vertcat(h, 0, 0))
    debris_centre = chain.origins[n] + ca.mtimes(chain.rotations[n], ca.vertcat(debris[0][1], 0, 0))
    rows = ca.vertcat(ca.fabs(transverse), ca.fabs(force), vibration)
    xup, xp = [x, u, p], [x, p]
    return SpatialRetractionModel(
        links=n,
        pieces=pieces,
        layout=layout,
        parameter_names=names,
        ode=ca.Function("spatial_retraction_ode", xup, ca.cse([xdot, power, dissipation]), ["x", "u", "p"],
                        ["xdot", "power", "dissipation"]),
        signals=ca.Function("spatial_retraction_signals", xup, [ca.cse(rows)], ["x", "u", "p"], ["signals"]),
        outputs=ca.Function("spatial_retraction_outputs", xup, [force, a_mid, a_tug[:3], taus[0]], ["x", "u", "p"],
                            ["force", "mid_acceleration", "tug_angular_acceleration", "root_moment"]),
        energy=ca.Function("spatial_retraction_energy", xp, [kinetic, elastic], ["x", "p"], ["kinetic", "elastic"]),
        momentum=ca.Function("spatial_retraction_momentum", xp, [linear, angular], ["x", "p"], ["linear", "angular"]),
        vibration_energy=ca.Function("spatial_retraction_vibration", xp, [vibration], ["x", "p"], ["E_vib"]),
        blocks=ca.Function("spatial_retraction_blocks", [x, pg], [M_chain, K_chain], ["x", "p"], ["M", "K"]),
        latch=ca.Function("spatial_retraction_latch", [x, pg, twist], [M_latch, g_latch], ["x", "p", "twist"],
                          ["M", "g"]),
        geometry=ca.Function("spatial_retraction_geometry", xp, [ca.horzcat(*chain.origins[1:], tip), debris_centre,
                                                                 chain.rotations[n]], ["x", "p"],
                             ["probe", "debris_centre", "debris_rotation"]),
    )
