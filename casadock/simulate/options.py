"""The numerical settings of a docking run (:class:`SimulationOptions`) and the chunk grid
they define: its output intervals, their times and the integrator's step budget per interval."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import budget
from ..params import ParameterError, check, field_label, param
from .integrators import METHODS

INTEGRATORS = METHODS


@dataclass(frozen=True)
class SimulationOptions:
    """Numerical settings of a docking simulation."""

    integrator: str = param("erk", choices=INTEGRATORS, cli="--integrator")  # erk (RK45, adaptive) measured fastest
    time_limit: float = param(4.0, "s", 0, 1e4, low_open=True, cli="--time-limit")
    # the grid on which outputs and accelerations are given
    output_step: float = param(1e-5, "s", 0, 1e-2, low_open=True)
    chunk: float = param(0.02, "s", 0, 10, low_open=True)  # integrated per call before the outcome is checked
    reltol: float = param(1e-10, "1", 0, 1e-2, low_open=True)
    abstol: float = param(1e-10, "1", 0, 1, low_open=True)
    # bound on the integrator's step (0: none; at most chunk). Unbounded, erk stepped over whole
    # grazing contacts at the throat's lip (4 of 966 Monte Carlo samples); 0.1 ms, about the
    # shortest contact at n = 10, costs nothing measurable (docs/docking.md).
    max_step: float = param(1e-4, "s", 0)
    # the run's functions, integrator included, compiled to C (casadock.simulate.functions; erk
    # only): None (the default) where a C compiler exists and the integrator is erk, True insists
    # (a warning and the interpreted functions if compilation fails), False never. The compiled
    # functions give the same numbers to the bit (the same operations in the same order).
    compiled: bool | None = param(None, flag=True)
    filter_hz: float = param(20.0, "Hz", 0, 1e5, low_open=True)  # cut-off of the low-pass filtered peak (docs/docking.md)
    first_phase: float = param(0.2, "s", 0, 1e4, low_open=True)  # after the first contact: the first-phase peak's window
    # bound on the integrator's work per chunk (its max_num_steps, spread over the chunk's output
    # intervals, at least 1000 each): beyond it the run fails (NumericalError) instead of hanging
    max_steps_per_chunk: int = param(2_000_000, "1", 1000, integer=True)
    # energy and momenta along the run (the summary's drift figures and dissipated energy, the
    # integration's own check); False skips them, those fields None: for batches that report
    # none of them (the Monte Carlo study's MC_OPTIONS)
    diagnostics: bool = param(True, flag=True)

    def __post_init__(self):
        check(self)
        if self.max_step > self.chunk:
            raise ParameterError(f"max_step = {self.max_step!r} s is out of range: must be >= 0 and <= chunk "
                                 f"({self.chunk:g}) s")
        if self.compiled is True and self.integrator != "erk":
            raise ParameterError(f"compiled = True needs integrator = 'erk', not {self.integrator!r}: compiled "
                                 "functions carry no derivatives, which cvodes and rosenbrock need")
        if self.chunk < self.output_step:
            raise ParameterError(f"chunk = {self.chunk:g} s must be >= output_step = {self.output_step:g} s")


def intervals(options: SimulationOptions) -> int:
    """The output intervals of one chunk."""
    return max(1, round(options.chunk / options.output_step))


def chunk_grid(options: SimulationOptions) -> np.ndarray:
    """The output times of one chunk after its start [s]: intervals(options) equal intervals."""
    return np.linspace(0.0, options.chunk, intervals(options) + 1)[1:]


def steps_per_interval(options: SimulationOptions) -> int:
    """The integrator's max_num_steps (per output interval) that bounds a chunk's work."""
    return max(1000, options.max_steps_per_chunk // intervals(options))


#: Bytes a docking run holds per output point and value of its history (the state and the
#: output rows): the chunks' pieces and their joined arrays, then the signals derived from
#: them (the filtered acceleration, the root moment); ``tests/test_budget.py`` checks the
#: estimate against a run's traced peak.
HISTORY_BYTES = 8 * 3


def check_history(options: SimulationOptions, width: int, links: int, runs: int = 1) -> None:
    """ParameterError (exit 2) naming the time limit unless ``runs`` histories of ``width``
    values a point (the state and the output rows), up to ``options.time_limit`` on the
    output grid, fit in this machine's memory (casadock.budget)."""
    points = options.time_limit / options.output_step + 1
    per_second = runs * width * HISTORY_BYTES / options.output_step
    name = field_label(SimulationOptions, "time_limit")
    each = f" for each of {runs} runs at once" if runs > 1 else ""
    budget.check(
        points * runs * width * HISTORY_BYTES,
        f"{name} = {options.time_limit:g} s keeps {points:.3g} output points of {width} values{each} "
        f"(every {options.output_step:g} s)",
        lambda limit: f"{name} must be <= {limit / per_second:.3g} s here at {links} links"
        + (f" and {runs} workers" if runs > 1 else ""))
