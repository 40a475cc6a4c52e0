"""Simulation: the docking stage, the retraction drive and its simulation, signal filters."""

from .docking import (INTEGRATORS, OUTCOMES, WALL_TOLERANCE, DockingResult, DockingSummary, SimulationOptions,
                      initial_state, simulate_docking)
from .drive import Bounds, Manoeuvre, Profile, check_manoeuvre, constant_rate_profile, minimum_duration
from .retraction import RetractionResult, RetractionSummary, simulate_retraction

__all__ = ["INTEGRATORS", "OUTCOMES", "WALL_TOLERANCE", "DockingResult", "DockingSummary", "SimulationOptions",
           "initial_state", "simulate_docking", "Bounds", "Manoeuvre", "Profile", "check_manoeuvre",
           "constant_rate_profile", "minimum_duration", "RetractionResult", "RetractionSummary", "simulate_retraction"]
