"""Analysis: the boundary problem's natural frequencies, mode shapes and modal response, the
frozen retraction problem, and the sensitivity of a motion to its start."""

from . import modes
from .modes import frequencies_along, frozen_scenario, natural_frequencies
from .sensitivity import Ensemble, ProfileStatistics, check_ensemble, growth_rate, nearby_states, separation

__all__ = ["modes", "frequencies_along", "frozen_scenario", "natural_frequencies", "Ensemble", "ProfileStatistics", "check_ensemble",
           "growth_rate", "nearby_states", "separation"]
