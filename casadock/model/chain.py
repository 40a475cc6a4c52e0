"""The planar model of one configuration: a generated module's CasADi functions and the ODE assembled
from them (derivation/chain.py derives them; the spatial model is casadock.model.spatial)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import casadi as ca
import numpy as np

from ..memo import memo
from ..params import Scenario
from .cache import generated_module
from .damping import damping_function, joint_damping, triangle, upper
from .links import LinkProperties, link_properties

#: The profiled docking chain's configuration (derivation/profiled.py; derivation/fingerprint.py
#: names it too, for the cache): per-link masses, centres and inertias and per-joint springs and
#: dampers as parameters.
PROFILED = "docking_profiled"
#: The profiled retraction chain's configuration (derivation/profiled_retraction.py): per-link
#: values of the deployed length and their d/dl as parameters, which the runtime model
#: (:func:`profiled_retraction_chain`) evaluates from the profile at the state's length.
PROFILED_RETRACTION = "retraction_profiled"
#: The profiled retraction model's own parameters beside the generated scalars: the joint
#: dampers' D [N m s] (d_j = D/h, the uniform chain's rule) and a floor D/EJ [s] on them
#: relative to the springs (d_j >= it k_j: RetractionModel.with_joint_damping).
PROFILED_DAMPING = ("probe.joint_damping", "model.kelvin_voigt")
#: The profiled retraction chain's function (q, qd, p) -> (M, F) (:func:`profiled_retraction_chain`).
DYNAMICS = "mass_matrix_and_forces"


@dataclass(frozen=True)
class PlanarModel:
    """The CasADi functions of one configuration and link count, plus the ODE assembled from them.

    State ``x = (q, qd)``; the ODE is ``x' = (qd, M(q, p)^-1 (F(q, qd, p) + Q_d(qd, c)))``, the
    linear system solved by LDL factorisation at each evaluation (CasADi's ``ldl``/``ldl_solve``
    unrolled into the SX function: the operations of its numerical LDL, in the same order, and
    common subexpressions of M, F and the factorisation shared), never inverted symbolically; Q_d
    is the structural damping of joint damping matrix C_j, ``c`` its upper triangle
    (casadock.model.damping). ``joints`` is B, the joint angles psi = B q.

    ``outputs`` (the docking configuration; else None) is (x, p, c) -> the per-point outputs of a
    docking simulation, :data:`OUTPUT_ROWS` rows: the tip (s, zeta) in the debris frame, the
    contact's gap, gap rate and normal force at the upper and lower wall, the tug's angular
    acceleration and the moment of the root joint (``joint_moments``' first row), one SX
    function so that the four share their subexpressions.
    """

    configuration: str
    links: int
    coordinates: tuple[str, ...]
    parameter_names: tuple[str, ...]
    functions: dict[str, ca.Function]
    ode: ca.Function  # (x, p, c) -> xdot
    accelerations: ca.Function  # (x, p, c) -> qdd
    joints: np.ndarray  # B (links x nq)
    damping: ca.Function  # (qd, c) -> (Q_d, P_d)
    outputs: ca.Function | None = None  # (x, p, c) -> OUTPUT_ROWS (class docstring)

    @property
    def nq(self) -> int:
        return len(self.coordinates)

    @property
    def pieces(self) -> int:
        """The profile table's pieces of the profiled retraction chain (casadock.model.profile_links); 0 otherwise."""
        return sum(name.endswith(".s0") and name.startswith("profile.piece_") for name in self.parameter_names)

    @property
    def nx(self) -> int:
        return 2 * self.nq

    @property
    def n_c(self) -> int:
        """The size of the ODE's structural damping input c."""
        return self.damping.size1_in(1)

    def contact_rows(self, X, p) -> list:
        """The gap, gap rate and normal force rows (upper and lower wall each) of the states X
        (columns, docking configuration)."""
        return list(self["contact"].map(X.size2())(X[:self.nq, :], X[self.nq:, :], p))

    def invariants(self, X, p) -> list:
        """Rows kinetic, elastic and contact energy, linear momentum (px, py) and angular
        momentum about the origin of the states X (columns)."""
        K = X.size2()
        q, qd = X[:self.nq, :], X[self.nq:, :]
        return [*self["energy"].map(K)(q, qd, p), *self["momentum"].map(K)(q, qd, p)]

    def index(self, coordinate: str) -> int:
        return self.coordinates.index(coordinate)

    def parameter_vector(self, scenario: Scenario, links: LinkProperties | None = None) -> np.ndarray:
        """``p`` in the generated order, from a scenario (SI units throughout). The profiled
        configuration's per-link and per-joint entries come from ``links`` (default: the
        scenario's probe cut into this model's links, casadock.model.links), its joint dampers
        D/h each, D = ``probe.joint_damping``: the uniform chain's rule (docs/design.md)."""
        if self.configuration == PROFILED_RETRACTION:
            from .profile_links import profile_table

            table = profile_table(scenario, self.pieces)
            named = [0.0 if name == PROFILED_DAMPING[1] else float(scenario.value(name))
                     for name in self.parameter_names[:len(self.parameter_names) - len(table)]]
            return np.concatenate([named, table])
        if self.configuration != PROFILED:
            return np.array([float(scenario.value(name)) for name in self.parameter_names])
        links = links or link_properties(scenario, scenario.probe.length, self.links)
        damping = np.full(self.links, scenario.probe.joint_damping / links.length)
        per = {"link_{}.mass": links.mass, "link_{}.centre": links.centre, "link_{}.inertia": links.inertia,
               "joint_{}.stiffness": links.joint_stiffness, "joint_{}.damping": damping}
        values = {name.format(i + 1): float(v[i]) for name, v in per.items() for i in range(self.links)}
        return np.array([values[name] if name in values else float(scenario.value(name))
                         for name in self.parameter_names])

    def __getitem__(self, name: str) -> ca.Function:
        return self.functions[name]

    @cached_property
    def stiffness(self) -> ca.Function:
        """(q, qd, p) -> K = -dF/dq, the parameters symbolic: built once per model rather than
        per call (the same operations, so the same bits, as with ``p`` substituted first)."""
        q, qd = ca.SX.sym("q", self.nq), ca.SX.sym("qd", self.nq)
        p = ca.SX.sym("p", self["forces"].size1_in(2))
        return ca.Function("K", [q, qd, p], [-ca.jacobian(self["forces"](q, qd, p), q)])

    def linearised(self, p: np.ndarray, q0: np.ndarray, free: list[int]) -> tuple[np.ndarray, np.ndarray]:
        """Mass and stiffness matrices [SI] linearised at ``q0`` at rest, over the coordinates
        ``free`` (K = -dF/dq, symmetrised)."""
        K = np.asarray(self.stiffness(q0, np.zeros(self.nq), p))[np.ix_(free, free)]
        M = np.asarray(self["mass_matrix"](q0, p))[np.ix_(free, free)]
        return M, (K + K.T) / 2

    def damping_input(self, p: np.ndarray, q0: np.ndarray, ratio: float) -> np.ndarray:
        """``c`` of the ODE: C_j's upper triangle giving every elastic mode of the chain
        linearised at the straight state ``q0`` the damping ratio ``ratio``
        (casadock.model.damping; zero for ratio 0)."""
        n = self.joints.shape[0]
        if ratio == 0:
            return np.zeros(triangle(n))
        free = list(range(self.nq))
        M, K = self.linearised(p, q0, free)
        return upper(joint_damping(M, K, self.joints, ratio))


#: The rows of PlanarModel.outputs: tip (s, zeta), gap, gap rate, normal force (upper and lower
#: wall each), the tug's angular acceleration, the root joint's moment.
TIP, GAP, GAP_RATE, FORCE, ALPHA, ROOT = slice(0, 2), slice(2, 4), slice(4, 6), slice(6, 8), 8, 9
OUTPUT_ROWS = 10


@memo(32)
def chain_model(configuration: str, links: int) -> PlanarModel:
    """The model of ``configuration`` with ``links`` links, its functions SX (interpreted; the
    docking simulation compiles the whole functions it evaluates, casadock.simulate.docking)."""
    module = generated_module(configuration, links)
    functions = {name: getattr(module, name)() for name in module.FUNCTIONS}
    coordinates = tuple(c for c, _ in module.COORDINATES)
    B = _joint_map(functions["joint_moments"], coordinates, len(module.PARAMETERS))
    return _assembled(configuration, links, coordinates, tuple(n for n, _ in module.PARAMETERS), functions, B)


@memo(16)
def profiled_retraction_chain(links: int, pieces: int) -> PlanarModel:
    """The profiled retraction chain (derivation/profiled_retraction.py) with its per-link
    values evaluated from a profile table of ``pieces`` pieces at the state's deployed length
    (casadock.model.profile_links.link_property_function): every function takes
    p = (the generated scalars, :data:`PROFILED_DAMPING`, the table) in place of the generated
    per-link parameters, so that the models built on a PlanarModel use it as they use the
    uniform chain."""
    from .profile_links import PIECE, link_property_function

    module = generated_module(PROFILED_RETRACTION, links)
    raw = {name: getattr(module, name)() for name in module.FUNCTIONS}
    coordinates = tuple(c for c, _ in module.COORDINATES)
    generated = tuple(n for n, _ in module.PARAMETERS)
    B = _joint_map(raw["joint_moments"], coordinates, len(generated))
    scalars = tuple(n for n in generated if not n.startswith(("link_", "joint_", "stowed.")))
    names = scalars + PROFILED_DAMPING + tuple(f"profile.piece_{k}.{c}" for k in range(pieces) for c in PIECE)
    q, qd = ca.SX.sym("q", len(coordinates)), ca.SX.sym("qd", len(coordinates))
    p = ca.SX.sym("p", len(names))
    n_s = len(scalars)
    D, kelvin_voigt = p[n_s], p[n_s + 1]
    length = q[coordinates.index("length")]
    v = link_property_function(links, pieces)(length=length, probe_length=p[scalars.index("probe.length")],
                                              table=p[n_s + 2:])
    damper = ca.fmax(D * links / length, kelvin_voigt * v["joint_stiffness"])
    per = [v["mass"], v["mass_dl"], v["centre"], v["centre_dl"], v["centre_dl2"], v["inertia"], v["inertia_dl"],
           v["joint_stiffness"], v["joint_stiffness_dl"], damper, v["stowed_mass"], v["stowed_mass_dl"]]
    p_gen = ca.vertcat(p[:n_s], *per)
    assert p_gen.numel() == len(generated)
    args = {"q": q, "qd": qd}
    functions = {}
    for name, f in raw.items():
        ins = [args[a] if a in args else p for a in f.name_in()]
        outs = f(*[args[a] if a in args else p_gen for a in f.name_in()])
        outs = outs if isinstance(outs, (list, tuple)) else [outs]
        functions[name] = ca.Function(name, ins, list(outs), f.name_in(), f.name_out())
    # M and F together, the links evaluated once for both (they are most of the work)
    M, F = ca.cse([raw["mass_matrix"](q, p_gen), raw["forces"](q, qd, p_gen)])
    functions[DYNAMICS] = ca.Function(DYNAMICS, [q, qd, p], [M, F], ["q", "qd", "p"], ["M", "F"])
    return _assembled(PROFILED_RETRACTION, links, coordinates, names, functions, B)


def _assembled(configuration: str, links: int, coordinates: tuple[str, ...], parameter_names: tuple[str, ...],
               functions: dict[str, ca.Function], B: np.ndarray) -> PlanarModel:
    """The PlanarModel of a chain's functions (class docstring: the ODE, the outputs)."""
    nq = len(coordinates)
    damping = damping_function(B)
    x = ca.SX.sym("x", 2 * nq)
    p = ca.SX.sym("p", len(parameter_names))
    c = ca.SX.sym("c", triangle(B.shape[0]))
    q, qd = x[:nq], x[nq:]
    M = functions["mass_matrix"](q, p)
    F = functions["forces"](q, qd, p) + damping(qd, c)[0]
    D, LT, perm = ca.ldl(M)
    qdd = ca.ldl_solve(F, D, LT, perm)
    ode = ca.Function("ode", [x, p, c], [ca.cse(ca.vertcat(qd, qdd))], ["x", "p", "c"], ["xdot"])
    acc = ca.Function("accelerations", [x, p, c], [ca.cse(qdd)], ["x", "p", "c"], ["qdd"])
    outputs = None
    if "contact" in functions and "tip" in functions:
        rows = ca.vertcat(functions["tip"](q, qd, p)[0], *functions["contact"](q, qd, p),
                          qdd[coordinates.index("theta_tug")], functions["joint_moments"](q, qd, p)[0])
        outputs = ca.Function("outputs", [x, p, c], [ca.cse(rows)], ["x", "p", "c"], ["rows"])
        assert outputs.size1_out(0) == OUTPUT_ROWS
    return PlanarModel(
        configuration=configuration,
        links=links,
        coordinates=coordinates,
        parameter_names=parameter_names,
        functions=functions,
        ode=ode,
        accelerations=acc,
        joints=B,
        damping=damping,
        outputs=outputs,
    )


def _joint_map(joint_moments: ca.Function, coordinates: tuple[str, ...], n_parameters: int) -> np.ndarray:
    """B (joints x coordinates) of psi = B q, read off the derivation's joint moments: at a
    straight state they are -(EJ/h) B q, so each row of their Jacobian, scaled by its largest
    entry, is -B_j (every parameter 1 and a unit length: any positive numbers do)."""
    nq = len(coordinates)
    q0 = np.zeros(nq)
    if "length" in coordinates:
        q0[coordinates.index("length")] = 1.0
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nq)
    J = np.asarray(ca.Function("J", [q, qd], [ca.jacobian(joint_moments(q, qd, np.ones(n_parameters)), q)])(
        q0, np.zeros(nq)))
    return np.round(-J / np.abs(J).max(axis=1, keepdims=True), 12)

