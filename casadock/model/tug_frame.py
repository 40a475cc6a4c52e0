"""The spatial retraction in the tug's frame: the model the retraction OCP transcribes.

Nothing in the spatial retraction depends on the tug's pose (no gravity, no field, the tip
welded): the motion is a system in the generalised velocities and the probe's shape alone. In
the tug's frame its coordinates are

    q   = (theta (6), alpha_1 .. alpha_n, l),   q' = (omega_tug, v_tug, alpha_1' .. alpha_n', l'),
    q'' = (omega_tug', v_tug', alpha'', l''),

the twist (omega; v) the tug's in its own frame, as in the spatial model's state
(casadock.model.spatial_retraction), and its rate the tug's spatial acceleration in that frame.
theta stands for the tug's pose: a quasi-coordinate whose rate is the twist, which enters no
equation (:attr:`TugFrameModel.quasi_coordinates`: the OCP holds it at its start and gives it no
continuity rows; with them, its six columns per node without curvature made IPOPT's linear
solves several times slower). So the planar OCP's
transcription (casadock.ocp.transcription: x = (q, q', l''), the r-rows of the implicit
equations of motion at the collocation points) takes this model as it takes the planar one.

``residual(q, q', q'', p, tau)``: the recursive Newton-Euler algorithm (Featherstone, Rigid Body
Dynamics Algorithms, 2008, ch. 5) on the spatial model's tree: a_i = X_i a_(i-1) + S_i alpha_i''
+ c_i outwards, f_i = I_i a_i + b_i (the growing bodies' Euler-Poincare bias), and inwards
f_(i-1) += X_i^T f_i; its rows are the base's f_0 less the tug's torque (6) and each joint's
S_i^T f_i - tau_i (3 each): linear in q'', no linear system, O(n) operations. It is zero on the
spatial model's motion (tested against its articulated-body ODE).

``mid_acceleration``: |the middle's acceleration across the probe's mean direction| [m/s^2]
smoothed as sqrt(|a_perp|^2 + EPS^2), EPS = :data:`EPS` (the bound |a| <= a_max needs second
derivatives, which |.| lacks at zero), the middle's inertial acceleration in the tug's axes:
a = v' + omega' x r + omega x (v + omega x r + 2 r') + r'', r the middle relative to the tug's
centre.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..memo import memo
from .damping import series_size
from .profile_links import PIECE, PIECE_BLOCK
from .spatial import articulated
from .spatial_retraction import (SpatialRetractionModel, actuator_force, generated_functions, mid_point, probe_tree,
                                 spatial_retraction_model, tree_vibration_energy)

#: m/s^2: the smoothing of |a_mid| (module docstring), a thousandth of the retraction's peaks
EPS = 1e-3


@dataclass(frozen=True)
class TugFrameModel:
    """CasADi functions (SX) of the spatial retraction in the tug's frame (module docstring),
    the interface of casadock.model.RetractionModel that the OCP uses: ``residual(q, q', q'',
    p, tau)`` (tau [N m] about the tug's three axes), ``vibration_energy(q, q', p)`` [J],
    ``mid_acceleration(q, q', q'', p)`` [m/s^2], ``accelerations(x, u, p) -> (q'', F)`` (the
    articulated-body algorithm's, u = (jerk, tau), F the actuator's force [N]) and
    ``mass_diagonal(x, p)`` (the chain's mass matrix's diagonal over q' but l')."""

    spatial: SpatialRetractionModel
    residual: ca.Function
    vibration_energy: ca.Function
    mid_acceleration: ca.Function
    accelerations: ca.Function
    mass_diagonal: ca.Function

    torque_axes = 3
    quasi_coordinates = tuple(range(6))  # theta: no equation reads it (module docstring)
    configuration = "spatial_retraction"

    @property
    def links(self) -> int:
        return self.spatial.links

    @property
    def identity(self) -> tuple:
        """What the OCP's functions are built once for (casadock.ocp.transcription)."""
        return (self.configuration, self.links, self.spatial.pieces)

    @property
    def nq(self) -> int:
        return 7 + 3 * self.links

    @property
    def nx(self) -> int:
        return 2 * self.nq + 1

    @property
    def length_index(self) -> int:
        return self.nq - 1

    @property
    def rate_index(self) -> int:
        return 2 * self.nq - 1

    @property
    def acceleration_index(self) -> int:
        return 2 * self.nq

    @property
    def free(self) -> list[int]:
        return list(range(self.nq - 1))

    @property
    def n_parameters(self) -> int:
        return self.spatial.n_parameters

    def parameter(self, p: np.ndarray, name: str) -> float:
        return self.spatial.parameter(p, name)

    def row_scale(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """1 / |M_rr| at x: the residual's rows in units of the mass matrix's diagonal."""
        return 1.0 / np.abs(np.asarray(self.mass_diagonal(x, p)).ravel())

    def reduced(self, X: np.ndarray) -> np.ndarray:
        """The spatial model's states X (rows, casadock.model.spatial_retraction.RetractionLayout)
        in this model's: the pose dropped, theta = 0."""
        X = np.atleast_2d(np.asarray(X, float))
        L = self.spatial.layout
        out = np.zeros((len(X), self.nx))
        out[:, 6:self.nq] = X[:, L.alpha.start:L.length + 1]
        out[:, self.nq:] = X[:, L.positions:]
        return out

    def in_space(self, x: np.ndarray, pose: np.ndarray) -> np.ndarray:
        """This model's state ``x`` as the spatial model's, the tug's pose (r_tug, q_tug) that
        of the spatial state ``pose``."""
        L = self.spatial.layout
        out = np.array(pose, float)
        out[L.alpha.start:L.length + 1] = x[6:self.nq]
        out[L.positions:] = x[self.nq:]
        return out


@memo(16)
def tug_frame_model(links: int, pieces: int = PIECE_BLOCK) -> TugFrameModel:
    """The spatial retraction in the tug's frame for ``links`` links and a profile table of
    ``pieces`` pieces (module docstring)."""
    fns, names = generated_functions()
    n = links
    nq = 7 + 3 * n
    q, qd, qdd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq), ca.SX.sym("qdd", nq)
    p = ca.SX.sym("p", len(names) + pieces * len(PIECE) + 2 * series_size(n))
    tau = ca.SX.sym("tau", 3)
    alpha, l = q[6:6 + 3 * n], q[nq - 1]
    twist, alpha_dot, ld = qd[:6], qd[6:6 + 3 * n], qd[nq - 1]
    a_tug, alpha_ddot, ldd = qdd[:6], qdd[6:6 + 3 * n], qdd[nq - 1]
    tree = probe_tree(fns, names, n, pieces, p, ca.SX.eye(3), ca.SX.zeros(3), twist, alpha, alpha_dot, l, ld, ldd)
    chain = tree.chain

    # Newton-Euler: outwards the accelerations and the bodies' forces, inwards the joints' rows
    forces = [ca.mtimes(I, a) + b for I, a, b in zip(chain.inertias, _accelerations(chain, a_tug, alpha_ddot),
                                                      tree.bodies.biases)]
    rows = [None] * n
    for i in reversed(range(n)):
        rows[i] = ca.mtimes(chain.subspaces[i].T, forces[i + 1]) - tree.taus[i]
        forces[i] = forces[i] + ca.mtimes(chain.transforms[i].T, forces[i + 1])
    residual = ca.vertcat(forces[0] - ca.vertcat(tau, 0, 0, 0), *rows)

    mid, e = mid_point(tree, n, l)  # in the tug's frame, relative to its centre
    w, wd = ca.vertcat(q, qd), ca.vertcat(qd, qdd)
    r_dot = ca.jtimes(mid, q, qd)
    r_ddot = ca.jtimes(r_dot, w, wd)
    omega, v, omega_dot, v_dot = twist[:3], twist[3:], a_tug[:3], a_tug[3:]
    a_mid = v_dot + ca.cross(omega_dot, mid) + ca.cross(omega, v + ca.cross(omega, mid) + 2 * r_dot) + r_ddot
    across = a_mid - ca.dot(a_mid, e) * e
    smooth = ca.sqrt(ca.dot(across, across) + EPS**2)

    # the articulated-body algorithm on the same tree, for the warm start's accelerations
    x, u = ca.SX.sym("x", 2 * nq + 1), ca.SX.sym("u", 4)
    tree_x = probe_tree(fns, names, n, pieces, p, ca.SX.eye(3), ca.SX.zeros(3), x[nq:nq + 6], x[6:6 + 3 * n],
                        x[nq + 6:nq + 6 + 3 * n], x[nq - 1], x[2 * nq - 1], x[2 * nq])
    biases = list(tree_x.bodies.biases)
    biases[0] = biases[0] - ca.vertcat(u[1:4], 0, 0, 0)
    a0, add = articulated(tree_x.chain, biases, tree_x.taus)
    qdd_x = ca.vertcat(a0, add, x[2 * nq])
    force = actuator_force(tree_x, x, ca.vertcat(x[nq:2 * nq], qdd_x, u[0]), x[nq - 1], x[2 * nq - 1])
    velocities = x[nq:2 * nq - 1]
    diagonal = ca.diag(ca.hessian(tree_x.kinetic, velocities)[0])

    qs = [q, qd, qdd, p]
    return TugFrameModel(
        spatial=spatial_retraction_model(links, pieces),
        residual=ca.Function("tug_frame_residual", [q, qd, qdd, p, tau], [residual], ["q", "qd", "qdd", "p", "tau"],
                             ["residual"]),
        vibration_energy=ca.Function("tug_frame_vibration", [q, qd, p], [tree_vibration_energy(tree)], ["q", "qd", "p"],
                                     ["E_vib"]),
        mid_acceleration=ca.Function("tug_frame_mid_acceleration", qs, [smooth], ["q", "qd", "qdd", "p"], ["a_mid"]),
        accelerations=ca.Function("tug_frame_accelerations", [x, u, p], [qdd_x, force], ["x", "u", "p"],
                                  ["qdd", "force"]),
        mass_diagonal=ca.Function("tug_frame_mass_diagonal", [x, p], [diagonal], ["x", "p"], ["diagonal"]),
    )


def _accelerations(chain, a_tug, alpha_ddot) -> list:
    """Each body's spatial acceleration in its frame, outwards from the tug's a_tug."""
    out = [a_tug]
    for i, (X, S, c) in enumerate(zip(chain.transforms, chain.subspaces, chain.biases)):
        out.append(ca.mtimes(X, out[-1]) + ca.mtimes(S, alpha_ddot[3 * i:3 * i + 3]) + c)
    return out

