"""The generated module of the spatial docking model's pieces (derivation/spatial.py)."""

from __future__ import annotations

import sympy as sp

from . import spatial as sd
from .chain_module import header
from .emit import Argument, FunctionSpec, Output, render_module
from .fingerprint import spatial_hash

MODULE = "spatial_docking"
COMMAND = "casadock regenerate"


def _column(*exprs) -> sp.Matrix:
    return sp.Matrix([*exprs])


def render() -> str:
    m = sd.spatial_docking()
    j, att = m.joint, m.attitude
    p = Argument("p", tuple(sd.parameter_vector()), "parameters, see PARAMETERS")
    alpha = Argument("alpha", tuple(j.alpha), "joint coordinates (twist about x, bend about y, bend about z) [rad]")
    alpha_dot = Argument("alpha_dot", tuple(j.alpha_dot), "their rates [rad/s]")
    v = m.link_values
    link = Argument("link", (v.mass, v.centre, v.inertia, v.polar_inertia),
                    "a link's mass [kg], its centre's distance from its root-side joint [m], bending and polar "
                    "inertia [kg m^2]")
    joint_values = Argument("joint", (v.bending_stiffness, v.torsional_stiffness, v.damping),
                            "a joint's bending and torsion springs [N m/rad], bending damper [N m s/rad]")
    quat = Argument("quaternion", tuple(att.quaternion), "attitude quaternion (w, x, y, z) [1]")
    omega = Argument("omega", tuple(att.omega), "body-frame angular velocity [rad/s]")
    tip = Argument("tip", tuple(m.tip), "the tip's centre in the debris frame [m]")
    tip_dot = Argument("tip_dot", tuple(m.tip_velocity), "its velocity relative to the debris, debris frame [m/s]")
    s = Argument("s", (m.s_axial,), "axial distance from the debris centre towards the exit [m]")
    order = "p = (" + ", ".join(f"{par.name} [{par.unit}]" for par in sd.SPATIAL_PARAMETERS) + ")"
    fns = [
        FunctionSpec("joint", "A probe joint R = R_z(alpha_z) R_y(alpha_y) R_x(alpha_x): the outer link's frame in\n"
                     "the inner one [1]; S, the relative angular velocity in the outer frame per unit\n"
                     "alpha' [1]; bias = (dS/dt) alpha' [rad/s^2].",
                     (alpha, alpha_dot), (Output("rotation", j.rotation, "1"), Output("rate_map", j.rate_map, "1"),
                                          Output("bias", j.bias, "rad/s^2"))),
        FunctionSpec("attitude", "A free body's rotation body -> inertial from its quaternion (normalised) [1],\n"
                     "and the quaternion's rate q' = q (x) (0, omega) / 2 [1/s].",
                     (quat, omega), (Output("rotation", att.rotation, "1"), Output("rate", att.rate, "1/s"))),
        FunctionSpec("link_body", "A probe link's mass [kg], centre in its frame [m] and inertia tensor about\n"
                     "the centre [kg m^2], from its own values.",
                     (link,), (Output("mass", _column(m.link.mass), "kg"),
                               Output("centre", m.link.centre, "m"),
                               Output("inertia", m.link.inertia, "kg m^2"))),
        FunctionSpec("bodies", "Mass [kg] and inertia tensor about the centre [kg m^2] of the tug and the\n"
                     f"debris.\n\n{order}",
                     (p,), (Output("tug_mass", _column(m.tug.mass), "kg"),
                            Output("tug_inertia", m.tug.inertia, "kg m^2"),
                            Output("debris_mass", _column(m.debris.mass), "kg"),
                            Output("debris_inertia", m.debris.inertia, "kg m^2"))),
        FunctionSpec("joint_load", "A joint's spring and damper moments on the outer link, conjugate to alpha\n"
                     "[N m], and the springs' potential [J], from the joint's own values.",
                     (alpha, alpha_dot, joint_values), (Output("moments", m.load.moments, "N m"),
                                                        Output("potential", _column(m.load.potential), "J"))),
        FunctionSpec("contact", "The nozzle wall on the tip, debris frame: gap along the wall's normal [m]\n"
                     "(negative when penetrating), its rate [m/s], the normal force [N], the force on\n"
                     "the tip [N] and the penalty energy [J].",
                     (tip, tip_dot, p), (Output("gap", _column(m.gap.gap), "m"),
                                         Output("gap_rate", _column(m.contact.gap_rate), "m/s"),
                                         Output("normal_force", _column(m.contact.normal_force), "N"),
                                         Output("force", m.contact.force, "N"),
                                         Output("energy", _column(m.contact.energy), "J"))),
        FunctionSpec("nozzle_wall", "The cone's radius R(s) [m] and the largest radius of the tip's centre clear\n"
                     "of the wall, R(s) - r_tip / cos(alpha) [m].",
                     (s, p), (Output("radius", _column(m.wall[0]), "m"), Output("tip_bound", _column(m.wall[1]), "m"))),
    ]
    digest = spatial_hash()
    doc = ("The spatial docking model's pieces (see derivation/spatial.py), independent of the number of\n"
           "links: casadock.model.spatial assembles them into the articulated-body algorithm.\n\n"
           f"Each builder returns a casadi.Function with named inputs and outputs.\n{order}")
    constants = {
        "CONFIGURATION": "spatial_docking",
        "PARAMETERS": tuple((par.name, par.unit) for par in sd.SPATIAL_PARAMETERS),
        "INPUTS_SHA256": digest,
    }
    return render_module(header=header("spatial.py", COMMAND, digest), doc=doc, constants=constants,
                         functions=fns)
