"""The spatial model's probe torsion where the scenario leaves it unset: that of a thin-walled
round tube with the probe's bending stiffness EJ.

For a thin-walled round tube of radius r and wall t, I = pi r^3 t, J_p = 2 I and G = E/(2 (1 + nu)),
so GJ = G J_p = EJ/(1 + nu); its polar inertia per length is rho J_p = 2 rho I = 2 EJ rho/E,
whatever its mass per length (the torsional wave speed sqrt(GJ / (rho J_p)) = sqrt(G/rho) is the
material's). The values below are aluminium's (the paper names no material).
"""

from __future__ import annotations

from .profile import POISSON, SPECIFIC_STIFFNESS, thin_tube_torsion
from .scenario import Scenario

__all__ = ["POISSON", "SPECIFIC_STIFFNESS", "spatial_value"]


def spatial_value(scenario: Scenario, name: str) -> float:
    """The value of ``name`` in ``scenario``; the probe's torsional stiffness and polar inertia
    per length, where unset (None), the thin-walled tube's (module docstring)."""
    value = scenario.value(name)
    if value is not None:
        return float(value)
    GJ, iota = thin_tube_torsion(scenario.probe.bending_stiffness)
    if name == "probe.torsional_stiffness":
        return GJ
    if name == "probe.polar_inertia_per_length":
        return iota
    raise ValueError(f"{name} has no value and no default rule")
