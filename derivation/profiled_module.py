"""The generated module of the profiled docking chain (derivation/profiled.py): the uniform
docking module's functions, with the profiled parameter vector."""

from __future__ import annotations

import sympy as sp

from . import profiled
from .chain import S_AXIAL
from .chain_module import header, module_name, regenerate_command
from .emit import Argument, FunctionSpec, Output, render_module
from .fingerprint import profiled_hash


def chain_functions(m, q: Argument, qd: Argument, p: Argument, order: str, forces_doc: str) -> list[FunctionSpec]:
    """The functions every profiled chain module emits (the docking's and the retraction's), from
    the derived chain ``m``; ``forces_doc`` says what its generalised forces hold."""
    return [
        FunctionSpec("mass_matrix", f"Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].\n\n{order}",
                     (q, p), (Output("M", m.mass_matrix, "mass matrix"),)),
        FunctionSpec("forces", forces_doc,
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


def render(links: int) -> str:
    """Source text of the generated module for ``links`` links."""
    m = profiled.derive(links)
    pars = profiled.parameters(links)
    q = Argument("q", tuple(m.q), "generalised coordinates, see COORDINATES")
    qd = Argument("qd", tuple(m.qd), "generalised speeds, d(q)/dt")
    p = Argument("p", tuple(profiled.parameter_vector(links)), "parameters, see PARAMETERS")
    order = (
        "q = (" + ", ".join(f"{s.name} [{u}]" for s, u in zip(m.q, m.coordinate_units)) + ")\n"
        "p = (" + ", ".join(f"{par.name} [{par.unit}]" for par in pars) + ")"
    )
    fns = chain_functions(m, q, qd, p, order, "Generalised forces F(q, qd, p) of M q'' = F: joint springs and\n"
                          "dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].") + [
        FunctionSpec("contact", "Nozzle contact, upper and lower wall: gap along the wall normal [m]\n"
                     "(negative when penetrating), its rate [m/s], normal force on the tip [N].",
                     (q, qd, p), (Output("gap", m.gap, "m"), Output("gap_rate", m.gap_rate, "m/s"),
                                  Output("normal_force", m.normal_force, "N"))),
        FunctionSpec("nozzle_wall", "The nozzle's wall at axial position s in the debris frame [m]: its radius\n"
                     "R(s) [m] and the largest |zeta| of the tip's centre clear of it, R(s) - r_tip / cos(alpha) [m].",
                     (Argument("s", (S_AXIAL,), "axial position in the debris frame [m]"), p),
                     (Output("radius", m.nozzle_wall[0:1, 0], "m"), Output("tip_bound", m.nozzle_wall[1:2, 0], "m"))),
    ]
    digest = profiled_hash(links)
    doc = (
        f"Tug + {links}-link profiled probe + debris, docking configuration (see derivation/profiled.py).\n\n"
        f"Each builder returns a casadi.Function with named inputs and outputs.\n{order}"
    )
    constants = {
        "CONFIGURATION": profiled.CONFIGURATION,
        "LINKS": links,
        "COORDINATES": tuple((s.name, u) for s, u in zip(m.q, m.coordinate_units)),
        "PARAMETERS": tuple((par.name, par.unit) for par in pars),
        "INPUTS_SHA256": digest,
    }
    return render_module(header=header("profiled.py", regenerate_command(profiled.CONFIGURATION, links), digest),
                         doc=doc, constants=constants, functions=fns)


def name(links: int) -> str:
    return module_name(profiled.CONFIGURATION, links)
