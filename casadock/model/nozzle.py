"""The nozzle's wall, from the generated code.

The cone is defined once, in the derivation (derivation/chain.py, ``nozzle_wall``): the
contact law uses it, and the docking modules carry it as the CasADi function
``nozzle_wall(s, p)``. Everything in casadock that needs the wall -- the outcome of a docking,
the Monte Carlo classifier, the largest start offset, the plots -- reads it here. With s the
axial position in the debris frame [m],

    R(s)     = R_t + (s - d_t) (R_e - R_t) / (d_e - d_t)       the wall's radius [m],
    zeta_max = R(s) - r_tip / cos(alpha),  cos(alpha) = (d_e - d_t) / sqrt((d_e - d_t)^2 + (R_e - R_t)^2),

zeta_max being the largest |zeta| of the tip's centre clear of the wall (gap g = 0), the cone
extended beyond its throat and exit planes.
"""

from __future__ import annotations

import casadi as ca

from ..memo import memo
from ..params import ParameterError, Scenario
from .cache import generated_module


@memo(32)
def _wall(links: int) -> tuple[ca.Function, tuple[str, ...]]:
    """The generated ``nozzle_wall`` of the docking module for ``links`` links (the wall does
    not depend on the link count; this is the module the scenario's docking runs, or, for a
    probe with a profile, the uniform twin of it: the profiled chain's wall is the same
    derivation/chain.py cone) and the names of its parameter vector, in order."""
    module = generated_module("docking", links)
    return module.nozzle_wall(), tuple(name for name, _ in module.PARAMETERS)


def nozzle_wall(scenario: Scenario, s: float) -> tuple[float, float]:
    """(R(s), zeta_max(s)) [m] at axial position ``s`` [m]: the wall's radius and the largest
    |zeta| of the tip's centre clear of it (module docstring)."""
    f, names = _wall(scenario.probe.links)
    out = f(float(s), [float(scenario.value(name)) for name in names])
    return float(out[0]), float(out[1])


def wall_radius(scenario: Scenario, s: float) -> float:
    """Largest |zeta| [m] of the tip's centre at axial position ``s`` [m] clear of the cone's
    wall, R(s) - r_tip / cos(alpha) (the cone extended beyond its exit and throat planes)."""
    return nozzle_wall(scenario, s)[1]


def max_offset(scenario: Scenario) -> float:
    """Largest |initial.offset| [m] that starts the tip on the exit plane clear of the wall:
    R_e - r_tip / cos(alpha)."""
    return wall_radius(scenario, scenario.nozzle.exit_distance)


def check_start(scenario: Scenario) -> Scenario:
    """``scenario``, or a ParameterError if its tip starts outside the nozzle
    (|initial.offset| >= :func:`max_offset`)."""
    clear = max_offset(scenario)
    if abs(scenario.initial.offset) >= clear:
        raise ParameterError(
            f"initial.offset = {scenario.initial.offset:g} m puts the tip outside the nozzle at the start: "
            f"|initial.offset| must be < {clear:g} m (nozzle.exit_radius less the tip's clearance)")
    return scenario
