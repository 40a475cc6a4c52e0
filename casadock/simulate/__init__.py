"""Simulation: the docking stage, the retraction over a drive profile (casadock.drive), signal filters."""

from .docking import (INTEGRATORS, OUTCOMES, WALL_TOLERANCE, DockingResult, DockingSummary, SimulationOptions,
                      initial_state, simulate_docking)
from .retraction import SUBSTEPS, RetractionResult, RetractionSummary, check_grid, check_retraction, simulate_retraction

__all__ = ["INTEGRATORS", "OUTCOMES", "WALL_TOLERANCE", "DockingResult", "DockingSummary", "SimulationOptions",
           "initial_state", "simulate_docking",
           "SUBSTEPS", "RetractionResult", "RetractionSummary", "check_grid", "check_retraction",
           "simulate_retraction"]
