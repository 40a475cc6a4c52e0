"""The symbolic parameters and coordinates shared by every derivation.

The order of ``PARAMETERS`` is the order of the parameter vector ``p`` of every generated
CasADi function; the runtime reads it back from the generated module, so this file is the
single source of truth for it.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Parameter:
    """One entry of the parameter vector: vocabulary name, code symbol, SI unit."""

    name: str
    symbol: str
    unit: str


#: Entries of the parameter vector ``p``, in order.
PARAMETERS: tuple[Parameter, ...] = (
    Parameter("tug.mass", "m_tug", "kg"),
    Parameter("tug.inertia", "J_tug", "kg m^2"),
    Parameter("tug.probe_offset", "a_root", "m"),
    Parameter("probe.length", "l_probe", "m"),
    Parameter("probe.bending_stiffness", "EJ", "N m^2"),
    Parameter("probe.mass_per_length", "mu", "kg/m"),
    Parameter("probe.joint_damping", "D_bend", "N m^2 s"),
    Parameter("debris.mass", "m_debris", "kg"),
    Parameter("debris.inertia", "J_debris", "kg m^2"),
    Parameter("nozzle.exit_radius", "R_exit", "m"),
    Parameter("nozzle.throat_radius", "R_throat", "m"),
    Parameter("nozzle.exit_distance", "d_exit", "m"),
    Parameter("nozzle.throat_distance", "d_throat", "m"),
    Parameter("contact.stiffness", "c_N", "N/m"),
    Parameter("contact.damping", "k_N", "N s/m"),
    Parameter("contact.friction", "mu_f", "1"),
    Parameter("contact.friction_velocity", "v_slip", "m/s"),
    Parameter("contact.tip_radius", "r_tip", "m"),
)

#: SymPy symbol for each parameter, by vocabulary name. No assumptions: nothing relies on
#: them, and SymPy's assumption queries were a third of the derivation time.
P = {par.name: sp.Symbol(par.symbol) for par in PARAMETERS}


def parameter_vector() -> list[sp.Symbol]:
    """The parameter symbols in the order of ``p``."""
    return [P[par.name] for par in PARAMETERS]
