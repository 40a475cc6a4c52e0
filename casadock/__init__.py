"""casadock: docking a space tug to a tumbling upper stage with a long flexible probe.

The pipeline's floors: ``params`` (the vocabulary), ``model`` (the one door to generated
code), ``simulate``, ``analyse``, ``ocp``, ``studies``, ``report``, ``cli``. The Python API
in one import::

    import casadock
    result = casadock.simulate_docking(casadock.presets.paper_long())

The names of the API are imported on first use (PEP 562), so that ``casadock regenerate``,
which needs SymPy alone, does not start numpy, CasADi and the simulation floors.
"""

from importlib import import_module
from importlib.metadata import PackageNotFoundError, version

from .params import ParameterError, Scenario, presets

#: where each lazily imported name of the API lives
_LAZY = {
    "natural_frequencies": "analyse", "ControlProblem": "ocp", "SolverOptions": "ocp", "Bounds": "drive", "DockingResult": "simulate",
    "Manoeuvre": "drive", "SimulationOptions": "simulate", "simulate_docking": "simulate",
    "simulate_retraction": "simulate", "RetractionStudy": "studies", "retract": "studies",
    "run_montecarlo": "studies.montecarlo",
}

try:
    __version__ = version("casadock")
except PackageNotFoundError:  # a source tree that was never installed
    __version__ = "0+unknown"

__all__ = ["presets", "Scenario", "ParameterError", "simulate_docking", "SimulationOptions", "DockingResult",
           "Manoeuvre", "Bounds", "simulate_retraction", "ControlProblem", "SolverOptions", "retract", "RetractionStudy",
           "natural_frequencies", "run_montecarlo", "__version__"]


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
