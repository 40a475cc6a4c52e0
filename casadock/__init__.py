"""casadock: docking a space tug to a tumbling upper stage with a long flexible probe.

The Python API in one import::

    import casadock
    result = casadock.simulate_docking(casadock.presets.paper_long())
"""

from pathlib import Path as _Path

# In a source checkout run without installing (``python -m casadock`` or ``python -m pytest``
# from the repository root), derivation/ and generated/ sit beside casadock/ rather than in
# it: the install maps them to casadock.derivation and casadock.generated (pyproject.toml).
# Looking in the checkout's root as well makes those two names resolve there too.
if not (_Path(__file__).parent / "generated").is_dir():
    _root = _Path(__file__).resolve().parent.parent
    if (_root / "generated" / "__init__.py").is_file() and (_root / "derivation" / "__init__.py").is_file():
        __path__.append(str(_root))

from . import control, presets, retraction  # noqa: E402
from .docking import DockingResult, SimulationOptions, simulate_docking  # noqa: E402
from .params import ParameterError, Scenario  # noqa: E402

__all__ = ["presets", "retraction", "control", "simulate_docking", "SimulationOptions", "DockingResult", "Scenario", "ParameterError"]
