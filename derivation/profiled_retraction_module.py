"""The generated module of the profiled retraction chain (derivation/profiled_retraction.py): the
uniform retraction module's functions, with the profiled parameter vector."""

from __future__ import annotations

from . import profiled_retraction
from .chain_module import header, module_name, regenerate_command
from .emit import Argument, render_module
from .fingerprint import profiled_retraction_hash
from .profiled_module import chain_functions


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
    fns = chain_functions(m, q, qd, p, order, "Generalised forces F(q, qd, p) of M q'' = F: joint springs and\n"
                          "dampers minus the velocity-product and variable-mass inertia terms [N, N m].")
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
