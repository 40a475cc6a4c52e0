"""The frozen-length retraction chain linearised at the straight probe: its mass and stiffness
matrices, elastic modes, the structural damping that gives them a damping ratio (the model's
parameter vector), pure-mode states, and the projection of a state onto its slow modes."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np

from ..params import ParameterError, Scenario, label
from .damping import damping_ratio, eigenproblem, joint_damping, rigid_modes, series, series_size
from .driven import RetractionModel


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
    x = straight_state(model, length)
    free = model.free
    M, K = model.chain.linearised(model.generated(p), x[: model.nq], free)
    return M, K, free


def chain_modes(model: RetractionModel, p: np.ndarray, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Elastic angular frequencies [rad/s] and mass-normalised mode shapes (columns, over the
    free coordinates) of the frozen-length chain; the rigid modes (3 welded, 4 pinned) dropped."""
    M, K, _ = linearised(model, p, length)
    w2, V, L = eigenproblem(M, K)
    rigid = rigid_modes(M, model.chain.links)
    # every shape back-substituted at once, then the elastic ones kept (joint_damping solves
    # for the elastic ones alone: LAPACK's blocking makes the two differ in the last bits, and
    # the OCP's start from the latched state is measured with these)
    return np.sqrt(np.maximum(w2[rigid:], 0.0)), np.linalg.solve(L.T, V)[:, rigid:]


def retraction_parameters(model: RetractionModel, scenario: Scenario, shortest: float | None = None,
                          ratio: float | None = None) -> np.ndarray:
    """The model's parameter vector ``p``: the scenario's numbers (SI) and the damping series
    that gives every elastic mode of the frozen-length chain the damping ratio ``ratio``
    (default ``probe.damping_ratio``, else the retraction stage's), fitted over deployed
    lengths [``shortest``, ``probe.length``] (default shortest: a quarter of the probe)."""
    p = model.chain.parameter_vector(scenario)
    ratio = damping_ratio(scenario, "retraction") if ratio is None else ratio
    longest = scenario.probe.length
    shortest = longest / 4 if shortest is None else min(shortest, longest)
    if ratio == 0:
        d = np.r_[shortest, longest, np.zeros(series_size(model.chain.links) - 2)]
    else:
        B = model.chain.joints[:, model.free]
        d = series(lambda L: joint_damping(*linearised(model, p, L)[:2], B, ratio), model.chain.links,
                   shortest, longest)
    return np.concatenate([p, d])


#: The largest angle [rad] a pure mode's start may turn the tug or a link by: a mode is a small
#: vibration about the straight probe; far beyond a radian the chain folds over and the linear
#: shape means nothing (at 1e300 J the integrator crawled for minutes).
MAX_MODE_ANGLE = 1.0


def mode_state(model: RetractionModel, p: np.ndarray, length: float, energy: float, mode: int = 1) -> np.ndarray:
    """Pure elastic ``mode`` of the frozen-length chain at rest with vibration energy
    ``energy`` [J] (linear: E = A^2 omega^2 / 2 for the mass-normalised shape). ParameterError
    if it would turn an angle by more than :data:`MAX_MODE_ANGLE`."""
    omega, shapes = chain_modes(model, p, length)
    x = straight_state(model, length)
    unit = math.sqrt(2.0) / omega[mode - 1] * shapes[:, mode - 1]  # the shape at 1 J
    angles = [i for i, f in enumerate(model.free) if model.chain.coordinates[f].startswith(("theta", "phi"))]
    largest = float(np.max(np.abs(unit[angles])))
    highest = (MAX_MODE_ANGLE / largest) ** 2  # J: the angles grow as sqrt(E)
    if not energy <= highest:
        raise ParameterError(f"{label('mode_energy', '--mode-energy')} = {energy:g} J is out of range: must be > 0 "
                             f"and <= {highest:.4g} J here, where the mode turns a link by {MAX_MODE_ANGLE:g} rad "
                             f"(a mode is a small vibration; {energy:g} J would turn it by "
                             f"{largest * math.sqrt(energy):.3g} rad)")
    x[model.free] += math.sqrt(2 * energy) / omega[mode - 1] * shapes[:, mode - 1]
    return x



def slow_part(model: RetractionModel, p: np.ndarray, x: np.ndarray, keep: int = 2) -> np.ndarray:
    """``x`` without its elastic modes above the first ``keep``: the deformation from the
    straight probe along the tug's axis, in the tug's axes, is expanded in the frozen-length
    modes (linear, mass-orthonormal: eta = S' M delta) and the higher modes' part removed from
    the coordinates and the speeds; the rigid motion (translation, spin) is left as it is.
    What the retraction OCP starts from when the state carries link modes its grid cannot
    resolve (the latched state: docs/retraction.md)."""
    nq, il, free = model.nq, model.length_index, model.free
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
    p = model.generated(p)
    lin, H = model.chain["momentum"](q_new, qs, p)
    mom = ca.Function("momentum", [qs], [ca.vertcat(lin, H)])
    target = np.concatenate([np.asarray(v).ravel() for v in model.chain["momentum"](q, qd, p)])
    A = np.column_stack([np.asarray(mom(rigid[:, k])).ravel() for k in range(3)])
    qd_new = qd_new + rigid @ np.linalg.solve(A, target - np.asarray(mom(qd_new)).ravel())
    out[:nq], out[nq:2 * nq] = q_new, qd_new
    return out
