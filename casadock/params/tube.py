"""The spatial model's probe torsion where the scenario leaves it unset: that of a thin-walled
round tube with the probe's bending stiffness EJ.

For a thin-walled round tube of radius r and wall t, I = pi r^3 t, J_p = 2 I and G = E/(2 (1 + nu)),
so GJ = G J_p = EJ/(1 + nu); its polar inertia per length is rho J_p = 2 rho I = 2 EJ rho/E,
whatever its mass per length (the torsional wave speed sqrt(GJ / (rho J_p)) = sqrt(G/rho) is the
material's). The values below are aluminium's (the paper names no material).
"""

from __future__ import annotations

from .scenario import Scenario

#: Poisson's ratio of the probe's material [1]
POISSON = 0.33
#: its specific stiffness E/rho [m^2/s^2] (aluminium: 70 GPa / 2700 kg/m^3)
SPECIFIC_STIFFNESS = 2.6e7


def spatial_value(scenario: Scenario, name: str) -> float:
    """The value of ``name`` in ``scenario``; the probe's torsional stiffness and polar inertia
    per length, where unset (None), the thin-walled tube's (module docstring)."""
    value = scenario.value(name)
    if value is not None:
        return float(value)
    EJ = scenario.probe.bending_stiffness
    if name == "probe.torsional_stiffness":
        return EJ / (1 + POISSON)
    if name == "probe.polar_inertia_per_length":
        return 2 * EJ / SPECIFIC_STIFFNESS
    raise ValueError(f"{name} has no value and no default rule")
