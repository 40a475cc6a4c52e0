"""The latch: a docking-stage state mapped onto the welded retraction model."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np

from ..params import ParameterError
from .chain import PROFILED_RETRACTION, PlanarModel, chain_model
from .driven import RetractionModel


def latched_state(model: RetractionModel, p: np.ndarray, docking_x: np.ndarray,
                  docking: tuple[PlanarModel, np.ndarray] | None = None) -> np.ndarray:
    """Map a docking-stage state (the tip at the throat) onto the welded retraction model.

    Positions: tug and links as they are; the debris placed by the weld (its axis along link n,
    centre ``d_throat`` beyond the tip), which moves it by the docking's small misalignment.
    Velocities: a perfectly plastic latch, the generalised momentum projected onto the welded
    motions, qd_r = (J' M_d J)^-1 J' M_d qd_d with J = d q_docking / d q_retraction, which
    conserves linear and angular momentum (rigid motions lie in J's range). The length is held
    (l' = 0). Retraction ``probe.length`` must equal the docking one (all deployed).
    ``docking``: the docking chain and its parameter vector (default: the uniform docking chain,
    whose parameters are the uniform retraction chain's; the profiled probe's needs its own)."""
    if model.chain.configuration not in ("retraction", PROFILED_RETRACTION):
        raise ParameterError("the latched start needs the welded configuration 'retraction'")
    links = model.chain.links
    dock, p_dock = docking if docking is not None else (chain_model("docking", links), model.generated(p))
    nd, nr = dock.nq, model.nq
    il = model.length_index
    names = model.chain.parameter_names
    qr = ca.SX.sym("qr", nr)
    p = model.generated(p)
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
    q_r[il] = model.parameter(p, "probe.length")
    q_d, J = (np.asarray(v) for v in to_docking(q_r, p))
    J = np.delete(J, il, axis=1)  # the length is held
    Md = np.asarray(dock["mass_matrix"](q_d.ravel(), p_dock))
    qd_r = np.linalg.solve(J.T @ Md @ J, J.T @ Md @ docking_x[nd:])
    x = np.zeros(model.nx)
    x[:nr] = q_r
    x[nr:2 * nr][model.free] = qd_r
    return x



def spatial_latched_state(model, p: np.ndarray, docking, p_docking: np.ndarray, docking_x: np.ndarray) -> np.ndarray:
    """Map a spatial docking state (the tip at the throat; casadock.model.spatial) onto the
    welded spatial retraction model (casadock.model.spatial_retraction), as the planar latch:

    positions: the tug and the joints as they are, all of the probe deployed; the debris placed
    by the weld, its axis along link n and its centre ``nozzle.throat_distance`` beyond the tip
    (its roll about its axis is immaterial: it is axisymmetric). Velocities: a perfectly
    plastic latch, the welded motions' velocities w = (omega_tug, v_tug, alpha') that keep the
    generalised momentum, (J^T M J) w = J^T M (docking velocities), with the debris' angular
    velocity and its centre's velocity (inertial) carried over to where the weld puts it;
    linear momentum is kept exactly, angular momentum changes by the debris' displacement.
    The length is held (l' = 0)."""
    DL, RL = docking.layout, model.layout
    x = np.zeros(model.nx)
    x[RL.r_tug], x[RL.q_tug], x[RL.alpha] = docking_x[DL.r_tug], docking_x[DL.q_tug], docking_x[DL.alpha]
    x[RL.length] = model.parameter(p, "probe.length")
    x[RL.velocities] = docking_x[DL.omega_tug.start:DL.alpha_dot.stop]
    points, centre, R_n = (np.asarray(v) for v in model.geometry(x, p))
    origin = points[:, model.links - 1]  # link n's root-side joint
    R_d = np.asarray(docking.geometry(docking_x, p_docking)[1])
    omega = R_d @ docking_x[DL.omega_debris]
    v_origin = R_d @ docking_x[DL.v_debris] + np.cross(omega, origin - centre.ravel())
    twist = np.r_[R_n.T @ omega, R_n.T @ v_origin]
    M, g = (np.asarray(v) for v in model.latch(x, np.asarray(p)[:model.n_generated], twist))
    x[RL.velocities] = np.linalg.solve(M, g.ravel())
    return x
