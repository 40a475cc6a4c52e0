"""The generated module of the profiled retraction chain (derivation/profiled_retraction.py): the
uniform retraction module's functions, with the profiled parameter vector."""

from __future__ import annotations

import sympy as sp

from . import profiled_retraction
from .chain_module import header, module_name, regenerate_command
from .emit import Argument, FunctionSpec, Output, render_module
from .fingerprint import profiled_retraction_hash


def render(links: int) -> str:
    """Source text of the generated module for ``links`` links."""
    m = profiled_retraction.derive(links)
    pars = profiled_retraction.parameters(links)
    q = Argument("q", tuple(m.q), "generalised coordinates, see COORDINATES")
    qd = Argument("qd", tuple(m.qd), "generalised speeds, d(q)/dt")
    p = Argument("p", tuple(profiled_retraction.parameter_vector(links)), "parameters, see PARAMETERS")
    order = (
        "q = (" + ", ".join(f"{s.name} [{u}]" for s, u in zip(m.q, m.coordinate_units)) + ")\n"
        "p = (" + ", ".join(f"{par.name} [{par.unit}]" for par in pars) + ")"
    )
    fns = [
        FunctionSpec("mass_matrix", f"Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].\n\n{order}",
                     (q, p), (Output("M", m.mass_matrix, "mass matrix"),)),
        FunctionSpec("forces", "Generalised forces F(q, qd, p) of M q'' = F: joint springs and\n"
                     "dampers minus the velocity-product and variable-mass inertia terms [N, N m].",
                     (q, qd, p), (Output("F", m.forces, "generalised forces"),)),
        FunctionSpec("energy", "Kinetic, elastic (joint springs) and contact penalty energy [J].",
                     (q, qd, p), (Output("kinetic", sp.Matrix([m.kinetic_energy]), "J"),
                                  Output("elastic", sp.Matrix([m.elastic_energy]), "J"),
                                  Output("contact", sp.Matrix([m.contact_energy]), "J"))),
        FunctionSpec("momentum", "Linear momentum (px, py) [kg m/s] and angular momentum about\n"
                     "the origin [kg m^2/s] of the whole system.",
                     (q, qd, p), (Output("linear", m.momentum[0:2, 0], "kg m/s"),
                                  Output("angular", m.momentum[2:3, 0], "kg m^2/s"))),
        FunctionSpec("mass_properties", "Total mass [kg], centre of mass (x, y) [m] and polar moment\n"
                     "of inertia about the origin [kg m^2].",
                     (q, p), (Output("mass", m.mass_properties[0:1, 0], "kg"),
                              Output("centre", m.mass_properties[1:3, 0], "m"),
                              Output("polar_inertia", m.mass_properties[3:4, 0], "kg m^2"))),
        FunctionSpec("tip", "Probe tip in the debris frame: axial s and lateral zeta [m] and their\n"
                     "rates [m/s] (velocity relative to the debris).",
                     (q, qd, p), (Output("position", m.tip_local[0:2, 0], "m"),
                                  Output("velocity", m.tip_local[2:4, 0], "m/s"))),
        FunctionSpec("joint_moments", "Moment of each joint's spring and damper on its outer link\n"
                     "[N m]; joint 1 is the root (tug to link 1).",
                     (q, qd, p), (Output("moments", m.joint_moments, "N m"),)),
        FunctionSpec("mid_point", "Position [m] and velocity [m/s] of the probe's middle.",
                     (q, qd, p), (Output("position", m.mid_point[0:2, 0], "m"),
                                  Output("velocity", m.mid_point[2:4, 0], "m/s"))),
    ]
    digest = profiled_retraction_hash(links)
    doc = (
        f"Tug + {links}-link profiled probe + debris, welded retraction configuration (see\n"
        f"derivation/profiled_retraction.py).\n\n"
        f"Each builder returns a casadi.Function with named inputs and outputs.\n{order}"
    )
    constants = {
        "CONFIGURATION": profiled_retraction.CONFIGURATION,
        "LINKS": links,
        "COORDINATES": tuple((s.name, u) for s, u in zip(m.q, m.coordinate_units)),
        "PARAMETERS": tuple((par.name, par.unit) for par in pars),
        "INPUTS_SHA256": digest,
    }
    return render_module(header=header("profiled_retraction.py",
                                       regenerate_command(profiled_retraction.CONFIGURATION, links), digest),
                         doc=doc, constants=constants, functions=fns)


def name(links: int) -> str:
    return module_name(profiled_retraction.CONFIGURATION, links)
