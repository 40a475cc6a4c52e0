"""casadock: docking a space tug to a tumbling upper stage with a long flexible probe.

The pipeline's floors: ``params`` (the vocabulary), ``model`` (the one door to generated
code), ``simulate``, ``analyse``, ``ocp``, ``studies``, ``report``, ``cli``. The Python API
in one import::

    import casadock
    result = casadock.simulate_docking(casadock.presets.paper_long())

The names of the API, and ``__version__`` (read from the installed metadata), are looked up
on first use (PEP 562), so that ``casadock regenerate``, which needs SymPy alone, and
``casadock --help`` do not start CasADi and the simulation floors.
"""

from importlib import import_module

from .params import ParameterError, Scenario, presets

#: where each lazily imported name of the API lives
_LAZY = {
    "natural_frequencies": "analyse", "ControlProblem": "ocp", "SolverOptions": "ocp", "Bounds": "drive", "DockingResult": "simulate",
    "Manoeuvre": "drive", "SimulationOptions": "simulate", "simulate_docking": "simulate",
    "simulate_retraction": "simulate", "RetractionStudy": "studies", "retract": "studies",
    "run_montecarlo": "studies.montecarlo",
}

__all__ = ["presets", "Scenario", "ParameterError", "simulate_docking", "SimulationOptions", "DockingResult",
           "Manoeuvre", "Bounds", "simulate_retraction", "ControlProblem", "SolverOptions", "retract", "RetractionStudy",
           "natural_frequencies", "run_montecarlo", "__version__"]


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(import_module(f".{_LAZY[name]}", __name__), name)
    elif name == "__version__":
        value = _version()
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("casadock")
    except PackageNotFoundError:  # a source tree that was never installed
        return "0+unknown"


def __dir__():
    return sorted(set(globals()) | set(_LAZY) | {"__version__"})
