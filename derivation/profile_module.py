"""The generated module of the profiled probe's boundary problems (derivation/profile.py)."""

from __future__ import annotations

from . import profile as pf
from .chain_module import header
from .emit import Argument, FunctionSpec, Output, render_module
from .fingerprint import profile_hash
from .spatial import PS

MODULE = "profile"
COMMAND = "casadock regenerate"


def render() -> str:
    ends = pf.bending_ends()
    _, inertias = pf.torsion_ends()
    K, M = pf.bending_element()
    Kt, Mt = pf.torsion_element()
    n, nt = K.rows, Kt.rows
    element = Argument("e", (pf.h, pf.EJ0, pf.EJ1, pf.mu0, pf.mu1),
                       "element: length h [m], EJ at its root-side and tip-side ends [N m^2], mu there [kg/m]")
    shaft = Argument("e", (pf.h, pf.GJ0, pf.GJ1, pf.iota0, pf.iota1),
                     "element: length h [m], GJ at its root-side and tip-side ends [N m^2], iota there [kg m]")
    tip_names = ("tug.mass", "tug.inertia", "tug.probe_offset", "debris.mass", "debris.inertia", "nozzle.throat_distance")
    tips = Argument("tips", tuple(PS[k] for k in tip_names), "m1 [kg], J1 [kg m^2], a [m], m2 [kg], J2 [kg m^2], d [m]")
    axial = Argument("axial", (PS["tug.axial_inertia"], PS["debris.axial_inertia"]), "I1, I2 [kg m^2]")
    dofs = (f"degrees of freedom (w0 [m], w0' [1], w1 [m], w1' [1], c_2 .. c_{pf.BUBBLES + 1} [1/m]): the\n"
            "end values at the element's root side (0) and tip side (1), and the Legendre\n"
            "coefficients of w'' inside")
    tdofs = (f"degrees of freedom (theta0, theta1 [rad], c_1 .. c_{pf.BUBBLES} [rad/m]): the end twists and\n"
             "the Legendre coefficients of theta' inside")
    fns = [
        FunctionSpec("bending_element", f"Stiffness K [N/m etc.] and mass M of one element of the profiled beam,\n"
                     f"EJ and mu linear along it; {n} {dofs}.",
                     (element,), (Output("K", K, "N m^2 / m^3 per dof pair"), Output("M", M, "kg per dof pair"))),
        FunctionSpec("torsion_element", f"Stiffness K and inertia M of one element of the profiled shaft, GJ and\n"
                     f"iota linear along it; {nt} {tdofs}.",
                     (shaft,), (Output("K", Kt, "N m per rad^2"), Output("M", Mt, "kg m^2"))),
        FunctionSpec("tip_mass_matrix", "The tip bodies' mass matrix in u = (eta(0), eta'(0), eta(l), eta'(l))\n"
                     "(derivation/boundary.py's M_tip; the tug at xi = 0, the debris at xi = l).",
                     (tips,), (Output("M_tip", ends.M_tip, "kg, kg m, kg m^2"),)),
        FunctionSpec("end_inertias", "The end bodies' axial inertia matrix in (theta(0), theta(l)).",
                     (axial,), (Output("I", inertias, "kg m^2"),)),
    ]
    digest = profile_hash()
    doc = ("The boundary problems of a probe of varying cross-section (see derivation/profile.py): the\n"
           "spectral elements of the profiled beam and shaft, and their end bodies.\n\n"
           "Each builder returns a casadi.Function with named inputs and outputs.")
    constants = {"BUBBLES": pf.BUBBLES, "BENDING_DOFS": n, "TORSION_DOFS": nt, "INPUTS_SHA256": digest}
    return render_module(header=header("profile.py", COMMAND, digest), doc=doc, constants=constants, functions=fns)
