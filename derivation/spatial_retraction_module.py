"""The generated module of the spatial retraction model's own pieces (derivation/spatial_retraction.py)."""

from __future__ import annotations

import sympy as sp

from . import spatial as sd
from . import spatial_retraction as sr
from .chain_module import header
from .emit import Argument, FunctionSpec, Output, render_module
from .fingerprint import spatial_retraction_hash

MODULE = "spatial_retraction"
COMMAND = "casadock regenerate"


def _column(*exprs) -> sp.Matrix:
    return sp.Matrix([*exprs])


def _length_function(name: str, doc: str, piece: sr.LengthDependent, what: str, p: Argument) -> FunctionSpec:
    length = Argument(piece.length.name, (piece.length,), what)
    return FunctionSpec(name, doc, (length, p), (Output("values", piece.values, "SI"),
                                                 Output("slopes", piece.slopes, "SI per m")))


def render() -> str:
    joint = sd.joint_kinematics()
    m = sr.spatial_retraction(joint)
    b, s = m.body, m.sliding
    p = Argument("p", tuple(sd.parameter_vector()), "parameters, see PARAMETERS")
    alpha = Argument("alpha", tuple(joint.alpha), "joint coordinates (twist about x, bend about y, bend about z) [rad]")
    alpha_dot = Argument("alpha_dot", tuple(joint.alpha_dot), "their rates [rad/s]")
    slide = Argument("slide", (s.offset_rate, s.offset_acceleration),
                     "the joint origin's rate [m/s] and acceleration [m/s^2] along the inner frame's x")
    v = Argument("v", tuple(b.velocity), "the frame's spatial velocity (angular [rad/s]; linear [m/s]), its coordinates")
    values = Argument("values", tuple(b.values), "mass [kg], centre on x [m], transverse and polar inertia about it [kg m^2]")
    rates = Argument("rates", tuple(b.rates), "their rates [kg/s, m/s, kg m^2/s]")
    c_ddot = Argument("c_ddot", (b.centre_acceleration,), "the centre's acceleration along x [m/s^2]")
    order = "p = (" + ", ".join(f"{par.name} [{par.unit}]" for par in sd.SPATIAL_PARAMETERS) + ")"
    fns = [
        FunctionSpec("sliding_joint", "A probe joint whose origin slides along the inner frame's x: the outer frame's\n"
                     "relative velocity u = (0; o' R^T e_x) [rad/s; m/s] and its componentwise rate\n"
                     "[rad/s^2; m/s^2].",
                     (alpha, alpha_dot, slide), (Output("velocity", s.velocity, "rad/s; m/s"),
                                                 Output("bias", s.bias, "rad/s^2; m/s^2"))),
        FunctionSpec("growing_body", "A body whose mass, centre (c, 0, 0) and inertia diag(J_p, J, J) change: its\n"
                     "spatial inertia about the frame's origin, momentum h = dT/dv [kg m^2/s; kg m/s],\n"
                     "Euler-Poincare bias v x* h + dh/dt at fixed v [N m; N] and kinetic energy [J].",
                     (v, values, rates, c_ddot), (Output("inertia", b.inertia, "kg, kg m, kg m^2"),
                                                  Output("momentum", b.momentum, "kg m^2/s; kg m/s"),
                                                  Output("bias", b.bias, "N m; N"),
                                                  Output("kinetic", _column(b.kinetic), "J"))),
        _length_function("welded_debris", "The debris welded on link n: (mass [kg], centre on the link's x [m],\n"
                         "transverse and axial inertia [kg m^2]) and slopes d/dh at the link's length h.\n\n"
                         f"{order}", m.debris, "the link's length [m]", p),
    ]
    digest = spatial_retraction_hash()
    doc = ("The spatial retraction model's own pieces (see derivation/spatial_retraction.py), independent of\n"
           "the number of links: casadock.model.spatial_retraction assembles them, with the spatial\n"
           "docking module's joints, attitudes and springs, into the articulated-body algorithm.\n\n"
           f"Each builder returns a casadi.Function with named inputs and outputs.\n{order}")
    constants = {
        "CONFIGURATION": "spatial_retraction",
        "PARAMETERS": tuple((par.name, par.unit) for par in sd.SPATIAL_PARAMETERS),
        "INPUTS_SHA256": digest,
    }
    return render_module(header=header("spatial_retraction.py", COMMAND, digest), doc=doc, constants=constants,
                         functions=fns)
