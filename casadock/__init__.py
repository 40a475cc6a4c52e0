"""casadock: docking a space tug to a tumbling upper stage with a long flexible probe.

The Python API in one import::

    import casadock
    result = casadock.simulate_docking(casadock.presets.paper_long())
"""

from . import presets
from .docking import DockingResult, SimulationOptions, simulate_docking
from .params import ParameterError, Scenario

__all__ = ["presets", "simulate_docking", "SimulationOptions", "DockingResult", "Scenario", "ParameterError"]
